//! Communication-aware 3D routes (SPEC §10): the scenario's lattice, the penalty Ψ of eq. 33,
//! and SINR computed only at the nodes the search considers, memoised across every leg and UAV
//! of one deployment.
//!
//! A [`RoutePlanner`] does four jobs, one module each:
//! - [`field`]: the memoised SINR of the nodes (`SinrMemo`) and the classes the A* reads;
//! - [`bounds`]: what geometry proves about a leg before its search (`Bounds`): which columns
//!   any source can reach, the legs provably without a C2-feasible path, and the lower bounds
//!   on the outages and the penalties still to come;
//! - [`leg`]: how a leg is searched (`Strategy`): which direction, which bounds, the check
//!   between nodes and its margins;
//! - [`tracking`]: what the re-planner needs to know which legs a move can change
//!   (`Tracking`): the nodes asked for and expanded, the bounds read, and the change of the
//!   sources themselves.

use hdnf_astar::{
    ColumnCostToGo, FallbackHint, Lattice, Neighbourhood, NodeClass, OutagesToGo, SearchSpec,
    Searcher,
};

use crate::backhaul;
use crate::channel::{Channel, lin_to_db};
use crate::scenario::Scenario;

/// ε_Ψ of eq. 33, dB.
pub const EPS_PSI_DB: f64 = 0.1;

/// Above this many moved sources, [`RoutePlanner::set_sources`] drops the memo around them
/// instead of recomputing it.
const MANY_MOVED_SOURCES: usize = 4;

/// Nodes the backwards BFS of a provably blocked leg settles at most ([`OutagesToGo`]): of the
/// budgets tried (0 to 20 000), the cheapest for the browser test's cut and re-join.
const OUTAGE_BFS_NODES: usize = 3_000;

/// ... or when it has settled this many at count 0: the goal lies in a large open region.
const OUTAGE_BFS_LEVEL0_NODES: usize = 2_000;

/// Spacing of the check of a leg's edges, m.
pub const EDGE_CHECK_STEP_M: f64 = 5.0;

/// Margins above Γ_ctrl tried, in order, when a feasible leg dips below Γ_ctrl between nodes, dB.
pub const EDGE_MARGINS_DB: [f64; 2] = [1.0, 3.0];

/// The A* lattice of a scenario: K×K cells over the area, layers `z = 0, Δh, …` up to `h_max`,
/// horizontal flight only at `z ≥ min_flight_alt_m`. Node `(ix, iy, iz)` sits at the cell centre
/// `((ix + ½)·W/K, (iy + ½)·H/K, iz·Δh)`.
pub fn lattice(s: &Scenario) -> Lattice {
    let k = s.sampling.grid_k.max(1);
    let dh = s.sampling.dh_m;
    let nz = (s.h_max_m() / dh + 1e-9).floor() as usize + 1;
    let min_layer = ((s.fleet.min_flight_alt_m / dh) - 1e-9).ceil().max(0.0) as usize;
    Lattice {
        nx: k,
        ny: k,
        nz,
        cell_m: [s.area_m[0] / k as f64, s.area_m[1] / k as f64, dh],
        min_horizontal_layer: min_layer.min(nz.saturating_sub(1)),
    }
}

/// Width of the distance bins of the column SINR bound ([`RoutePlanner`]'s `up_tables`), m.
const UP_BIN_M: f64 = 2.0;

/// Column distance maps kept at most (one per goal column, 40 KB each at K = 100).
const COL_DIST_KEPT: usize = 64;

/// Tables of `up_tables` kept at most (one per station altitude in use).
const UP_TABLES_MAX: usize = 64;

/// Legs whose ends lie at least this many columns apart (Chebyshev) get the penalty bound
/// [`ColumnCostToGo`] in their feasible search; on shorter ones the search is small already.
const COST_BOUND_MIN_COLUMNS: usize = 12;
/// A fallback leg from a covered region into a dead zone is first searched forwards with this
/// many expansions; only if that does not reach the goal does a backwards search look for a
/// floor on the optimum's outages (`RoutePlanner::search_from_region`), with at most
/// [`FLOOR_PROBE_EXPANSIONS`].
const FLOOR_TRY_EXPANSIONS: usize = 3_000;
/// See [`FLOOR_TRY_EXPANSIONS`].
const FLOOR_PROBE_EXPANSIONS: usize = 5_000;
/// A fallback leg from a dead zone into a covered region is searched backwards only when the
/// dead zone around its start spans at least this share of the way: the columns from the start
/// to the nearest one within a source's reach (`band`), against the columns between the ends
/// (`RoutePlanner::search_nodes`). Measured on the drags of `replan_profile` (docs/PERFORMANCE.md).
const REVERSE_MIN_DEAD_SHARE: f64 = 0.4;

