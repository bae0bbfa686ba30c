//! `sinr-phases` and `weights`: the C2 SINR per flight phase against the threshold, and c_syn
//! over the phase weights.

use super::*;

/// One run of `weights`: the weights, the seed, c_syn, the success rate and the stations.
type WeightRun = ([f64; 3], u64, f64, f64, usize);

/// The thresholds of `sinr-phases`, dB.
pub(super) const THRESHOLDS_DB: [f64; 6] = [14.0, 16.0, 18.0, 20.0, 22.0, 24.0];

/// The phases of SPEC §5, in the order of `coverage::SinrDb`.
pub(super) const PHASES: [&str; 3] = ["terminal", "vertical", "corridor"];

pub(super) fn sinr_phases(ctx: &Ctx<'_>, dir: &Path) -> Result<(), LabError> {
    use hdnf_core::generator::{GenSpec, generate};
    let req = ctx.req;
    let schemes = ["hdnf", "matd3_2d"];
    let mut jobs = Vec::new();
    for &area in &AREAS_M {
        for &seed in &req.seeds {
            for scheme in schemes {
                jobs.push((area, seed, scheme));
            }
        }
    }
    // Per phase, the fraction of samples at or above each threshold.
    type Probs = [[f64; THRESHOLDS_DB.len()]; 3];
    let probs: Vec<Probs> = parallel(req, "sinr-phases", &jobs, |&(area, seed, scheme)| {
        let mut s = generate(&GenSpec {
            area_m: area,
            tasks: 30,
            max_bs: paired_max_bs(area),
            seed,
        });
        ctx.models.apply(&mut s);
        let r = plan_with(ctx.req, &s, scheme).map_err(|e| format!("{area} m seed {seed}: {e}"))?;
        let ev = hdnf_core::coverage::evaluate(&s, &r.deployment.bs);
        let mut p = [[0.0; THRESHOLDS_DB.len()]; 3];
        for (k, xs) in [
            &ev.sinr_db.terminal,
            &ev.sinr_db.vertical,
            &ev.sinr_db.corridor,
        ]
        .into_iter()
        .enumerate()
        {
            for (t, &g) in THRESHOLDS_DB.iter().enumerate() {
                p[k][t] = hdnf_core::coverage::share_at_least(xs.iter().copied(), g);
            }
        }
        Ok(p)
    })?;
    let results: Vec<(f64, u64, &str, Probs)> = jobs
        .iter()
        .zip(probs)
        .map(|(&(a, seed, scheme), p)| (a, seed, scheme, p))
        .collect();

    let mut csv = String::from("area_m,seed,scheme,phase,threshold_db,probability\n");
    for (area, seed, scheme, p) in &results {
        for (k, phase) in PHASES.iter().enumerate() {
            for (t, g) in THRESHOLDS_DB.iter().enumerate() {
                let _ = writeln!(csv, "{area},{seed},{scheme},{phase},{g},{:.6}", p[k][t]);
            }
        }
    }
    write(&dir.join("sinr_phases.csv"), &csv)?;
    let mean = |scheme: &str, area: Option<f64>, k: usize, t: usize| -> f64 {
        let xs: Vec<f64> = results
            .iter()
            .filter(|r| r.2 == scheme && area.is_none_or(|a| r.0 == a))
            .map(|r| r.3[k][t])
            .filter(|x| x.is_finite())
            .collect();
        if xs.is_empty() {
            f64::NAN
        } else {
            xs.iter().sum::<f64>() / xs.len() as f64
        }
    };
    let mut md = format!(
        "# sinr-phases\n\n`hdnf experiment sinr-phases --seeds {}{}`: for each scheme's planned deployment (30 tasks, \
         {}), the share of SPEC §5's samples of each flight phase whose C2 SINR (every station \
         counted, as `hdnf evaluate`) is at least the threshold. Means over {} seeds; every value is in \
         sinr_phases.csv.\n",
        seeds_text(&req.seeds),
        models_flags(ctx.models),
        ctx.models.text(),
        req.seeds.len()
    );
    for (k, phase) in PHASES.iter().enumerate() {
        let mut series = Vec::new();
        for scheme in schemes {
            for area in [3000.0, 5000.0] {
                series.push(Series {
                    name: format!("{scheme}, {area} m"),
                    points: THRESHOLDS_DB
                        .iter()
                        .enumerate()
                        .map(|(t, &g)| (g, mean(scheme, Some(area), k, t)))
                        .filter(|p| p.1.is_finite())
                        .collect(),
                    raw: vec![],
                });
            }
        }
        let title = format!(
            "{phase} phase: P(SINR ≥ threshold){}",
            models_suffix(ctx.models)
        );
        hdnf_plot::line_chart(
            &dir.join(format!("sinr_{phase}")),
            &series,
            &Labels {
                title: &title,
                x: "threshold (dB)",
                y: "C2 satisfaction probability",
            },
        )?;
        let _ = writeln!(md, "\n## {phase}\n\n![{phase}](sinr_{phase}.png)\n");
        let _ = writeln!(
            md,
            "| scheme, area | {} |",
            THRESHOLDS_DB
                .iter()
                .map(|g| format!("{g} dB"))
                .collect::<Vec<_>>()
                .join(" | ")
        );
        let _ = writeln!(md, "|---|{}", "---:|".repeat(THRESHOLDS_DB.len()));
        for scheme in schemes {
            for area in AREAS_M.iter().map(|&a| Some(a)).chain([None]) {
                let cells: Vec<String> = (0..THRESHOLDS_DB.len())
                    .map(|t| format!("{:.3}", mean(scheme, area, k, t)))
                    .collect();
                let name = area.map_or_else(
                    || format!("**{scheme}, all**"),
                    |a| format!("{scheme}, {a} m"),
                );
                let _ = writeln!(md, "| {name} | {} |", cells.join(" | "));
            }
        }
    }
    write(&dir.join("sinr_phases.md"), &md)?;
    Ok(())
}

