use super::*;
use crate::generator::{GenSpec, generate};
use crate::route::RoutePlanner;
use crate::scenario::Interference;

/// 8 tasks over `area_m`, with `grid_k` samples a side.
fn eight_tasks(area_m: f64, grid_k: usize, seed: u64) -> Scenario {
    let mut s = generate(&GenSpec {
        area_m,
        tasks: 8,
        max_bs: 8,
        seed,
    });
    s.sampling.grid_k = grid_k;
    s
}

fn small(seed: u64, interference: Interference) -> Scenario {
    let mut s = eight_tasks(2000.0, 40, seed);
    s.radio.interference = interference;
    s
}

fn routes_of(s: &Scenario) -> Vec<Vec<u64>> {
    let ids: Vec<u64> = s.tasks.iter().map(|t| t.id).collect();
    ids.chunks(3).map(|c| c.to_vec()).collect()
}

fn stations(seed: u64) -> Vec<[f64; 3]> {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    (0..6)
        .map(|_| {
            [
                rng.random_range(100.0..1900.0),
                rng.random_range(100.0..1900.0),
                rng.random_range(30.0..200.0),
            ]
        })
        .collect()
}

/// A 3000 m scenario with 8 stations at random (most legs partly covered), and the random
/// source that placed them, for the moves.
fn partly_covered(seed: u64) -> (Scenario, Vec<[f64; 3]>, rand_chacha::ChaCha8Rng) {
    use rand::{Rng, SeedableRng};
    let s = eight_tasks(3000.0, 50, seed);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let bs: Vec<[f64; 3]> = (0..8)
        .map(|_| {
            [
                rng.random_range(100.0..2900.0),
                rng.random_range(100.0..2900.0),
                rng.random_range(30.0..200.0),
            ]
        })
        .collect();
    (s, bs, rng)
}

/// Drops the stats, which legitimately differ.
fn same(a: &Replanned, b: &Replanned) {
    assert_eq!(a.deployment, b.deployment);
    assert_eq!(a.uavs, b.uavs);
    assert_eq!(a.metrics, b.metrics);
}

/// Incremental moves give exactly what planning from scratch gives, move after move, in
/// both interference modes, and most moves re-plan fewer legs than all.
#[test]
fn incremental_equals_from_scratch() {
    use rand::{Rng, SeedableRng};
    let mut partial = 0;
    let mut moves = 0;
    for (seed, mode) in [
        (1, Interference::Orthogonal),
        (2, Interference::Orthogonal),
        (8, Interference::Orthogonal),
        (3, Interference::CoChannel),
    ] {
        let s = small(seed, mode);
        let routes = routes_of(&s);
        let mut r = Replanner::new(&s, &stations(seed), &routes).unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed + 100);
        for k in 0..16 {
            let i = rng.random_range(0..r.stations().len());
            let q = r.stations()[i];
            // Large jumps and drag-sized steps.
            let reach = if k % 2 == 0 { 150.0 } else { 20.0 };
            let to = [
                q[0] + rng.random_range(-reach..reach),
                q[1] + rng.random_range(-reach..reach),
                q[2] + rng.random_range(-20.0..20.0),
            ];
            let got = r.move_station(i, to).unwrap().clone();
            let fresh = Replanner::new(&s, r.stations(), &routes).unwrap();
            same(&got, fresh.result());
            moves += 1;
            if !got.stats.full_rebuild && got.stats.legs_replanned < got.stats.legs_total {
                partial += 1;
            }
            if mode == Interference::CoChannel {
                // Interference reaches everywhere: all legs, unless the station relays no C2.
                assert!(got.stats.full_rebuild || got.stats.legs_replanned == 0);
            }
        }
    }
    assert!(
        partial >= 12,
        "only {partial} of {moves} moves were incremental"
    );
}

/// Many drag-sized moves on partly covered deployments (300, over 12 of them), each
/// compared with planning from scratch. Here a leg with no C2-feasible path kept a fallback path after a station moved
/// closer, though its outage bounds (from columns it never asked for) no longer held: seed
/// 10, second move, 43 outage nodes where planning from scratch finds 42. Such legs are now
/// re-planned whenever a source appears at a new position.
#[test]
fn many_small_moves_are_exact() {
    use rand::Rng;
    let (mut partial, mut moves) = (0, 0);
    for seed in 10..22 {
        let (s, bs, mut rng) = partly_covered(seed);
        let routes = routes_of(&s);
        let mut r = Replanner::new(&s, &bs, &routes).unwrap();
        for _ in 0..25 {
            let i = rng.random_range(0..r.stations().len());
            let q = r.stations()[i];
            let to = [
                q[0] + rng.random_range(-80.0..80.0),
                q[1] + rng.random_range(-80.0..80.0),
                q[2] + rng.random_range(-10.0..10.0),
            ];
            let got = r.move_station(i, to).unwrap().clone();
            same(
                &got,
                Replanner::new(&s, r.stations(), &routes).unwrap().result(),
            );
            moves += 1;
            partial += usize::from(got.stats.legs_replanned < got.stats.legs_total);
        }
    }
    assert!(
        partial * 2 > moves,
        "only {partial} of {moves} moves were incremental"
    );
}

