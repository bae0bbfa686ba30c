//! `heatmaps` and `trajectories`: one plan per scheme at 3000 m and 5000 m (the first seed),
//! under both C2 models, drawn as coverage maps and as isometric 3D routes.

use std::fmt::Write as _;
use std::path::Path;

use hdnf_core::generator::{GenSpec, generate, paired_max_bs};
use hdnf_core::plan::{PlanResult, UavOut};
use hdnf_core::scenario::Scenario;
use hdnf_plot::{HeatPanel, HeatScale, IsoPanel};

use super::{C2_MODELS, Ctx, SCHEMES, models_flags, models_suffix, parallel, plan_with};
use crate::LabError;
use crate::error::write;

/// The areas of both figures (the paper's smallest and largest).
const MAP_AREAS_M: [f64; 2] = [3000.0, 5000.0];

/// The heatmap's cells per side.
const SLICE_N: usize = 120;

/// One plan of the maps.
struct MapRun {
    area_m: f64,
    c2: &'static str,
    scheme: &'static str,
    scenario: Scenario,
    result: PlanResult,
    /// SINR at the cruise altitude from the C2 sources the UAVs can use (`SLICE_N²`, dB).
    slice_db: Vec<f32>,
}

fn map_runs(ctx: &Ctx<'_>, label: &str, with_slice: bool) -> Result<(u64, Vec<MapRun>), LabError> {
    let seed = ctx.req.seeds.first().copied().unwrap_or(0);
    let mut jobs = Vec::new();
    for area in MAP_AREAS_M {
        for (c2, end_to_end) in C2_MODELS {
            for scheme in SCHEMES {
                jobs.push((area, c2, end_to_end, scheme));
            }
        }
    }
    let runs = parallel(
        ctx.req,
        label,
        &jobs,
        |&(area_m, c2, end_to_end, scheme)| {
            let mut s = generate(&GenSpec {
                area_m,
                tasks: 30,
                max_bs: paired_max_bs(area_m),
                seed,
            });
            ctx.models.apply(&mut s);
            s.radio.c2_end_to_end = end_to_end;
            let result = plan_with(ctx.req, &s, scheme)
                .map_err(|e| format!("{area_m} m seed {seed}: {e}"))?;
            let slice_db = if with_slice {
                let ch = hdnf_core::channel::Channel::new(&s);
                let sources = hdnf_core::backhaul::c2_sources(&s, &ch, &result.deployment.bs);
                hdnf_core::replan::sinr_slice_db(&s, &ch, &sources, s.fleet.cruise_alt_m, SLICE_N)
            } else {
                vec![]
            };
            Ok(MapRun {
                area_m,
                c2,
                scheme,
                scenario: s,
                result,
                slice_db,
            })
        },
    )?;
    Ok((seed, runs))
}

/// The runs of each figure: per area and C2 model, one per scheme.
fn figures(runs: &[MapRun]) -> Vec<(f64, &'static str, Vec<&MapRun>)> {
    let mut out = Vec::new();
    for area in MAP_AREAS_M {
        for (c2, _) in C2_MODELS {
            out.push((
                area,
                c2,
                runs.iter()
                    .filter(|r| r.area_m == area && r.c2 == c2)
                    .collect(),
            ));
        }
    }
    out
}

use hdnf_core::sim::position_at;

/// The positions of every outage slot of `u`, one polyline per run of slots.
fn outage_paths(u: &UavOut) -> Vec<Vec<[f64; 3]>> {
    u.outage_intervals_s
        .iter()
        .map(|&[a, b]| {
            let slots = ((b - a).max(0.0).round() as usize).min(100_000);
            (0..=slots)
                .filter_map(|k| position_at(&u.trajectory, a + k as f64))
                .collect()
        })
        .collect()
}

fn ground(ps: &[[f64; 3]]) -> Vec<[f64; 2]> {
    ps.iter().map(|p| [p[0], p[1]]).collect()
}

/// Tasks whose cell of the slice is below `gamma_db`: uncovered at the cruise altitude.
fn tasks_uncovered(r: &MapRun, gamma_db: f64) -> usize {
    let s = &r.scenario;
    let cell = |v: f64, side: f64| {
        (((v / side) * SLICE_N as f64).floor().max(0.0) as usize).min(SLICE_N - 1)
    };
    s.tasks
        .iter()
        .filter(|t| {
            r.slice_db
                .get(cell(t.pos_m[1], s.area_m[1]) * SLICE_N + cell(t.pos_m[0], s.area_m[0]))
                .is_some_and(|&v| f64::from(v) < gamma_db)
        })
        .count()
}

/// Share of the slice's cells at or above `gamma_db`.
fn covered_share(slice: &[f32], gamma_db: f64) -> f64 {
    hdnf_core::coverage::share_at_least(slice.iter().map(|&v| f64::from(v)), gamma_db)
}

fn panel_caption(r: &MapRun) -> String {
    let m = &r.result.metrics;
    format!(
        "{}: {} BSs, {} outage slots, {:.0} % done",
        r.scheme,
        m.bs_count,
        m.outage_slots,
        100.0 * m.success_rate
    )
}

