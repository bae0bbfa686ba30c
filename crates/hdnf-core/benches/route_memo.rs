//! SPEC §10's "compute SINR only where the search needs it (memoised), rather than over the
//! whole grid, unless measurements favour the whole grid", measured on the final deployment and
//! the final routes of the 5000 m / 35-station / 30-task plan (default deployer and options).
//!
//! Set-up, untimed: one `plan()` per seed gives `deployment.bs` and the UAVs' task orders; the
//! legs are rebuilt as `plan::route_and_fly` builds them (depot → tasks → depot, move weight
//! `ω_e·η·W_u`). It prints, per seed, the lattice size and how many node SINRs the memoised A*
//! computes. Timed, on seed 0 (group `route_memo_5000m_35bs`):
//!
//! - `planner_new`: `RoutePlanner::new` (C2 sources, `S_max`, the orthogonal mode's per-column
//!   source lists, the searcher's and the memo's arrays). Paid by both designs; `plan()` pays it
//!   before its A* clock starts.
//! - `astar_memoised`: every leg on a fresh planner (made in the untimed batch set-up), with
//!   `S` computed lazily when the search first asks for a node: the A* stage as implemented.
//! - `grid_fill_node_sinr_db`: `RoutePlanner::node_sinr_db(n)` for every lattice node on a fresh
//!   planner (fills the memo; `Channel::best_sinr` over every source per node).
//! - `grid_fill_near_sources`: the cheapest whole-grid fill we could write under orthogonal
//!   interference: per node, the best power over only the sources within
//!   `channel::cover_radius_m` of its column (the same shortcut the lazy class closure uses; the
//!   column lists are built in the untimed set-up because `RoutePlanner::new` already builds them).
//!   Skipped under co-channel interference (the generator's scenarios are orthogonal).
//! - `astar_on_filled_grid`: every leg on a planner whose memo was filled beforehand (untimed):
//!   the search alone once `S` is known everywhere.
//!
//! - `edge_check_final_legs`: `RoutePlanner::edges_covered` on the final legs only (for scale:
//!   part of both designs' A* time; it calls `Channel::best_sinr` every 5 m, not the memo).
//!
//! A whole-grid design costs `grid_fill_* + astar_on_filled_grid`; the memoised one costs
//! `astar_memoised`. Criterion runs the variants one after the other, so load on the other
//! core can skew one against another; before them, the bench also runs the memoised A* and the
//! near-source whole grid alternately, [`PAIRED_REPS`] times per seed, and prints the medians
//! and the median per-rep ratio. Before timing, the bench asserts that both give bit-identical legs.
//!
//! `cargo bench -p hdnf-core --bench route_memo`

use std::hint::black_box;
use std::time::Duration;

use criterion::{BatchSize, Criterion, SamplingMode, criterion_group, criterion_main};
use hdnf_core::channel::{self, Channel, lin_to_db};
use hdnf_core::route::{Leg, RoutePlanner, node_pos};
use hdnf_core::scenario::{Interference, Scenario};

mod common;

use common::UavLegs;

const SEEDS: [u64; 3] = [0, 1, 2];

/// Reps of the paired (alternating) comparison per seed.
const PAIRED_REPS: usize = 5;

/// Every leg of every UAV, in plan order.
fn plan_all(p: &mut RoutePlanner, uavs: &[UavLegs]) -> Vec<Leg> {
    let mut out = Vec::new();
    for u in uavs {
        for w in u.stops.windows(2) {
            out.push(p.plan_leg(w[0], w[1], u.move_weight));
        }
    }
    out
}

fn fill_grid(p: &mut RoutePlanner) -> f64 {
    let mut acc = 0.0;
    for n in 0..p.lattice().len() {
        acc += p.node_sinr_db(n);
    }
    acc
}

/// Per lattice column, the sources that can give any node of it `S ≥ Γ_ctrl` (orthogonal mode).
fn near_lists(s: &Scenario, ch: &Channel, p: &RoutePlanner) -> Vec<Vec<u16>> {
    let l = *p.lattice();
    let r = channel::cover_radius_m(s, ch);
    (0..l.nx * l.ny)
        .map(|col| {
            let c = node_pos(&l, col);
            p.sources()
                .iter()
                .enumerate()
                .filter(|(_, q)| (q[0] - c[0]).powi(2) + (q[1] - c[1]).powi(2) <= r * r)
                .map(|(i, _)| i as u16)
                .collect()
        })
        .collect()
}

