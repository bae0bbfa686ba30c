//! `scaling`, `distributions` and `models`: the runs of every scheme over the five
//! configurations, their means, their boxplots, and the same under the other models.

use super::*;

/// A metric of `scaling`: its CSV column, its caption, and its value in a run.
type Metric<'a> = (&'a str, &'a str, &'a dyn Fn(&Row) -> f64);

/// A metric of `distributions`: CSV column, caption, y axis, and the value of a run (none where
/// it is undefined: no task completed).
type DistMetric = (
    &'static str,
    &'static str,
    &'static str,
    fn(&Row) -> Option<f64>,
);

/// The C2 models of SPEC §11 that `scaling` runs: `(name, radio.c2_end_to_end)`.
pub(super) const C2_MODELS: [(&str, bool); 2] = [("end_to_end", true), ("link_level", false)];

/// The runs of `scaling` under `ctx.models`: every scheme, area and seed, under both C2
/// models (from the cache when an earlier experiment planned them).
pub(super) fn scaling_rows(ctx: &Ctx<'_>) -> Result<ScalingRuns, LabError> {
    if let Some(rows) = ctx
        .cache
        .scaling
        .lock()
        .ok()
        .and_then(|c| c.iter().find(|e| e.0 == ctx.models).map(|e| e.1.clone()))
    {
        return Ok(rows);
    }
    let req = ctx.req;
    let configs: Vec<(f64, usize)> = AREAS_M.iter().map(|&a| (a, paired_max_bs(a))).collect();
    let total = configs.len() * req.seeds.len() * SCHEMES.len() * C2_MODELS.len();
    let bar = progress(req, "scaling", total);
    let mut all: Vec<(&'static str, Row)> = Vec::new();
    for (model, end_to_end) in C2_MODELS {
        let grid = compare::Grid {
            configs: configs.clone(),
            seeds: req.seeds.clone(),
            tasks: 30,
            deployers: SCHEMES.iter().map(|s| s.to_string()).collect(),
            modes: vec![ctx.models.interference],
            threads: req.threads,
            options: PlanOptions::default(),
            c2_end_to_end: end_to_end,
            energy_model: ctx.models.energy,
            server: req.server.clone(),
        };
        let rows = compare::run(&grid, &compare::by_name, &|| bar.inc(1))?;
        all.extend(rows.into_iter().map(|r| (model, r)));
    }
    bar.finish_and_clear();
    let all = Arc::new(all);
    if let Ok(mut c) = ctx.cache.scaling.lock() {
        c.push((ctx.models, all.clone()));
    }
    Ok(all)
}

pub(super) fn opt(x: Option<f64>) -> String {
    x.map_or(String::new(), |v| format!("{v:.6}"))
}

pub(super) fn scaling(ctx: &Ctx<'_>, dir: &Path) -> Result<(), LabError> {
    let req = ctx.req;
    let all = scaling_rows(ctx)?;
    let mut csv = String::from(
        "c2_model,area_m,max_bs,seed,scheme,success_rate,outage_slots,bs_count,c_syn,c_conn,mean_delivery_s,energy_per_success_kj\n",
    );
    for (model, r) in all.iter() {
        let _ = writeln!(
            csv,
            "{model},{},{},{},{},{:.6},{},{},{:.6},{:.6},{},{}",
            r.area_m,
            r.max_bs,
            r.seed,
            r.deployer,
            r.success_rate,
            r.outage_slots,
            r.bs_count,
            r.c_syn,
            r.c_conn,
            opt(r.mean_delivery_s),
            opt(r.energy_per_success_kj)
        );
    }
    write(&dir.join("scaling.csv"), &csv)?;
    let mean = |model: &str, scheme: &str, area: f64, f: &dyn Fn(&Row) -> f64| -> f64 {
        let xs: Vec<f64> = all
            .iter()
            .filter(|(m, r)| *m == model && r.deployer == scheme && r.area_m == area)
            .map(|(_, r)| f(r))
            .collect();
        if xs.is_empty() {
            f64::NAN
        } else {
            xs.iter().sum::<f64>() / xs.len() as f64
        }
    };
    let metrics: [Metric<'_>; 3] = [
        ("outage_slots", "total outage slots (1 s)", &|r: &Row| {
            r.outage_slots as f64
        }),
        ("bs_count", "deployed UAV-BSs", &|r: &Row| r.bs_count as f64),
        ("success_rate", "task success rate", &|r: &Row| {
            r.success_rate
        }),
    ];
    let mut md = format!(
        "# scaling\n\n`hdnf experiment scaling --seeds {}{}`: 30 tasks, {}, the paper's five \
         configurations (3000 m with 15 stations … 5000 m with 35), every scheme on the same scenario of each seed. \
         Means over {} seeds; every run is in scaling.csv.\n",
        seeds_text(&req.seeds),
        models_flags(ctx.models),
        ctx.models.text(),
        req.seeds.len()
    );
    for (model, _) in C2_MODELS {
        let _ = writeln!(md, "\n## C2 model `{model}`\n");
        for (key, label, f) in &metrics {
            let series: Vec<Series> = SCHEMES
                .iter()
                .map(|s| Series {
                    name: s.to_string(),
                    points: AREAS_M
                        .iter()
                        .map(|&a| (a, mean(model, s, a, *f)))
                        .filter(|p| p.1.is_finite())
                        .collect(),
                    raw: vec![],
                })
                .collect();
            let title = format!(
                "{label} against the area ({model} C2){}",
                models_suffix(ctx.models)
            );
            hdnf_plot::line_chart(
                &dir.join(format!("{key}_{model}")),
                &series,
                &Labels {
                    title: &title,
                    x: "area side (m)",
                    y: label,
                },
            )?;
            let _ = writeln!(md, "![{label}]({key}_{model}.png)\n");
            let _ = writeln!(
                md,
                "| {label} | {} |",
                AREAS_M
                    .iter()
                    .map(|a| format!("{a} m"))
                    .collect::<Vec<_>>()
                    .join(" | ")
            );
            let _ = writeln!(md, "|---|{}", "---:|".repeat(AREAS_M.len()));
            for s in SCHEMES {
                let cells: Vec<String> = AREAS_M
                    .iter()
                    .map(|&a| fmt_metric(key, mean(model, s, a, *f)))
                    .collect();
                let _ = writeln!(md, "| {s} | {} |", cells.join(" | "));
            }
            md.push('\n');
        }
    }
    write(&dir.join("scaling.md"), &md)?;
    Ok(())
}

/// The metrics of `distributions`: CSV column, caption, y axis, and the value of a run (none
/// where it is undefined: no task completed).
pub(super) const DIST_METRICS: [DistMetric; 4] = [
    ("success_rate", "task success rate", "success rate", |r| {
        Some(r.success_rate)
    }),
    (
        "outage_slots",
        "total outage slots",
        "outage slots (1 s each)",
        |r| Some(r.outage_slots as f64),
    ),
    (
        "mean_delivery_s",
        "mean delivery time of the successful tasks",
        "time (s)",
        |r| r.mean_delivery_s,
    ),
    (
        "energy_per_success_kj",
        "energy per successful task",
        "energy (kJ)",
        |r| r.energy_per_success_kj,
    ),
];

pub(super) fn distributions(ctx: &Ctx<'_>, dir: &Path) -> Result<(), LabError> {
    let req = ctx.req;
    let all = scaling_rows(ctx)?;
    let mut csv = String::from("c2_model,area_m,seed,scheme");
    for (key, ..) in DIST_METRICS {
        let _ = write!(csv, ",{key}");
    }
    csv.push('\n');
    for (model, r) in all.iter() {
        let _ = write!(csv, "{model},{},{},{}", r.area_m, r.seed, r.deployer);
        for (.., f) in DIST_METRICS {
            let _ = write!(csv, ",{}", opt(f(r)));
        }
        csv.push('\n');
    }
    write(&dir.join("distributions.csv"), &csv)?;
    let values =
        |model: &str, scheme: &str, area: Option<f64>, f: fn(&Row) -> Option<f64>| -> Vec<f64> {
            let mut xs: Vec<f64> = all
                .iter()
                .filter(|(m, r)| {
                    *m == model && r.deployer == scheme && area.is_none_or(|a| r.area_m == a)
                })
                .filter_map(|(_, r)| f(r))
                .collect();
            xs.sort_by(f64::total_cmp);
            xs
        };
    let mut md = format!(
        "# distributions\n\n`hdnf experiment distributions --seeds {}{}`: the runs of `scaling` (30 tasks, {}, \
         the five configurations, {} seeds), as boxplots per scheme: the box spans the quartiles, the thick line is \
         the median, the whiskers reach the most extreme runs within 1.5 IQR, and every run is a dot. The mean \
         delivery time and the energy per successful task exist only for runs that completed a task; the tables \
         give how many did. Every run is in distributions.csv.\n",
        seeds_text(&req.seeds),
        models_flags(ctx.models),
        ctx.models.text(),
        req.seeds.len()
    );
    for (model, _) in C2_MODELS {
        let _ = writeln!(md, "\n## C2 model `{model}`\n");
        for (scope, area) in [("all areas", None), ("5000 m", Some(5000.0))] {
            let panels: Vec<BoxPanel> = DIST_METRICS
                .iter()
                .map(|&(_, caption, y, f)| BoxPanel {
                    title: caption.to_string(),
                    y_label: y.to_string(),
                    groups: SCHEMES
                        .iter()
                        .map(|sch| (sch.to_string(), values(model, sch, area, f)))
                        .collect(),
                })
                .collect();
            let file = format!(
                "boxplots_{model}_{}",
                if area.is_some() { "5000m" } else { "all" }
            );
            let runs = if area.is_some() {
                req.seeds.len()
            } else {
                req.seeds.len() * AREAS_M.len()
            };
            let title = format!(
                "{model} C2, {scope}: {runs} runs per scheme ({})",
                ctx.models.text().replace('`', "")
            );
            hdnf_plot::box_panels(&dir.join(&file), &title, &panels, 2)?;
            let _ = writeln!(md, "### {scope}\n\n![{model}, {scope}]({file}.png)\n");
            let _ = writeln!(
                md,
                "| scheme | {} |",
                DIST_METRICS
                    .iter()
                    .map(|m| format!("{}: median [IQR] (runs)", m.0))
                    .collect::<Vec<_>>()
                    .join(" | ")
            );
            let _ = writeln!(md, "|---|{}", "---:|".repeat(DIST_METRICS.len()));
            for sch in SCHEMES {
                let cells: Vec<String> = DIST_METRICS
                    .iter()
                    .map(|&(key, .., f)| {
                        let xs = values(model, sch, area, f);
                        let fmtv = |v: f64| {
                            if key == "success_rate" {
                                format!("{:.1} %", 100.0 * v)
                            } else {
                                format!("{v:.1}")
                            }
                        };
                        if xs.is_empty() {
                            "– (0)".to_string()
                        } else {
                            format!(
                                "{} [{}, {}] ({})",
                                fmtv(quantile(&xs, 0.5)),
                                fmtv(quantile(&xs, 0.25)),
                                fmtv(quantile(&xs, 0.75)),
                                xs.len()
                            )
                        }
                    })
                    .collect();
                let _ = writeln!(md, "| {sch} | {} |", cells.join(" | "));
            }
            md.push('\n');
        }
    }
    write(&dir.join("distributions.md"), &md)?;
    Ok(())
}

/// `models`: the experiments whose numbers depend on the interference or the energy model,
/// under each combination other than the default (whose results are the top-level ones),
/// into `OUT/INTERFERENCE-ENERGY/NAME/`, and a summary across all four.
pub(super) fn models(ctx: &Ctx<'_>, dir: &Path) -> Result<(), LabError> {
    let req = ctx.req;
    for m in Models::ALL.into_iter().filter(|&m| m != Models::DEFAULT) {
        let sub = Ctx {
            req,
            models: m,
            cache: ctx.cache,
            report: ctx.report,
        };
        // The energy model changes which tasks Stage One can assign, and so the corridors a
        // deployer covers: every experiment runs under every combination.
        let names = [
            Name::Scaling,
            Name::Distributions,
            Name::SinrPhases,
            Name::Heatmaps,
            Name::Trajectories,
            Name::Weights,
        ];
        for n in names {
            run_one(&sub, n, &dir.join(m.dir()).join(n.dir()))?;
        }
    }
    // The summary: means over the areas and seeds per combination, C2 model and scheme.
    let mut rows: Vec<(Models, &'static str, &'static str, [f64; 5])> = Vec::new();
    for m in Models::ALL {
        let all = scaling_rows(&Ctx {
            req,
            models: m,
            cache: ctx.cache,
            report: ctx.report,
        })?;
        for (c2, _) in C2_MODELS {
            for sch in SCHEMES {
                let sel: Vec<&Row> = all
                    .iter()
                    .filter(|(c, r)| *c == c2 && r.deployer == sch)
                    .map(|(_, r)| r)
                    .collect();
                let mean = |f: &dyn Fn(&Row) -> Option<f64>| {
                    let xs: Vec<f64> = sel.iter().filter_map(|r| f(r)).collect();
                    if xs.is_empty() {
                        f64::NAN
                    } else {
                        xs.iter().sum::<f64>() / xs.len() as f64
                    }
                };
                rows.push((
                    m,
                    c2,
                    sch,
                    [
                        mean(&|r| Some(r.success_rate)),
                        mean(&|r| Some(r.outage_slots as f64)),
                        mean(&|r| Some(r.bs_count as f64)),
                        mean(&|r| Some(r.c_syn)),
                        mean(&|r| r.energy_per_success_kj),
                    ],
                ));
            }
        }
    }
    let cols = [
        "success_rate",
        "outage_slots",
        "bs_count",
        "c_syn",
        "energy_per_success_kj",
    ];
    let mut csv = format!(
        "interference,energy_model,c2_model,scheme,{}\n",
        cols.join(",")
    );
    for (m, c2, sch, v) in &rows {
        let _ = writeln!(
            csv,
            "{},{},{c2},{sch},{}",
            m.interference.as_str(),
            m.energy.as_str(),
            v.iter()
                .map(|x| format!("{x:.6}"))
                .collect::<Vec<_>>()
                .join(",")
        );
    }
    write(&dir.join("models.csv"), &csv)?;
    let mut md = format!(
        "# models\n\n`hdnf experiment models --seeds {}`: the experiments whose numbers depend on SPEC §3's interference \
         mode or §6's energy model, under each combination. The default (`orthogonal`, `carried_payload`) is the \
         top level of docs/results/; the others are here:\n\n",
        seeds_text(&req.seeds)
    );
    for m in Models::ALL.into_iter().filter(|&m| m != Models::DEFAULT) {
        let d = m.dir();
        let _ = writeln!(
            md,
            "- {}: [scaling]({d}/scaling/scaling.md), [distributions]({d}/distributions/distributions.md), \
             [sinr-phases]({d}/sinr-phases/sinr_phases.md), [heatmaps]({d}/heatmaps/heatmaps.md), \
             [trajectories]({d}/trajectories/trajectories.md), [weights]({d}/weights/weights.md)",
            m.text()
        );
    }
    md.push_str(
        "\nThe energy model enters the deployments too: it decides which tasks Stage One can assign, and so \
         which corridors a deployer covers. `topologies` and `training` depend on neither model.\n\nMeans over \
         the five configurations and the seeds (models.csv; – where no run completed a task):\n",
    );
    for (c2, _) in C2_MODELS {
        let _ = writeln!(md, "\n## C2 model `{c2}`\n");
        for (k, col) in cols.iter().enumerate() {
            let _ = writeln!(
                md,
                "| {col} | {} |",
                Models::ALL
                    .iter()
                    .map(|m| format!("{} / {}", m.interference.as_str(), m.energy.as_str()))
                    .collect::<Vec<_>>()
                    .join(" | ")
            );
            let _ = writeln!(md, "|---|{}", "---:|".repeat(Models::ALL.len()));
            for sch in SCHEMES {
                let cells: Vec<String> = Models::ALL
                    .iter()
                    .map(|&m| {
                        rows.iter()
                            .find(|r| r.0 == m && r.1 == c2 && r.2 == sch)
                            .map_or(f64::NAN, |r| r.3[k])
                    })
                    .map(|v| {
                        if v.is_nan() {
                            "–".to_string()
                        } else if *col == "success_rate" {
                            format!("{:.1} %", 100.0 * v)
                        } else {
                            format!("{v:.2}")
                        }
                    })
                    .collect();
                let _ = writeln!(md, "| {sch} | {} |", cells.join(" | "));
            }
            md.push('\n');
        }
    }
    write(&dir.join("models.md"), &md)?;
    Ok(())
}
