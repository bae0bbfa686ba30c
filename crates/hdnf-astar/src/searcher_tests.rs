use super::*;
use crate::*;

fn open(_: usize) -> NodeClass {
    NodeClass::Open { penalty: 0.0 }
}

#[test]
fn generation_wrap_around_resets_state() {
    let lattice = Lattice::new(6, 6, 2, [1.0; 3], 0).unwrap();
    let mut searcher = Searcher::new(&lattice);
    let goal = lattice.index(5, 5, 1).unwrap();
    let first = searcher.search(&lattice, 0, goal, 1.0, open).unwrap();
    let blocked_goal = |v: usize| {
        if v == goal {
            NodeClass::Blocked
        } else {
            open(v)
        }
    };
    let fallback = searcher
        .search(&lattice, 0, goal, 1.0, blocked_goal)
        .unwrap();
    assert!(!fallback.feasible);
    searcher.set_base(u32::MAX - 3 * STAMPS_PER_CALL);
    for _ in 0..4 {
        assert_eq!(
            searcher.search(&lattice, 0, goal, 1.0, open).unwrap(),
            first
        );
        assert_eq!(
            searcher
                .search(&lattice, 0, goal, 1.0, blocked_goal)
                .unwrap(),
            fallback
        );
    }
    assert!(searcher.base < 100 * STAMPS_PER_CALL);
}

/// The fallback run asks the outage bound once per node, and what it keeps belongs to one
/// call: a reused searcher, on another bound, returns what a fresh one returns.
#[test]
fn the_fallback_bound_is_asked_once_per_node_and_per_call() {
    let lattice = Lattice::new(12, 9, 4, [10.0, 10.0, 5.0], 1).unwrap();
    let (start, goal) = (
        lattice.index(0, 4, 0).unwrap(),
        lattice.index(11, 4, 0).unwrap(),
    );
    // Every path crosses a wall of blocked nodes at x = 6, where the penalties vary, so that
    // nodes are labelled more than once; left of it one outage is still to come.
    let class = |v: usize| {
        if v % 12 == 6 {
            NodeClass::Blocked
        } else {
            NodeClass::Open {
                penalty: (v % 5) as f64,
            }
        }
    };
    let wall = |v: usize| u32::from(v % 12 < 6);
    let asked = std::cell::RefCell::new(std::collections::HashMap::<usize, u32>::new());
    let counting = |v: usize| {
        *asked.borrow_mut().entry(v).or_default() += 1;
        wall(v)
    };
    fn spec<B: Fn(usize) -> u32>(start: usize, goal: usize, b: B) -> SearchSpec<B> {
        SearchSpec::new(start, goal, 1.0)
            .skip_feasible_run()
            .with_outage_bound(b)
    }
    let mut reused = Searcher::new(&lattice);
    let first = reused
        .search_spec(&lattice, spec(start, goal, counting), class, |_| {})
        .unwrap();
    assert!(
        asked.borrow().values().all(|&n| n == 1),
        "{:?}",
        asked.borrow()
    );
    assert!(asked.borrow().len() > 20);
    assert_eq!(
        first,
        Searcher::new(&lattice)
            .search_spec(&lattice, spec(start, goal, wall), class, |_| {})
            .unwrap()
    );
    // On the zero bound, the reused searcher asks for every node that a fresh one asks for: it
    // keeps nothing of the first call.
    let run = |searcher: &mut Searcher| {
        let asked = std::cell::RefCell::new(std::collections::BTreeMap::<usize, u32>::new());
        let zero = |v: usize| {
            *asked.borrow_mut().entry(v).or_default() += 1;
            0
        };
        let p = searcher
            .search_spec(&lattice, spec(start, goal, zero), class, |_| {})
            .unwrap();
        (p, asked.into_inner())
    };
    let (again, asked_again) = run(&mut reused);
    let (fresh, asked_fresh) = run(&mut Searcher::new(&lattice));
    assert_eq!((again, &asked_again), (fresh, &asked_fresh));
    assert_eq!(first.outage_nodes, 1);
    assert!(asked_again.len() >= asked.borrow().len());
}

#[test]
fn searcher_resizes_for_another_lattice() {
    let small = Lattice::new(2, 2, 1, [1.0; 3], 0).unwrap();
    let big = Lattice::new(10, 10, 3, [1.0; 3], 1).unwrap();
    let mut searcher = Searcher::new(&small);
    let p = searcher.search(&big, 0, big.len() - 1, 1.0, open).unwrap();
    assert_eq!(p.nodes.first(), Some(&0));
    assert_eq!(p.nodes.last(), Some(&(big.len() - 1)));
    let q = searcher.search(&small, 0, 3, 1.0, open).unwrap();
    assert_eq!(q.nodes, vec![0, 3]);
}