pub(super) fn heatmaps(ctx: &Ctx<'_>, dir: &Path) -> Result<(), LabError> {
    let (seed, runs) = map_runs(ctx, "heatmaps", true)?;
    let Some(first) = runs.first() else {
        return Ok(());
    };
    let radio = &first.scenario.radio;
    let (gamma, gamma_bh, alt) = (
        radio.ctrl_sinr_db,
        radio.backhaul_sinr_db,
        first.scenario.fleet.cruise_alt_m,
    );
    let scale = HeatScale {
        lo_db: -10.0,
        hi_db: 50.0,
        boundary_db: gamma,
        dashed_db: gamma_bh,
        label: format!("best C2 SINR at {alt:.0} m (dB)"),
        boundary_name: format!("Γ_ctrl = {gamma} dB"),
        dashed_name: format!("Γ_bh = {gamma_bh} dB"),
    };
    let mut csv = String::from(
        "area_m,c2_model,seed,scheme,bs_count,outage_slots,success_rate,covered_share_cruise,tasks_uncovered_cruise,uavs_with_outage\n",
    );
    let mut md = format!(
        "# heatmaps\n\n`hdnf experiment heatmaps --seeds {seed}{}`: each scheme's plan of seed {seed} at 3000 m and \
         5000 m (30 tasks, {}), as the best C2 SINR at the cruise altitude ({alt:.0} m) over a {SLICE_N} × {SLICE_N} \
         grid. The solid red line is the coverage boundary (Γ_ctrl = {gamma} dB; outside it the UAVs have no C2), \
         the dashed blue line the backhaul threshold (Γ_bh = {gamma_bh} dB), the thin lines the routes (one colour \
         per UAV) and the thick red stretches the signal-interruption paths: the slots flown in outage (SPEC §11). \
         Under `end_to_end` C2 only the stations that the backhaul joins to the depot serve, so the map shows what \
         the UAVs can really use; under `link_level` every station counts. covered_share_cruise in heatmaps.csv is \
         the share of the map at or above Γ_ctrl, and a task is uncovered when the map is below Γ_ctrl above it.\n",
        models_flags(ctx.models),
        ctx.models.text()
    );
    for (area, c2, sel) in figures(&runs) {
        let mut panels = Vec::new();
        for r in &sel {
            let s = &r.scenario;
            let m = &r.result.metrics;
            let outage: Vec<Vec<[f64; 3]>> = r.result.uavs.iter().flat_map(outage_paths).collect();
            let covered = covered_share(&r.slice_db, gamma);
            let with_outage = r.result.uavs.iter().filter(|u| u.outage_slots > 0).count();
            let _ = writeln!(
                csv,
                "{area},{c2},{seed},{},{},{},{:.6},{covered:.6},{},{with_outage}",
                r.scheme,
                m.bs_count,
                m.outage_slots,
                m.success_rate,
                tasks_uncovered(r, gamma)
            );
            panels.push(HeatPanel {
                title: panel_caption(r),
                extent_m: s.area_m,
                n: SLICE_N,
                values_db: r.slice_db.clone(),
                depot_m: [s.depot_m[0], s.depot_m[1]],
                stations_m: r
                    .result
                    .deployment
                    .bs
                    .iter()
                    .map(|b| [b[0], b[1]])
                    .collect(),
                tasks_m: s.tasks.iter().map(|t| t.pos_m).collect(),
                routes_m: r
                    .result
                    .uavs
                    .iter()
                    .map(|u| u.trajectory.iter().map(|p| [p[0], p[1]]).collect())
                    .collect(),
                outage_paths_m: outage.iter().map(|o| ground(o)).collect(),
            });
        }
        let file = format!("heatmap_{area:.0}m_{c2}");
        let title = format!(
            "{area:.0} m × {area:.0} m, seed {seed}, {c2} C2{}: coverage at {alt:.0} m",
            models_suffix(ctx.models)
        );
        hdnf_plot::heatmap_panels(&dir.join(&file), &title, &panels, &scale, 4)?;
        let _ = writeln!(
            md,
            "\n## {area:.0} m, `{c2}` C2\n\n![{area:.0} m, {c2}]({file}.png)\n"
        );
        let _ = writeln!(
            md,
            "| scheme | stations | share of the map covered | tasks uncovered | outage slots | UAVs with an outage | success rate |\n|---|---:|---:|---:|---:|---:|---:|"
        );
        for r in &sel {
            let m = &r.result.metrics;
            let with_outage = r.result.uavs.iter().filter(|u| u.outage_slots > 0).count();
            let _ = writeln!(
                md,
                "| {} | {} | {:.1} % | {} of {} | {} | {with_outage} of {} | {:.1} % |",
                r.scheme,
                m.bs_count,
                100.0 * covered_share(&r.slice_db, gamma),
                tasks_uncovered(r, gamma),
                r.scenario.tasks.len(),
                m.outage_slots,
                r.result.uavs.len(),
                100.0 * m.success_rate
            );
        }
    }
    write(&dir.join("heatmaps.csv"), &csv)?;
    write(&dir.join("heatmaps.md"), &md)?;
    Ok(())
}

