//! Property tests against simple, independent references (Dijkstra, BFS, lexicographic
//! Dijkstra) built on `Lattice::neighbours`.

use std::cell::RefCell;
use std::cmp::{Ordering, Reverse};
use std::collections::{BinaryHeap, VecDeque};

use hdnf_astar::{
    ColumnCostToGo, FallbackHint, Lattice, Neighbourhood, NodeClass, OutagesToGo, Path,
    SearchError, SearchSpec, Searcher, astar,
};
use proptest::prelude::*;

#[derive(Debug, Clone)]
struct Case {
    lattice: Lattice,
    classes: Vec<NodeClass>,
    start: usize,
    goal: usize,
    w: f64,
}

fn class_strategy(p_blocked: f64, p_closed: f64) -> impl Strategy<Value = NodeClass> {
    (0.0f64..1.0, 0.0f64..1.0, 0.0f64..50.0).prop_map(move |(u, z, penalty)| {
        if u < p_closed {
            NodeClass::Closed
        } else if u < p_closed + p_blocked * (1.0 - p_closed) {
            NodeClass::Blocked
        } else if z < 0.2 {
            NodeClass::Open { penalty: 0.0 }
        } else {
            NodeClass::Open { penalty }
        }
    })
}

fn case_strategy() -> impl Strategy<Value = Case> {
    (
        2usize..12,
        2usize..12,
        1usize..6,
        [0.5f64..100.0, 0.5f64..100.0, 0.5f64..100.0],
        prop_oneof![9 => 0.0f64..1.0, 1 => Just(1.0)],
        prop_oneof![Just(0.0), 0.0f64..0.6],
        prop_oneof![1 => Just(0.0), 6 => 0.01f64..3.0],
        // Closed nodes (no-fly zones) in one case of three.
        prop_oneof![2 => Just(0.0), 1 => 0.0f64..0.4],
    )
        .prop_flat_map(|(nx, ny, nz, cell_m, minh_frac, p_blocked, w, p_closed)| {
            let n = nx * ny * nz;
            let lattice = Lattice {
                nx,
                ny,
                nz,
                cell_m,
                // Mostly below nz; 1 case in 10 equal to nz (no horizontal move at all).
                min_horizontal_layer: (minh_frac * nz as f64) as usize,
            };
            (
                Just(lattice),
                proptest::collection::vec(class_strategy(p_blocked, p_closed), n),
                0..n,
                0..n,
                Just(w),
            )
        })
        .prop_map(|(lattice, classes, start, goal, w)| Case {
            lattice,
            classes,
            start,
            goal,
            w,
        })
}

/// Total order on non-NaN floats for the reference heaps.
#[derive(Debug, Clone, Copy, PartialEq)]
struct F(f64);
impl Eq for F {}
impl PartialOrd for F {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for F {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0)
    }
}

fn is_blocked(c: NodeClass) -> bool {
    c == NodeClass::Blocked
}

/// Never entered by either search.
fn is_closed(c: NodeClass) -> bool {
    c == NodeClass::Closed
}

fn step_cost(c: &Case, len_m: f64, v: usize) -> f64 {
    match c.classes[v] {
        NodeClass::Closed => f64::INFINITY,
        NodeClass::Blocked => c.w * len_m,
        NodeClass::Open { penalty } => c.w * len_m + penalty,
    }
}

/// Lexicographic Dijkstra on `(outages, cost)`; with `allow_blocked = false` it is the plain
/// Dijkstra restricted to non-blocked nodes (outages then stay 0).
fn reference(c: &Case, allow_blocked: bool) -> Option<(usize, f64, Vec<usize>)> {
    let n = c.lattice.len();
    let mut best = vec![(usize::MAX, f64::INFINITY); n];
    let mut parent = vec![usize::MAX; n];
    let mut done = vec![false; n];
    let mut heap = BinaryHeap::new();
    best[c.start] = (0, 0.0);
    heap.push(Reverse((0usize, F(0.0), c.start)));
    while let Some(Reverse((o, F(g), u))) = heap.pop() {
        if done[u] {
            continue;
        }
        done[u] = true;
        if u == c.goal {
            let mut path = vec![u];
            let mut v = u;
            while v != c.start {
                v = parent[v];
                path.push(v);
            }
            path.reverse();
            return Some((o, g, path));
        }
        c.lattice.neighbours(u, &mut |v, len_m| {
            let blocked = is_blocked(c.classes[v]);
            if done[v] || is_closed(c.classes[v]) || (blocked && !allow_blocked) {
                return;
            }
            let cand = (o + usize::from(blocked), g + step_cost(c, len_m, v));
            if cand < best[v] {
                best[v] = cand;
                parent[v] = u;
                heap.push(Reverse((cand.0, F(cand.1), v)));
            }
        });
    }
    None
}