#[test]
fn errors_instead_of_panics() {
    let lattice = Lattice::new(3, 3, 1, [1.0; 3], 0).unwrap();
    let e = astar(&lattice, 9, 0, 1.0, open).unwrap_err();
    assert_eq!(e, SearchError::StartOutOfRange { start: 9, len: 9 });
    let e = astar(&lattice, 0, 100, 1.0, open).unwrap_err();
    assert_eq!(e, SearchError::GoalOutOfRange { goal: 100, len: 9 });
    let e = astar(&lattice, 0, 8, f64::NAN, open).unwrap_err();
    assert!(matches!(e, SearchError::BadMoveWeight { .. }));
    let e = astar(&lattice, 0, 8, 1.0, |_| NodeClass::Open { penalty: -1.0 }).unwrap_err();
    assert!(matches!(e, SearchError::BadPenalty { penalty: -1.0, .. }));
    let bad = Lattice {
        nx: 0,
        ny: 1,
        nz: 1,
        cell_m: [1.0; 3],
        min_horizontal_layer: 0,
    };
    let e = astar(&bad, 0, 0, 1.0, open).unwrap_err();
    assert!(matches!(
        e,
        SearchError::Lattice(LatticeError::EmptyDimension { .. })
    ));
    let bad = Lattice {
        cell_m: [1.0, f64::NAN, 1.0],
        ..lattice
    };
    assert!(matches!(
        astar(&bad, 0, 1, 1.0, open),
        Err(SearchError::Lattice(LatticeError::BadCellSize {
            axis: 1,
            ..
        }))
    ));
    let huge = Lattice {
        nx: usize::MAX,
        ny: 2,
        ..lattice
    };
    assert!(matches!(
        huge.validate(),
        Err(LatticeError::TooManyNodes { .. })
    ));
    // No horizontal move anywhere: another column is unreachable.
    let flat = Lattice::new(2, 1, 2, [1.0; 3], 2).unwrap();
    let e = astar(&flat, 0, 1, 1.0, open).unwrap_err();
    assert_eq!(e, SearchError::Unreachable { start: 0, goal: 1 });
}

#[test]
fn negative_zero_weight_and_penalty_are_fine() {
    let lattice = Lattice::new(4, 1, 1, [1.0; 3], 0).unwrap();
    let p = astar(&lattice, 0, 3, -0.0, |_| NodeClass::Open { penalty: -0.0 }).unwrap();
    assert_eq!(p.cost.to_bits(), 0.0f64.to_bits());
    assert_eq!(p.nodes, vec![0, 1, 2, 3]);
}

/// Across a dead zone (every node blocked) the lattice paths that make the same moves in
/// another order cost the same, and the fallback run follows one of them down. Ordered by how
/// their sums happened to round, it searched that plateau at random: 934 expansions here for a
/// path of 66 nodes, against 66 now.
#[test]
fn the_fallback_run_crosses_a_dead_zone_along_one_path() -> Result<(), Box<dyn std::error::Error>> {
    let lattice = Lattice::new(60, 60, 12, [50.0, 50.0, 10.0], 3)?;
    let start = lattice.index(0, 0, 0).ok_or("start")?;
    let goal = lattice.index(59, 31, 0).ok_or("goal")?;
    let hood = Neighbourhood::new(&lattice)?;
    let mut to_go = OutagesToGo::default();
    to_go.run(&hood, goal, |_| true, usize::MAX, usize::MAX);
    let spec = SearchSpec::new(start, goal, 1.7)
        .skip_feasible_run()
        .with_outage_bound(|v| to_go.at(v));
    let mut expanded = 0;
    let path = Searcher::new(&lattice).search_spec(
        &lattice,
        spec,
        |_| NodeClass::Blocked,
        |_| expanded += 1,
    )?;
    // Up to the first horizontal layer, across 59 columns, down again: every node entered.
    assert_eq!(path.outage_nodes, 3 + 59 + 3);
    assert!(
        expanded <= 2 * path.nodes.len(),
        "{expanded} nodes expanded for a path of {}",
        path.nodes.len()
    );
    // The least cost among them: three vertical moves up, 31 diagonal and 28 straight ones
    // at that layer, three down (to rounding).
    let least_m = 60.0 + 31.0 * 50.0 * 2f64.sqrt() + 28.0 * 50.0;
    assert!(
        (path.length_m - least_m).abs() < 1e-9 * least_m,
        "{} m",
        path.length_m
    );
    assert!(
        (path.cost - 1.7 * least_m).abs() < 1e-9 * path.cost,
        "cost {}",
        path.cost
    );
    Ok(())
}

proptest::proptest! {
    /// The fallback open list pops in the order of one heap of `(outages, f, tie, node)`,
    /// whatever the outage counts pushed (rising, falling back, far apart, equal keys).
    #[test]
    fn fallback_open_list_pops_in_key_order(
        ops in proptest::collection::vec(
            (proptest::bool::weighted(0.6), 0u32..4, 0u32..3, 0u32..50, 0.0f64..8.0, 0u64..3),
            1..300,
        ),
    ) {
        let mut list = OpenList::default();
        let mut reference = BinaryHeap::new();
        list.clear();
        for (push, bump, f, node, g, ulps) in ops {
            if push {
                // Counts near a running level, sometimes far above it.
                let outages = bump + if node % 7 == 0 { 1_000 } else { 0 };
                // Keys a few units in the last place apart as well (what rounding leaves).
                let f = f64::from_bits((f64::from(f) * 0.5 + 1.0).to_bits() + ulps * 40_000);
                list.push::<true>(outages, f, g, node);
                let tie = !((g.to_bits() >> 31) as u32);
                reference.push(Reverse((outages, fallback_f_bits(f), tie, node)));
            } else {
                let want = reference.pop().map(|Reverse((_, _, _, n))| n);
                proptest::prop_assert_eq!(list.pop::<true>(), want);
            }
        }
        while let Some(Reverse((_, _, _, n))) = reference.pop() {
            proptest::prop_assert_eq!(list.pop::<true>(), Some(n));
        }
        proptest::prop_assert_eq!(list.pop::<true>(), None);
    }
}
