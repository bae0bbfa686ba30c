//! Communication-aware 3D routes (SPEC §10): the scenario's lattice, the penalty Ψ of eq. 33,
//! and SINR computed only at the nodes the search considers, memoised across every leg and UAV
//! of one deployment.

use hdnf_astar::{
    ColumnCostToGo, FallbackHint, Lattice, Neighbourhood, NodeClass, OutagesToGo, Searcher,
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

/// Plans legs on one deployment, memoising `S` per node.
pub struct RoutePlanner {
    lattice: Lattice,
    channel: Channel,
    sources: Vec<[f64; 3]>,
    memo_db: Vec<f32>,
    gamma_db: f64,
    s_max_db: f64,
    lambda_out: f64,
    searcher: Searcher,
    evaluations: usize,
    /// Orthogonal mode only: per lattice column, the sources close enough to give any node of
    /// it `S ≥ Γ_ctrl` (the others cannot change a node's class or penalty).
    near: Option<Vec<Vec<u16>>>,
    /// [`crate::channel::cover_radius_m`] of the scenario, m.
    cover_r_m: f64,
    /// When set, one bit per lattice node: the nodes whose class the searches asked for, and
    /// the nodes they expanded.
    touched: Option<NodeSet>,
    expanded: Option<NodeSet>,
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
    /// The column distances of [`Self::column_outage_bound`] by goal column (at most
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
    /// Whether long legs get the penalty bound (on unless [`Self::set_cost_bound`] turns it off).
    cost_bound_on: bool,
    /// Whether fallback legs from a covered region may get an outage floor (see
    /// [`Self::set_outage_floor`]).
    floor_on: bool,
    /// Nodes the searches expanded so far.
    expansions: usize,
    /// When set (with `touched`), one bit per column: the columns where a higher `S` could
    /// lower a penalty bound that the searches used ([`ColumnCostToGo::shadow`]).
    shadow: Option<Vec<u64>>,
    /// When set, the searches run, for [`Self::bound_digest`].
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

/// What [`RoutePlanner::set_sources`] changed.
#[derive(Debug, Clone, PartialEq)]
pub struct SourceChange {
    /// The memoised nodes whose `S` changed.
    pub nodes: NodeSet,
    /// Those whose `S` rose (a lower penalty, or open where they were blocked).
    pub better: NodeSet,
    /// The sources removed, added or moved (old and new positions).
    pub moved: Vec<[f64; 3]>,
    /// Whether `S_max` changed (then every penalty changed).
    pub s_max_changed: bool,
    /// One bit per column: the columns whose bound on `S` may have risen (every column within
    /// the cover radius of a moved source whose bound rose, or was not known).
    pub columns_up: Vec<u64>,
}

/// One search of [`RoutePlanner::plan_leg_traced`]: its path and, when it was checked, what
/// the edge check said.
#[derive(Debug, Clone, PartialEq)]
pub struct Attempt {
    /// Node positions, m.
    pub points_m: Vec<[f64; 3]>,
    /// `Some(covered)` when [`RoutePlanner::edges_covered`] ran on it.
    pub edges_covered: Option<bool>,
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
        let mut p = RoutePlanner {
            searcher: Searcher::new(&lattice),
            memo_db: vec![f32::NAN; lattice.len()],
            lattice,
            channel,
            sources,
            gamma_db: s.radio.ctrl_sinr_db,
            s_max_db: f64::NEG_INFINITY,
            lambda_out: s.weights.lambda_out,
            evaluations: 0,
            near: None,
            cover_r_m: 0.0,
            touched: None,
            expanded: None,
            band: Vec::new(),
            flight: vec![COLUMN_UNKNOWN; lattice.nx * lattice.ny],
            flight_comp: Vec::new(),
            hood: Neighbourhood::new(&lattice).ok().map(std::sync::Arc::new),
            to_go: OutagesToGo::default(),
            to_go_key: None,
            col_dist: Vec::new(),
            col_up: Vec::new(),
            up_tables: Vec::new(),
            cost_to_go: ColumnCostToGo::default(),
            cost_bound_on: true,
            floor_on: true,
            expansions: 0,
            shadow: None,
            bound_calls: None,
        };
        if p.channel.power_falls_with_distance() {
            p.col_up = vec![f64::NAN; lattice.nx * lattice.ny];
        }
        p.s_max_db = p.compute_s_max_db();
        // Interference only lowers the SINR, so the radius bounds both modes.
        p.cover_r_m = crate::channel::cover_radius_m(s, &p.channel);
        p.band = p.compute_band();
        if p.channel.interference == crate::scenario::Interference::Orthogonal {
            let l = p.lattice;
            let near = (0..l.nx * l.ny).map(|c| p.near_list(c)).collect();
            p.near = Some(near);
        }
        p
    }

    /// [`RoutePlanner::band`] for the current sources: per column, the fewest horizontal moves
    /// (8-connected, so a Chebyshev distance on the column grid) to a column within the cover
    /// radius of a source. Every column on the way is beyond that radius, so each node a path
    /// enters before it gets there is blocked. `u16::MAX` where no column is within reach.
    fn compute_band(&self) -> Vec<u16> {
        let l = self.lattice;
        let r = self.cover_r_m;
        let mut dist = vec![u16::MAX; l.nx * l.ny];
        let mut queue = std::collections::VecDeque::new();
        for (c, d) in dist.iter_mut().enumerate() {
            let x = node_pos(&l, c);
            if self
                .sources
                .iter()
                .any(|q| (q[0] - x[0]).powi(2) + (q[1] - x[1]).powi(2) <= r * r)
            {
                *d = 0;
                queue.push_back(c);
            }
        }
        while let Some(c) = queue.pop_front() {
            let (x, y) = ((c % l.nx) as i64, (c / l.nx) as i64);
            for dy in -1..=1 {
                for dx in -1..=1 {
                    let (u, v) = (x + dx, y + dy);
                    if u < 0 || v < 0 || u >= l.nx as i64 || v >= l.ny as i64 {
                        continue;
                    }
                    let n = u as usize + l.nx * v as usize;
                    if dist[n] == u16::MAX {
                        dist[n] = dist[c].saturating_add(1);
                        queue.push_back(n);
                    }
                }
            }
        }
        dist
    }

    /// Whether `S ≥ Γ_ctrl` at node `n` (memoised).
    fn open(&mut self, n: usize) -> bool {
        let mut v = self.memo_db[n];
        if v.is_nan() {
            // As the search's `Field::class` fills it.
            v = self.near_sinr_db(n);
            self.memo_db[n] = v;
        }
        v as f64 >= self.gamma_db
    }

    /// How many of the nodes of column `c` at layers `lo..hi` are below `Γ_ctrl`.
    fn blocked_in(&mut self, c: usize, lo: usize, hi: usize) -> u32 {
        let columns = self.lattice.nx * self.lattice.ny;
        (lo..hi.min(self.lattice.nz))
            .filter(|&z| !self.open(c + columns * z))
            .count() as u32
    }

    /// Fills `flight` where unknown, and its components.
    fn ensure_flight(&mut self) {
        if !self.flight_comp.is_empty() {
            return;
        }
        let l = self.lattice;
        let columns = l.nx * l.ny;
        for c in 0..columns {
            if self.flight[c] != COLUMN_UNKNOWN {
                continue;
            }
            // Beyond the cover radius every node is blocked; else look from the top down.
            let open = self.band[c] == 0
                && (l.min_horizontal_layer..l.nz)
                    .rev()
                    .any(|z| self.open(c + columns * z));
            self.flight[c] = if open { COLUMN_OPEN } else { COLUMN_BLOCKED };
        }
        let mut comp = vec![u32::MAX; columns];
        let mut next = 0;
        let mut stack = Vec::new();
        for c0 in 0..columns {
            if self.flight[c0] != COLUMN_OPEN || comp[c0] != u32::MAX {
                continue;
            }
            comp[c0] = next;
            stack.push(c0);
            while let Some(c) = stack.pop() {
                let flight = &self.flight;
                for_each_column_neighbour(&l, c, |n| {
                    if flight[n] == COLUMN_OPEN && comp[n] == u32::MAX {
                        comp[n] = next;
                        stack.push(n);
                    }
                });
            }
            next += 1;
        }
        self.flight_comp = comp;
    }

    /// The blocked nodes that every path between the ground nodes `start` and `goal` (in
    /// different columns) enters at its ends: climbing in the start's column to the horizontal
    /// layer (layers `1..=m`), and coming down in the goal's column (layers `0..=m`), with `m`
    /// the lattice's `min_horizontal_layer`. A horizontal move needs both ends at layer `m` or
    /// above, so a path enters the goal's column at layer `m` or above and comes down through
    /// every layer below.
    fn end_outages(&mut self, start: usize, goal: usize) -> (u32, u32) {
        let columns = self.lattice.nx * self.lattice.ny;
        let m = self.lattice.min_horizontal_layer;
        (
            self.blocked_in(start % columns, start / columns + 1, m + 1),
            self.blocked_in(goal % columns, 0, m + 1),
        )
    }

    /// True when every path between the ground nodes `start` and `goal` provably enters a node
    /// below `Γ_ctrl`: it must climb or come down through one at its ends, or the goal's column
    /// has no open node at a horizontal layer, or no column next to the start's lies in the
    /// goal's component of such columns (a path moves between columns only at the horizontal
    /// layers, so between components it crosses a column where each of those nodes is
    /// blocked). Then the A*'s first run, which would search every open node reachable from
    /// the start before it gave up, is skipped
    /// ([`hdnf_astar::Searcher::search_runs`]).
    pub fn provably_blocked(&mut self, start: usize, goal: usize) -> bool {
        let columns = self.lattice.nx * self.lattice.ny;
        let (sc, gc) = (start % columns, goal % columns);
        if sc == gc {
            return false;
        }
        self.ensure_flight();
        let target = self.flight_comp[gc];
        if target == u32::MAX {
            return true;
        }
        let l = self.lattice;
        let mut joined = false;
        for_each_column_neighbour(&l, sc, |n| joined |= self.flight_comp[n] == target);
        if !joined {
            return true;
        }
        self.end_outages(start, goal) != (0, 0)
    }

    /// [`OutagesToGo`] from `goal`, with nodes below `Γ_ctrl + margin_db` blocked, into
    /// `self.to_go`; reused while the sources and the goal stay the same.
    fn outages_to_go(&mut self, goal: usize, margin_db: f64) {
        let key = (goal, margin_db.to_bits());
        if self.to_go_key == Some(key) {
            return;
        }
        let threshold = self.gamma_db + margin_db;
        let Some(hood) = self.hood.clone() else {
            return;
        };
        let mut field = std::mem::take(&mut self.to_go);
        field.run(
            &hood,
            goal,
            |v| {
                self.open(v);
                (self.memo_db[v] as f64) < threshold
            },
            OUTAGE_BFS_NODES,
            OUTAGE_BFS_LEVEL0_NODES,
        );
        self.to_go = field;
        self.to_go_key = Some(key);
    }

    /// A lower bound on the blocked nodes still to come from each node to `goal`, for a leg
    /// from `start` ([`Self::provably_blocked`] computed `flight`). Per column, the fewest
    /// columns without an open node at a horizontal layer that a path from it to the goal's
    /// column enters (a 0-1 BFS from the goal's column), plus the blocked nodes of the climb at
    /// the start and the descent at the goal. Consistent: a horizontal move changes the column
    /// term by at most the entered column's weight, and a weight of 1 means the node entered is
    /// blocked; a vertical move in the start's or the goal's column changes the end terms by
    /// exactly the node entered.
    fn column_outage_bound(&mut self, start: usize, goal: usize) -> ColumnBound {
        let l = self.lattice;
        let columns = l.nx * l.ny;
        let m = l.min_horizontal_layer;
        let (sc, gc) = (start % columns, goal % columns);
        let dist = match self.col_dist.iter().find(|(g, _)| *g == gc) {
            Some((_, d)) => d.clone(),
            None => {
                let d = std::sync::Arc::new(self.column_distances(gc));
                if self.col_dist.len() >= COL_DIST_KEPT {
                    self.col_dist.clear();
                }
                self.col_dist.push((gc, d.clone()));
                d
            }
        };
        // `climb[z]`: blocked nodes among layers z+1..=m of the start's column;
        // `descent[z]`: among layers 0..z of the goal's column (z ≤ m).
        let mut climb = vec![0u32; m + 1];
        for z in (0..m).rev() {
            climb[z] = climb[z + 1] + u32::from(!self.open(sc + columns * (z + 1)));
        }
        let mut descent = vec![0u32; m + 1];
        for z in 1..=m {
            descent[z] = descent[z - 1] + u32::from(!self.open(gc + columns * (z - 1)));
        }
        ColumnBound {
            start_column: sc,
            goal_column: gc,
            dist,
            climb,
            descent,
        }
    }

    /// The 0-1 BFS of [`Self::column_outage_bound`] from the goal's column `gc`.
    fn column_distances(&self, gc: usize) -> Vec<u32> {
        let (nx, ny) = (self.lattice.nx, self.lattice.ny);
        let mut dist = vec![u32::MAX; nx * ny];
        let mut done = vec![false; nx * ny];
        let mut deque = std::collections::VecDeque::with_capacity(2 * nx * ny);
        dist[gc] = 0;
        deque.push_back(gc as u32);
        while let Some(c) = deque.pop_front() {
            let c = c as usize;
            // A 0-1 BFS pops a column first at its final distance; later pops are stale.
            if std::mem::replace(&mut done[c], true) {
                continue;
            }
            // Entering `c` from a neighbour costs its weight.
            let w = u32::from(self.flight[c] != COLUMN_OPEN);
            let d = dist[c] + w;
            let (x, y) = (c % nx, c / nx);
            for v in y.saturating_sub(1)..=(y + 1).min(ny - 1) {
                let row = v * nx;
                for n in row + x.saturating_sub(1)..=row + (x + 1).min(nx - 1) {
                    if d < dist[n] {
                        dist[n] = d;
                        if w == 0 {
                            deque.push_front(n as u32);
                        } else {
                            deque.push_back(n as u32);
                        }
                    }
                }
            }
        }
        dist
    }

    /// The sources within the cover radius of column `c`, in source order.
    fn near_list(&self, c: usize) -> Vec<u16> {
        let (x, r) = (node_pos(&self.lattice, c), self.cover_r_m);
        self.sources
            .iter()
            .enumerate()
            .filter(|(_, q)| (q[0] - x[0]).powi(2) + (q[1] - x[1]).powi(2) <= r * r)
            .map(|(i, _)| i as u16)
            .collect()
    }

    /// Starts (or restarts) recording which lattice nodes the searches ask for and expand.
    pub fn track_nodes(&mut self) {
        self.shadow = Some(vec![0; (self.lattice.nx * self.lattice.ny).div_ceil(64)]);
        self.touched = Some(vec![0; self.lattice.len().div_ceil(64)]);
        self.expanded = Some(vec![0; self.lattice.len().div_ceil(64)]);
    }

    /// The nodes asked for, and the nodes expanded, since [`Self::track_nodes`] or the last
    /// call; recording goes on from empty.
    pub fn take_touched(&mut self) -> (NodeSet, NodeSet) {
        let words = self.lattice.len().div_ceil(64);
        let take = |s: &mut Option<NodeSet>| match s {
            Some(t) => std::mem::replace(t, vec![0; words]),
            None => vec![0; words],
        };
        (take(&mut self.touched), take(&mut self.expanded))
    }

    /// The columns where a higher `S` could lower a penalty bound that the searches used, since
    /// [`Self::track_nodes`] or the last call (one bit per column); recording goes on from empty.
    pub fn take_shadow(&mut self) -> Vec<u64> {
        let words = (self.lattice.nx * self.lattice.ny).div_ceil(64);
        match &mut self.shadow {
            Some(t) => std::mem::replace(t, vec![0; words]),
            None => vec![0; words],
        }
    }

    /// Replaces the C2 sources (orthogonal interference only: `None` otherwise, and nothing
    /// changes). Every memoised node within the cover radius of a source that was removed,
    /// added or moved gets its `S` computed again; the ones whose value changed are returned.
    /// `S_max` is computed again unless `hold_s_max`.
    ///
    /// A search that expanded none of the changed nodes, and asked for none that got better,
    /// returns the same path on the new sources if `S_max` is unchanged
    /// ([`hdnf_astar::Searcher::search_runs`]). An edge check can change only at points within the cover
    /// radius of a moved source: beyond it a source cannot lift any point to `Γ_ctrl`
    /// ([`Self::edges_affected`]).
    pub fn set_sources(
        &mut self,
        sources: Vec<[f64; 3]>,
        hold_s_max: bool,
    ) -> Option<SourceChange> {
        self.near.as_ref()?;
        let l = self.lattice;
        let moved: Vec<[f64; 3]> = self
            .sources
            .iter()
            .filter(|q| !sources.contains(q))
            .chain(sources.iter().filter(|q| !self.sources.contains(q)))
            .copied()
            .collect();
        self.sources = sources;
        let r = self.cover_r_m;
        let columns = l.nx * l.ny;
        let mut changed = vec![0u64; l.len().div_ceil(64)];
        let mut better = vec![0u64; l.len().div_ceil(64)];
        let mut near = Vec::with_capacity(columns);
        // Source indices shift when sources come and go, so every list is rebuilt.
        for c in 0..columns {
            near.push(self.near_list(c));
        }
        self.near = Some(near);
        self.band = self.compute_band();
        self.flight_comp.clear();
        self.to_go_key = None;
        self.col_dist.clear();
        let mut columns_up = vec![0u64; columns.div_ceil(64)];
        for c in 0..columns {
            let x = node_pos(&l, c);
            if !moved
                .iter()
                .any(|q| (q[0] - x[0]).powi(2) + (q[1] - x[1]).powi(2) <= r * r)
            {
                continue;
            }
            self.flight[c] = COLUMN_UNKNOWN;
            if let Some(&old) = self.col_up.get(c) {
                self.col_up[c] = f64::NAN;
                if old.is_nan() || self.col_up_db(c) > old {
                    columns_up[c / 64] |= 1 << (c % 64);
                }
            }
            for iz in 0..l.nz {
                let n = c + columns * iz;
                let old = self.memo_db[n];
                if old.is_nan() {
                    continue;
                }
                if moved.len() > MANY_MOVED_SOURCES {
                    // A large change (the backhaul cut or joined again): recomputing every node
                    // to find which ones changed costs more than the searches that follow. Drop
                    // the memo entry and count the node as changed and better, which can only
                    // re-plan more legs, never fewer.
                    self.memo_db[n] = f32::NAN;
                    changed[n / 64] |= 1 << (n % 64);
                    better[n / 64] |= 1 << (n % 64);
                    continue;
                }
                let new = self.near_sinr_db(n);
                if new.to_bits() != old.to_bits() {
                    self.memo_db[n] = new;
                    changed[n / 64] |= 1 << (n % 64);
                    if new > old {
                        better[n / 64] |= 1 << (n % 64);
                    }
                }
            }
        }
        let s_max_changed = !hold_s_max && self.refresh_s_max();
        Some(SourceChange {
            nodes: changed,
            better,
            moved,
            s_max_changed,
            columns_up,
        })
    }

    /// [`Self::col_up`] at column `c`, computed when unknown (`INFINITY` with no bound).
    fn col_up_db(&mut self, c: usize) -> f64 {
        let Some(&v) = self.col_up.get(c) else {
            return f64::INFINITY;
        };
        if !v.is_nan() {
            return v;
        }
        let x = node_pos(&self.lattice, c);
        // The sources that `S` at the column's nodes counts: its near list (orthogonal mode), or
        // those within the cover radius, chosen by the same test (co-channel).
        let r2 = self.cover_r_m * self.cover_r_m;
        let chosen: Vec<usize> = match self.near.as_deref() {
            Some(near) => near[c].iter().map(|&i| i as usize).collect(),
            None => (0..self.sources.len())
                .filter(|&i| {
                    (self.sources[i][0] - x[0]).powi(2) + (self.sources[i][1] - x[1]).powi(2) <= r2
                })
                .collect(),
        };
        let mut best = 0.0f64;
        for i in chosen {
            let q = self.sources[i];
            let d = ((q[0] - x[0]).powi(2) + (q[1] - x[1]).powi(2)).sqrt();
            let k = (d / UP_BIN_M).floor() as usize;
            if let Some(&p) = self.up_table(q[2]).get(k) {
                best = best.max(p);
            }
        }
        // Interference only lowers the SINR, so this bounds both modes. The 1e-3 dB covers
        // the memo's rounding of `S` to `f32`.
        let db = lin_to_db(best / self.channel.noise_w);
        let db = if db.is_finite() { db + 1e-3 } else { -1e30 };
        self.col_up[c] = db;
        db
    }

    /// The table of `up_tables` for a source at `alt_m`, built when first needed.
    fn up_table(&mut self, alt_m: f64) -> std::sync::Arc<Vec<f64>> {
        if let Some((_, t)) = self.up_tables.iter().find(|(a, _)| *a == alt_m.to_bits()) {
            return t.clone();
        }
        let l = self.lattice;
        let bins = (self.cover_r_m / UP_BIN_M).ceil() as usize + 2;
        let t: Vec<f64> = (0..bins)
            .map(|k| {
                let d = k as f64 * UP_BIN_M;
                (l.min_horizontal_layer..l.nz)
                    .map(|z| {
                        self.channel
                            .rx_power_w([0.0, 0.0, alt_m], [d, 0.0, z as f64 * l.cell_m[2]])
                    })
                    .fold(0.0, f64::max)
            })
            .collect();
        let t = std::sync::Arc::new(t);
        if self.up_tables.len() >= UP_TABLES_MAX {
            // Altitudes come and go as stations are lifted; keep the memory bounded.
            self.up_tables.clear();
        }
        self.up_tables.push((alt_m.to_bits(), t.clone()));
        t
    }

    /// The lower bound on a column's penalty for [`ColumnCostToGo::run`]: `λ_out·Ψ` of the
    /// column's bound on `S`, `None` where that bound is below `Γ_ctrl + margin_db`.
    fn column_penalty(&mut self, c: usize, margin_db: f64) -> Option<f64> {
        let up = self.col_up_db(c);
        if up < self.gamma_db + margin_db {
            return None;
        }
        Some(self.lambda_out * psi(up, self.s_max_db, self.gamma_db).unwrap_or(0.0))
    }

    /// `S` at node `n` from the sources near its column (orthogonal mode), dB, as memoised.
    fn near_sinr_db(&mut self, n: usize) -> f32 {
        self.evaluations += 1;
        let near = self
            .near
            .as_deref()
            .map(|near| near[n % (self.lattice.nx * self.lattice.ny)].as_slice());
        memo_value(near_sinr(
            &self.channel,
            &self.sources,
            near,
            node_pos(&self.lattice, n),
        ))
    }

    /// The memoised nodes with `S ≥ Γ_ctrl`, one bit each.
    pub fn open_nodes(&self) -> NodeSet {
        let mut set = vec![0u64; self.memo_db.len().div_ceil(64)];
        for (n, &v) in self.memo_db.iter().enumerate() {
            if v as f64 >= self.gamma_db {
                set[n / 64] |= 1 << (n % 64);
            }
        }
        set
    }

    /// Computes `S_max` again from the current sources; true when it changed.
    pub fn refresh_s_max(&mut self) -> bool {
        let before = self.s_max_db;
        self.s_max_db = self.compute_s_max_db();
        self.s_max_db.to_bits() != before.to_bits()
    }

    /// Whether anything measured along a polyline of lattice nodes (its edge check, or the
    /// simulation's slots between its points) can differ after the sources `moved`: some node
    /// of it lies within the cover radius plus one horizontal cell diagonal of one of them. A
    /// point between two consecutive nodes lies within that diagonal of one of them, and a
    /// source beyond the cover radius cannot lift a point to `Γ_ctrl` or be its best source
    /// where another reaches it.
    pub fn edges_affected(&self, points_m: &[[f64; 3]], moved: &[[f64; 3]]) -> bool {
        if self.near.is_none() {
            return true;
        }
        let l = &self.lattice;
        let reach = self.cover_r_m + (l.cell_m[0].powi(2) + l.cell_m[1].powi(2)).sqrt();
        points_m.iter().any(|p| {
            moved
                .iter()
                .any(|q| (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) <= reach * reach)
        })
    }

    /// The lattice.
    pub fn lattice(&self) -> &Lattice {
        &self.lattice
    }

    /// The C2 sources in use.
    pub fn sources(&self) -> &[[f64; 3]] {
        &self.sources
    }

    /// Turns the penalty bound of long legs' feasible searches ([`ColumnCostToGo`]) on or off;
    /// the paths are the same either way (benchmarks compare the two).
    pub fn set_cost_bound(&mut self, on: bool) {
        self.cost_bound_on = on;
    }

    /// Turns the outage floor of fallback legs from a covered region on or off (a backwards
    /// search for the optimum's outages, where the forward search runs long; see
    /// [`Self::search_nodes`]); the paths are the same either way (benchmarks compare the two).
    pub fn set_outage_floor(&mut self, on: bool) {
        self.floor_on = on;
    }

    /// How many nodes the searches expanded so far.
    pub fn expansions(&self) -> usize {
        self.expansions
    }

    /// How many node SINRs were computed so far.
    pub fn evaluations(&self) -> usize {
        self.evaluations
    }

    /// `S_max` of eq. 33, dB: the best SINR over the lattice. The SINR peaks next to a source,
    /// so it is taken over the 3×3×3 nodes around each source's nearest node.
    pub fn s_max_db(&self) -> f64 {
        self.s_max_db
    }

    /// Sets `S_max` (as a drag holds it), for tests that plan from scratch on held values.
    #[cfg(test)]
    pub(crate) fn set_s_max_db(&mut self, v: f64) {
        self.s_max_db = v;
    }

    fn compute_s_max_db(&mut self) -> f64 {
        let l = self.lattice;
        let mut best = f64::NEG_INFINITY;
        for q in self.sources.clone() {
            let (ix, iy, iz) = self.nearest(q);
            for dz in -1i64..=1 {
                for dy in -1i64..=1 {
                    for dx in -1i64..=1 {
                        let (x, y, z) = (ix as i64 + dx, iy as i64 + dy, iz as i64 + dz);
                        if x < 0
                            || y < 0
                            || z < 0
                            || x >= l.nx as i64
                            || y >= l.ny as i64
                            || z >= l.nz as i64
                        {
                            continue;
                        }
                        if let Some(n) = l.index(x as usize, y as usize, z as usize) {
                            best = best.max(self.node_sinr_db(n));
                        }
                    }
                }
            }
        }
        best
    }

    fn nearest(&self, q: [f64; 3]) -> (usize, usize, usize) {
        let l = &self.lattice;
        let ix = ((q[0] / l.cell_m[0]).floor().max(0.0) as usize).min(l.nx - 1);
        let iy = ((q[1] / l.cell_m[1]).floor().max(0.0) as usize).min(l.ny - 1);
        let iz = ((q[2] / l.cell_m[2]).round().max(0.0) as usize).min(l.nz - 1);
        (ix, iy, iz)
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

    /// `S` at a node, dB, memoised.
    pub fn node_sinr_db(&mut self, n: usize) -> f64 {
        let m = self.memo_db[n];
        if !m.is_nan() {
            return m as f64;
        }
        self.evaluations += 1;
        self.memo_db[n] = memo_value(
            self.channel
                .best_sinr(&self.sources, node_pos(&self.lattice, n)),
        );
        self.memo_db[n] as f64
    }

    /// Plans one leg from the ground node under `from` to the ground node under `to`.
    /// `move_weight_per_m` is `ω_e·η·W_u`.
    ///
    /// The A* of SPEC §10 guarantees `S ≥ Γ_ctrl` at every node of a feasible path, but a UAV
    /// also flies between nodes, where the SINR can dip (between the discs of two stations, say).
    /// So a feasible leg is checked every [`EDGE_CHECK_STEP_M`] along its edges; if it dips
    /// below Γ_ctrl, the leg is planned again with nodes within [`EDGE_MARGINS_DB`] of Γ_ctrl
    /// treated as outage too, and the first re-plan that passes the check replaces it.
    pub fn plan_leg(&mut self, from: [f64; 2], to: [f64; 2], move_weight_per_m: f64) -> Leg {
        self.plan_leg_traced(from, to, move_weight_per_m, &mut |_| {})
    }

    /// [`Self::plan_leg`], reporting each search it ran, in order.
    pub fn plan_leg_traced(
        &mut self,
        from: [f64; 2],
        to: [f64; 2],
        move_weight_per_m: f64,
        trace: &mut dyn FnMut(Attempt),
    ) -> Leg {
        let leg = self.plan_leg_with_margin(from, to, move_weight_per_m, 0.0);
        if !leg.feasible {
            trace(Attempt {
                points_m: leg.points_m.clone(),
                edges_covered: None,
            });
            return leg;
        }
        let covered = self.edges_covered(&leg.points_m);
        trace(Attempt {
            points_m: leg.points_m.clone(),
            edges_covered: Some(covered),
        });
        if covered {
            return leg;
        }
        for margin in EDGE_MARGINS_DB {
            let again = self.plan_leg_with_margin(from, to, move_weight_per_m, margin);
            let covered = again.feasible && self.edges_covered(&again.points_m);
            trace(Attempt {
                points_m: again.points_m.clone(),
                edges_covered: again.feasible.then_some(covered),
            });
            if covered {
                return again;
            }
        }
        leg
    }

    /// True when `S ≥ Γ_ctrl` all along the polyline (sampled every [`EDGE_CHECK_STEP_M`]).
    pub fn edges_covered(&self, points_m: &[[f64; 3]]) -> bool {
        let gamma = crate::channel::db_to_lin(self.gamma_db);
        // Only a source within the cover radius can lift a point to Γ_ctrl (orthogonal mode),
        // so the others are skipped before their received power is computed.
        let covered =
            |x: [f64; 3]| self.channel.sinr_within(&self.sources, x, self.cover_r_m) >= gamma;
        for w in points_m.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len =
                ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt();
            let n = (len / EDGE_CHECK_STEP_M).ceil() as usize;
            for i in 1..n {
                let f = i as f64 / n as f64;
                let x = [
                    a[0] + f * (b[0] - a[0]),
                    a[1] + f * (b[1] - a[1]),
                    a[2] + f * (b[2] - a[2]),
                ];
                if !covered(x) {
                    return false;
                }
            }
        }
        true
    }

    fn plan_leg_with_margin(
        &mut self,
        from: [f64; 2],
        to: [f64; 2],
        move_weight_per_m: f64,
        margin_db: f64,
    ) -> Leg {
        let (start, goal) = (self.ground_node(from), self.ground_node(to));
        let lattice = self.lattice;
        match self.search_nodes(start, goal, move_weight_per_m, margin_db) {
            Ok(p) => Leg {
                points_m: p.nodes.iter().map(|&n| node_pos(&lattice, n)).collect(),
                feasible: p.feasible,
                outage_nodes: p.outage_nodes,
                cost: p.cost,
                length_m: p.length_m,
            },
            // Start and goal come from `ground_node`, so they are always in range; keep the
            // planner total anyway with a straight, unplanned leg.
            Err(_) => {
                let (a, b) = (node_pos(&lattice, start), node_pos(&lattice, goal));
                let len = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
                Leg {
                    points_m: vec![a, b],
                    feasible: false,
                    outage_nodes: 1,
                    cost: move_weight_per_m * len,
                    length_m: len,
                }
            }
        }
    }

    /// The A* of SPEC §10 between two lattice nodes, with nodes below `Γ_ctrl + margin_db`
    /// treated as outage (no check between nodes).
    pub fn search_nodes(
        &mut self,
        start: usize,
        goal: usize,
        move_weight_per_m: f64,
        margin_db: f64,
    ) -> Result<hdnf_astar::Path, hdnf_astar::SearchError> {
        let lattice = self.lattice;
        let columns = lattice.nx * lattice.ny;
        // When the geometry proves the leg infeasible, the first run is skipped, and the
        // lexicographic run gets a second bound: the columns beyond reach it must still cross.
        let blocked = self.provably_blocked(start, goal);
        // A fallback leg from a dead zone into a covered region is searched the other way.
        // Forwards, the extra cost that the covered end asks for (climbing to where its open
        // nodes are) comes last, where the heuristic cannot see it, and the search fills every
        // layer of the dead zone first; backwards it comes first, and the dead zone, where
        // the heuristic is exact, is crossed along one path. Path costs differ between the
        // directions only by the two end nodes' terms, the same for every path, so the optimum
        // is the same path set.
        let reverse = blocked
            && self.flight[start % columns] != COLUMN_OPEN
            && self.flight[goal % columns] == COLUMN_OPEN;
        if reverse {
            let mut p = self.search_one_way(
                goal,
                start,
                move_weight_per_m,
                margin_db,
                true,
                0,
                usize::MAX,
            )?;
            p.nodes.reverse();
            let (outages, cost) =
                self.forward_terms(start, goal, p.outage_nodes, p.cost, margin_db);
            p.outage_nodes = outages;
            p.cost = cost;
            p.feasible = p.outage_nodes == 0;
            return Ok(p);
        }
        if self.floor_on
            && blocked
            && self.flight[start % columns] == COLUMN_OPEN
            && self.flight[goal % columns] != COLUMN_OPEN
        {
            return self.search_from_region(start, goal, move_weight_per_m, margin_db);
        }
        self.search_one_way(
            start,
            goal,
            move_weight_per_m,
            margin_db,
            blocked,
            0,
            usize::MAX,
        )
    }

    /// The search of a provably blocked leg from a covered region (a column with an open node
    /// at a horizontal layer) into a dead zone.
    ///
    /// Every node of the region has the same fewest outages to the goal, and where the outage
    /// bound undershoots it, the search fills the whole region, every layer of it, before it
    /// looks further. So a search that runs long is stopped, a search the other way (from the
    /// dead zone, where the bound is tight, so usually short) tells the optimum's outages, and
    /// the search starts again with them as a floor ([`FallbackHint`]). The result is the same
    /// optimum as without (the replan benchmark checks that the paths are the same, too).
    fn search_from_region(
        &mut self,
        start: usize,
        goal: usize,
        move_weight_per_m: f64,
        margin_db: f64,
    ) -> Result<hdnf_astar::Path, hdnf_astar::SearchError> {
        match self.search_one_way(
            start,
            goal,
            move_weight_per_m,
            margin_db,
            true,
            0,
            FLOOR_TRY_EXPANSIONS,
        ) {
            Err(hdnf_astar::SearchError::BudgetExhausted) => {}
            out => return out,
        }
        let mut floor = 0;
        if let Ok(p) = self.search_one_way(
            goal,
            start,
            move_weight_per_m,
            margin_db,
            true,
            0,
            FLOOR_PROBE_EXPANSIONS,
        ) {
            floor = self
                .forward_terms(start, goal, p.outage_nodes, p.cost, margin_db)
                .0 as u32;
        }
        self.search_one_way(
            start,
            goal,
            move_weight_per_m,
            margin_db,
            true,
            floor,
            usize::MAX,
        )
    }

    /// The outages and cost from `start` to `goal` of a path searched from `goal` to `start`
    /// with these: forwards the leg enters `goal` and not `start`, backwards the other way
    /// round.
    fn forward_terms(
        &mut self,
        start: usize,
        goal: usize,
        outages: usize,
        cost: f64,
        margin_db: f64,
    ) -> (usize, f64) {
        let (_, mut field) = self.split(margin_db);
        let term = |c: NodeClass| match c {
            NodeClass::Blocked => (1, 0.0),
            NodeClass::Open { penalty } => (0, penalty),
        };
        let (o_in, pen_in) = term(field.class(goal));
        let (o_out, pen_out) = term(field.class(start));
        (
            (outages + o_in).saturating_sub(o_out),
            cost + pen_in - pen_out,
        )
    }

    /// [`Self::search_nodes`] in the given direction; `blocked`: the leg is provably blocked;
    /// `floor`: a floor on the optimum's outages (used where it exceeds the outage bound at
    /// `start`); the search gives up after `max_expansions`.
    #[allow(clippy::too_many_arguments)]
    fn search_one_way(
        &mut self,
        start: usize,
        goal: usize,
        move_weight_per_m: f64,
        margin_db: f64,
        blocked: bool,
        floor: u32,
        max_expansions: usize,
    ) -> Result<hdnf_astar::Path, hdnf_astar::SearchError> {
        let lattice = self.lattice;
        let columns = lattice.nx * lattice.ny;
        let (gx, gy) = (goal % lattice.nx, (goal / lattice.nx) % lattice.ny);
        if let Some(calls) = self.bound_calls.as_mut() {
            let call = BoundCall {
                start,
                goal,
                margin_db,
                blocked,
            };
            // The outage floor's searches repeat the first one's bound.
            if !calls.contains(&call) {
                calls.push(call);
            }
        }
        let outage_bound = self.outage_bound(start, goal, margin_db, blocked);
        let band = std::mem::take(&mut self.band);
        let bound = |n: usize| outage_bound.at(&band, n);
        // The feasible run of a long leg gets the penalties still to come as a bound
        // ([`ColumnCostToGo`]).
        let (sx, sy) = (start % lattice.nx, (start / lattice.nx) % lattice.ny);
        let with_cost = self.cost_bound_on
            && !blocked
            && !self.col_up.is_empty()
            && sx.abs_diff(gx).max(sy.abs_diff(gy)) >= COST_BOUND_MIN_COLUMNS;
        let mut to_go_cost = std::mem::take(&mut self.cost_to_go);
        if with_cost {
            to_go_cost.run(&lattice, start, goal, move_weight_per_m, |c| {
                self.column_penalty(c, margin_db)
            });
        }
        let cost_bound = |n: usize| {
            if with_cost {
                to_go_cost.bound(&lattice, n)
            } else {
                0.0
            }
        };
        let mut expanded = self.expanded.take();
        let mut expansions = 0usize;
        let (searcher, mut field) = self.split(margin_db);
        let on_expand = |n: usize| {
            expansions += 1;
            if let Some(e) = expanded.as_deref_mut() {
                e[n / 64] |= 1 << (n % 64);
            }
        };
        let hint = FallbackHint {
            outage_floor: if floor > bound(start) { floor } else { 0 },
            max_expansions,
        };
        let out = searcher.search_runs(
            &lattice,
            start,
            goal,
            move_weight_per_m,
            |n| field.class(n),
            bound,
            cost_bound,
            on_expand,
            !blocked,
            hint,
        );
        self.expanded = expanded;
        self.expansions += expansions;
        if with_cost
            && let (Some(t), Some(sh)) = (self.touched.as_deref(), self.shadow.as_deref_mut())
        {
            // The columns asked for: every column the leg's searches asked for so far, a
            // superset of this search's (a retry with a margin asks again for nodes the first
            // search asked for, and `touched` keeps only one bit).
            let mut asked = vec![false; columns];
            for n in set_nodes(t) {
                asked[n % columns] = true;
            }
            to_go_cost.shadow(&lattice, (0..columns).filter(|&c| asked[c]), sh);
        }
        self.cost_to_go = to_go_cost;
        self.band = band;
        if let Some(t) = outage_bound.to_go {
            self.to_go = t;
        }
        out
    }

    /// The fallback run's outage bound for a search from `start` to `goal` (it takes
    /// `self.to_go` when it uses it; [`OutageBound::to_go`] gives it back).
    fn outage_bound(
        &mut self,
        start: usize,
        goal: usize,
        margin_db: f64,
        blocked: bool,
    ) -> OutageBound {
        let lattice = self.lattice;
        let columns = lattice.nx * lattice.ny;
        let column_bound = if blocked {
            Some(self.column_outage_bound(start, goal))
        } else {
            None
        };
        // The backwards BFS pays off when the start lies in a covered region, which the
        // fallback would otherwise search through before it leaves (a start in a dead zone
        // gets a tight bound from the columns already).
        let want_bfs = blocked && self.flight[start % columns] == COLUMN_OPEN;
        if want_bfs {
            self.outages_to_go(goal, margin_db);
        }
        let to_go = want_bfs.then(|| std::mem::take(&mut self.to_go));
        let min_layer = lattice.min_horizontal_layer;
        let gz = goal / columns;
        let climb = min_layer.saturating_sub(gz) as u32;
        let d_goal = u32::from(self.band.get(goal % columns).copied().unwrap_or(0));
        let exit = if d_goal == 0 {
            0
        } else {
            d_goal.saturating_add(climb)
        };
        OutageBound {
            lattice,
            goal,
            exit,
            column_bound,
            to_go,
        }
    }

    /// Starts recording the searches' outage bounds (see [`Self::take_bound_calls`]).
    pub fn track_bounds(&mut self) {
        self.bound_calls = Some(Vec::new());
    }

    /// The searches run since [`Self::track_bounds`] or the last call, for
    /// [`Self::bound_digest`]; recording goes on from empty.
    pub fn take_bound_calls(&mut self) -> Vec<BoundCall> {
        self.bound_calls
            .as_mut()
            .map(std::mem::take)
            .unwrap_or_default()
    }

    /// What the outage bounds of `calls` read, on the current sources: for each call, whether
    /// the columns of its ends have an open node at a horizontal layer, then its bound at every
    /// node of `nodes`. A search whose classes did not change and whose digest did not change
    /// runs the same way: these are all it reads of nodes it never asked for.
    pub fn bound_digest(&mut self, calls: &[BoundCall], nodes: &[u64]) -> Vec<u32> {
        let columns = self.lattice.nx * self.lattice.ny;
        let mut out = Vec::new();
        if calls.is_empty() {
            return out;
        }
        self.ensure_flight();
        for c in calls {
            out.push(
                u32::from(self.flight[c.start % columns]) << 8
                    | u32::from(self.flight[c.goal % columns]),
            );
            let ob = self.outage_bound(c.start, c.goal, c.margin_db, c.blocked);
            out.extend(set_nodes(nodes).map(|n| ob.at(&self.band, n)));
            out.push(ob.at(&self.band, c.start));
            if let Some(t) = ob.to_go {
                self.to_go = t;
            }
        }
        out
    }

    /// The class A* gives node `n`: outage below `Γ_ctrl + margin_db`, else `λ_out·Ψ(S)`.
    pub fn node_class(&mut self, n: usize, margin_db: f64) -> NodeClass {
        self.split(margin_db).1.class(n)
    }

    fn split(&mut self, margin_db: f64) -> (&mut Searcher, Field<'_>) {
        (
            &mut self.searcher,
            Field {
                lattice: self.lattice,
                memo: &mut self.memo_db,
                channel: &self.channel,
                sources: &self.sources,
                near: self.near.as_deref(),
                touched: self.touched.as_deref_mut(),
                evaluations: &mut self.evaluations,
                gamma_db: self.gamma_db,
                margin_db,
                s_max_db: self.s_max_db,
                lambda_out: self.lambda_out,
            },
        )
    }
}

/// The memoised SINR field the search reads, borrowed from a [`RoutePlanner`].
struct Field<'a> {
    lattice: Lattice,
    memo: &'a mut [f32],
    channel: &'a Channel,
    sources: &'a [[f64; 3]],
    near: Option<&'a [Vec<u16>]>,
    touched: Option<&'a mut [u64]>,
    evaluations: &'a mut usize,
    gamma_db: f64,
    margin_db: f64,
    s_max_db: f64,
    lambda_out: f64,
}