/// The phase weights of `weights`: the simplex in steps of 0.1 (66 points).
pub(super) fn weight_grid() -> Vec<[f64; 3]> {
    let mut out = Vec::new();
    for i in 0..=10u32 {
        for j in 0..=(10 - i) {
            let (t, v) = (f64::from(i) / 10.0, f64::from(j) / 10.0);
            out.push([t, v, (1.0 - t - v).max(0.0)]);
        }
    }
    out
}

pub(super) fn weights(ctx: &Ctx<'_>, dir: &Path) -> Result<(), LabError> {
    use hdnf_core::generator::{GenSpec, generate};
    let req = ctx.req;
    const AREA_M: f64 = 3000.0;
    let grid = weight_grid();
    let jobs: Vec<([f64; 3], u64)> = grid
        .iter()
        .flat_map(|&w| req.seeds.iter().map(move |&seed| (w, seed)))
        .collect();
    let deployer = hdnf_core::deploy::DEFAULT_DEPLOYER;
    let metrics = parallel(req, "weights", &jobs, |&(w, seed)| {
        let mut s = generate(&GenSpec {
            area_m: AREA_M,
            tasks: 30,
            max_bs: paired_max_bs(AREA_M),
            seed,
        });
        s.weights.phase = w;
        ctx.models.apply(&mut s);
        let r = plan_with(ctx.req, &s, deployer)
            .map_err(|e| format!("weights {w:?} seed {seed}: {e}"))?;
        Ok((r.metrics.c_syn, r.metrics.success_rate, r.metrics.bs_count))
    })?;
    let results: Vec<([f64; 3], u64, f64, f64, usize)> = jobs
        .iter()
        .zip(metrics)
        .map(|(&(w, seed), (c, sr, n))| (w, seed, c, sr, n))
        .collect();
    let mut csv = String::from("omega_t,omega_v,omega_c,seed,c_syn,success_rate,bs_count\n");
    for (w, seed, c, sr, n) in &results {
        let _ = writeln!(
            csv,
            "{:.1},{:.1},{:.1},{seed},{c:.6},{sr:.6},{n}",
            w[0], w[1], w[2]
        );
    }
    write(&dir.join("weights.csv"), &csv)?;
    let mean_at = |w: &[f64; 3], f: &dyn Fn(&WeightRun) -> f64| -> f64 {
        let xs: Vec<f64> = results
            .iter()
            .filter(|r| r.0.iter().zip(w).all(|(a, b)| (a - b).abs() < 1e-9))
            .map(f)
            .collect();
        if xs.is_empty() {
            f64::NAN
        } else {
            xs.iter().sum::<f64>() / xs.len() as f64
        }
    };
    let points: Vec<(f64, f64, f64, f64)> = grid
        .iter()
        .map(|w| (w[0], w[1], w[2], mean_at(w, &|r| r.2)))
        .filter(|p| p.3.is_finite())
        .collect();
    hdnf_plot::ternary(
        &dir.join("weights"),
        &format!(
            "c_syn of the planned deployment ({deployer}, {AREA_M} m){}",
            models_suffix(ctx.models)
        ),
        [
            "ω_t = 1 (terminal)",
            "ω_v = 1 (vertical)",
            "ω_c = 1 (corridor)",
        ],
        "c_syn",
        &points,
    )?;
    let best = points
        .iter()
        .copied()
        .fold(None::<(f64, f64, f64, f64)>, |b, p| {
            if b.is_none_or(|b| p.3 > b.3) {
                Some(p)
            } else {
                b
            }
        });
    let worst = points
        .iter()
        .copied()
        .fold(None::<(f64, f64, f64, f64)>, |b, p| {
            if b.is_none_or(|b| p.3 < b.3) {
                Some(p)
            } else {
                b
            }
        });
    let default = hdnf_core::scenario::Weights::default().phase;
    let mut md = format!(
        "# weights\n\n`hdnf experiment weights --seeds {}{}`: the default deployer (`{deployer}`) plans the {AREA_M} m \
         configuration (30 tasks, 15 stations, {}) with the phase weights (ω_t, ω_v, ω_c) of eq. 25 on a 0.1 grid of \
         the simplex (66 points), and the plot shows the mean c_syn of its deployment over {} seeds. The weights \
         enter c_syn directly and the pruning of Algorithm 3 (which keeps c_syn within ε). Every run is in \
         weights.csv.\n\n![weights](weights.png)\n\n",
        seeds_text(&req.seeds),
        models_flags(ctx.models),
        ctx.models.text(),
        req.seeds.len()
    );
    for (name, p) in [("highest", best), ("lowest", worst)] {
        if let Some(p) = p {
            let _ = writeln!(
                md,
                "- {name} c_syn: {:.3} at (ω_t, ω_v, ω_c) = ({:.1}, {:.1}, {:.1})",
                p.3, p.0, p.1, p.2
            );
        }
    }
    let _ = writeln!(
        md,
        "- SPEC's default weights ({:.1}, {:.1}, {:.1}): c_syn {:.3}, success rate {:.1} %, {:.1} stations",
        default[0],
        default[1],
        default[2],
        mean_at(&default, &|r| r.2),
        100.0 * mean_at(&default, &|r| r.3),
        mean_at(&default, &|r| r.4 as f64)
    );
    write(&dir.join("weights.md"), &md)?;
    Ok(())
}
