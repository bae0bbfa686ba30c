//! [`Searcher`]: reusable scratch space and the two runs of the search (feasible, then fewest
//! outages).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use crate::N_MOVES;
use crate::lattice::{Lattice, LatticeDistances, LatticeError};
use crate::neighbourhood::Neighbourhood;
use crate::search::{NodeClass, Path, SearchError};

/// Search state of one node (24 bytes, so that the hot relaxation loop touches one small
/// record per neighbour).
///
/// `stamp` orders the node's states within one search call whose base is `base` (a multiple of
/// [`STAMPS_PER_CALL`]): `< base` nothing is valid; `base` the class is cached in `penalty`
/// (`f64::INFINITY` = blocked); `base + 2r − 1` open in run `r` (`g` and `parent_move` valid);
/// `base + 2r` closed in run `r`, for runs `r = 1` (feasible) and `r = 2` (fallback). Every
/// later state implies the class is cached, and a node from run 1 reads as untouched in run 2.
#[derive(Debug, Clone, Copy)]
struct NodeState {
    g: f64,
    penalty: f64,
    stamp: u32,
    /// Index of the move from the parent into this node, [`NO_MOVE`] for the start.
    parent_move: u8,
    /// Whether `bound` holds the fallback run's outage bound at this node (cleared whenever
    /// the class is cached anew, so it belongs to the current call; in padding).
    has_bound: bool,
    /// The outage bound at this node, when `has_bound` (bounds above `u16::MAX` are not kept).
    bound: u16,
}

// The two bound fields sit in what would be padding.
const _: () = assert!(std::mem::size_of::<NodeState>() == 24);

/// The low mantissa bits of `f` that the fallback run's key leaves out ([`fallback_f_bits`]).
const FALLBACK_KEY_DROP_BITS: u32 = 16;

/// The fallback run's cost key: the bits of `f ≥ 0` with the lowest [`FALLBACK_KEY_DROP_BITS`]
/// of its 52 mantissa bits cleared, i.e. `f` rounded down to a relative 2⁻³⁶ (1.5·10⁻¹¹). The
/// order of the keys is that of `f`, except that values so close compare equal. So a fallback
/// path's cost is the least to within that much per node whose label it settled, far below
/// anything the plan reports, and where two costs are that close the deeper node goes first
/// ([`OpenList`]).
#[inline]
fn fallback_f_bits(f: f64) -> u64 {
    f.to_bits() & !((1u64 << FALLBACK_KEY_DROP_BITS) - 1)
}

/// Stamp values used by one search call (see [`NodeState`]).
const STAMPS_PER_CALL: u32 = 5;

/// `parent_move` of the start node.
const NO_MOVE: u8 = u8::MAX;

const FRESH: NodeState = NodeState {
    g: f64::INFINITY,
    penalty: f64::INFINITY,
    stamp: 0,
    parent_move: NO_MOVE,
    has_bound: false,
    bound: 0,
};

/// The open list: binary min-heaps of packed integer keys, with lazy deletion (stale entries are
/// skipped when popped).
///
/// Keys are bit patterns of non-negative `f64`s, whose integer order is their numeric order, so
/// the heaps compare plain integers:
///
/// * feasible run: one `u128` per entry, `f_bits << 64 | tie << 32 | node`;
/// * fallback run: `(outages << 96 | f_bits << 32 | tie, node)`. The entries at one outage
///   count, `level` (the last popped when its heap ran empty), go to a heap of their own, keyed
///   as the feasible run's, and a pop takes the smaller of the two heaps' tops. The fallback
///   run's outage key rarely changes (its bound is often exact from the start), so most of its
///   entries are 16 bytes, not 32, in the same order.
///
/// `tie = !(g_bits >> 31)` (the complement of `g`'s exponent and top 20 mantissa bits) breaks
/// exact `f` ties towards the larger `g`, i.e. the deeper node, which keeps plateaus of equal
/// `f` (zero penalties) from being explored breadth-first.
///
/// In the fallback run `f_bits` is [`fallback_f_bits`]: `f` to a relative 2⁻³⁶, so that the
/// tie rule also reaches the plateaus that rounding breaks up. Blocked nodes cost their motion
/// term only, so across a dead zone the many lattice paths of the same moves in another order
/// have the same cost, and their `f` differ only by how the sums of those moves were rounded
/// (a relative 10⁻¹⁴). Ordered by those last bits, the run searched such a plateau at random,
/// every layer of it; ordered as equal, it follows one path down.
#[derive(Debug, Clone, Default)]
struct OpenList {
    feasible: BinaryHeap<Reverse<u128>>,
    /// The fallback entries pushed at outage count `level`, keyed as `feasible`'s.
    level_heap: BinaryHeap<Reverse<u128>>,
    level: u32,
    fallback: BinaryHeap<Reverse<(u128, u32)>>,
}

