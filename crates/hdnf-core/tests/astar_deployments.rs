//! The communication-aware A* on random deployments: its path costs exactly what Dijkstra's
//! algorithm finds on the same graph (the scenario's lattice, with the node classes that the
//! channel gives), it enters no node below Γ_ctrl whenever a feasible path exists, and it is
//! connected under the 26-neighbourhood. With random no-fly zones (SPEC §2), it never enters a
//! closed node, no point of its path (every metre) lies in a zone, and it finds no path exactly
//! when Dijkstra's algorithm finds none outside the closed nodes.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use hdnf_astar::{Lattice, NodeClass};
use hdnf_core::airspace::Airspace;
use hdnf_core::generator::{GenSpec, generate};
use hdnf_core::route::RoutePlanner;
use hdnf_core::scenario::NoFlyZone;
use proptest::prelude::*;

#[derive(PartialEq)]
struct Item(f64, usize);
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

fn coords(l: &Lattice, n: usize) -> (i64, i64, i64) {
    (
        (n % l.nx) as i64,
        ((n / l.nx) % l.ny) as i64,
        (n / (l.nx * l.ny)) as i64,
    )
}

/// Moves of the SPEC §10 graph, written independently of hdnf-astar.
fn moves(l: &Lattice, n: usize) -> Vec<(usize, f64)> {
    let (x, y, z) = coords(l, n);
    let mut out = Vec::new();
    for dz in -1..=1i64 {
        for dy in -1..=1i64 {
            for dx in -1..=1i64 {
                if dx == 0 && dy == 0 && dz == 0 {
                    continue;
                }
                let (a, b, c) = (x + dx, y + dy, z + dz);
                if a < 0
                    || b < 0
                    || c < 0
                    || a >= l.nx as i64
                    || b >= l.ny as i64
                    || c >= l.nz as i64
                {
                    continue;
                }
                let horizontal = dx != 0 || dy != 0;
                let min = l.min_horizontal_layer as i64;
                if horizontal && (z < min || c < min) {
                    continue;
                }
                let len = ((dx as f64 * l.cell_m[0]).powi(2)
                    + (dy as f64 * l.cell_m[1]).powi(2)
                    + (dz as f64 * l.cell_m[2]).powi(2))
                .sqrt();
                out.push(((c as usize * l.ny + b as usize) * l.nx + a as usize, len));
            }
        }
    }
    out
}

fn penalty(c: NodeClass) -> Option<f64> {
    match c {
        NodeClass::Blocked | NodeClass::Closed => None,
        NodeClass::Open { penalty } => Some(penalty),
    }
}

/// Dijkstra over non-blocked nodes (the start is never entered, so its class does not matter).
fn dijkstra(l: &Lattice, class: &[NodeClass], w: f64, start: usize, goal: usize) -> Option<f64> {
    let mut dist = vec![f64::INFINITY; l.len()];
    let mut heap = BinaryHeap::new();
    dist[start] = 0.0;
    heap.push(Item(0.0, start));
    while let Some(Item(d, n)) = heap.pop() {
        if n == goal {
            return Some(d);
        }
        if d > dist[n] {
            continue;
        }
        for (m, len) in moves(l, n) {
            let Some(p) = penalty(class[m]) else { continue };
            // (a closed node, like a blocked one, is never entered here)
            let nd = d + w * len + p;
            if nd < dist[m] {
                dist[m] = nd;
                heap.push(Item(nd, m));
            }
        }
    }
    None
}