impl Field<'_> {
    fn class(&mut self, n: usize) -> NodeClass {
        if let Some(t) = self.touched.as_deref_mut() {
            t[n / 64] |= 1 << (n % 64);
        }
        let mut v = self.memo[n];
        if v.is_nan() {
            let near = self
                .near
                .map(|near| near[n % (self.lattice.nx * self.lattice.ny)].as_slice());
            *self.evaluations += 1;
            v = memo_value(near_sinr(
                self.channel,
                self.sources,
                near,
                node_pos(&self.lattice, n),
            ));
            self.memo[n] = v;
        }
        if (v as f64) < self.gamma_db + self.margin_db {
            return NodeClass::Blocked;
        }
        match psi(v as f64, self.s_max_db, self.gamma_db) {
            None => NodeClass::Blocked,
            Some(p) => NodeClass::Open {
                penalty: self.lambda_out * p,
            },
        }
    }
}

/// `S` (linear) at `x`: over the sources of a column's near list (orthogonal mode), or over
/// every source (`None`: co-channel).
fn near_sinr(channel: &Channel, sources: &[[f64; 3]], near: Option<&[u16]>, x: [f64; 3]) -> f64 {
    match near {
        Some(list) => {
            channel.best_rx_power_w(list.iter().map(|&i| sources[i as usize]), x) / channel.noise_w
        }
        None => channel.best_sinr(sources, x),
    }
}