impl OpenList {
    fn clear(&mut self) {
        self.feasible.clear();
        self.level_heap.clear();
        self.fallback.clear();
    }

    #[inline]
    fn push<const FALLBACK: bool>(&mut self, outages: u32, f: f64, g: f64, node: u32) {
        let tie = !((g.to_bits() >> 31) as u32);
        if FALLBACK {
            if self.level_heap.is_empty() && self.fallback.is_empty() {
                self.level = outages;
            }
            let f_bits = fallback_f_bits(f);
            if outages == self.level {
                let key = (u128::from(f_bits) << 64) | (u128::from(tie) << 32) | u128::from(node);
                self.level_heap.push(Reverse(key));
            } else {
                let key =
                    (u128::from(outages) << 96) | (u128::from(f_bits) << 32) | u128::from(tie);
                self.fallback.push(Reverse((key, node)));
            }
        } else {
            let key = (u128::from(f.to_bits()) << 64) | (u128::from(tie) << 32) | u128::from(node);
            self.feasible.push(Reverse(key));
        }
    }

    #[inline]
    fn pop<const FALLBACK: bool>(&mut self) -> Option<u32> {
        if FALLBACK {
            // The level heap's top as a fallback entry: `(outages << 96 | f << 32 | tie, node)`.
            let level_top = self.level_heap.peek().map(|&Reverse(k)| {
                (
                    (u128::from(self.level) << 96) | ((k >> 64) << 32) | ((k >> 32) & 0xFFFF_FFFF),
                    k as u32,
                )
            });
            match (level_top, self.fallback.peek()) {
                (Some(a), Some(&Reverse(b))) if b < a => self.pop_other(),
                (Some(_), _) => self.level_heap.pop().map(|Reverse(k)| k as u32),
                (None, _) => self.pop_other(),
            }
        } else {
            self.feasible.pop().map(|Reverse(key)| key as u32)
        }
    }

    /// Pops the fallback heap; its count becomes the level when the level heap is empty.
    #[inline]
    fn pop_other(&mut self) -> Option<u32> {
        let Reverse((key, node)) = self.fallback.pop()?;
        if self.level_heap.is_empty() {
            self.level = (key >> 96) as u32;
        }
        Some(node)
    }
}