/// BFS over non-blocked nodes: does a feasible path exist?
fn feasible_exists(c: &Case) -> bool {
    let mut seen = vec![false; c.lattice.len()];
    let mut queue = VecDeque::from([c.start]);
    seen[c.start] = true;
    while let Some(u) = queue.pop_front() {
        if u == c.goal {
            return true;
        }
        c.lattice.neighbours(u, &mut |v, _| {
            if !seen[v] && !is_blocked(c.classes[v]) && !is_closed(c.classes[v]) {
                seen[v] = true;
                queue.push_back(v);
            }
        });
    }
    false
}

/// 0-1 BFS on the number of blocked nodes entered: the minimum outage count.
fn min_outages(c: &Case) -> Option<usize> {
    let mut dist = vec![usize::MAX; c.lattice.len()];
    let mut deque = VecDeque::from([(c.start, 0usize)]);
    dist[c.start] = 0;
    while let Some((u, d)) = deque.pop_front() {
        if d > dist[u] {
            continue;
        }
        if u == c.goal {
            return Some(d);
        }
        c.lattice.neighbours(u, &mut |v, _| {
            if is_closed(c.classes[v]) {
                return;
            }
            let b = usize::from(is_blocked(c.classes[v]));
            if d + b < dist[v] {
                dist[v] = d + b;
                if b == 0 {
                    deque.push_front((v, d + b));
                } else {
                    deque.push_back((v, d + b));
                }
            }
        });
    }
    None
}

/// Checks that `nodes` is a valid walk from start to goal and recomputes its
/// `(outages, cost, length_m)` with one fixed summation.
fn walk_cost(c: &Case, nodes: &[usize]) -> Result<(usize, f64, f64), TestCaseError> {
    prop_assert_eq!(nodes.first(), Some(&c.start));
    prop_assert_eq!(nodes.last(), Some(&c.goal));
    let (mut outages, mut cost, mut length_m) = (0, 0.0, 0.0);
    for pair in nodes.windows(2) {
        let (u, v) = (pair[0], pair[1]);
        let (ux, uy, uz) = c
            .lattice
            .coords(u)
            .ok_or_else(|| TestCaseError::fail("u range"))?;
        let (vx, vy, vz) = c
            .lattice
            .coords(v)
            .ok_or_else(|| TestCaseError::fail("v range"))?;
        let d = [
            vx as i64 - ux as i64,
            vy as i64 - uy as i64,
            vz as i64 - uz as i64,
        ];
        prop_assert!(
            d.iter().all(|x| x.abs() <= 1) && d != [0, 0, 0],
            "not 26-neighbours"
        );
        if d[0] != 0 || d[1] != 0 {
            prop_assert!(
                uz.min(vz) >= c.lattice.min_horizontal_layer,
                "horizontal move {:?} -> {:?} below layer {}",
                (ux, uy, uz),
                (vx, vy, vz),
                c.lattice.min_horizontal_layer
            );
        }
        let mut len_m = None;
        c.lattice.neighbours(u, &mut |x, l| {
            if x == v {
                len_m = Some(l);
            }
        });
        let len_m = len_m.ok_or_else(|| TestCaseError::fail("move not in neighbours"))?;
        prop_assert!(!is_closed(c.classes[v]), "entered closed node {}", v);
        outages += usize::from(is_blocked(c.classes[v]));
        cost += step_cost(c, len_m, v);
        length_m += len_m;
    }
    Ok((outages, cost, length_m))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.abs().max(1.0)
}