/// `S` (dB, as the memo stores it) at every node from the per-column source lists.
fn fill_grid_near(ch: &Channel, p: &RoutePlanner, near: &[Vec<u16>], out: &mut Vec<f32>) {
    let l = *p.lattice();
    let cols = l.nx * l.ny;
    let src = p.sources();
    out.clear();
    out.extend((0..l.len()).map(|n| {
        let x = node_pos(&l, n);
        let best = near[n % cols]
            .iter()
            .map(|&i| ch.rx_power_w(src[i as usize], x))
            .fold(0.0f64, f64::max);
        let db = lin_to_db(best / ch.noise_w);
        if db.is_finite() { db as f32 } else { -1e30 }
    }));
}

struct Case {
    s: Scenario,
    bs: Vec<[f64; 3]>,
    uavs: Vec<UavLegs>,
    legs: Vec<Leg>,
}

fn setup(seed: u64) -> Case {
    let s = common::scenario_5000(seed);
    let r = common::run_plan(&s, &*common::default_deployer());
    let uavs = common::final_legs(&s, &r);
    let bs = r.deployment.bs.clone();

    // What the memoised search touches, against the lattice.
    let mut p = RoutePlanner::new(&s, &bs);
    let (len, at_new) = (p.lattice().len(), p.evaluations());
    let lazy = plan_all(&mut p, &uavs);
    let used = p.evaluations();
    let n_legs: usize = uavs.iter().map(|u| u.stops.len() - 1).sum();
    let l = *p.lattice();
    eprintln!(
        "route_memo 5000m_35bs/s{seed}: {} stations, {} C2 sources, {} UAVs with tasks, {n_legs} legs; lattice {}x{}x{} = {len} nodes; \
         node SINRs computed: {at_new} by RoutePlanner::new (S_max), {used} after all legs = {:.2} % of the lattice \
         (plan re-planned Stage One: {})",
        bs.len(),
        p.sources().len(),
        uavs.len(),
        l.nx,
        l.ny,
        l.nz,
        100.0 * used as f64 / len as f64,
        r.models.energy_reserve > hdnf_core::plan::DEFAULT_ENERGY_RESERVE,
    );

    // The filled memo gives the same legs, bit for bit.
    let mut q = RoutePlanner::new(&s, &bs);
    fill_grid(&mut q);
    assert_eq!(q.evaluations(), len, "fill computes every node once");
    let full = plan_all(&mut q, &uavs);
    assert_eq!(lazy, full, "seed {seed}: lazy and whole-grid legs differ");

    // The near-list fill reproduces node_sinr_db exactly (orthogonal mode).
    let ch = Channel::new(&s);
    if ch.interference == Interference::Orthogonal {
        let near = near_lists(&s, &ch, &q);
        let mut grid = Vec::new();
        fill_grid_near(&ch, &q, &near, &mut grid);
        for (n, &v) in grid.iter().enumerate() {
            let want = q.node_sinr_db(n) as f32;
            // Below Γ_ctrl the two may differ (a far source can be the best one); the class
            // and the penalty cannot.
            if (want as f64) >= s.radio.ctrl_sinr_db || (v as f64) >= s.radio.ctrl_sinr_db {
                assert_eq!(v.to_bits(), want.to_bits(), "seed {seed}: node {n}");
            }
        }
    }
    Case {
        s,
        bs,
        uavs,
        legs: lazy,
    }
}

