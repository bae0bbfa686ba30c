use super::*;
use crate::generator::{GenSpec, generate};

/// A 3000 m scenario of seed `seed` with 2 tasks and 4 stations, on a `grid_k` × `grid_k`
/// lattice.
fn small_scenario(seed: u64, grid_k: usize) -> crate::scenario::Scenario {
    let mut s = generate(&GenSpec {
        area_m: 3000.0,
        tasks: 2,
        max_bs: 4,
        seed,
    });
    s.sampling.grid_k = grid_k;
    s
}

/// The column bound on `S` is at least `S` at every covered node of the column at a
/// horizontal layer, for stations at any altitude, and it follows a moved station.
#[test]
fn column_bound_is_above_every_node() {
    let s = small_scenario(3, 60);
    let ch = Channel::new(&s);
    let mut sources = vec![
        [700.0, 900.0, 35.0],
        [1500.0, 1600.0, 120.0],
        [2300.0, 800.0, 195.0],
        [1400.0, 1500.0, 0.0],
    ];
    let mut p = RoutePlanner::with_sources(&s, ch, sources.clone());
    assert!(!p.bounds.col_up.is_empty());
    let l = p.lattice;
    let columns = l.nx * l.ny;
    for round in 0..2 {
        let (mut tight, mut open) = (0, 0);
        for c in 0..columns {
            let up = p.col_up_db(c);
            let best = (l.min_horizontal_layer..l.nz)
                .map(|z| p.node_sinr_db(c + columns * z))
                .fold(f64::NEG_INFINITY, f64::max);
            // Below Γ_ctrl a node is blocked whatever its `S`; a source beyond the cover
            // radius (which the bound leaves out) cannot lift it there.
            if best >= p.sinr.gamma_db {
                assert!(
                    up >= best,
                    "round {round}, column {c}: bound {up} dB below S = {best} dB"
                );
                open += 1;
                tight += usize::from(up - best < 0.5);
            }
        }
        // Within half a dB of the best node in most covered columns.
        assert!(
            open > 100 && tight * 10 > open * 9,
            "{tight} of {open} covered columns within 0.5 dB"
        );
        sources[1] = [1650.0, 1500.0, 60.0];
        p.set_sources(sources.clone(), false);
    }
}

/// Two stations far apart: a leg between them provably crosses an outage, and its search
/// (first run skipped) gives what the plain search gives. A third station between them
/// removes the proof.
#[test]
fn provably_blocked_follows_the_geometry() {
    let mut s = generate(&GenSpec {
        area_m: 4000.0,
        tasks: 2,
        max_bs: 3,
        seed: 1,
    });
    s.sampling.grid_k = 40;
    let ch = Channel::new(&s);
    let r = crate::channel::cover_radius_m(&s, &ch);
    assert!(r < 1000.0, "cover radius {r} m");
    let (a, b) = ([600.0, 2000.0, 100.0], [3400.0, 2000.0, 100.0]);
    let mut p = RoutePlanner::with_sources(&s, ch.clone(), vec![a, b]);
    let (start, goal) = (
        p.ground_node([600.0, 2000.0]),
        p.ground_node([3400.0, 2000.0]),
    );
    assert!(p.provably_blocked(start, goal));
    assert!(!p.provably_blocked(start, start));
    let leg = p.plan_leg([600.0, 2000.0], [3400.0, 2000.0], 1.0);
    assert!(!leg.feasible && leg.outage_nodes > 0);
    // The same search with both runs (the first one finds nothing).
    let lattice = p.lattice;
    let (searcher, mut field) = p.split(0.0);
    let plain = searcher
        .search(&lattice, start, goal, 1.0, |n| field.class(n))
        .unwrap();
    assert_eq!(
        (plain.outage_nodes, plain.feasible),
        (leg.outage_nodes, false)
    );
    assert!((plain.cost - leg.cost).abs() <= 1e-9 * plain.cost);
    // A chain of stations closes the gap.
    let chain: Vec<[f64; 3]> = (0..=7)
        .map(|k| [600.0 + 400.0 * k as f64, 2000.0, 100.0])
        .collect();
    p.set_sources(chain, false);
    assert!(!p.provably_blocked(start, goal));
    assert!(p.plan_leg([600.0, 2000.0], [3400.0, 2000.0], 1.0).feasible);
}

#[test]
fn set_nodes_lists_every_bit() {
    let check =
        |set: &[u64], expect: &[usize]| assert_eq!(set_nodes(set).collect::<Vec<_>>(), expect);
    check(&[], &[]);
    check(&[0, 0], &[]);
    check(&[0b1011, 0], &[0, 1, 3]);
    check(&[1 << 63, 1, 0, u64::MAX >> 62], &[63, 64, 192, 193]);
}