/// The penalty Ψ of eq. 33 (dB inputs): `None` for an outage node (`S < Γ_ctrl`).
///
/// ```
/// use hdnf_core::route::psi;
/// assert_eq!(psi(10.0, 30.0, 14.0), None);
/// assert_eq!(psi(30.0, 30.0, 14.0), Some(0.0));
/// assert_eq!(psi(14.0, 30.0, 14.0), Some(1.0));
/// assert_eq!(psi(20.0, 14.05, 14.0), Some(0.0)); // S_max within ε_Ψ of Γ_ctrl
/// ```
pub fn psi(s_db: f64, s_max_db: f64, gamma_db: f64) -> Option<f64> {
    if s_db < gamma_db {
        None
    } else if s_max_db <= gamma_db + EPS_PSI_DB {
        Some(0.0)
    } else {
        Some(((s_max_db - s_db) / (s_max_db - gamma_db)).max(0.0))
    }
}

/// One planned leg between two waypoints.
#[derive(Debug, Clone, PartialEq)]
pub struct Leg {
    /// Node positions from the start node to the goal node, m.
    pub points_m: Vec<[f64; 3]>,
    /// No node in outage.
    pub feasible: bool,
    /// Outage nodes entered.
    pub outage_nodes: usize,
    /// A* cost.
    pub cost: f64,
    /// 3D length, m.
    pub length_m: f64,
}

mod bounds;
mod closed;
mod field;
mod leg;
#[cfg(test)]
mod tests;
mod tracking;

pub use closed::{clear_path, closed_nodes, reachable_tasks};
pub use leg::Attempt;
pub use tracking::{BoundCall, SourceChange, TrackedLeg};

/// Plans legs on one deployment, memoising `S` per node.
#[derive(Clone)]
pub struct RoutePlanner {
    lattice: Lattice,
    /// The nodes no-fly zones close ([`closed_nodes`]), shared by the planners of a scenario.
    closed: Option<std::sync::Arc<NodeSet>>,
    searcher: Searcher,
    sinr: SinrMemo,
    bounds: Bounds,
    strategy: Strategy,
    tracking: Tracking,
}

/// The SINR field of the C2 sources, computed at the nodes the searches ask for.
#[derive(Clone)]
struct SinrMemo {
    channel: Channel,
    sources: Vec<[f64; 3]>,
    /// `S` per node, dB (`NaN` until asked for).
    memo_db: Vec<f32>,
    gamma_db: f64,
    /// `S_max` of eq. 33, dB.
    s_max_db: f64,
    lambda_out: f64,
    /// Node SINRs computed so far.
    evaluations: usize,
    /// Orthogonal mode only: per lattice column, the sources close enough to give any node of
    /// it `S ≥ Γ_ctrl` (the others cannot change a node's class or penalty).
    near: Option<std::sync::Arc<Vec<Vec<u16>>>>,
    /// [`crate::channel::cover_radius_m`] of the scenario, m.
    cover_r_m: f64,
}

/// What geometry proves before a search, per column, and the bounds built on it.
#[derive(Clone)]
struct Bounds {
    /// Per lattice column: the fewest horizontal moves to a column within the cover radius of a
    /// source (beyond it every node is blocked), for the fallback search's outage bound.
    band: Vec<u16>,
    /// Per lattice column, whether a node at a horizontal layer (`z ≥ min_horizontal_layer`)
    /// has `S ≥ Γ_ctrl`: [`COLUMN_UNKNOWN`], [`COLUMN_OPEN`] or [`COLUMN_BLOCKED`], computed
    /// when a leg first needs it and forgotten around the sources that move.
    flight: Vec<u8>,
    /// The 8-connected components of the open columns of `flight` (`u32::MAX` for a blocked
    /// one); empty when out of date.
    flight_comp: Vec<u32>,
    /// The lattice's moves, for [`OutagesToGo`].
    hood: Option<std::sync::Arc<Neighbourhood>>,
    /// The last [`OutagesToGo`] and its `(goal, margin)`; forgotten when the sources change.
    to_go: OutagesToGo,
    to_go_key: Option<(usize, u64)>,
    /// The column distances of [`RoutePlanner::column_outage_bound`] by goal column (at most
    /// [`COL_DIST_KEPT`]); forgotten when `flight` changes.
    col_dist: Vec<(usize, std::sync::Arc<Vec<u32>>)>,
    /// Per lattice column, an upper bound on `S` (dB) at its horizontal layers, from the
    /// sources within the cover radius (`NaN` until needed; forgotten around the sources that
    /// move), for the penalty bound of the feasible search. Empty when the channel model does
    /// not let received power fall with distance at every height difference (then no bound).
    col_up: Vec<f64>,
    /// Per source altitude (its bits): the largest received power over the horizontal layers,
    /// W, at horizontal distances `k·UP_BIN_M` (received power falls with the distance at
    /// every height difference, so a bin's first value bounds the bin).
    up_tables: Vec<(u64, std::sync::Arc<Vec<f64>>)>,
    cost_to_go: ColumnCostToGo,
}