/// A drag (S_max held) ends, after `end_drag`, where planning from scratch does.
#[test]
fn drag_then_end_is_exact() {
    for seed in [6, 7] {
        let s = small(seed, Interference::Orthogonal);
        let routes = routes_of(&s);
        let mut r = Replanner::new(&s, &stations(seed), &routes).unwrap();
        let q = r.stations()[0];
        for k in 1..=6 {
            r.drag_station(
                0,
                [
                    q[0] + 37.0 * k as f64,
                    q[1] - 11.0 * k as f64,
                    q[2] + 0.7 * k as f64,
                ],
            )
            .unwrap();
        }
        let got = r.end_drag().clone();
        let fresh = Replanner::new(&s, r.stations(), &routes).unwrap();
        same(&got, fresh.result());
    }
}

/// Cutting the backhaul at the depot and joining it again, as the browser test does:
/// station 0 dragged away (every leg falls back to the fewest-outage search, most of them
/// skipping the first run), other stations dragged while it is away, then station 0
/// dragged back. After every step and every `end_drag`, the same as planning from scratch.
#[test]
fn cut_and_rejoin_is_exact() {
    let mut s = generate(&GenSpec {
        area_m: 5000.0,
        tasks: 30,
        max_bs: 35,
        seed: 0,
    });
    s.sampling.grid_k = 60;
    let d = crate::deploy::builtin(crate::deploy::DEFAULT_DEPLOYER).unwrap();
    let p = crate::plan::plan(
        &s,
        d.as_ref(),
        &crate::plan::PlanOptions::default(),
        &mut |_| true,
    )
    .unwrap();
    let routes: Vec<Vec<u64>> = p.uavs.iter().map(|u| u.tasks.clone()).collect();
    let mut r = Replanner::new(&s, &p.deployment.bs, &routes).unwrap();
    let n = r.stations().len();
    let (mut skipped, mut cut) = (0, false);
    for (i, dx, dy) in [
        (0, 900.0, -450.0),
        (3.min(n - 1), -750.0, -600.0),
        (7.min(n - 1), 675.0, 825.0),
        (0, -900.0, 450.0),
    ] {
        let q = r.stations()[i];
        for k in 1..=5 {
            let f = k as f64 / 5.0;
            let got = r
                .drag_station(i, [q[0] + dx * f, q[1] + dy * f, q[2]])
                .unwrap()
                .clone();
            cut |= got.deployment.reaches_depot.iter().all(|x| !x);
            skipped = skipped.max(
                r.legs
                    .iter()
                    .flatten()
                    .filter(|l| l.provably_blocked)
                    .count(),
            );
            // A drag holds S_max: compare with a fresh re-planner after the same drag.
            let mut fresh = Replanner::new(&s, &r.bs, &routes).unwrap();
            fresh.planner = RoutePlanner::new(&s, &fresh.bs);
            fresh.planner.set_s_max_db(r.planner.s_max_db());
            fresh.plan_all("first");
            same(&got, fresh.result());
        }
        let got = r.end_drag().clone();
        same(
            &got,
            Replanner::new(&s, r.stations(), &routes).unwrap().result(),
        );
    }
    assert!(cut, "station 0 never cut the backhaul");
    assert!(skipped >= 10, "only {skipped} legs skipped the first run");
}

/// The kept grids of the heatmap slice give what computing it afresh gives, after moves
/// that cut a station off the backhaul and join it again.
#[test]
fn cached_slice_equals_the_direct_one() {
    let s = small(9, Interference::Orthogonal);
    let mut r = Replanner::new(&s, &stations(9), &routes_of(&s)).unwrap();
    let ch = Channel::new(&s);
    for (k, to) in [
        [300.0, 300.0, 80.0],
        [1900.0, 1900.0, 200.0],
        [310.0, 305.0, 90.0],
    ]
    .into_iter()
    .enumerate()
    {
        r.move_station(k % r.stations().len(), to).unwrap();
        for (alt, n) in [(100.0, 40), (100.0, 40), (50.0, 17)] {
            assert_eq!(
                r.sinr_slice_db(alt, n),
                sinr_slice_db(&s, &ch, r.sources(), alt, n)
            );
        }
    }
}