thread_local! {
    /// One searcher reused across all cases (different lattices, many generations).
    static SHARED: RefCell<Option<Searcher>> = const { RefCell::new(None) };
}

fn run_case(c: &Case) -> Result<(), TestCaseError> {
    // The class closure is asked at most once per node per search, never for the start.
    let mut calls = vec![0u32; c.lattice.len()];
    let result = astar(&c.lattice, c.start, c.goal, c.w, |v| {
        calls[v] += 1;
        c.classes[v]
    });
    prop_assert!(calls.iter().all(|&k| k <= 1), "class asked twice");
    prop_assert!(
        c.start == c.goal || calls[c.start] == 0,
        "class asked for the start"
    );

    // A searcher reused across cases agrees exactly with a fresh one.
    let reused = SHARED.with(|s| {
        let mut s = s.borrow_mut();
        let searcher = s.get_or_insert_with(|| Searcher::new(&c.lattice));
        searcher.search(&c.lattice, c.start, c.goal, c.w, |v| c.classes[v])
    });
    prop_assert_eq!(&reused, &result);

    let feasible = feasible_exists(c);
    let min_out = min_outages(c);
    let path: Path = match result {
        Err(SearchError::Unreachable { .. }) => {
            prop_assert!(min_out.is_none(), "reported unreachable, but a path exists");
            return Ok(());
        }
        Err(e) => return Err(TestCaseError::fail(format!("unexpected error {e}"))),
        Ok(p) => p,
    };
    let (outages, cost, length_m) = walk_cost(c, &path.nodes)?;
    prop_assert_eq!(outages, path.outage_nodes);
    prop_assert!(
        close(path.cost, cost),
        "reported cost {} vs recomputed {}",
        path.cost,
        cost
    );
    prop_assert!(close(path.length_m, length_m));
    prop_assert_eq!(path.feasible, feasible);
    if c.start == c.goal {
        prop_assert_eq!(&path.nodes, &vec![c.start]);
        prop_assert_eq!(path.cost, 0.0);
        return Ok(());
    }
    if feasible {
        // (1) optimal among feasible paths, (2) enters no blocked node.
        prop_assert_eq!(outages, 0);
        let (_, _, ref_nodes) =
            reference(c, false).ok_or_else(|| TestCaseError::fail("reference found none"))?;
        let (_, ref_cost, _) = walk_cost(c, &ref_nodes)?;
        prop_assert!(
            close(cost, ref_cost),
            "cost {} vs Dijkstra {}",
            cost,
            ref_cost
        );
    } else {
        // (4) minimum outages, then minimum cost.
        prop_assert_eq!(Some(outages), min_out);
        let (ref_out, _, ref_nodes) =
            reference(c, true).ok_or_else(|| TestCaseError::fail("reference found none"))?;
        let (_, ref_cost, _) = walk_cost(c, &ref_nodes)?;
        prop_assert_eq!(outages, ref_out);
        prop_assert!(
            close(cost, ref_cost),
            "cost {} vs lexicographic {}",
            cost,
            ref_cost
        );
    }
    Ok(())
}