/// A SINR as the memo stores it: dB in `f32`, with `-inf` (no source at all) as a very low value.
fn memo_value(sinr_lin: f64) -> f32 {
    let db = lin_to_db(sinr_lin);
    if db.is_finite() { db as f32 } else { -1e30 }
}

/// One search of [`RoutePlanner::search_nodes`], as [`RoutePlanner::bound_digest`] needs it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundCall {
    start: usize,
    goal: usize,
    margin_db: f64,
    blocked: bool,
}

/// The fallback run's lower bound on the blocked nodes still to come, from two facts: beyond
/// the cover radius every node is blocked, and a change of column needs the horizontal layer.
/// - A path that reaches a column within some source's reach first climbs to the horizontal
///   layer in its own column, then crosses at least `d − 1` more columns out of reach (`d`: its
///   column's `band`); and from that reach to the goal it crosses `d_goal` columns out of reach
///   and comes down to the goal (`exit`).
/// - A path that never does makes every move left to the goal through blocked nodes.
///
/// The smaller of the two is admissible and consistent: each move changes either by at most
/// one, and only entering a blocked node can lower it. With a provably blocked leg, the larger
/// of that and [`ColumnBound`] (and of [`OutagesToGo`] from a covered start).
struct OutageBound {
    lattice: Lattice,
    goal: usize,
    exit: u32,
    column_bound: Option<ColumnBound>,
    to_go: Option<OutagesToGo>,
}

