//! `hdnf-astar` against `pathfinding::directed::astar::astar` on the same graph.
//!
//! Setup: a 100×100×21 lattice (cells 50×50×10 m, horizontal moves from layer 3 up), node
//! classes precomputed into a `Vec` from a synthetic smooth SINR field (dB) with four deep
//! blobs (blocked cores) and one blocked hemispherical shell, `Γ_ctrl = 8 dB`, penalty
//! `λ_out·Ψ(S)` with `λ_out = 20` and the paper's eq. 33, `move_weight = 1` per metre. Six
//! feasible ground-to-ground start/goal pairs across the map are timed as one iteration.
//!
//! Both searches use the same successors (`Neighbourhood::for_each`, blocked nodes skipped),
//! the same step costs `w·len + penalty` and the same heuristic `w·LatticeDistances(v, goal)`
//! (the empty-lattice shortest path length, hdnf-astar's own heuristic);
//! `pathfinding` gets an `f64` newtype with a total order, so both sum identical `f64` terms in
//! the same order, and the optimal costs are asserted bit-identical before timing.

use std::hint::black_box;
use std::ops::Add;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use hdnf_astar::{Lattice, LatticeDistances, Neighbourhood, NodeClass, Path, Searcher, astar};
use pathfinding::num_traits::Zero;

const GAMMA_CTRL_DB: f64 = 8.0;
const EPS_PSI_DB: f64 = 0.1;
const LAMBDA_OUT: f64 = 20.0;
const MOVE_WEIGHT_PER_M: f64 = 1.0;

/// Feasible pairs `(ix, iy)` on the ground layer.
const PAIRS: [((usize, usize), (usize, usize)); 6] = [
    ((2, 2), (97, 97)),
    ((97, 2), (2, 97)),
    ((50, 1), (50, 98)),
    ((1, 50), (98, 50)),
    ((10, 85), (85, 12)),
    ((30, 20), (70, 60)),
];

/// An infeasible pair: the goal lies inside the blocked shell.
const ENCLOSED: ((usize, usize), (usize, usize)) = ((2, 2), (86, 86));

/// Blobs `(x_m, y_m, z_m, radius_m, depth_db)`.
const BLOBS: [(f64, f64, f64, f64, f64); 4] = [
    (2500.0, 2500.0, 100.0, 450.0, 25.0),
    (1200.0, 3800.0, 80.0, 350.0, 25.0),
    (3800.0, 1300.0, 120.0, 400.0, 25.0),
    (3500.0, 3900.0, 60.0, 300.0, 25.0),
];

/// Synthetic smooth SINR field, dB.
fn sinr_db(x: f64, y: f64, z: f64) -> f64 {
    let mut s = 18.0
        + 6.0 * (x / 900.0).sin() * (y / 1300.0).cos()
        + 4.0 * ((x + y) / 1700.0).sin()
        + z / 40.0;
    for (bx, by, bz, r, depth) in BLOBS {
        let d2 = (x - bx).powi(2) + (y - by).powi(2) + (z - bz).powi(2);
        s -= depth * (-d2 / (r * r)).exp();
    }
    // A blocked hemispherical shell (150–300 m) around (4300, 4300, 0).
    let d = ((x - 4300.0).powi(2) + (y - 4300.0).powi(2) + z * z).sqrt();
    if (150.0..=300.0).contains(&d) {
        s -= 40.0;
    }
    s
}

fn setup() -> (Lattice, Vec<NodeClass>) {
    let lattice = Lattice::new(100, 100, 21, [50.0, 50.0, 10.0], 3).expect("lattice");
    let mut s = Vec::with_capacity(lattice.len());
    for v in 0..lattice.len() {
        let (ix, iy, iz) = lattice.coords(v).expect("in range");
        let c = lattice.cell_m;
        s.push(sinr_db(
            ix as f64 * c[0],
            iy as f64 * c[1],
            iz as f64 * c[2],
        ));
    }
    let s_max = s.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let classes = s
        .iter()
        .map(|&s| {
            if s < GAMMA_CTRL_DB {
                NodeClass::Blocked
            } else if s_max <= GAMMA_CTRL_DB + EPS_PSI_DB {
                NodeClass::Open { penalty: 0.0 }
            } else {
                let psi = ((s_max - s) / (s_max - GAMMA_CTRL_DB)).max(0.0);
                NodeClass::Open {
                    penalty: LAMBDA_OUT * psi,
                }
            }
        })
        .collect();
    (lattice, classes)
}