/// Per UAV: the 3D length flown, the sum of its altitude changes, and the ground length of
/// its tour through its stops (depot, tasks in order, depot) as straight lines.
fn path_stats(s: &Scenario, u: &UavOut) -> (f64, f64, f64) {
    let mut climb = 0.0;
    for w in u.trajectory.windows(2) {
        climb += (w[1][2] - w[0][2]).abs();
    }
    let mut stops = vec![[s.depot_m[0], s.depot_m[1]]];
    stops.extend(
        u.tasks
            .iter()
            .filter_map(|id| s.tasks.iter().find(|t| t.id == *id))
            .map(|t| t.pos_m),
    );
    stops.push([s.depot_m[0], s.depot_m[1]]);
    let straight: f64 = stops
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum();
    (u.distance_m, climb, straight)
}

pub(super) fn trajectories(ctx: &Ctx<'_>, dir: &Path) -> Result<(), LabError> {
    let (seed, runs) = map_runs(ctx, "trajectories", false)?;
    let mut csv = String::from(
        "area_m,c2_model,seed,scheme,uav,tasks,distance_m,altitude_change_m,straight_tour_m,outage_slots\n",
    );
    let mut md = format!(
        "# trajectories\n\n`hdnf experiment trajectories --seeds {seed}{}`: the 3D routes of each scheme's plan of \
         seed {seed} at 3000 m and 5000 m (30 tasks, {}), the plans of `heatmaps`, in an isometric view. Each axis \
         fills its side of the cube, so altitude is exaggerated against the ground. One colour per UAV; the thick \
         red stretches are flown in outage; black dots on grey stems are the stations, crosses the tasks. The \
         tables give, over the UAVs that fly, the 3D length flown against the straight ground tour through the \
         same stops (the detour), and the total altitude change (climbs and descents; a flight with no detour \
         climbs and descends once per stop). Every UAV is in trajectories.csv.\n",
        models_flags(ctx.models),
        ctx.models.text()
    );
    for (area, c2, sel) in figures(&runs) {
        let mut panels = Vec::new();
        let _ = writeln!(
            md,
            "\n## {area:.0} m, `{c2}` C2\n\n![{area:.0} m, {c2}](isometric_{area:.0}m_{c2}.png)\n"
        );
        let _ = writeln!(
            md,
            "| scheme | UAVs flying | flown (km) | straight tour (km) | detour | altitude change (km) | outage slots |\n|---|---:|---:|---:|---:|---:|---:|"
        );
        for r in &sel {
            let s = &r.scenario;
            let z_max = r
                .result
                .uavs
                .iter()
                .flat_map(|u| u.trajectory.iter().map(|p| p[2]))
                .chain(r.result.deployment.bs.iter().map(|b| b[2]))
                .fold(s.fleet.cruise_alt_m, f64::max);
            let (mut flown, mut climb, mut straight, mut flying) = (0.0, 0.0, 0.0, 0);
            for u in &r.result.uavs {
                let (d, c, st) = path_stats(s, u);
                let _ = writeln!(
                    csv,
                    "{area},{c2},{seed},{},{},{},{d:.3},{c:.3},{st:.3},{}",
                    r.scheme,
                    u.id,
                    u.tasks.len(),
                    u.outage_slots
                );
                if !u.tasks.is_empty() {
                    flying += 1;
                    flown += d;
                    climb += c;
                    straight += st;
                }
            }
            let detour = if straight > 0.0 {
                format!("{:.3}", flown / straight)
            } else {
                "–".into()
            };
            let _ = writeln!(
                md,
                "| {} | {flying} | {:.1} | {:.1} | {detour} | {:.2} | {} |",
                r.scheme,
                flown / 1e3,
                straight / 1e3,
                climb / 1e3,
                r.result.metrics.outage_slots
            );
            panels.push(IsoPanel {
                title: panel_caption(r),
                extent_m: [s.area_m[0], s.area_m[1], (z_max * 1.05).ceil()],
                depot_m: s.depot_m,
                stations_m: r.result.deployment.bs.clone(),
                tasks_m: s
                    .tasks
                    .iter()
                    .map(|t| [t.pos_m[0], t.pos_m[1], 0.0])
                    .collect(),
                paths_m: r
                    .result
                    .uavs
                    .iter()
                    .map(|u| u.trajectory.iter().map(|p| [p[0], p[1], p[2]]).collect())
                    .collect(),
                outage_paths_m: r.result.uavs.iter().flat_map(outage_paths).collect(),
            });
        }
        let title = format!(
            "{area:.0} m × {area:.0} m, seed {seed}, {c2} C2{}: 3D routes (x, y, altitude in m)",
            models_suffix(ctx.models)
        );
        hdnf_plot::isometric_panels(
            &dir.join(format!("isometric_{area:.0}m_{c2}")),
            &title,
            &panels,
            4,
        )?;
    }
    write(&dir.join("trajectories.csv"), &csv)?;
    write(&dir.join("trajectories.md"), &md)?;
    Ok(())
}