/// For each node, the fewest blocked nodes any path from it to the goal enters (0-1 BFS from the
/// goal on the symmetric lattice graph); 0 where the goal is out of reach.
fn outages_to_goal(c: &Case) -> Vec<u32> {
    let mut dist = vec![u32::MAX; c.lattice.len()];
    let mut deque = VecDeque::from([(c.goal, 0u32)]);
    dist[c.goal] = 0;
    while let Some((x, d)) = deque.pop_front() {
        if d > dist[x] {
            continue;
        }
        // Entering x from a neighbour y costs [x blocked].
        let b = u32::from(is_blocked(c.classes[x]));
        c.lattice.neighbours(x, &mut |y, _| {
            if d + b < dist[y] {
                dist[y] = d + b;
                if b == 0 {
                    deque.push_front((y, d + b));
                } else {
                    deque.push_back((y, d + b));
                }
            }
        });
    }
    dist.into_iter()
        .map(|d| if d == u32::MAX { 0 } else { d })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, ..ProptestConfig::default() })]

    /// A consistent, admissible outage bound (a fraction of the exact remaining outages) leaves
    /// the result's outage count and cost unchanged.
    #[test]
    fn outage_bound_keeps_the_optimum(c in case_strategy(), alpha in prop_oneof![Just(1.0f64), 0.0f64..1.0]) {
        let exact = outages_to_goal(&c);
        let bound = |v: usize| (alpha * exact[v] as f64).floor() as u32;
        let plain = astar(&c.lattice, c.start, c.goal, c.w, |v| c.classes[v]);
        let bounded = Searcher::new(&c.lattice).search_with_outage_bound(&c.lattice, c.start, c.goal, c.w, |v| c.classes[v], bound);
        match (plain, bounded) {
            (Ok(a), Ok(b)) => {
                prop_assert_eq!(a.feasible, b.feasible);
                prop_assert_eq!(a.outage_nodes, b.outage_nodes);
                prop_assert!(close(a.cost, b.cost), "cost {} without the bound, {} with it", a.cost, b.cost);
                let (outages, cost, _) = walk_cost(&c, &b.nodes)?;
                prop_assert_eq!(outages, b.outage_nodes);
                prop_assert!(close(cost, b.cost));
            }
            (Err(a), Err(b)) => prop_assert_eq!(a, b),
            (a, b) => return Err(TestCaseError::fail(format!("without the bound {a:?}, with it {b:?}"))),
        }
    }

    /// A floor on the optimum's outages (anything up to the true minimum, over a loose
    /// outage bound) leaves the outage count and the cost unchanged, and so does a budget the
    /// search does not run out of; a search that runs out says so.
    #[test]
    fn outage_floor_keeps_the_optimum(
        c in case_strategy(),
        alpha in prop_oneof![Just(0.0f64), 0.0f64..1.0],
        floor_frac in prop_oneof![2 => Just(1.0f64), 1 => 0.0f64..1.0],
        budget in prop_oneof![Just(usize::MAX), 0usize..60],
    ) {
        let exact = outages_to_goal(&c);
        let bound = |v: usize| (alpha * exact[v] as f64).floor() as u32;
        let plain = astar(&c.lattice, c.start, c.goal, c.w, |v| c.classes[v]);
        let floor = min_outages(&c).map_or(0, |m| (floor_frac * m as f64).floor() as u32);
        let hint = FallbackHint { outage_floor: floor, max_expansions: budget };
        let expansions = RefCell::new(0usize);
        let hinted = Searcher::new(&c.lattice).search_spec(&c.lattice, SearchSpec { feasible_run: floor == 0, hint, ..SearchSpec::new(c.start, c.goal, c.w) }.with_outage_bound(bound), |v| c.classes[v], |_| *expansions.borrow_mut() += 1);
        match (plain, hinted) {
            (Ok(a), Ok(b)) => {
                prop_assert_eq!(a.feasible, b.feasible);
                prop_assert_eq!(a.outage_nodes, b.outage_nodes);
                prop_assert!(close(a.cost, b.cost), "cost {} without the floor, {} with it (floor {})", a.cost, b.cost, floor);
                let (outages, cost, _) = walk_cost(&c, &b.nodes)?;
                prop_assert_eq!(outages, b.outage_nodes);
                prop_assert!(close(cost, b.cost));
            }
            (_, Err(SearchError::BudgetExhausted)) => {
                prop_assert!(budget != usize::MAX);
                prop_assert!(*expansions.borrow() > budget, "gave up after {} of {} expansions", expansions.borrow(), budget);
            }
            (Err(a), Err(b)) => prop_assert_eq!(a, b),
            (a, b) => return Err(TestCaseError::fail(format!("without the floor {a:?}, with it {b:?}"))),
        }
    }

    /// The backwards BFS of `OutagesToGo` is exact with no budget, and with any budget an
    /// admissible, consistent bound, exact wherever it is below its cap; as the search's bound
    /// it leaves the optimum unchanged, with the first run skipped or not.
    #[test]
    fn outages_to_go_is_a_consistent_bound(c in case_strategy(), budget in prop_oneof![Just(usize::MAX), 0usize..200], level0 in prop_oneof![Just(usize::MAX), 0usize..50]) {
        let exact = outages_to_goal(&c);
        let hood = Neighbourhood::new(&c.lattice).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let blocked = |v: usize| is_blocked(c.classes[v]);
        let mut field = OutagesToGo::default();
        // A first run elsewhere, to check that the buffers are reset.
        field.run(&hood, c.start, blocked, usize::MAX, usize::MAX);
        field.run(&hood, c.goal, blocked, budget, level0);
        for (v, &want) in exact.iter().enumerate() {
            // `outages_to_goal` writes 0 where the goal is out of reach.
            let reachable = want != 0 || v == c.goal || field.at(v) == 0;
            if budget == usize::MAX && level0 == usize::MAX && reachable {
                prop_assert_eq!(field.at(v), want, "node {}", v);
            }
            if want != 0 || v == c.goal {
                prop_assert!(field.at(v) <= want, "node {}: bound {} > exact {}", v, field.at(v), want);
            }
            let mut bad = None;
            hood.for_each(v, |u, _| {
                if field.at(v) > u32::from(blocked(u)).saturating_add(field.at(u)) {
                    bad = Some(u);
                }
            });
            prop_assert!(bad.is_none(), "not consistent on {} -> {:?}", v, bad);
        }
        prop_assert_eq!(field.at(c.goal), 0);
        let plain = astar(&c.lattice, c.start, c.goal, c.w, |v| c.classes[v]);
        let bounded = Searcher::new(&c.lattice).search_with_outage_bound(&c.lattice, c.start, c.goal, c.w, |v| c.classes[v], |v| field.at(v));
        let skipped = Searcher::new(&c.lattice).search_spec(&c.lattice, SearchSpec::new(c.start, c.goal, c.w).skip_feasible_run().with_outage_bound(|v| field.at(v)), |v| c.classes[v], |_| {});
        for other in [bounded, skipped] {
            match (&plain, other) {
                (Ok(a), Ok(b)) => {
                    prop_assert_eq!(a.feasible, b.feasible);
                    prop_assert_eq!(a.outage_nodes, b.outage_nodes);
                    prop_assert!(close(a.cost, b.cost), "cost {} without the bound, {} with it", a.cost, b.cost);
                }
                (Err(a), Err(b)) => prop_assert_eq!(a, &b),
                (a, b) => return Err(TestCaseError::fail(format!("without the bound {a:?}, with it {b:?}"))),
            }
        }
    }

    #[test]
    fn search_matches_references(c in case_strategy()) {
        run_case(&c)?;
    }

    #[test]
    fn fast_neighbourhood_equals_plain(c in case_strategy()) {
        let hood = Neighbourhood::new(&c.lattice).map_err(|e| TestCaseError::fail(e.to_string()))?;
        for u in 0..c.lattice.len() {
            let (mut fast, mut plain) = (Vec::new(), Vec::new());
            hood.for_each(u, |v, l| fast.push((v, l.to_bits())));
            c.lattice.neighbours(u, &mut |v, l| plain.push((v, l.to_bits())));
            fast.sort_unstable();
            plain.sort_unstable();
            prop_assert_eq!(fast, plain);
        }
    }
}