impl OutageBound {
    /// The bound at node `n`. Called for every node the fallback run labels, so the node's
    /// coordinates come from one pair of `u32` divisions (node indices fit in `u32`).
    fn at(&self, band: &[u16], n: usize) -> u32 {
        let l = &self.lattice;
        let (nx, columns) = (l.nx as u32, (l.nx * l.ny) as u32);
        let min_layer = l.min_horizontal_layer as u32;
        let split = |n: u32| {
            let z = n / columns;
            let c = n - z * columns;
            let y = c / nx;
            (c - y * nx, y, z, c)
        };
        let (gx, gy, gz, _) = split(self.goal as u32);
        let (x, y, z, c) = split(n as u32);
        let climb = |z: u32| min_layer.saturating_sub(z);
        let across_xy = x.abs_diff(gx).max(y.abs_diff(gy));
        let moves = if across_xy == 0 {
            z.abs_diff(gz)
        } else {
            across_xy
                .max(z.abs_diff(gz))
                .max(climb(z) + across_xy + climb(gz))
        };
        let d = u32::from(band.get(c as usize).copied().unwrap_or(0));
        let via_reach = if d == 0 {
            0
        } else {
            (d - 1).saturating_add(climb(z))
        }
        .saturating_add(self.exit);
        let across = self
            .column_bound
            .as_ref()
            .map_or(0, |b| b.at_column(c as usize, z as usize));
        let near_goal = self.to_go.as_ref().map_or(0, |t| t.at(n));
        via_reach.min(moves).max(across).max(near_goal)
    }
}