/// The re-planner on a plan's own routes and stations reproduces the plan's UAVs and
/// metrics.
#[test]
fn matches_plan() {
    let s = small(4, Interference::Orthogonal);
    let d = crate::deploy::builtin(crate::deploy::DEFAULT_DEPLOYER).unwrap();
    let p = crate::plan::plan(
        &s,
        d.as_ref(),
        &crate::plan::PlanOptions::default(),
        &mut |_| true,
    )
    .unwrap();
    let routes: Vec<Vec<u64>> = p.uavs.iter().map(|u| u.tasks.clone()).collect();
    let r = Replanner::new(&s, &p.deployment.bs, &routes).unwrap();
    assert_eq!(r.result().uavs, p.uavs);
    assert_eq!(r.result().metrics, p.metrics);
    assert_eq!(r.result().deployment.links, p.deployment.links);
}

#[test]
fn refuses_bad_routes() {
    let s = small(5, Interference::Orthogonal);
    let bs = stations(5);
    assert!(matches!(
        Replanner::new(&s, &bs, &[vec![999]]),
        Err(ReplanError::UnknownTask { uav: 0, id: 999 })
    ));
    let id = s.tasks[0].id;
    assert!(matches!(
        Replanner::new(&s, &bs, &[vec![id], vec![id]]),
        Err(ReplanError::DuplicateTask { uav: 1, .. })
    ));
    let mut r = Replanner::new(&s, &bs, &routes_of(&s)).unwrap();
    assert!(matches!(
        r.move_station(99, [0.0; 3]),
        Err(ReplanError::NoSuchStation { index: 99, .. })
    ));
    assert!(matches!(
        r.move_station(0, [f64::NAN, 0.0, 0.0]),
        Err(ReplanError::NotFinite { index: 0 })
    ));
}

/// Legs planned on two workers (each on a fork of the planner, its memo merged back) give
/// what one worker gives, move after move: the same results and stats, and the same record
/// of each leg's searches, so that the next move re-plans the same legs. Large jumps, drags
/// and their ends, on partly covered deployments where many legs fall back.
#[test]
fn two_workers_plan_as_one() {
    use rand::Rng;
    let Ok(pool) = rayon::ThreadPoolBuilder::new().num_threads(2).build() else {
        return;
    };
    let (mut parallel_updates, mut fallback) = (0, 0);
    pool.install(|| {
        assert_eq!(crate::par::workers(), 2);
        for seed in [10, 13, 17] {
            let (s, bs, mut rng) = partly_covered(seed);
            let routes = routes_of(&s);
            let mut one = Replanner::new(&s, &bs, &routes).unwrap();
            one.set_parallel_legs(None);
            let mut two = Replanner::new(&s, &bs, &routes).unwrap();
            two.set_parallel_legs(Some(0));
            assert_eq!(one.result(), two.result());
            for k in 0..18 {
                let i = rng.random_range(0..bs.len());
                let q = one.stations()[i];
                let reach = if k % 3 == 0 { 600.0 } else { 60.0 };
                let to = [
                    q[0] + rng.random_range(-reach..reach),
                    q[1] + rng.random_range(-reach..reach),
                    q[2] + rng.random_range(-10.0..10.0),
                ];
                let (a, b) = if k % 4 == 3 {
                    (one.end_drag().clone(), two.end_drag().clone())
                } else if k % 2 == 1 {
                    (
                        one.drag_station(i, to).unwrap().clone(),
                        two.drag_station(i, to).unwrap().clone(),
                    )
                } else {
                    (
                        one.move_station(i, to).unwrap().clone(),
                        two.move_station(i, to).unwrap().clone(),
                    )
                };
                assert_eq!(a, b, "seed {seed}, move {k}");
                parallel_updates += usize::from(b.stats.legs_replanned > 1);
                for (x, y) in one.legs.iter().flatten().zip(two.legs.iter().flatten()) {
                    // Every field: the path, what its searches asked for and expanded, its
                    // ends, its shadow, its bounds and its attempts.
                    assert_eq!(x, y);
                    fallback += usize::from(!x.leg.feasible);
                }
                assert!(
                    one.planner.open_nodes() == two.planner.open_nodes(),
                    "seed {seed}, move {k}: the memos differ"
                );
            }
        }
    });
    assert!(
        parallel_updates >= 10,
        "{parallel_updates} updates on two workers"
    );
    assert!(fallback > 0, "no fallback leg");
}
