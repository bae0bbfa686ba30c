//! Communication-aware A* on a 3D lattice (SPEC §10, paper Algorithm "3D Communication-Aware
//! A* Planner").
//!
//! The search graph is a regular `nx × ny × nz` lattice of cell-nodes with the 26-neighbourhood.
//! Horizontal moves (any move with a non-zero x or y component) are allowed only when **both**
//! endpoints lie at or above [`Lattice::min_horizontal_layer`]; pure vertical moves are allowed
//! everywhere.
//!
//! Every node has a C2 class ([`NodeClass`]) that the caller supplies lazily through a closure:
//! the search asks only for nodes it considers entering, and asks at most once per node per
//! search call (the answer is cached in the [`Searcher`]), so the caller may compute SINR on
//! demand.
//!
//! * The step cost into node `v` is `move_weight_per_m · ‖Δ‖ + penalty(v)`, where `‖Δ‖` is the
//!   metric length of the move and `penalty(v) = λ_out·Ψ(S(v))` is the caller's penalty.
//! * The heuristic is `move_weight_per_m` times the length of the shortest path from `v` to the
//!   goal on the lattice with no blocked node (the horizontal rule kept;
//!   [`LatticeDistances::to_goal`]): admissible and consistent, because every penalty is
//!   non-negative and the real graph is a subgraph of that one. It is much tighter than the
//!   straight-line distance: lattice paths are up to 8 % longer than the straight line, they must
//!   climb to the horizontal layer and come down, and with the Euclidean heuristic the search had
//!   to fill that whole gap around long legs.
//! * [`NodeClass::Blocked`] nodes (`S < Γ_ctrl`) are never entered by the feasible search. When
//!   no path avoids them, the search falls back to the path that first minimises the number of
//!   blocked nodes entered and then the cost (a blocked node costs only its motion term), and
//!   marks it infeasible. Its costs are compared to a relative 2⁻³⁶, and costs that close go
//!   to the deeper node: across a dead zone many paths cost the same but for rounding, and
//!   ordered by their rounding the search filled the zone (`Searcher`'s open list).
//!
//! ```
//! use hdnf_astar::{astar, Lattice, NodeClass};
//!
//! // 3 cells along x, 2 layers; horizontal moves only on layer 1 and above.
//! let lattice = Lattice::new(3, 1, 2, [10.0, 10.0, 5.0], 1)?;
//! let start = lattice.index(0, 0, 0).ok_or("start")?;
//! let goal = lattice.index(2, 0, 0).ok_or("goal")?;
//! let path = astar(&lattice, start, goal, 1.0, |_node| NodeClass::Open { penalty: 0.0 })?;
//! // Climb 5 m, fly 2 × 10 m on layer 1, descend 5 m.
//! assert!(path.feasible);
//! assert_eq!(path.nodes.len(), 5);
//! assert!((path.cost - 30.0).abs() < 1e-12);
//! assert!((path.length_m - 30.0).abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]

/// Largest number of nodes a lattice may have: node indices are stored as `u32` in the search
/// state.
pub const MAX_NODES: usize = u32::MAX as usize - 1;

/// Number of moves in the 26-neighbourhood.
pub(crate) const N_MOVES: usize = 26;

mod bounds;
mod lattice;
mod neighbourhood;
mod search;
mod searcher;

pub use bounds::{ColumnCostToGo, OutagesToGo};
pub use lattice::{Lattice, LatticeDistances, LatticeError};
pub use neighbourhood::Neighbourhood;
pub use search::{NodeClass, Path, SearchError, astar};
pub use searcher::{FallbackHint, SearchSpec, Searcher};