/// [`RoutePlanner::column_outage_bound`], evaluated per node.
struct ColumnBound {
    start_column: usize,
    goal_column: usize,
    dist: std::sync::Arc<Vec<u32>>,
    climb: Vec<u32>,
    descent: Vec<u32>,
}

impl ColumnBound {
    /// The bound at the node of column `c` and layer `z`.
    fn at_column(&self, c: usize, z: usize) -> u32 {
        let m = self.descent.len() - 1;
        if c == self.goal_column {
            return self.descent[z.min(m)];
        }
        let climb = if c == self.start_column {
            self.climb.get(z).copied().unwrap_or(0)
        } else {
            0
        };
        self.dist[c]
            .saturating_add(self.descent[m])
            .saturating_add(climb)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generator::{GenSpec, generate};

    /// The column bound on `S` is at least `S` at every covered node of the column at a
    /// horizontal layer, for stations at any altitude, and it follows a moved station.
    #[test]
    fn column_bound_is_above_every_node() {
        let mut s = generate(&GenSpec {
            area_m: 3000.0,
            tasks: 2,
            max_bs: 4,
            seed: 3,
        });
        s.sampling.grid_k = 60;
        let ch = Channel::new(&s);
        let mut sources = vec![
            [700.0, 900.0, 35.0],
            [1500.0, 1600.0, 120.0],
            [2300.0, 800.0, 195.0],
            [1400.0, 1500.0, 0.0],
        ];
        let mut p = RoutePlanner::with_sources(&s, ch, sources.clone());
        assert!(!p.col_up.is_empty());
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
                if best >= p.gamma_db {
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
}