/// One search of [`Searcher::search_spec`]: its ends and weight, and what the caller knows.
///
/// - `outage_bound(v)` is a lower bound on the blocked nodes that any path from `v` to `goal`
///   enters (`v` itself not counted), consistent: for every move `u → v`, `outage_bound(u) ≤
///   [v blocked] + outage_bound(v)`. The fallback run orders its nodes by it, as the distance
///   heuristic orders the cost; the result is the same optimum as with the bound 0. The
///   feasible run does not use it; the fallback run asks it at most once per node (bounds up to
///   `u16::MAX` are kept in the node's state).
/// - `cost_bound(v)` is a lower bound on the cost from `v` to `goal` for the feasible run, used
///   where it exceeds the distance heuristic: consistent (for every move `u → v` into an open
///   node, `cost_bound(u) ≤ step cost + cost_bound(v)`, and 0 at the goal), and `INFINITY`
///   where no feasible path reaches the goal ([`crate::ColumnCostToGo::bound`] is one). The
///   fallback run does not use it. The result is the same optimum.
/// - `feasible_run` false skips the first run. A caller that knows that every path from
///   `start` to `goal` enters a blocked node (`outage_bound(start) > 0` proves it) saves the
///   first run, which would search every open node reachable from `start` before it gave up;
///   the lexicographic run returns the same path. Should a path avoid every blocked node after
///   all, the result is a cheapest such path, with `feasible = true`.
/// - `hint` gives the fallback run a floor on the optimum's outages, and both runs a budget.
#[derive(Debug, Clone, Copy)]
pub struct SearchSpec<B = fn(usize) -> u32, K = fn(usize) -> f64> {
    /// The start node.
    pub start: usize,
    /// The goal node.
    pub goal: usize,
    /// `ω_e·η·W_u`, the cost of one metre of flight (finite, ≥ 0).
    pub move_weight_per_m: f64,
    /// Whether the first, feasible run is made.
    pub feasible_run: bool,
    /// A floor on the fallback run's outages, and a budget of expansions.
    pub hint: FallbackHint,
    /// A lower bound on the outages still to come.
    pub outage_bound: B,
    /// A lower bound on the cost still to come, for the feasible run.
    pub cost_bound: K,
}

impl SearchSpec {
    /// A search from `start` to `goal` with no bound, both runs, and no hint.
    pub fn new(start: usize, goal: usize, move_weight_per_m: f64) -> SearchSpec {
        SearchSpec {
            start,
            goal,
            move_weight_per_m,
            feasible_run: true,
            hint: FallbackHint::default(),
            outage_bound: |_| 0,
            cost_bound: |_| 0.0,
        }
    }
}

impl<B, K> SearchSpec<B, K> {
    /// With this outage bound (see [`SearchSpec`]).
    pub fn with_outage_bound<B2: Fn(usize) -> u32>(self, outage_bound: B2) -> SearchSpec<B2, K> {
        let SearchSpec {
            start,
            goal,
            move_weight_per_m,
            feasible_run,
            hint,
            cost_bound,
            ..
        } = self;
        SearchSpec {
            start,
            goal,
            move_weight_per_m,
            feasible_run,
            hint,
            outage_bound,
            cost_bound,
        }
    }

    /// With this cost bound for the feasible run (see [`SearchSpec`]).
    pub fn with_cost_bound<K2: Fn(usize) -> f64>(self, cost_bound: K2) -> SearchSpec<B, K2> {
        let SearchSpec {
            start,
            goal,
            move_weight_per_m,
            feasible_run,
            hint,
            outage_bound,
            ..
        } = self;
        SearchSpec {
            start,
            goal,
            move_weight_per_m,
            feasible_run,
            hint,
            outage_bound,
            cost_bound,
        }
    }

    /// Without the feasible run: every path is known to enter a blocked node.
    pub fn skip_feasible_run(self) -> Self {
        SearchSpec {
            feasible_run: false,
            ..self
        }
    }

    /// With this hint for the fallback run.
    pub fn with_hint(self, hint: FallbackHint) -> Self {
        SearchSpec { hint, ..self }
    }
}

/// What a caller knows beyond the outage bound, for [`SearchSpec::with_hint`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FallbackHint {
    /// A lower bound on the blocked nodes that every path from `start` to `goal` enters
    /// (`goal` counted, `start` not), for the fallback run; 0 when none is known.
    ///
    /// The fallback run then orders its nodes by `max(outages so far + outage_bound(v),
    /// outage_floor)` instead of the first term alone, and reopens a closed node when it finds
    /// a better label (the key is no longer consistent, only admissible). Where the outage
    /// bound undershoots the optimum across a whole open region (every node of the region has
    /// the same optimum), this saves searching the region level by level before the optimum's
    /// level is reached. The result is the same optimum.
    pub outage_floor: u32,
    /// The search gives up with [`SearchError::BudgetExhausted`] after this many expansions
    /// (both runs together).
    pub max_expansions: usize,
}

impl Default for FallbackHint {
    fn default() -> FallbackHint {
        FallbackHint {
            outage_floor: 0,
            max_expansions: usize::MAX,
        }
    }
}