/// A fully open lattice: the cost is the weighted straight-line optimum where the graph allows
/// it (a sanity check of the heuristic's scale), and the class is asked only near the line.
#[test]
fn open_lattice_asks_few_classes() {
    let lattice = Lattice::new(60, 60, 4, [50.0, 50.0, 10.0], 0).expect("lattice");
    let goal = lattice.index(59, 0, 0).expect("goal");
    let mut asked = 0usize;
    let path = astar(&lattice, 0, goal, 1.0, |_| {
        asked += 1;
        NodeClass::Open { penalty: 0.0 }
    })
    .expect("path");
    assert!((path.cost - 59.0 * 50.0).abs() < 1e-9);
    assert!(asked < 60 * 30, "asked {asked} classes");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// On a lattice with no blocked node and no penalty, the heuristic is the exact distance:
    /// the optimal cost from every start equals it (so it is as tight as an admissible
    /// heuristic can be there, and never above the truth).
    #[test]
    fn heuristic_is_exact_on_an_open_lattice(
        nx in 2usize..9, ny in 2usize..9, nz in 2usize..6,
        cell in [0.5f64..100.0, 0.5f64..100.0, 0.5f64..100.0],
        minh in 0usize..3, ends in (0.0f64..1.0, 0.0f64..1.0),
    ) {
        let lattice = Lattice { nx, ny, nz, cell_m: cell, min_horizontal_layer: minh.min(nz - 1) };
        let n = lattice.len();
        let (start, goal) = (((ends.0 * n as f64) as usize).min(n - 1), ((ends.1 * n as f64) as usize).min(n - 1));
        let d = hdnf_astar::LatticeDistances::new(&lattice);
        let h = d.between(&lattice, start, goal).expect("in range");
        let path = astar(&lattice, start, goal, 1.0, |_| NodeClass::Open { penalty: 0.0 }).expect("reachable");
        prop_assert!(h <= path.cost * (1.0 + 1e-12), "heuristic {} above the optimum {}", h, path.cost);
        prop_assert!((path.cost - h).abs() <= 1e-9 * path.cost.max(1.0), "heuristic {} vs optimum {}", h, path.cost);
    }
}