/// Which of the optional speed-ups the searches use (the paths are the same either way).
#[derive(Clone)]
struct Strategy {
    /// Long legs get the penalty bound (see [`RoutePlanner::set_cost_bound`]).
    cost_bound_on: bool,
    /// Fallback legs from a covered region may get an outage floor (see
    /// [`RoutePlanner::set_outage_floor`]).
    floor_on: bool,
}

/// What the searches asked for, for the re-planner.
#[derive(Clone)]
struct Tracking {
    /// When set, one bit per lattice node: the nodes whose class the searches asked for, and
    /// the nodes they expanded.
    touched: Option<NodeSet>,
    expanded: Option<NodeSet>,
    /// Nodes the searches expanded so far.
    expansions: usize,
    /// When set (with `touched`), one bit per column: the columns where a higher `S` could
    /// lower a penalty bound that the searches used ([`ColumnCostToGo::shadow`]).
    shadow: Option<Vec<u64>>,
    /// When set, the searches run, for [`RoutePlanner::bound_digest`].
    bound_calls: Option<Vec<BoundCall>>,
}

const COLUMN_UNKNOWN: u8 = 0;
const COLUMN_OPEN: u8 = 1;
const COLUMN_BLOCKED: u8 = 2;

/// A set of lattice nodes, one bit each.
pub type NodeSet = Vec<u64>;

/// True when the two node sets share a node.
pub fn sets_intersect(a: &[u64], b: &[u64]) -> bool {
    a.iter().zip(b).any(|(x, y)| x & y != 0)
}

/// The nodes of a node set, in increasing order.
fn set_nodes(set: &[u64]) -> impl Iterator<Item = usize> + '_ {
    set.iter().enumerate().flat_map(|(i, &word)| {
        std::iter::successors((word != 0).then_some(word), |&bits| {
            let rest = bits & (bits - 1);
            (rest != 0).then_some(rest)
        })
        .map(move |bits| i * 64 + bits.trailing_zeros() as usize)
    })
}

impl RoutePlanner {
    /// A planner for the deployment `bs`. Its C2 sources are the depot and the stations (with
    /// `radio.c2_end_to_end`, only those the backhaul joins to the depot).
    pub fn new(s: &Scenario, bs: &[[f64; 3]]) -> RoutePlanner {
        let channel = Channel::new(s);
        let sources = backhaul::c2_sources(s, &channel, bs);
        Self::with_sources(s, channel, sources)
    }

    /// A planner over explicit C2 sources.
    pub fn with_sources(s: &Scenario, channel: Channel, sources: Vec<[f64; 3]>) -> RoutePlanner {
        let lattice = lattice(s);
        let columns = lattice.nx * lattice.ny;
        let col_up = if channel.power_falls_with_distance() {
            vec![f64::NAN; columns]
        } else {
            Vec::new()
        };
        // Interference only lowers the SINR, so the radius bounds both modes.
        let cover_r_m = crate::channel::cover_radius_m(s, &channel);
        let orthogonal = channel.interference == crate::scenario::Interference::Orthogonal;
        let mut p = RoutePlanner {
            closed: closed_nodes(s).map(std::sync::Arc::new),
            searcher: Searcher::new(&lattice),
            sinr: SinrMemo {
                memo_db: vec![f32::NAN; lattice.len()],
                channel,
                sources,
                gamma_db: s.radio.ctrl_sinr_db,
                s_max_db: f64::NEG_INFINITY,
                lambda_out: s.weights.lambda_out,
                evaluations: 0,
                near: None,
                cover_r_m,
            },
            bounds: Bounds {
                band: Vec::new(),
                flight: vec![COLUMN_UNKNOWN; columns],
                flight_comp: Vec::new(),
                hood: Neighbourhood::new(&lattice).ok().map(std::sync::Arc::new),
                to_go: OutagesToGo::default(),
                to_go_key: None,
                col_dist: Vec::new(),
                col_up,
                up_tables: Vec::new(),
                cost_to_go: ColumnCostToGo::default(),
            },
            strategy: Strategy {
                cost_bound_on: true,
                floor_on: true,
            },
            tracking: Tracking {
                touched: None,
                expanded: None,
                expansions: 0,
                shadow: None,
                bound_calls: None,
            },
            lattice,
        };
        // `S_max` from every source, as the memo's first values; the band from the near lists.
        p.sinr.s_max_db = p.compute_s_max_db();
        if orthogonal {
            p.sinr.near = Some(std::sync::Arc::new(p.near_lists()));
        }
        p.bounds.band = p.compute_band();
        p
    }

