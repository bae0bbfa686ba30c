//! The browser test's drags on the 5000 m scenario of a seed, in metres, through the re-planner:
//! station 0 dragged 1 km out (cutting the backhaul at the depot), three others, station 0
//! dragged back, each in 15 steps and an `end_drag`. Prints the slowest steps. For profiles:
//!
//! ```sh
//! cargo build --release -p hdnf-core --example replan_profile
//! valgrind --tool=callgrind --toggle-collect='*replan_profile::step*' target/release/examples/replan_profile 0
//! HOT=77 valgrind --tool=callgrind --toggle-collect='*replan_profile::hot*' target/release/examples/replan_profile 0
//! ```
//!
//! (`HOT=k` runs step `k` through `hot`, so that a profile can isolate it; with `LEGS=1` as
//! well, every leg of the state after step `k` is then planned again from scratch and listed
//! with the nodes its search expanded, its outages, its length flown and horizontally, and the
//! octile distance between its ends, its highest altitude, and its cost, in all and per metre
//! flown.) The stations are
//! `greedy3d`'s, the deployment the browser test times its re-plans on, or those of the deployer
//! named after the seed (`replan_profile 0 mincover`, the browser test's second session). With `session` in place
//! of the seed it replays the browser's recorded session instead
//! (`benches/replan_session_5000m.json`, on the deployer it names), move for move as the
//! re-plan benchmark does, the heatmap slice included. docs/UI.md cites it. `PAR=0` plans an
//! update's legs on one worker (`Replanner::set_parallel_legs(None)`); under callgrind, which
//! counts a function's instructions only on the thread that calls it, run with
//! `RAYON_NUM_THREADS=1` (as `scripts/replan-instructions.sh` does).

use std::time::Instant;

use hdnf_core::channel::Channel;
use hdnf_core::deploy;
use hdnf_core::generator::{GenSpec, generate};
use hdnf_core::plan::{PlanOptions, plan, route_stops};
use hdnf_core::replan::{RecordedSession, RecordedStep, Replanner};
use hdnf_core::route::RoutePlanner;
use hdnf_core::scenario::Scenario;