/// Reusable A* scratch space (per-node `g`, parent, open/closed state and cached classes, plus
/// the open list), sized to a lattice.
///
/// Between searches nothing is cleared: generation counters mark which per-node entries belong
/// to the current search, so a search costs time proportional to the nodes it touches, not to
/// the lattice size.
///
/// ```
/// use hdnf_astar::{Lattice, NodeClass, Searcher};
/// let lattice = Lattice::new(20, 20, 5, [50.0, 50.0, 10.0], 1)?;
/// let mut searcher = Searcher::new(&lattice);
/// let mut sinr_evaluations = 0;
/// let mut class = |_v: usize| {
///     sinr_evaluations += 1;
///     NodeClass::Open { penalty: 0.0 }
/// };
/// for goal in [lattice.index(19, 0, 0), lattice.index(19, 19, 0)] {
///     let path = searcher.search(&lattice, 0, goal.ok_or("goal")?, 0.5, &mut class)?;
///     assert!(path.feasible && path.nodes.len() >= 2);
/// }
/// assert!(sinr_evaluations > 0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct Searcher {
    /// `None` until sized to a valid lattice.
    hood: Option<Neighbourhood>,
    nodes: Vec<NodeState>,
    /// Outage counts, used by the fallback run only (valid where the node is open or closed in
    /// run 2).
    outages: Vec<u32>,
    open_list: OpenList,
    /// Stamp base of the current search call (see [`NodeState`]).
    base: u32,
    /// The heuristic's table for the current lattice (shared with each run's context).
    distances: Option<std::sync::Arc<LatticeDistances>>,
}

/// Per-run constants.
struct RunCtx {
    goal: usize,
    goal_c: [i64; 3],
    distances: std::sync::Arc<LatticeDistances>,
    move_weight_per_m: f64,
    /// `move_weight_per_m · len_m` per move.
    move_cost: [f64; N_MOVES],
}

impl RunCtx {
    #[inline]
    fn heuristic(&self, c: [i64; 3]) -> f64 {
        self.move_weight_per_m * self.distances.to_goal(c, self.goal_c)
    }
}

/// The bounds one run reads: the fallback run's outage bound and floor, the feasible run's
/// cost bound (see [`SearchSpec`]).
struct RunBounds<'a, B, K> {
    outage: &'a B,
    cost: &'a K,
    floor: u32,
}

/// Outcome of one run.
enum RunOutcome {
    Found,
    Exhausted,
}

impl Searcher {
    /// Allocates scratch space for `lattice` (nothing when the lattice is invalid; the search
    /// then reports the lattice error).
    pub fn new(lattice: &Lattice) -> Self {
        let mut searcher = Searcher {
            hood: None,
            nodes: Vec::new(),
            outages: Vec::new(),
            open_list: OpenList::default(),
            base: 0,
            distances: None,
        };
        // An invalid lattice is reported by `search`.
        let _ = searcher.prepare(lattice);
        searcher
    }

    /// Makes the scratch space fit `lattice` (re-sizing only when it differs from the previous
    /// one) and starts a new search call.
    fn prepare(&mut self, lattice: &Lattice) -> Result<(), LatticeError> {
        let same = self.hood.as_ref().is_some_and(|h| h.lattice() == lattice);
        if !same {
            self.hood = None;
            let hood = Neighbourhood::new(lattice)?;
            self.nodes.clear();
            self.nodes.resize(lattice.len(), FRESH);
            self.outages.clear();
            self.outages.resize(lattice.len(), 0);
            self.base = 0;
            self.hood = Some(hood);
        }
        if !self.distances.as_ref().is_some_and(|d| d.fits(lattice)) {
            self.distances = Some(shared_distances(lattice));
        }
        if self.base > u32::MAX - 2 * STAMPS_PER_CALL {
            // Stamps would wrap: start again from a clean slate (once per ~850 million calls).
            self.nodes.fill(FRESH);
            self.base = 0;
        }
        self.base += STAMPS_PER_CALL;
        Ok(())
    }

    /// Test hook: jump the stamp base close to its wrap-around point.
    #[cfg(test)]
    fn set_base(&mut self, base: u32) {
        self.base = base;
    }

