//! Interactive re-planning (`replan::Replanner`) at 5000 m / 35 stations / 30 tasks, K = 100,
//! driven as the browser drives it (and as `wasm-core/bench/replan.mjs` does in WASM): for every
//! station, a drag of 10 steps (`drag_station`, 13.7 m east and 7.1 m north per step), then
//! `end_drag`. In the same run, the obvious alternative: re-planning every route from scratch
//! (`Replanner::new`) on the planned deployment.
//!
//! Then, for each seed, every leg planned from scratch on the deployment as planned, with the
//! backhaul cut at the depot, and with three stations moved and the backhaul joined again (the
//! browser test's worst case).
//!
//! Last, for the same three states, every leg planned with the penalty bound of long legs
//! (`hdnf_astar::ColumnCostToGo`) and without it, then with the outage floor of fallback legs
//! from a covered region (`hdnf_astar::FallbackHint`) and without it: times, nodes expanded,
//! and a check that the paths are the same.
//!
//! First of all it replays the browser test's 5000 m session (`replan_session_5000m.json`,
//! `REPLAN_SESSION_ONLY=1` stops there) and prints its slowest re-plan against the target.
//!
//! `cargo bench -p hdnf-core --bench replan` prints medians for seeds 0–2 (`REPLAN_SEEDS=0,1,5`
//! for others; `REPLAN_VERIFY=1` moves instead of dragging and checks every step against
//! planning from scratch); under
//! `cargo test --benches` it drags one station as a smoke test.

use std::time::Instant;

use hdnf_core::deploy::{self, DEFAULT_DEPLOYER};
use hdnf_core::generator::{GenSpec, generate};
use hdnf_core::plan::{PlanOptions, plan};
use hdnf_core::replan::{RecordedSession, Replanner};
use hdnf_core::route::RoutePlanner;

fn quantile(v: &[f64], p: f64) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    v[((p * v.len() as f64) as usize).min(v.len() - 1)]
}

/// The slowest re-plan of the browser's session should take at most this, natively and in WASM
/// (docs/UI.md): twice that is what the browser test allows, for slower machines.
const SESSION_TARGET_MS: f64 = 50.0;

/// The browser test's 5000 m session (`HDNF_REPLAN_SESSION=… node tests/browser/run.mjs`
/// writes one; `benches/replan_session_5000m.json` is committed), replayed natively on the
/// same plan: every step as the page times it (the move, then the heatmap slice), with the
/// legs of an update on every core (the default) and, in the same rounds, on one
/// (`Replanner::set_parallel_legs(None)`, what WASM does). Returns the default's times, ms, and
/// prints the slowest of both.
fn replay_session(rounds: usize) -> Vec<f64> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/benches/replan_session_5000m.json"
    );
    let text =
        std::fs::read_to_string(std::env::var("REPLAN_SESSION").unwrap_or_else(|_| path.into()))
            .expect("the session file");
    let session: RecordedSession = serde_json::from_str(&text).expect("a session");
    let s = generate(&GenSpec {
        area_m: 5000.0,
        tasks: 30,
        max_bs: 35,
        seed: 0,
    });
    let d = deploy::builtin(&session.deployer).expect("the session's deployer");
    let p = plan(&s, d.as_ref(), &PlanOptions::default(), &mut |_| true).expect("plan");
    let routes: Vec<Vec<u64>> = p.uavs.iter().map(|u| u.tasks.clone()).collect();
    // [every core, one worker]
    let mut worst = [
        vec![0.0f64; session.moves.len()],
        vec![0.0f64; session.moves.len()],
    ];
    let mut legs = vec![0usize; session.moves.len()];
    let t0 = Instant::now();
    let mut now_ms = || t0.elapsed().as_secs_f64() * 1e3;
    // The two modes alternate round by round, so that both meet the machine's drift alike.
    for round in 0..rounds {
        for (mode, worst) in worst.iter_mut().enumerate() {
            let times = session
                .replay(
                    1,
                    &mut || {
                        let mut r = Replanner::new(&s, &p.deployment.bs, &routes)?;
                        if mode == 1 {
                            r.set_parallel_legs(None);
                        }
                        Ok(r)
                    },
                    &mut |_| {},
                    &mut now_ms,
                )
                .expect("a recorded step");
            for (k, t) in times.iter().enumerate() {
                legs[k] = t.legs;
                // The fastest of the rounds: the machine's noise only ever adds.
                worst[k] = if round == 0 { t.ms } else { worst[k].min(t.ms) };
            }
        }
    }
    let [all, one] = worst;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    for (label, worst) in [
        (format!("legs on {cores} cores"), &all),
        ("legs on one core".to_string(), &one),
    ] {
        let mut order: Vec<usize> = (0..worst.len()).collect();
        order.sort_by(|&a, &b| worst[b].total_cmp(&worst[a]));
        let slowest: Vec<String> = order
            .iter()
            .take(5)
            .map(|&k| {
                format!(
                    "#{k} {} {:.1} ms {} legs",
                    session.moves[k].kind(),
                    worst[k],
                    legs[k]
                )
            })
            .collect();
        let max = quantile(worst, 1.0);
        eprintln!(
            "the browser's 5000 m session, {label} ({} re-plans, fastest of {rounds} rounds each): median {:.1} ms, max {max:.1} ms ({} the target of {SESSION_TARGET_MS} ms); slowest {}",
            worst.len(),
            quantile(worst, 0.5),
            if max <= SESSION_TARGET_MS {
                "within"
            } else {
                "over"
            },
            slowest.join(", ")
        );
    }
    eprintln!(
        "  one core / {cores} cores: max {:.2}x, sum {:.2}x",
        quantile(&one, 1.0) / quantile(&all, 1.0),
        one.iter().sum::<f64>() / all.iter().sum::<f64>()
    );
    all
}