/// Paired runs, alternating, so that load on the other core hits both designs alike: per rep,
/// the memoised A* on a fresh planner, then the near-source grid fill plus the search on a
/// filled memo (the memo is filled untimed, through `node_sinr_db`, which stores the same
/// classes). Prints the medians (ms) and the median of the per-rep ratios.
fn paired(c: &Case, seed: u64, reps: usize) {
    use std::time::Instant;
    let Case { s, bs, uavs, .. } = c;
    let ch = Channel::new(s);
    if ch.interference != Interference::Orthogonal {
        return;
    }
    let (mut lazy, mut fill, mut search, mut ratio) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut grid = Vec::new();
    for _ in 0..reps {
        let mut p = RoutePlanner::new(s, bs);
        let t = Instant::now();
        black_box(plan_all(&mut p, black_box(uavs)));
        let a = t.elapsed().as_secs_f64() * 1e3;
        drop(p);

        let mut q = RoutePlanner::new(s, bs);
        let near = near_lists(s, &ch, &q);
        let t = Instant::now();
        fill_grid_near(black_box(&ch), black_box(&q), black_box(&near), &mut grid);
        black_box(grid.last().copied());
        let f = t.elapsed().as_secs_f64() * 1e3;
        fill_grid(&mut q);
        let t = Instant::now();
        black_box(plan_all(&mut q, black_box(uavs)));
        let b = t.elapsed().as_secs_f64() * 1e3;

        lazy.push(a);
        fill.push(f);
        search.push(b);
        ratio.push((f + b) / a);
    }
    eprintln!(
        "route_memo paired 5000m_35bs/s{seed} ({reps} reps): memoised A* {:.1} ms; whole grid = near-source fill {:.1} ms + search on filled memo {:.1} ms; \
         median ratio (whole grid)/(memoised) = {:.3}",
        common::median(&lazy),
        common::median(&fill),
        common::median(&search),
        common::median(&ratio),
    );
}

fn bench(c: &mut Criterion) {
    let cases: Vec<Case> = SEEDS.iter().map(|&seed| setup(seed)).collect();
    // Criterion passes `--bench` under `cargo bench`; skip the paired runs in test mode.
    if std::env::args().any(|a| a == "--bench") {
        for (case, &seed) in cases.iter().zip(&SEEDS) {
            paired(case, seed, PAIRED_REPS);
        }
    }
    let Case { s, bs, uavs, legs } = &cases[0];
    let ch = Channel::new(s);

    let mut g = c.benchmark_group("route_memo_5000m_35bs");
    g.sampling_mode(SamplingMode::Flat);
    g.bench_function("planner_new", |b| {
        b.iter(|| RoutePlanner::new(black_box(s), black_box(bs)))
    });
    g.bench_function("astar_memoised", |b| {
        b.iter_batched(
            || RoutePlanner::new(s, bs),
            |mut p| {
                let legs = plan_all(&mut p, black_box(uavs));
                (legs, p)
            },
            BatchSize::PerIteration,
        )
    });
    g.bench_function("grid_fill_node_sinr_db", |b| {
        b.iter_batched(
            || RoutePlanner::new(s, bs),
            |mut p| {
                let acc = fill_grid(&mut p);
                (acc, p)
            },
            BatchSize::PerIteration,
        )
    });
    if ch.interference == Interference::Orthogonal {
        let p = RoutePlanner::new(s, bs);
        let near = near_lists(s, &ch, &p);
        let mut grid = Vec::with_capacity(p.lattice().len());
        g.bench_function("grid_fill_near_sources", |b| {
            b.iter(|| {
                fill_grid_near(black_box(&ch), black_box(&p), black_box(&near), &mut grid);
                black_box(grid.last().copied())
            })
        });
    }
    g.bench_function("astar_on_filled_grid", |b| {
        b.iter_batched(
            || {
                let mut p = RoutePlanner::new(s, bs);
                fill_grid(&mut p);
                p
            },
            |mut p| {
                let legs = plan_all(&mut p, black_box(uavs));
                (legs, p)
            },
            BatchSize::PerIteration,
        )
    });
    // For scale: the between-node check of the final legs alone (`plan_leg` runs it once per
    // feasible leg, and again for each margin re-plan).
    let checker = RoutePlanner::new(s, bs);
    g.bench_function("edge_check_final_legs", |b| {
        b.iter(|| {
            black_box(legs)
                .iter()
                .filter(|l| checker.edges_covered(&l.points_m))
                .count()
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(5));
    targets = bench
}
criterion_main!(benches);