    /// Finds the cheapest path from `start` to `goal` on `lattice`.
    ///
    /// * `move_weight_per_m` is `ω_e·η·W_u`, the cost of one metre of flight (finite, ≥ 0).
    /// * `class(v)` gives the C2 class of node `v`. It is called only for nodes the search
    ///   considers entering, at most once per node per call (never for `start`), so it may
    ///   compute SINR on demand. An `Open` penalty must be finite and ≥ 0.
    ///
    /// When some path enters no [`NodeClass::Blocked`] node, the result is a minimum-cost such
    /// path with `feasible = true`. Otherwise a second, lexicographic run returns the path with
    /// the fewest blocked nodes and then the least cost (costs are compared to a relative 2⁻³⁶,
    /// and costs that close go to the deeper node first), with `feasible = false`. When
    /// `start == goal` the path is `[start]` with cost 0 and no class is asked.
    ///
    /// The searcher may be reused with other lattices; it re-sizes itself when needed.
    ///
    /// # Errors
    /// [`SearchError`] for an invalid lattice, an out-of-range `start` or `goal`, a bad weight or
    /// penalty, or a goal that no path reaches.
    pub fn search(
        &mut self,
        lattice: &Lattice,
        start: usize,
        goal: usize,
        move_weight_per_m: f64,
        class: impl FnMut(usize) -> NodeClass,
    ) -> Result<Path, SearchError> {
        self.search_with_outage_bound(lattice, start, goal, move_weight_per_m, class, |_| 0)
    }

    /// [`Self::search`], with a lower bound on the outages still to come for the fallback run.
    ///
    /// `outage_bound(v)` must not exceed the number of blocked nodes that any path from `v` to
    /// `goal` enters (`v` itself not counted), and must be consistent: for every move `u → v`,
    /// `outage_bound(u) ≤ [v blocked] + outage_bound(v)`. Then the result is the same
    /// lexicographic optimum (fewest blocked nodes, then least cost) as with the bound 0, found
    /// while expanding fewer nodes: a good bound steers the fallback run towards the goal as the
    /// distance heuristic steers the cost. The feasible run does not use it.
    pub fn search_with_outage_bound(
        &mut self,
        lattice: &Lattice,
        start: usize,
        goal: usize,
        move_weight_per_m: f64,
        class: impl FnMut(usize) -> NodeClass,
        outage_bound: impl Fn(usize) -> u32,
    ) -> Result<Path, SearchError> {
        let spec = SearchSpec::new(start, goal, move_weight_per_m).with_outage_bound(outage_bound);
        self.search_spec(lattice, spec, class, |_| {})
    }