/// Per column, the smallest penalty of an open node at a horizontal layer (`None`: none is
/// open), scaled by `frac` ≤ 1: a lower bound for `ColumnCostToGo`.
fn column_penalties(c: &Case, frac: f64) -> Vec<Option<f64>> {
    let l = &c.lattice;
    let columns = l.nx * l.ny;
    (0..columns)
        .map(|col| {
            (l.min_horizontal_layer..l.nz)
                .filter_map(|z| match c.classes[col + columns * z] {
                    NodeClass::Open { penalty } => Some(penalty * frac),
                    NodeClass::Blocked | NodeClass::Closed => None,
                })
                .fold(None, |m: Option<f64>, p| Some(m.map_or(p, |m| m.min(p))))
        })
        .collect()
}

/// Reference column costs: Dijkstra from the goal's column over the 8-connected columns, where
/// entering a column costs `w` times the horizontal move's length plus its penalty (none for the
/// goal's column; a column with `None` is never entered).
fn column_costs(c: &Case, pens: &[Option<f64>]) -> Vec<f64> {
    let l = &c.lattice;
    let columns = l.nx * l.ny;
    let gc = c.goal % columns;
    let mut dist = vec![f64::INFINITY; columns];
    let mut heap = BinaryHeap::from([Reverse((F(0.0), gc))]);
    dist[gc] = 0.0;
    while let Some(Reverse((F(d), x))) = heap.pop() {
        if d > dist[x] {
            continue;
        }
        let p = if x == gc { Some(0.0) } else { pens[x] };
        let Some(p) = p else { continue };
        let (ix, iy) = ((x % l.nx) as i64, (x / l.nx) as i64);
        for dy in -1i64..=1 {
            for dx in -1i64..=1 {
                let (u, v) = (ix + dx, iy + dy);
                if (dx, dy) == (0, 0) || u < 0 || v < 0 || u >= l.nx as i64 || v >= l.ny as i64 {
                    continue;
                }
                let y = u as usize + l.nx * v as usize;
                let len =
                    ((dx as f64 * l.cell_m[0]).powi(2) + (dy as f64 * l.cell_m[1]).powi(2)).sqrt();
                let nd = d + c.w * len + p;
                if nd < dist[y] {
                    dist[y] = nd;
                    heap.push(Reverse((F(nd), y)));
                }
            }
        }
    }
    dist
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, ..ProptestConfig::default() })]

    /// The penalty bound of `ColumnCostToGo` is admissible (at most the exact column cost, and
    /// that cost at the start's column) and consistent on every move into an open node, and a
    /// search that uses it returns a path of the cost Dijkstra finds (or the same fallback
    /// optimum).
    #[test]
    fn column_cost_to_go_keeps_the_optimum(c in case_strategy(), frac in prop_oneof![Just(1.0f64), 0.0f64..1.0]) {
        let pens = column_penalties(&c, frac);
        let mut to_go = ColumnCostToGo::default();
        to_go.run(&c.lattice, c.start, c.goal, c.w, |col| pens[col]);
        let hood = Neighbourhood::new(&c.lattice).map_err(|e| TestCaseError::fail(e.to_string()))?;
        for v in 0..c.lattice.len() {
            let b = to_go.bound(&c.lattice, v);
            prop_assert!(b >= 0.0);
            let mut bad = None;
            hood.for_each(v, |u, len_m| {
                // Moving v → u into an open node.
                if !is_blocked(c.classes[u]) && b > step_cost(&c, len_m, u) + to_go.bound(&c.lattice, u) + 1e-9 * b.max(1.0) {
                    bad = Some(u);
                }
            });
            prop_assert!(bad.is_none(), "not consistent on {} -> {:?}", v, bad);
        }
        prop_assert_eq!(to_go.bound(&c.lattice, c.goal), 0.0);
        // At most the exact column cost everywhere, and exact at the start's column (settled).
        let exact = column_costs(&c, &pens);
        let columns = c.lattice.nx * c.lattice.ny;
        for (col, &cost) in exact.iter().enumerate() {
            prop_assert!(to_go.column(col) <= cost * (1.0 + 1e-9) + 1e-9, "column {}: bound {} > cost {}", col, to_go.column(col), cost);
        }
        let sc = c.start % columns;
        if sc != c.goal % columns && exact[sc].is_finite() {
            prop_assert!(close(to_go.column(sc), exact[sc]), "start column: bound {} against cost {}", to_go.column(sc), exact[sc]);
        }
        let plain = astar(&c.lattice, c.start, c.goal, c.w, |v| c.classes[v]);
        let bounded = Searcher::new(&c.lattice).search_spec(&c.lattice, SearchSpec::new(c.start, c.goal, c.w).with_cost_bound(|v| to_go.bound(&c.lattice, v)), |v| c.classes[v], |_| {});
        match (plain, bounded) {
            (Ok(a), Ok(b)) => {
                prop_assert_eq!(a.feasible, b.feasible);
                prop_assert_eq!(a.outage_nodes, b.outage_nodes);
                prop_assert!(close(a.cost, b.cost), "cost {} vs {} with the bound", a.cost, b.cost);
                if a.feasible {
                    let (_, ref_cost, _) = walk_cost(&c, &reference(&c, false).ok_or_else(|| TestCaseError::fail("no reference"))?.2)?;
                    prop_assert!(close(b.cost, ref_cost), "cost {} vs Dijkstra {}", b.cost, ref_cost);
                }
            }
            (Err(a), Err(b)) => prop_assert_eq!(a, b),
            (a, b) => prop_assert!(false, "{:?} vs {:?}", a, b),
        }
    }

    /// Lowering column penalties outside the shadow of a set of columns leaves the bound at
    /// each of those columns no higher than the new exact column cost.
    #[test]
    fn shadow_covers_every_lowering_that_matters(
        c in case_strategy(),
        picks in proptest::collection::vec(0usize..1000, 1..8),
        lower in proptest::collection::vec((0usize..1000, 0.0f64..1.0), 1..20),
    ) {
        let l = &c.lattice;
        let columns = l.nx * l.ny;
        let pens = column_penalties(&c, 1.0);
        let mut old = ColumnCostToGo::default();
        old.run(l, c.start, c.goal, c.w, |col| pens[col]);
        let asked: Vec<usize> = picks.iter().map(|&p| p % columns).collect();
        let mut shadow = vec![0u64; columns.div_ceil(64)];
        old.shadow(l, asked.iter().copied(), &mut shadow);
        let in_shadow = |col: usize| shadow[col / 64] >> (col % 64) & 1 == 1;
        // Lower (or open) some columns outside the shadow.
        let mut new_pens = pens.clone();
        for &(col, f) in &lower {
            let col = col % columns;
            if !in_shadow(col) {
                new_pens[col] = Some(new_pens[col].map_or(0.0, |p| p * f));
            }
        }
        let exact = column_costs(&c, &new_pens);
        for &col in &asked {
            prop_assert!(old.column(col) <= exact[col] * (1.0 + 1e-9) + 1e-9, "column {}: old bound {} > new cost {}", col, old.column(col), exact[col]);
        }
    }
}
