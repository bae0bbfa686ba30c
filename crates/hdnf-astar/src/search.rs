//! The search API: node classes, paths, errors, and the one-call [`astar`].

use std::fmt;

use crate::lattice::{Lattice, LatticeError};
use crate::searcher::Searcher;

/// The C2 class of a node, supplied lazily by the caller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NodeClass {
    /// `S < Γ_ctrl`: never entered by the feasible search; entered by the fallback search at
    /// one outage each, with only the motion term as cost.
    Blocked,
    /// Closed airspace (a no-fly zone): never entered by either search. A closed start is
    /// left; a closed goal is [`SearchError::Unreachable`].
    Closed,
    /// Enterable node.
    Open {
        /// Communication penalty `λ_out·Ψ(S)` added when the node is entered; finite and ≥ 0.
        penalty: f64,
    },
}

/// A path returned by the search.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    /// Node indices from the start to the goal, both included (`[start]` when they coincide).
    pub nodes: Vec<usize>,
    /// `Σ (move_weight_per_m · length_m(move) + penalty(entered node))` over the moves, summed
    /// from the start; the start node's penalty is not counted, blocked nodes count penalty 0.
    pub cost: f64,
    /// Total metric length of the moves, metres.
    pub length_m: f64,
    /// Number of [`NodeClass::Blocked`] nodes entered (0 when `feasible`).
    pub outage_nodes: usize,
    /// `true` when the path enters no blocked node (it is then cost-optimal among such paths);
    /// `false` when no such path exists and this is the fallback path, which minimises
    /// `outage_nodes` first and the cost second.
    pub feasible: bool,
}

/// Why a search returned no path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SearchError {
    /// The lattice is invalid.
    Lattice(LatticeError),
    /// `start` is not a node index of the lattice.
    StartOutOfRange {
        /// The given start index.
        start: usize,
        /// Number of nodes of the lattice.
        len: usize,
    },
    /// `goal` is not a node index of the lattice.
    GoalOutOfRange {
        /// The given goal index.
        goal: usize,
        /// Number of nodes of the lattice.
        len: usize,
    },
    /// `move_weight_per_m` is negative, infinite or NaN.
    BadMoveWeight {
        /// The given weight.
        move_weight_per_m: f64,
    },
    /// The class closure returned an `Open` penalty that is negative, infinite or NaN.
    BadPenalty {
        /// The node whose class was asked.
        node: usize,
        /// The returned penalty.
        penalty: f64,
    },
    /// The goal cannot be reached at all, even through blocked nodes (this happens only when
    /// `min_horizontal_layer >= nz` and the goal is in another column).
    Unreachable {
        /// The start index.
        start: usize,
        /// The goal index.
        goal: usize,
    },
    /// The search expanded [`FallbackHint::max_expansions`] nodes without reaching the goal.
    BudgetExhausted,
}

impl fmt::Display for SearchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SearchError::Lattice(e) => write!(f, "{e}"),
            SearchError::StartOutOfRange { start, len } => {
                write!(
                    f,
                    "start node {start} is out of range (lattice has {len} nodes)"
                )
            }
            SearchError::GoalOutOfRange { goal, len } => {
                write!(
                    f,
                    "goal node {goal} is out of range (lattice has {len} nodes)"
                )
            }
            SearchError::BadMoveWeight { move_weight_per_m } => write!(
                f,
                "move_weight_per_m = {move_weight_per_m} must be finite and non-negative"
            ),
            SearchError::BadPenalty { node, penalty } => write!(
                f,
                "penalty {penalty} of node {node} must be finite and non-negative"
            ),
            SearchError::BudgetExhausted => write!(f, "the search ran out of its expansion budget"),
            SearchError::Unreachable { start, goal } => {
                write!(
                    f,
                    "goal node {goal} cannot be reached from start node {start}"
                )
            }
        }
    }
}

impl std::error::Error for SearchError {}

impl From<LatticeError> for SearchError {
    fn from(e: LatticeError) -> Self {
        SearchError::Lattice(e)
    }
}

/// Runs one search with a fresh [`Searcher`]. Prefer a reused [`Searcher`] when planning many
/// paths on the same lattice: its scratch arrays are allocated once.
///
/// See [`Searcher::search`] for the arguments, the result and the errors.
///
/// ```
/// use hdnf_astar::{astar, Lattice, NodeClass};
/// // A 3×3 single-layer map with a wall in the middle column except at the bottom row.
/// let lattice = Lattice::new(3, 3, 1, [1.0; 3], 0)?;
/// let wall = [lattice.index(1, 0, 0), lattice.index(1, 1, 0)];
/// let class = |v: usize| {
///     if wall.contains(&Some(v)) { NodeClass::Blocked } else { NodeClass::Open { penalty: 0.0 } }
/// };
/// let (start, goal) = (lattice.index(0, 0, 0).ok_or("s")?, lattice.index(2, 0, 0).ok_or("g")?);
/// let path = astar(&lattice, start, goal, 1.0, class)?;
/// assert!(path.feasible);
/// assert!((path.cost - (2.0 + 2.0 * 2f64.sqrt())).abs() < 1e-12); // down, across, up
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn astar(
    lattice: &Lattice,
    start: usize,
    goal: usize,
    move_weight_per_m: f64,
    class: impl FnMut(usize) -> NodeClass,
) -> Result<Path, SearchError> {
    Searcher::new(lattice).search(lattice, start, goal, move_weight_per_m, class)
}