/// A speed-up of the route planner that the bench turns on and off.
type Toggle = (&'static str, fn(&mut RoutePlanner, bool));

fn main() {
    let full = std::env::args().any(|a| a == "--bench");
    replay_session(if full { 5 } else { 1 });
    if std::env::var("REPLAN_SESSION_ONLY").is_ok_and(|v| v == "1") {
        return;
    }
    // `REPLAN_SEEDS=0,1,2,3,4,5` for other seeds.
    let seeds: Vec<u64> = match std::env::var("REPLAN_SEEDS") {
        Ok(v) => v.split(',').filter_map(|x| x.trim().parse().ok()).collect(),
        Err(_) if full => vec![0, 1, 2],
        Err(_) => vec![0],
    };
    // `REPLAN_VERIFY=1`: every step moves the station (`S_max` recomputed, as from scratch)
    // and is checked against planning from scratch.
    let verify = std::env::var("REPLAN_VERIFY").is_ok_and(|v| v == "1");
    let mut floor_totals = [0usize; 2];
    for &seed in &seeds {
        let s = generate(&GenSpec {
            area_m: 5000.0,
            tasks: 30,
            max_bs: 35,
            seed,
        });
        let d = deploy::builtin(DEFAULT_DEPLOYER).expect("default deployer");
        let p = plan(&s, d.as_ref(), &PlanOptions::default(), &mut |_| true).expect("plan");
        let routes: Vec<Vec<u64>> = p.uavs.iter().map(|u| u.tasks.clone()).collect();
        let bs = p.deployment.bs.clone();
        let mut scratch = Vec::new();
        for _ in 0..if full { 5 } else { 1 } {
            let t = Instant::now();
            std::hint::black_box(Replanner::new(&s, &bs, &routes).expect("replanner"));
            scratch.push(t.elapsed().as_secs_f64() * 1e3);
        }
        let mut r = Replanner::new(&s, &bs, &routes).expect("replanner");
        assert_eq!(
            r.result().uavs,
            p.uavs,
            "the re-planner does not reproduce the plan"
        );
        let (mut steps, mut ends, mut slices) = (Vec::new(), Vec::new(), Vec::new());
        let (mut legs, mut replanned, mut end_rebuilds) = (0usize, 0usize, 0usize);
        for (i, q) in bs.iter().enumerate().take(if full { bs.len() } else { 1 }) {
            for k in 1..=10 {
                let to = [q[0] + 13.7 * k as f64, q[1] + 7.1 * k as f64, q[2]];
                let t = Instant::now();
                let out = if verify {
                    r.move_station(i, to)
                } else {
                    r.drag_station(i, to)
                }
                .expect("drag");
                steps.push(t.elapsed().as_secs_f64() * 1e3);
                legs += out.stats.legs_total;
                replanned += out.stats.legs_replanned;
                if verify {
                    let fresh = Replanner::new(&s, r.stations(), &routes).expect("replanner");
                    assert_eq!(
                        r.result().uavs,
                        fresh.result().uavs,
                        "seed {seed}, station {i}, step {k}: the re-plan differs from planning from scratch"
                    );
                }
                let t = Instant::now();
                std::hint::black_box(r.sinr_slice_db(100.0, 100));
                slices.push(t.elapsed().as_secs_f64() * 1e3);
            }
            let t = Instant::now();
            end_rebuilds += (r.end_drag().stats.reason == "s_max") as usize;
            ends.push(t.elapsed().as_secs_f64() * 1e3);
        }
        eprintln!(
            "seed {seed}: {} drag steps: median {:.1} ms, p95 {:.1}, max {:.1}; legs re-planned {replanned}/{legs} ({:.1} %); \
             end_drag median {:.1} ms, {end_rebuilds} changed S_max; slice 100x100 median {:.1} ms; \
             from scratch median {:.1} ms = {:.0}x the drag step median",
            steps.len(),
            quantile(&steps, 0.5),
            quantile(&steps, 0.95),
            quantile(&steps, 1.0),
            100.0 * replanned as f64 / legs.max(1) as f64,
            quantile(&ends, 0.5),
            quantile(&slices, 0.5),
            quantile(&scratch, 0.5),
            quantile(&scratch, 0.5) / quantile(&steps, 0.5),
        );
        // The browser test's worst case: station 0 (the depot's backhaul link) dragged 1 km
        // away cuts every station off from the depot; three others dragged meanwhile; station 0
        // back joins most of them again. Planning every leg from scratch in each state bounds a
        // re-plan there (the cut, the re-join and the end of a drag that changes S_max).
        let mut cut = bs.clone();
        cut[0][0] += 900.0;
        cut[0][1] -= 450.0;
        let mut rejoined = cut.clone();
        let n = bs.len();
        for (i, dx, dy) in [
            (3.min(n - 1), -750.0, -600.0),
            (7.min(n - 1), 675.0, 825.0),
            (12.min(n - 1), -600.0, 450.0),
        ] {
            rejoined[i][0] += dx;
            rejoined[i][1] += dy;
        }
        rejoined[0] = bs[0];
        let mut line = format!(
            "seed {seed}: every leg from scratch (median of {}):",
            if full { 5 } else { 1 }
        );
        for (name, q) in [
            ("as planned", &bs),
            ("backhaul cut at the depot", &cut),
            ("three stations moved, joined again", &rejoined),
        ] {
            let mut t = Vec::new();
            let mut outages = 0;
            for _ in 0..if full { 5 } else { 1 } {
                let t0 = Instant::now();
                let r = Replanner::new(&s, q, &routes).expect("replanner");
                t.push(t0.elapsed().as_secs_f64() * 1e3);
                outages = r.result().metrics.outage_slots;
            }
            line += &format!(
                " {name} {:.1} ms ({outages} outage slots);",
                quantile(&t, 0.5)
            );
        }
        eprintln!("{line}");
        // The penalty bound of long legs' feasible searches against none (the distance
        // heuristic alone), and the outage floor of fallback legs from a covered region against
        // none, on the same states: every leg of every route with a fresh `RoutePlanner`, the
        // same paths either way.
        let every_leg = |q: &Vec<[f64; 3]>, set: &dyn Fn(&mut RoutePlanner)| {
            let (mut t, mut expansions, mut legs) = (Vec::new(), 0, Vec::new());
            for _ in 0..if full { 5 } else { 1 } {
                let t0 = Instant::now();
                let mut rp = RoutePlanner::new(&s, q);
                set(&mut rp);
                legs.clear();
                for route in &routes {
                    let tasks: Vec<&hdnf_core::scenario::Task> = route
                        .iter()
                        .filter_map(|id| s.tasks.iter().find(|t| t.id == *id))
                        .collect();
                    let payload: f64 = tasks.iter().map(|t| t.payload_kg).sum();
                    let w = s.weights.omega_e * s.fleet.energy_j_per_m_kg * payload;
                    let depot = [s.depot_m[0], s.depot_m[1]];
                    let stops: Vec<[f64; 2]> = std::iter::once(depot)
                        .chain(tasks.iter().map(|t| t.pos_m))
                        .chain(std::iter::once(depot))
                        .collect();
                    for pair in stops.windows(2) {
                        legs.push(rp.plan_leg(pair[0], pair[1], w));
                    }
                }
                t.push(t0.elapsed().as_secs_f64() * 1e3);
                expansions = rp.expansions();
            }
            (quantile(&t, 0.5), expansions, legs)
        };
        let toggles: [Toggle; 2] = [
            ("penalty bound", |rp, on| rp.set_cost_bound(on)),
            ("outage floor", |rp, on| rp.set_outage_floor(on)),
        ];
        for (what, toggle) in toggles {
            let mut line = format!(
                "seed {seed}: every leg, A* only, {what} on / off (median of {}):",
                if full { 5 } else { 1 }
            );
            for (name, q) in [
                ("as planned", &bs),
                ("backhaul cut", &cut),
                ("joined again", &rejoined),
            ] {
                let on = every_leg(q, &|rp| toggle(rp, true));
                let off = every_leg(q, &|rp| toggle(rp, false));
                assert!(on.2 == off.2, "{name}: the {what} changed a path");
                if what == "outage floor" && name != "as planned" {
                    floor_totals[0] += on.1;
                    floor_totals[1] += off.1;
                }
                line += &format!(
                    " {name} {:.1} / {:.1} ms, {} / {} nodes expanded;",
                    on.0, off.0, on.1, off.1
                );
            }
            eprintln!("{line}");
        }
    }
    eprintln!(
        "seeds {seeds:?}: nodes expanded with the backhaul cut and joined again, all seeds: outage floor on {} / off {}",
        floor_totals[0], floor_totals[1]
    );
}