/// Lexicographic Dijkstra on (blocked nodes entered, cost): the fallback's optimum.
fn lexicographic(
    l: &Lattice,
    class: &[NodeClass],
    w: f64,
    start: usize,
    goal: usize,
) -> Option<(usize, f64)> {
    let mut dist = vec![(usize::MAX, f64::INFINITY); l.len()];
    let mut heap = BinaryHeap::new();
    dist[start] = (0, 0.0);
    // `Item` orders in reverse (for a min-heap), so `Reverse(Item)` orders by cost.
    heap.push(std::cmp::Reverse((
        0usize,
        std::cmp::Reverse(Item(0.0, start)),
    )));
    while let Some(std::cmp::Reverse((o, std::cmp::Reverse(Item(d, n))))) = heap.pop() {
        if n == goal {
            return Some((o, d));
        }
        if (o, d) > dist[n] {
            continue;
        }
        for (m, len) in moves(l, n) {
            if class[m] == NodeClass::Closed {
                continue;
            }
            let (no, nd) = match penalty(class[m]) {
                Some(p) => (o, d + w * len + p),
                None => (o + 1, d + w * len),
            };
            if (no, nd) < dist[m] {
                dist[m] = (no, nd);
                heap.push(std::cmp::Reverse((no, std::cmp::Reverse(Item(nd, m)))));
            }
        }
    }
    None
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn astar_equals_dijkstra_on_random_deployments(
        area in 400.0f64..2500.0,
        k in 5usize..13,
        h_max in 40.0f64..120.0,
        min_fly in prop::sample::select(vec![10.0f64, 20.0, 30.0]),
        ctrl_db in 5.0f64..35.0,
        stations in prop::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0), 0..5),
        w in 0.01f64..2000.0,
        ends in (0.0f64..1.0, 0.0f64..1.0),
        seed in 0u64..1000,
        zones in prop::collection::vec(
            (0.0f64..1.0, 0.0f64..1.0, 0.02f64..0.4, 0.02f64..0.4, 0.0f64..1.0, 0.0f64..1.5, any::<bool>()),
            0..3,
        ),
    ) {
        let mut s = generate(&GenSpec { area_m: area, tasks: 3, max_bs: 5, seed });
        s.sampling.grid_k = k;
        s.ecsn.alt_m = [min_fly, h_max];
        s.fleet.min_flight_alt_m = min_fly;
        s.radio.ctrl_sinr_db = ctrl_db;
        // Rectangles or triangles, from a random floor to a random ceiling (some above h_max).
        s.no_fly = zones
            .iter()
            .enumerate()
            .map(|(i, &(x, y, wx, wy, floor, top, triangle))| {
                let (x0, y0) = (x * area, y * area);
                let (x1, y1) = (x0 + wx * area, y0 + wy * area);
                let ring = if triangle {
                    vec![[x0, y0], [x1, y0], [x0, y1]]
                } else {
                    vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
                };
                let floor_m = floor * h_max;
                NoFlyZone {
                    id: format!("z{i}"),
                    polygon_m: Some(ring),
                    polygon_deg: None,
                    floor_m,
                    ceiling_m: floor_m + 5.0 + top * h_max,
                }
            })
            .collect();
        // Tasks in a zone are refused; these tests need only the lattice.
        let air = Airspace::of(&s);
        s.tasks.retain(|t| air.zone_under(t.pos_m).is_none());
        prop_assume!(!s.tasks.is_empty());
        prop_assume!(s.validate().is_ok());
        let airspace = Airspace::of(&s);
        let bs: Vec<[f64; 3]> = stations.iter().map(|&(x, y, z)| [x * area, y * area, min_fly + z * (h_max - min_fly)]).collect();
        let mut planner = RoutePlanner::new(&s, &bs);
        let l = *planner.lattice();
        let class: Vec<NodeClass> = (0..l.len()).map(|n| planner.node_class(n, 0.0)).collect();
        let start = ((ends.0 * l.len() as f64) as usize).min(l.len() - 1);
        let goal = ((ends.1 * l.len() as f64) as usize).min(l.len() - 1);
        let ends_closed = start != goal && (class[start] == NodeClass::Closed || class[goal] == NodeClass::Closed);
        let Ok(path) = planner.search_nodes(start, goal, w, 0.0) else {
            // No path: a closed end, or none outside the closed nodes.
            prop_assert!(ends_closed || lexicographic(&l, &class, w, start, goal).is_none(), "A* found no path, Dijkstra did");
            return Ok(());
        };
        prop_assert!(!ends_closed, "a path from or to a closed node");
        for &n in &path.nodes[1..] {
            prop_assert!(class[n] != NodeClass::Closed, "entered closed node {n}");
        }
        let pos: Vec<[f64; 3]> = path.nodes.iter().map(|&n| planner.node_pos(n)).collect();
        for pair in pos.windows(2) {
            let p = airspace.segment_entry(pair[0], pair[1]);
            prop_assert!(p.is_none(), "the path passes through a zone at {p:?}");
        }
        prop_assert_eq!(path.nodes.first().copied(), Some(start));
        prop_assert_eq!(path.nodes.last().copied(), Some(goal));
        // Connected under the 26-neighbourhood, with the horizontal rule; recompute the cost.
        let mut cost = 0.0;
        for pair in path.nodes.windows(2) {
            let step = moves(&l, pair[0]).into_iter().find(|(m, _)| *m == pair[1]);
            prop_assert!(step.is_some(), "{} -> {} is not a move of the graph", pair[0], pair[1]);
            let (_, len) = step.unwrap();
            cost += w * len + penalty(class[pair[1]]).unwrap_or(0.0);
        }
        match dijkstra(&l, &class, w, start, goal) {
            Some(best) => {
                prop_assert!(path.feasible, "a feasible path exists (cost {best}) but A* says infeasible");
                for &n in &path.nodes[1..] {
                    prop_assert!(penalty(class[n]).is_some(), "entered node {n} below Γ_ctrl");
                }
                prop_assert!((cost - best).abs() <= 1e-9 * best.max(1.0), "A* {cost} vs Dijkstra {best}");
                prop_assert!((path.cost - best).abs() <= 1e-9 * best.max(1.0), "reported {} vs Dijkstra {best}", path.cost);
            }
            None => {
                prop_assert!(!path.feasible, "no feasible path exists, yet A* says feasible");
                // The fallback (with the planner's outage bound) reaches the lexicographic optimum.
                let (best_o, best_c) = lexicographic(&l, &class, w, start, goal).expect("A* found a path, so one exists");
                let entered = path.nodes[1..].iter().filter(|&&n| penalty(class[n]).is_none()).count();
                prop_assert_eq!(entered, best_o, "fallback enters {} blocked nodes, the optimum {}", entered, best_o);
                prop_assert_eq!(path.outage_nodes, best_o);
                prop_assert!((cost - best_c).abs() <= 1e-9 * best_c.max(1.0), "fallback cost {cost} vs lexicographic {best_c}");
            }
        }
    }
}