/// `f64` cost with a total order, for `pathfinding` (all costs are finite and non-negative).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Cost(f64);
impl Eq for Cost {}
impl PartialOrd for Cost {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Cost {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}
impl Add for Cost {
    type Output = Cost;
    fn add(self, rhs: Cost) -> Cost {
        Cost(self.0 + rhs.0)
    }
}
impl Zero for Cost {
    fn zero() -> Self {
        Cost(0.0)
    }
    fn is_zero(&self) -> bool {
        self.0 == 0.0
    }
}

fn pathfinding_astar(
    lattice: &Lattice,
    hood: &Neighbourhood,
    distances: &LatticeDistances,
    classes: &[NodeClass],
    start: usize,
    goal: usize,
) -> Option<(Vec<usize>, Cost)> {
    let w = MOVE_WEIGHT_PER_M;
    pathfinding::directed::astar::astar(
        &start,
        |&u| {
            // A fixed-size buffer: no allocation per expansion.
            let mut buf = [(0usize, Cost(0.0)); 26];
            let mut n = 0;
            hood.for_each(u, |v, len_m| {
                if let NodeClass::Open { penalty } = classes[v] {
                    buf[n] = (v, Cost(w * len_m + penalty));
                    n += 1;
                }
            });
            buf.into_iter().take(n)
        },
        |&v| Cost(w * distances.between(lattice, v, goal).expect("in range")),
        |&v| v == goal,
    )
}

fn ground(lattice: &Lattice, (ix, iy): (usize, usize)) -> usize {
    lattice.index(ix, iy, 0).expect("in range")
}

fn bench(c: &mut Criterion) {
    let (lattice, classes) = setup();
    let hood = Neighbourhood::new(&lattice).expect("lattice");
    let distances = LatticeDistances::new(&lattice);
    let pairs: Vec<(usize, usize)> = PAIRS
        .iter()
        .map(|&(s, g)| (ground(&lattice, s), ground(&lattice, g)))
        .collect();
    let blocked = classes.iter().filter(|c| **c == NodeClass::Blocked).count();
    eprintln!("lattice {} nodes, {} blocked", lattice.len(), blocked);

    // Same optimal cost, bit for bit, before timing.
    let mut searcher = Searcher::new(&lattice);
    for &(s, g) in &pairs {
        let mut asked = 0usize;
        let ours = searcher
            .search(&lattice, s, g, MOVE_WEIGHT_PER_M, |v| {
                asked += 1;
                classes[v]
            })
            .expect("path");
        assert!(ours.feasible, "pair {s}->{g} must be feasible");
        let (pf_nodes, pf_cost) =
            pathfinding_astar(&lattice, &hood, &distances, &classes, s, g).expect("pf");
        assert_eq!(ours.cost.to_bits(), pf_cost.0.to_bits(), "cost {s}->{g}");
        eprintln!(
            "pair {s}->{g}: cost {:.3}, {} nodes, {:.0} m, {} classes asked, same nodes as \
             pathfinding: {}",
            ours.cost,
            ours.nodes.len(),
            ours.length_m,
            asked,
            ours.nodes == pf_nodes
        );
    }
    let (es, eg) = (ground(&lattice, ENCLOSED.0), ground(&lattice, ENCLOSED.1));
    let mut asked = 0usize;
    let fallback = searcher
        .search(&lattice, es, eg, MOVE_WEIGHT_PER_M, |v| {
            asked += 1;
            classes[v]
        })
        .expect("fallback path");
    assert!(!fallback.feasible && fallback.outage_nodes > 0);
    eprintln!(
        "enclosed pair {es}->{eg}: infeasible, {} outage nodes, cost {:.3}, {} classes asked",
        fallback.outage_nodes, fallback.cost, asked
    );

    let mut group = c.benchmark_group("astar_100x100x21");
    group.bench_function("hdnf_searcher_reused", |b| {
        b.iter(|| {
            let mut total = 0.0;
            for &(s, g) in &pairs {
                let p: Path = searcher
                    .search(&lattice, s, g, MOVE_WEIGHT_PER_M, |v| classes[v])
                    .expect("path");
                total += p.cost;
            }
            black_box(total)
        })
    });
    group.bench_function("hdnf_astar_fresh", |b| {
        b.iter(|| {
            let mut total = 0.0;
            for &(s, g) in &pairs {
                let p = astar(&lattice, s, g, MOVE_WEIGHT_PER_M, |v| classes[v]).expect("path");
                total += p.cost;
            }
            black_box(total)
        })
    });
    group.bench_function("pathfinding_astar", |b| {
        b.iter(|| {
            let mut total = 0.0;
            for &(s, g) in &pairs {
                let (_, cost) =
                    pathfinding_astar(&lattice, &hood, &distances, &classes, s, g).expect("pf");
                total += cost.0;
            }
            black_box(total)
        })
    });
    group.bench_function("hdnf_fallback_enclosed_goal", |b| {
        b.iter(|| {
            let p = searcher.search(&lattice, es, eg, MOVE_WEIGHT_PER_M, |v| classes[v]);
            black_box(p.map(|p| p.outage_nodes))
        })
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