/// The proof is sound: on random deployments, every leg it calls blocked has no C2-feasible
/// path (both runs of the plain A*), and the goal's column at the horizontal layer counts.
#[test]
fn provably_blocked_legs_have_no_feasible_path() {
    use rand::{Rng, SeedableRng};
    let mut s = generate(&GenSpec {
        area_m: 3000.0,
        tasks: 2,
        max_bs: 3,
        seed: 4,
    });
    s.sampling.grid_k = 30;
    let ch = Channel::new(&s);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let (mut proven, mut at_layer_m) = (0, 0);
    for _ in 0..40 {
        let sources: Vec<[f64; 3]> = (0..rng.random_range(2..7))
            .map(|_| {
                [
                    rng.random_range(0.0..3000.0),
                    rng.random_range(0.0..3000.0),
                    rng.random_range(30.0..200.0),
                ]
            })
            .collect();
        let mut p = RoutePlanner::with_sources(&s, ch.clone(), sources);
        let m = p.lattice.min_horizontal_layer;
        let columns = p.lattice.nx * p.lattice.ny;
        for _ in 0..15 {
            let (a, b) = (
                [rng.random_range(0.0..3000.0), rng.random_range(0.0..3000.0)],
                [rng.random_range(0.0..3000.0), rng.random_range(0.0..3000.0)],
            );
            let (start, goal) = (p.ground_node(a), p.ground_node(b));
            if !p.provably_blocked(start, goal) {
                continue;
            }
            proven += 1;
            let gc = goal % columns;
            if p.blocked_in(gc, 0, m) == 0 && p.blocked_in(gc, m, m + 1) == 1 {
                at_layer_m += 1;
            }
            let lattice = p.lattice;
            let (searcher, mut field) = p.split(0.0);
            let plain = searcher
                .search(&lattice, start, goal, 1.0, |n| field.class(n))
                .expect("search");
            assert!(!plain.feasible && plain.outage_nodes > 0, "{a:?} -> {b:?}");
        }
    }
    assert!(
        proven > 20 && at_layer_m > 0,
        "{proven} proven, {at_layer_m} by the goal's layer m alone"
    );
}

/// The column distances of the outage bound equal a plain Dijkstra's over the column grid
/// (8-connected, entering a column without an open horizontal node costs 1), on random
/// patterns of open and blocked columns and goals, the grid's edges and corners included.
#[test]
fn column_distances_match_dijkstra() {
    use rand::{Rng, SeedableRng};
    let s = small_scenario(3, 23);
    let ch = Channel::new(&s);
    let mut p = RoutePlanner::with_sources(&s, ch, vec![[1500.0, 1500.0, 100.0]]);
    let (nx, ny) = (p.lattice.nx, p.lattice.ny);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    for round in 0..40 {
        let share_open = [0.0, 0.1, 0.5, 0.9, 1.0][round % 5];
        for f in p.bounds.flight.iter_mut() {
            *f = if rng.random_bool(share_open) {
                COLUMN_OPEN
            } else {
                COLUMN_BLOCKED
            };
        }
        let gc = match round % 4 {
            0 => 0,
            1 => nx * ny - 1,
            2 => nx - 1,
            _ => rng.random_range(0..nx * ny),
        };
        let got = p.column_distances(gc);
        // Dijkstra: the cost of a move from `c` towards the goal is the weight of `c`'s
        // neighbour nearer the goal, i.e. searching from the goal, a move out of `c` costs
        // `c`'s weight.
        let mut want = vec![u32::MAX; nx * ny];
        let mut heap = std::collections::BinaryHeap::new();
        want[gc] = 0;
        heap.push(std::cmp::Reverse((0u32, gc)));
        while let Some(std::cmp::Reverse((d, c))) = heap.pop() {
            if d > want[c] {
                continue;
            }
            let step = u32::from(p.bounds.flight[c] != COLUMN_OPEN);
            let (x, y) = ((c % nx) as i64, (c / nx) as i64);
            for dy in -1..=1 {
                for dx in -1..=1 {
                    let (u, v) = (x + dx, y + dy);
                    if (dx, dy) == (0, 0) || u < 0 || v < 0 || u >= nx as i64 || v >= ny as i64 {
                        continue;
                    }
                    let n = u as usize + nx * v as usize;
                    if d + step < want[n] {
                        want[n] = d + step;
                        heap.push(std::cmp::Reverse((d + step, n)));
                    }
                }
            }
        }
        assert_eq!(got, want, "round {round}, goal column {gc}");
    }
}

/// Each column's list of near sources is every source within the cover radius of its centre,
/// in source order, for sources inside the area, on its edges and outside it, before and after
/// the sources change.
#[test]
fn near_lists_hold_every_source_within_the_cover_radius() {
    let s = small_scenario(5, 37);
    let ch = Channel::new(&s);
    let brute = |p: &RoutePlanner| -> Vec<Vec<u16>> {
        let (l, r) = (p.lattice, p.sinr.cover_r_m);
        (0..l.nx * l.ny)
            .map(|c| {
                let x = node_pos(&l, c);
                (0..p.sinr.sources.len())
                    .filter(|&i| {
                        let q = p.sinr.sources[i];
                        (q[0] - x[0]).powi(2) + (q[1] - x[1]).powi(2) <= r * r
                    })
                    .map(|i| i as u16)
                    .collect()
            })
            .collect()
    };
    let sources = vec![
        s.depot_m,
        [0.0, 0.0, 60.0],
        [3000.0, 1500.0, 120.0],
        [1234.5, 2999.9, 90.0],
        [-400.0, 1500.0, 100.0],
        [1500.0, 3700.0, 100.0],
    ];
    let mut p = RoutePlanner::with_sources(&s, ch, sources.clone());
    let near = p.sinr.near.clone().expect("orthogonal");
    assert_eq!(*near, brute(&p));
    assert!(
        near.iter().any(|n| n.len() >= 2),
        "no column near two sources"
    );
    let moved: Vec<[f64; 3]> = sources
        .iter()
        .rev()
        .map(|q| [q[0] + 310.0, q[1] - 170.0, q[2]])
        .collect();
    p.set_sources(moved, false).expect("orthogonal");
    assert_eq!(*p.sinr.near.clone().expect("orthogonal"), brute(&p));
}