    /// The search `spec` describes, calling `on_expand(v)` for every node the search expands
    /// (closes), in either run, the goal included; the other methods are shorthands for it.
    ///
    /// With the nodes whose class was asked (the closure of `class`), `on_expand` tells a
    /// caller which changes of the classes can change the result: the same search on new
    /// classes returns the same path if no expanded node changed class, and no other node asked
    /// for became cheaper (open with a lower penalty, or open where it was blocked). A node that
    /// was only generated sits in the open list with a key at least the goal's, and a higher
    /// cost only raises it. [`SearchSpec`] says what each of its parts may be.
    ///
    /// ```
    /// use hdnf_astar::{Lattice, NodeClass, SearchSpec, Searcher};
    /// let lattice = Lattice::new(8, 1, 2, [10.0, 10.0, 5.0], 1)?;
    /// let (start, goal) = (lattice.index(0, 0, 0).ok_or("start")?, lattice.index(7, 0, 0).ok_or("goal")?);
    /// // Node 3 of the top layer is blocked: every path enters it, so skip the feasible run.
    /// let blocked = lattice.index(3, 0, 1).ok_or("node")?;
    /// let class = |v: usize| if v == blocked { NodeClass::Blocked } else { NodeClass::Open { penalty: 0.0 } };
    /// let spec = SearchSpec::new(start, goal, 1.0).skip_feasible_run().with_outage_bound(|v: usize| u32::from(v % 8 <= 3 && v >= 8));
    /// let mut expanded = 0;
    /// let path = Searcher::new(&lattice).search_spec(&lattice, spec, class, |_| expanded += 1)?;
    /// assert!(!path.feasible && path.outage_nodes == 1);
    /// assert!(expanded >= path.nodes.len());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn search_spec<B: Fn(usize) -> u32, K: Fn(usize) -> f64>(
        &mut self,
        lattice: &Lattice,
        spec: SearchSpec<B, K>,
        mut class: impl FnMut(usize) -> NodeClass,
        mut on_expand: impl FnMut(usize),
    ) -> Result<Path, SearchError> {
        let SearchSpec {
            start,
            goal,
            move_weight_per_m,
            feasible_run,
            hint,
            outage_bound,
            cost_bound,
        } = spec;
        self.prepare(lattice)?;
        let len = lattice.len();
        if start >= len {
            return Err(SearchError::StartOutOfRange { start, len });
        }
        if goal >= len {
            return Err(SearchError::GoalOutOfRange { goal, len });
        }
        if !(move_weight_per_m.is_finite() && move_weight_per_m >= 0.0) {
            return Err(SearchError::BadMoveWeight { move_weight_per_m });
        }
        if start == goal {
            return Ok(Path {
                nodes: vec![start],
                cost: 0.0,
                length_m: 0.0,
                outage_nodes: 0,
                feasible: true,
            });
        }
        // `+ 0.0` turns -0.0 into +0.0, so that every key's bit pattern orders numerically.
        let w = move_weight_per_m + 0.0;
        let Some(hood) = self.hood.as_ref() else {
            // `prepare` succeeded, so the neighbourhood exists; stay panic-free regardless.
            return Err(SearchError::Unreachable { start, goal });
        };
        let (goal_c, _) = hood.coords_and_mask(goal);
        let mut move_cost = [0.0; N_MOVES];
        for (c, mv) in move_cost.iter_mut().zip(hood.moves.iter()) {
            *c = w * mv.len_m;
        }
        let Some(distances) = self.distances.clone() else {
            return Err(SearchError::Unreachable { start, goal });
        };
        let ctx = RunCtx {
            goal,
            goal_c: goal_c.map(|c| c as i64),
            distances,
            move_weight_per_m: w,
            move_cost,
        };

        // The goal must be entered by every path: if it is blocked, skip the feasible run; if it
        // is closed, no path exists.
        let goal_penalty = self.class_of(goal, &mut class)?;
        if goal_penalty == CLOSED {
            return Err(SearchError::Unreachable { start, goal });
        }
        let goal_blocked = goal_penalty == f64::INFINITY;
        let mut budget = hint.max_expansions;
        let feasible = RunBounds {
            outage: &|_| 0,
            cost: &cost_bound,
            floor: 0,
        };
        if feasible_run
            && !goal_blocked
            && let RunOutcome::Found = self.run::<false, _, _>(
                &ctx,
                &feasible,
                start,
                &mut class,
                &mut on_expand,
                &mut budget,
            )?
        {
            return Ok(self.reconstruct(lattice, start, goal, true));
        }
        let fallback = RunBounds {
            outage: &outage_bound,
            cost: &|_| 0.0,
            floor: hint.outage_floor,
        };
        match self.run::<true, _, _>(
            &ctx,
            &fallback,
            start,
            &mut class,
            &mut on_expand,
            &mut budget,
        )? {
            RunOutcome::Found => {
                let mut p = self.reconstruct(lattice, start, goal, false);
                p.feasible = p.outage_nodes == 0;
                Ok(p)
            }
            RunOutcome::Exhausted => Err(SearchError::Unreachable { start, goal }),
        }
    }

    /// Cached class of `v` as a penalty (`INFINITY` = blocked), asking `class` on a cache miss.
    fn class_of(
        &mut self,
        v: usize,
        class: &mut impl FnMut(usize) -> NodeClass,
    ) -> Result<f64, SearchError> {
        let base = self.base;
        let Some(st) = self.nodes.get_mut(v) else {
            return Ok(f64::INFINITY);
        };
        if st.stamp < base {
            st.penalty = penalty_of(v, class(v))?;
            st.stamp = base;
            st.has_bound = false;
        }
        Ok(st.penalty)
    }

    /// One A* run. `FALLBACK = false` (run 1): blocked nodes are skipped and the key is
    /// `g + h`. `FALLBACK = true` (run 2): blocked nodes cost one outage and their motion term,
    /// and the key is `(outages + outage_bound, g + h)` ordered lexicographically (the bound
    /// is an admissible, consistent outage heuristic; 0 is one).
    fn run<const FALLBACK: bool, B: Fn(usize) -> u32, K: Fn(usize) -> f64>(
        &mut self,
        ctx: &RunCtx,
        bounds: &RunBounds<'_, B, K>,
        start: usize,
        class: &mut impl FnMut(usize) -> NodeClass,
        on_expand: &mut impl FnMut(usize),
        budget: &mut usize,
    ) -> Result<RunOutcome, SearchError> {
        let RunBounds {
            outage: outage_bound,
            cost: cost_bound,
            floor: outage_floor,
        } = *bounds;
        let base = self.base;
        // With a floor the keys are admissible but not consistent, so a closed node may still
        // get a better label, and is then opened again.
        let reopen = FALLBACK && outage_floor > 0;
        let open = base + if FALLBACK { 3 } else { 1 };
        let closed = open + 1;
        let Some(hood) = self.hood.as_ref() else {
            return Ok(RunOutcome::Exhausted);
        };
        let nodes = &mut self.nodes[..];
        let outages = &mut self.outages[..];
        let heap = &mut self.open_list;
        heap.clear();

        let (start_c, _) = hood.coords_and_mask(start);
        let start_h = ctx.heuristic(start_c.map(|c| c as i64));
        if let Some(st) = nodes.get_mut(start) {
            // The start is closed before any relaxation, so its class (never asked, possibly
            // stale in `penalty`) is never read.
            st.g = 0.0;
            st.parent_move = NO_MOVE;
            st.stamp = open;
        }
        if FALLBACK && let Some(o) = outages.get_mut(start) {
            *o = 0;
        }
        let start_o = if FALLBACK {
            outage_bound(start).max(outage_floor)
        } else {
            0
        };
        heap.push::<FALLBACK>(start_o, start_h, 0.0, start as u32);

        while let Some(u) = heap.pop::<FALLBACK>() {
            let u = u as usize;
            let Some(su) = nodes.get_mut(u) else { continue };
            if su.stamp == closed {
                continue; // stale duplicate (lazy deletion)
            }
            su.stamp = closed;
            on_expand(u);
            if u == ctx.goal {
                return Ok(RunOutcome::Found);
            }
            if *budget == 0 {
                return Err(SearchError::BudgetExhausted);
            }
            *budget -= 1;
            let g_u = su.g;
            let o_u = if FALLBACK {
                outages.get(u).copied().unwrap_or(0)
            } else {
                0
            };
            let (c, mut mask) = hood.coords_and_mask(u);
            let c = c.map(|c| c as i64);
            while mask != 0 {
                let k = mask.trailing_zeros() as usize;
                mask &= mask - 1;
                let mv = &hood.moves[k];
                let v = u.wrapping_add_signed(mv.delta);
                let Some(sv) = nodes.get_mut(v) else { continue };
                if sv.stamp == closed && !reopen {
                    continue;
                }
                if sv.stamp < base {
                    sv.penalty = penalty_of(v, class(v))?;
                    sv.stamp = base;
                    sv.has_bound = false;
                }
                if sv.penalty == CLOSED {
                    continue;
                }
                let (step, o_v) = if sv.penalty == f64::INFINITY {
                    if !FALLBACK {
                        continue;
                    }
                    (ctx.move_cost[k], o_u + 1)
                } else {
                    (ctx.move_cost[k] + sv.penalty, o_u)
                };
                let g_v = g_u + step;
                if !FALLBACK && sv.stamp != open && cost_bound(v) == f64::INFINITY {
                    // No feasible path from `v` reaches the goal.
                    continue;
                }
                let labelled = sv.stamp == open || sv.stamp == closed;
                let better = !labelled
                    || if FALLBACK {
                        (o_v, g_v) < (outages.get(v).copied().unwrap_or(0), sv.g)
                    } else {
                        g_v < sv.g
                    };
                if !better {
                    continue;
                }
                sv.g = g_v;
                sv.parent_move = k as u8;
                sv.stamp = open;
                if FALLBACK && let Some(o) = outages.get_mut(v) {
                    *o = o_v;
                }
                let mut h = ctx.heuristic([c[0] + mv.d[0], c[1] + mv.d[1], c[2] + mv.d[2]]);
                if !FALLBACK {
                    h = h.max(cost_bound(v));
                }
                let key_o = if FALLBACK {
                    // A node is often labelled more than once; its bound is computed once.
                    let b = if sv.has_bound {
                        u32::from(sv.bound)
                    } else {
                        let b = outage_bound(v);
                        if let Ok(kept) = u16::try_from(b) {
                            sv.bound = kept;
                            sv.has_bound = true;
                        }
                        b
                    };
                    o_v.saturating_add(b).max(outage_floor)
                } else {
                    0
                };
                heap.push::<FALLBACK>(key_o, g_v + h, g_v, v as u32);
            }
        }
        Ok(RunOutcome::Exhausted)
    }

    /// Follows the parent moves back from the goal of the run just finished.
    fn reconstruct(&self, lattice: &Lattice, start: usize, goal: usize, feasible: bool) -> Path {
        let mut nodes = vec![goal];
        let mut v = goal;
        if let Some(hood) = self.hood.as_ref() {
            // A path visits each node at most once: the bound only guards against corruption.
            while v != start && nodes.len() <= self.nodes.len() {
                let Some(mv) = self
                    .nodes
                    .get(v)
                    .and_then(|st| hood.moves.get(st.parent_move as usize))
                else {
                    break;
                };
                v = v.wrapping_add_signed(-mv.delta);
                nodes.push(v);
            }
        }
        nodes.reverse();
        let length_m = nodes
            .windows(2)
            .filter_map(|w| lattice.distance_m(w[0], w[1]))
            .sum();
        let cost = self.nodes.get(goal).map_or(0.0, |st| st.g);
        let outage_nodes = if feasible {
            0
        } else {
            self.outages.get(goal).map_or(0, |&o| o as usize)
        };
        Path {
            nodes,
            cost,
            length_m,
            outage_nodes,
            feasible,
        }
    }
}