    /// The lattice.
    pub fn lattice(&self) -> &Lattice {
        &self.lattice
    }

    /// The C2 sources in use.
    pub fn sources(&self) -> &[[f64; 3]] {
        &self.sinr.sources
    }

    /// Turns the penalty bound of long legs' feasible searches ([`ColumnCostToGo`]) on or off;
    /// the paths are the same either way (benchmarks compare the two).
    pub fn set_cost_bound(&mut self, on: bool) {
        self.strategy.cost_bound_on = on;
    }

    /// Turns the outage floor of fallback legs from a covered region on or off (a backwards
    /// search for the optimum's outages, where the forward search runs long; see
    /// [`Self::search_nodes`]); the paths are the same either way (benchmarks compare the two).
    pub fn set_outage_floor(&mut self, on: bool) {
        self.strategy.floor_on = on;
    }

    /// How many nodes the searches expanded so far.
    pub fn expansions(&self) -> usize {
        self.tracking.expansions
    }

    /// How many node SINRs were computed so far.
    pub fn evaluations(&self) -> usize {
        self.sinr.evaluations
    }

    /// `S_max` of eq. 33, dB: the best SINR over the lattice. The SINR peaks next to a source,
    /// so it is taken over the 3×3×3 nodes around each source's nearest node.
    pub fn s_max_db(&self) -> f64 {
        self.sinr.s_max_db
    }

    /// Sets `S_max` (as a drag holds it), for tests that plan from scratch on held values.
    #[cfg(test)]
    pub(crate) fn set_s_max_db(&mut self, v: f64) {
        self.sinr.s_max_db = v;
    }

    /// Position of a node, m.
    pub fn node_pos(&self, n: usize) -> [f64; 3] {
        node_pos(&self.lattice, n)
    }

    /// The ground node of the cell holding `xy`.
    pub fn ground_node(&self, xy: [f64; 2]) -> usize {
        let (ix, iy, _) = self.nearest([xy[0], xy[1], 0.0]);
        ix + self.lattice.nx * iy
    }

    fn nearest(&self, q: [f64; 3]) -> (usize, usize, usize) {
        let l = &self.lattice;
        let ix = ((q[0] / l.cell_m[0]).floor().max(0.0) as usize).min(l.nx - 1);
        let iy = ((q[1] / l.cell_m[1]).floor().max(0.0) as usize).min(l.ny - 1);
        let iz = ((q[2] / l.cell_m[2]).round().max(0.0) as usize).min(l.nz - 1);
        (ix, iy, iz)
    }
}

/// Calls `f` for each of the up to 8 columns next to column `c`.
#[inline]
fn for_each_column_neighbour(l: &Lattice, c: usize, mut f: impl FnMut(usize)) {
    let (x, y) = (c % l.nx, c / l.nx);
    for v in y.saturating_sub(1)..=(y + 1).min(l.ny - 1) {
        for u in x.saturating_sub(1)..=(x + 1).min(l.nx - 1) {
            if (u, v) != (x, y) {
                f(u + l.nx * v);
            }
        }
    }
}

/// Position of a lattice node, m.
pub fn node_pos(l: &Lattice, n: usize) -> [f64; 3] {
    let ix = n % l.nx;
    let iy = (n / l.nx) % l.ny;
    let iz = n / (l.nx * l.ny);
    [
        (ix as f64 + 0.5) * l.cell_m[0],
        (iy as f64 + 0.5) * l.cell_m[1],
        iz as f64 * l.cell_m[2],
    ]
}