type Step = (f64, usize, &'static str);

#[inline(never)]
fn hot(r: &mut Replanner, i: usize, to: [f64; 3], end: bool) -> Step {
    timed(r, i, to, end)
}

#[inline(never)]
fn timed(r: &mut Replanner, i: usize, to: [f64; 3], end: bool) -> Step {
    let t = Instant::now();
    let out = if end {
        r.end_drag().clone()
    } else {
        r.drag_station(i, to).expect("drag").clone()
    };
    (
        t.elapsed().as_secs_f64() * 1e3,
        out.stats.legs_replanned,
        out.stats.reason,
    )
}

#[inline(never)]
fn step(
    r: &mut Replanner,
    i: usize,
    to: [f64; 3],
    end: bool,
    k: usize,
    hot_at: Option<usize>,
) -> Step {
    if hot_at == Some(k) {
        hot(r, i, to, end)
    } else {
        timed(r, i, to, end)
    }
}

/// One recorded step, timed as the page times it: the move, then the heatmap slice.
#[inline(never)]
fn session_step(r: &mut Replanner, step: &RecordedStep, alt_m: f64) -> Step {
    let t = Instant::now();
    let out = step.apply(r).expect("a recorded step").clone();
    std::hint::black_box(r.sinr_slice_db(alt_m, 100));
    (
        t.elapsed().as_secs_f64() * 1e3,
        out.stats.legs_replanned,
        out.stats.reason,
    )
}

#[inline(never)]
fn hot_session(r: &mut Replanner, step: &RecordedStep, alt_m: f64) -> Step {
    session_step(r, step, alt_m)
}

/// Plans every leg of `routes` (task ids) from scratch on the re-planner's current sources, and
/// lists each one's search (`LEGS=1`).
fn list_legs(s: &Scenario, r: &Replanner, routes: &[Vec<u64>]) {
    let mut planner = RoutePlanner::with_sources(s, Channel::new(s), r.sources().to_vec());
    for (u, ids) in routes.iter().enumerate() {
        let route: Vec<usize> = ids
            .iter()
            .filter_map(|id| s.tasks.iter().position(|t| t.id == *id))
            .collect();
        let (stops, w) = route_stops(s, &route);
        for pair in stops.windows(2) {
            let before = planner.expansions();
            let leg = planner.plan_leg(pair[0], pair[1], w);
            let expanded = planner.expansions() - before;
            let p = &leg.points_m;
            let horizontal_m: f64 = p
                .windows(2)
                .map(|e| (e[1][0] - e[0][0]).hypot(e[1][1] - e[0][1]))
                .sum();
            let (dx, dy) = match (p.first(), p.last()) {
                (Some(a), Some(b)) => ((a[0] - b[0]).abs(), (a[1] - b[1]).abs()),
                _ => (0.0, 0.0),
            };
            let octile_m = dx.max(dy) + (2f64.sqrt() - 1.0) * dx.min(dy);
            let top_m = p.iter().map(|q| q[2]).fold(0.0, f64::max);
            println!(
                "  uav {u} ({:.0}, {:.0}) -> ({:.0}, {:.0}): {expanded} nodes expanded, {} outages, \
                 {:.0} m flown, {horizontal_m:.0} m horizontally (octile {octile_m:.0} m), up to {top_m:.0} m, \
                 cost {:.0} ({:.1} per m flown)",
                pair[0][0],
                pair[0][1],
                pair[1][0],
                pair[1][1],
                leg.outage_nodes,
                leg.length_m,
                leg.cost,
                leg.cost / leg.length_m.max(1e-9),
            );
        }
    }
}

fn main() {
    let arg = std::env::args().nth(1);
    let hot_at: Option<usize> = std::env::var("HOT").ok().and_then(|v| v.parse().ok());
    let session: Option<RecordedSession> = (arg.as_deref() == Some("session")).then(|| {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/benches/replan_session_5000m.json"
        );
        serde_json::from_str(&std::fs::read_to_string(path).expect("the session file"))
            .expect("a session")
    });
    let seed: u64 = arg.and_then(|a| a.parse().ok()).unwrap_or(0);
    let s = generate(&GenSpec {
        area_m: 5000.0,
        tasks: 30,
        max_bs: 35,
        seed,
    });
    let named = std::env::args().nth(2);
    let deployer = session
        .as_ref()
        .map(|x| x.deployer.as_str())
        .or(named.as_deref())
        .unwrap_or("greedy3d");
    let d = deploy::builtin(deployer).expect("a built-in deployer");
    let p = plan(&s, d.as_ref(), &PlanOptions::default(), &mut |_| true).expect("a plan");
    let routes: Vec<Vec<u64>> = p.uavs.iter().map(|u| u.tasks.clone()).collect();
    let bs = p.deployment.bs.clone();
    let mut r = Replanner::new(&s, &bs, &routes).expect("a re-planner");
    if std::env::var("PAR").as_deref() == Ok("0") {
        r.set_parallel_legs(None);
    }
    let n = bs.len();
    let mut log = Vec::new();
    if let Some(session) = &session {
        r.sinr_slice_db(session.slice_alt_m, 100);
        for (k, st) in session.moves.iter().enumerate() {
            let x = if hot_at == Some(k) {
                hot_session(&mut r, st, session.slice_alt_m)
            } else {
                session_step(&mut r, st, session.slice_alt_m)
            };
            let i = st.station().unwrap_or(usize::MAX);
            log.push((i, st.kind().to_string(), x));
            if hot_at == Some(k) && std::env::var_os("LEGS").is_some() {
                println!("the legs after step {k}, planned from scratch:");
                list_legs(&s, &r, &routes);
            }
        }
    }
    for (i, dx, dy) in [
        (0usize, 900.0, -450.0),
        (3.min(n - 1), -750.0, -600.0),
        (7.min(n - 1), 675.0, 825.0),
        (12.min(n - 1), -600.0, 450.0),
        (0, -900.0, 450.0),
    ] {
        if session.is_some() {
            break;
        }
        let q = r.stations()[i];
        for k in 1..=15 {
            let f = k as f64 / 15.0;
            let x = step(
                &mut r,
                i,
                [q[0] + dx * f, q[1] + dy * f, q[2]],
                false,
                log.len(),
                hot_at,
            );
            log.push((i, format!("step {k}"), x));
        }
        let x = step(&mut r, i, [0.0; 3], true, log.len(), hot_at);
        log.push((i, "end".to_string(), x));
    }
    let total: f64 = log.iter().map(|l| l.2.0).sum();
    let what = if session.is_some() {
        "the browser's session".to_string()
    } else {
        format!("seed {seed}")
    };
    println!("{what}: {} re-plans, {total:.1} ms in all", log.len());
    let mut order: Vec<usize> = (0..log.len()).collect();
    order.sort_by(|&a, &b| log[b].2.0.total_cmp(&log[a].2.0));
    for &k in order.iter().take(6) {
        let (i, step, (ms, legs, why)) = &log[k];
        let i = if *i == usize::MAX {
            "-".to_string()
        } else {
            i.to_string()
        };
        println!("  #{k} station {i} {step}: {ms:.1} ms, {legs} legs re-planned {why}");
    }
}