/// The distance table of `lattice`'s shape: the last one made, shared by every searcher of
/// the process while the shape stays the same (a plan makes several route planners on one
/// lattice, each with its searcher), else a new one.
fn shared_distances(lattice: &Lattice) -> std::sync::Arc<LatticeDistances> {
    static LAST: std::sync::Mutex<Option<std::sync::Arc<LatticeDistances>>> =
        std::sync::Mutex::new(None);
    let mut last = LAST.lock().unwrap_or_else(|p| p.into_inner());
    match last.as_ref() {
        Some(d) if d.fits(lattice) => d.clone(),
        _ => {
            let d = std::sync::Arc::new(LatticeDistances::new(lattice));
            *last = Some(d.clone());
            d
        }
    }
}

/// The penalty that stands for [`NodeClass::Closed`].
const CLOSED: f64 = f64::NEG_INFINITY;

/// Validates a class and turns it into a penalty (`INFINITY` = blocked, [`CLOSED`] = closed).
#[inline]
fn penalty_of(node: usize, class: NodeClass) -> Result<f64, SearchError> {
    match class {
        NodeClass::Blocked => Ok(f64::INFINITY),
        NodeClass::Closed => Ok(CLOSED),
        NodeClass::Open { penalty } if penalty.is_finite() && penalty >= 0.0 => Ok(penalty + 0.0),
        NodeClass::Open { penalty } => Err(SearchError::BadPenalty { node, penalty }),
    }
}

#[cfg(test)]
#[path = "searcher_tests.rs"]
mod tests;
