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
//!   marks it infeasible.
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

use std::cmp::{Ordering, Reverse};
use std::collections::BinaryHeap;
use std::fmt;

/// Largest number of nodes a lattice may have: node indices are stored as `u32` in the search
/// state.
pub const MAX_NODES: usize = u32::MAX as usize - 1;

/// Number of moves in the 26-neighbourhood.
const N_MOVES: usize = 26;

// ---------------------------------------------------------------------------------------------
// Lattice
// ---------------------------------------------------------------------------------------------

/// A regular 3D lattice of cell-nodes.
///
/// Node `(ix, iy, iz)` has index `ix + nx·(iy + ny·iz)` (x fastest) and sits at
/// `(ix·dx, iy·dy, iz·dz)` metres relative to node 0, where `[dx, dy, dz] = cell_m`.
///
/// The fields are public so that a lattice can be built literally; [`Lattice::new`] and
/// [`Lattice::validate`] check them, and every search validates the lattice it is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lattice {
    /// Number of cells along x (≥ 1).
    pub nx: usize,
    /// Number of cells along y (≥ 1).
    pub ny: usize,
    /// Number of altitude layers (≥ 1); layer 0 is the ground layer.
    pub nz: usize,
    /// Node spacing `[dx, dy, dz]` in metres (each finite and > 0).
    pub cell_m: [f64; 3],
    /// Horizontal moves are allowed only when both endpoints have `iz >= min_horizontal_layer`;
    /// pure vertical moves are allowed everywhere. A value `>= nz` forbids horizontal moves.
    pub min_horizontal_layer: usize,
}

/// Why a [`Lattice`] is unusable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LatticeError {
    /// One of `nx`, `ny`, `nz` is zero.
    EmptyDimension {
        /// The three dimensions as given.
        dims: [usize; 3],
    },
    /// `nx·ny·nz` overflows or exceeds [`MAX_NODES`].
    TooManyNodes {
        /// The three dimensions as given.
        dims: [usize; 3],
    },
    /// A cell spacing is not finite or not strictly positive.
    BadCellSize {
        /// Axis of the offending spacing (0 = x, 1 = y, 2 = z).
        axis: usize,
        /// The offending spacing, metres.
        cell_m: f64,
    },
}

impl fmt::Display for LatticeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LatticeError::EmptyDimension { dims } => {
                write!(f, "lattice dimensions {dims:?} must all be at least 1")
            }
            LatticeError::TooManyNodes { dims } => {
                write!(
                    f,
                    "lattice dimensions {dims:?} give more than {MAX_NODES} nodes"
                )
            }
            LatticeError::BadCellSize { axis, cell_m } => write!(
                f,
                "lattice cell_m[{axis}] = {cell_m} must be finite and greater than 0"
            ),
        }
    }
}

impl std::error::Error for LatticeError {}

impl Lattice {
    /// Builds and validates a lattice (see the field docs for the rules).
    ///
    /// ```
    /// use hdnf_astar::Lattice;
    /// let lattice = Lattice::new(100, 100, 21, [50.0, 50.0, 10.0], 3)?;
    /// assert_eq!(lattice.len(), 210_000);
    /// assert!(Lattice::new(0, 1, 1, [1.0; 3], 0).is_err());
    /// # Ok::<(), hdnf_astar::LatticeError>(())
    /// ```
    pub fn new(
        nx: usize,
        ny: usize,
        nz: usize,
        cell_m: [f64; 3],
        min_horizontal_layer: usize,
    ) -> Result<Self, LatticeError> {
        let lattice = Lattice {
            nx,
            ny,
            nz,
            cell_m,
            min_horizontal_layer,
        };
        lattice.validate()?;
        Ok(lattice)
    }

    /// Checks the dimensions (each ≥ 1, at most [`MAX_NODES`] nodes) and the cell sizes (finite,
    /// > 0).
    pub fn validate(&self) -> Result<(), LatticeError> {
        let dims = [self.nx, self.ny, self.nz];
        if dims.contains(&0) {
            return Err(LatticeError::EmptyDimension { dims });
        }
        match self
            .nx
            .checked_mul(self.ny)
            .and_then(|n| n.checked_mul(self.nz))
        {
            Some(n) if n <= MAX_NODES => {}
            _ => return Err(LatticeError::TooManyNodes { dims }),
        }
        for (axis, &cell_m) in self.cell_m.iter().enumerate() {
            if !(cell_m.is_finite() && cell_m > 0.0) {
                return Err(LatticeError::BadCellSize { axis, cell_m });
            }
        }
        Ok(())
    }

    /// Number of nodes, `nx·ny·nz` (saturating at `usize::MAX` for absurd dimensions, which
    /// [`Lattice::validate`] rejects).
    pub fn len(&self) -> usize {
        self.nx.saturating_mul(self.ny).saturating_mul(self.nz)
    }

    /// `true` when the lattice has no node (some dimension is zero).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Index of node `(ix, iy, iz)`, or `None` when a coordinate is out of range.
    ///
    /// ```
    /// use hdnf_astar::Lattice;
    /// let lattice = Lattice::new(4, 3, 2, [1.0; 3], 0)?;
    /// assert_eq!(lattice.index(1, 2, 1), Some(1 + 4 * (2 + 3 * 1)));
    /// assert_eq!(lattice.index(4, 0, 0), None);
    /// # Ok::<(), hdnf_astar::LatticeError>(())
    /// ```
    pub fn index(&self, ix: usize, iy: usize, iz: usize) -> Option<usize> {
        if ix < self.nx && iy < self.ny && iz < self.nz {
            Some(ix + self.nx * (iy + self.ny * iz))
        } else {
            None
        }
    }

    /// Coordinates `(ix, iy, iz)` of node `idx`, or `None` when `idx >= len()`.
    ///
    /// ```
    /// use hdnf_astar::Lattice;
    /// let lattice = Lattice::new(4, 3, 2, [1.0; 3], 0)?;
    /// assert_eq!(lattice.coords(23), Some((3, 2, 1)));
    /// assert_eq!(lattice.coords(24), None);
    /// # Ok::<(), hdnf_astar::LatticeError>(())
    /// ```
    pub fn coords(&self, idx: usize) -> Option<(usize, usize, usize)> {
        if idx >= self.len() {
            return None;
        }
        let layer = self.nx * self.ny;
        let iz = idx / layer;
        let rem = idx - iz * layer;
        let iy = rem / self.nx;
        Some((rem - iy * self.nx, iy, iz))
    }

    /// Euclidean distance in metres between nodes `a` and `b`, or `None` when either is out of
    /// range. (The search's heuristic is the tighter [`LatticeDistances`].)
    pub fn distance_m(&self, a: usize, b: usize) -> Option<f64> {
        let (ax, ay, az) = self.coords(a)?;
        let (bx, by, bz) = self.coords(b)?;
        Some(metric_length_m(
            self.cell_m,
            diff(ax, bx),
            diff(ay, by),
            diff(az, bz),
        ))
    }

    /// Calls `out(v, length_m)` for every neighbour `v` of `idx` reachable in one move (the
    /// 26-neighbourhood restricted by the lattice bounds and the horizontal rule), with the
    /// metric length of the move in metres. Does nothing when `idx` is out of range.
    ///
    /// This is a plain, unoptimised enumeration (kept independent of the search's precomputed
    /// tables); see [`Neighbourhood`] for the fast one. Both yield bit-identical lengths.
    ///
    /// ```
    /// use hdnf_astar::Lattice;
    /// let lattice = Lattice::new(3, 3, 3, [1.0; 3], 0)?;
    /// let mut count = 0;
    /// lattice.neighbours(lattice.index(1, 1, 1).ok_or("centre")?, &mut |_v, _len_m| count += 1);
    /// assert_eq!(count, 26);
    /// // Below min_horizontal_layer only vertical moves exist.
    /// let lattice = Lattice::new(3, 3, 3, [1.0; 3], 2)?;
    /// let mut count = 0;
    /// lattice.neighbours(lattice.index(1, 1, 1).ok_or("centre")?, &mut |_v, _len_m| count += 1);
    /// assert_eq!(count, 2);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn neighbours(&self, idx: usize, out: &mut impl FnMut(usize, f64)) {
        let Some((ix, iy, iz)) = self.coords(idx) else {
            return;
        };
        for dz in -1i64..=1 {
            for dy in -1i64..=1 {
                for dx in -1i64..=1 {
                    if dx == 0 && dy == 0 && dz == 0 {
                        continue;
                    }
                    let (Some(vx), Some(vy), Some(vz)) = (
                        ix.checked_add_signed(dx as isize),
                        iy.checked_add_signed(dy as isize),
                        iz.checked_add_signed(dz as isize),
                    ) else {
                        continue;
                    };
                    let horizontal = dx != 0 || dy != 0;
                    if horizontal && iz.min(vz) < self.min_horizontal_layer {
                        continue;
                    }
                    if let Some(v) = self.index(vx, vy, vz) {
                        out(v, metric_length_m(self.cell_m, dx, dy, dz));
                    }
                }
            }
        }
    }
}

/// Shortest-path lengths on the empty lattice: every node open, every move of the
/// 26-neighbourhood allowed (no horizontal rule), by displacement in cells. A lower bound on the
/// length of every path of a [`Lattice`], and the search's heuristic.
///
/// Computed once per lattice shape by dynamic programming over the displacements (an optimal
/// path on the empty lattice only needs moves whose components share the signs of the
/// displacement), with the same move lengths as the search, then scaled by `1 − 10⁻¹²` so that
/// rounding can never make it exceed a real path's summed length.
///
/// ```
/// use hdnf_astar::{Lattice, LatticeDistances};
/// let lattice = Lattice::new(10, 10, 3, [50.0, 50.0, 10.0], 0)?;
/// let d = LatticeDistances::new(&lattice);
/// // 3 cells east and 1 north: one diagonal and two straight moves.
/// let want = (50.0f64.powi(2) * 2.0).sqrt() + 2.0 * 50.0;
/// assert!((d.get(3, 1, 0) - want).abs() < 1e-9);
/// // Never shorter than the straight line.
/// assert!(d.get(3, 1, 0) >= (150.0f64.powi(2) + 50.0f64.powi(2)).sqrt());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct LatticeDistances {
    nx: usize,
    ny: usize,
    cell_m: [f64; 3],
    min_horizontal_layer: usize,
    table: Vec<f64>,
}

impl LatticeDistances {
    /// The table for a lattice's shape (`nx × ny × nz` displacements).
    pub fn new(lattice: &Lattice) -> LatticeDistances {
        let (nx, ny, nz) = (lattice.nx.max(1), lattice.ny.max(1), lattice.nz.max(1));
        let moves: Vec<([usize; 3], f64)> = (1..8usize)
            .map(|m| {
                let d = [m & 1, (m >> 1) & 1, (m >> 2) & 1];
                (
                    d,
                    metric_length_m(lattice.cell_m, d[0] as i64, d[1] as i64, d[2] as i64),
                )
            })
            .collect();
        let mut table = vec![f64::INFINITY; nx * ny * nz];
        table[0] = 0.0;
        for z in 0..nz {
            for y in 0..ny {
                for x in 0..nx {
                    let i = x + nx * (y + ny * z);
                    for &(d, len) in &moves {
                        if x >= d[0] && y >= d[1] && z >= d[2] {
                            let j = (x - d[0]) + nx * ((y - d[1]) + ny * (z - d[2]));
                            let v = table[j] + len;
                            if v < table[i] {
                                table[i] = v;
                            }
                        }
                    }
                }
            }
        }
        for v in &mut table {
            *v *= 1.0 - 1e-12;
        }
        LatticeDistances {
            nx,
            ny,
            cell_m: lattice.cell_m,
            min_horizontal_layer: lattice.min_horizontal_layer,
            table,
        }
    }

    /// The search's heuristic, metres: the shortest path from node coordinates `c` to `goal` on
    /// the lattice with the horizontal rule but no blocked node. To change column a path first
    /// climbs to the horizontal layer `m` (if below it), crosses at or above it, and comes down
    /// to the goal: `(a − z)·Δz + D(Δx, Δy, |a − b|) + (b − z_goal)·Δz` with `a = max(z, m)`,
    /// `b = max(z_goal, m)`. It is an exact distance on a graph that contains every real path,
    /// so it is admissible and consistent, and it no longer lets a path leave the ground at a
    /// diagonal for free.
    #[inline]
    pub fn to_goal(&self, c: [i64; 3], goal: [i64; 3]) -> f64 {
        let (dx, dy) = (
            c[0].abs_diff(goal[0]) as usize,
            c[1].abs_diff(goal[1]) as usize,
        );
        if dx == 0 && dy == 0 {
            return self.get(0, 0, c[2].abs_diff(goal[2]) as usize);
        }
        let m = self.min_horizontal_layer as i64;
        let (a, b) = (c[2].max(m), goal[2].max(m));
        let vertical = ((a - c[2]) + (b - goal[2])) as f64 * self.cell_m[2] * (1.0 - 1e-12);
        vertical + self.get(dx, dy, a.abs_diff(b) as usize)
    }

    /// The shortest empty-lattice path length for a displacement of `(dx, dy, dz)` cells (in
    /// absolute value), metres; `INFINITY` outside the lattice's shape.
    #[inline]
    pub fn get(&self, dx: usize, dy: usize, dz: usize) -> f64 {
        if dx >= self.nx || dy >= self.ny {
            return f64::INFINITY;
        }
        self.table
            .get(dx + self.nx * (dy + self.ny * dz))
            .copied()
            .unwrap_or(f64::INFINITY)
    }

    /// [`Self::to_goal`] between nodes `a` and `b` of `lattice` (which must have this table's
    /// shape), metres; `None` when either is out of range.
    pub fn between(&self, lattice: &Lattice, a: usize, b: usize) -> Option<f64> {
        let (ax, ay, az) = lattice.coords(a)?;
        let (bx, by, bz) = lattice.coords(b)?;
        Some(self.to_goal(
            [ax as i64, ay as i64, az as i64],
            [bx as i64, by as i64, bz as i64],
        ))
    }

    fn fits(&self, lattice: &Lattice) -> bool {
        self.nx == lattice.nx.max(1)
            && self.ny == lattice.ny.max(1)
            && self.min_horizontal_layer == lattice.min_horizontal_layer
            && self.table.len() == self.nx * self.ny * lattice.nz.max(1)
            && self.cell_m == lattice.cell_m
    }
}

/// Signed difference `a − b` of two coordinates.
#[inline]
fn diff(a: usize, b: usize) -> i64 {
    a as i64 - b as i64
}

/// Metric length of the lattice displacement `(dx, dy, dz)` (in cells), metres. Every length and
/// every heuristic value in this crate goes through this one function, so they agree bit for bit.
#[inline]
fn metric_length_m(cell_m: [f64; 3], dx: i64, dy: i64, dz: i64) -> f64 {
    let x = dx as f64 * cell_m[0];
    let y = dy as f64 * cell_m[1];
    let z = dz as f64 * cell_m[2];
    (x * x + y * y + z * z).sqrt()
}

// ---------------------------------------------------------------------------------------------
// Precomputed neighbourhood
// ---------------------------------------------------------------------------------------------

/// One move of the 26-neighbourhood.
#[derive(Debug, Clone, Copy)]
struct Move {
    /// Index offset of the move.
    delta: isize,
    /// Cell displacement.
    d: [i64; 3],
    /// Metric length, metres.
    len_m: f64,
}

/// The 26-neighbourhood of a [`Lattice`] with precomputed index offsets, lengths and validity
/// masks: enumerating a node's neighbours costs two integer divisions and one bit-scan per
/// neighbour. [`Searcher`] uses it internally; it is public so that other searches (the
/// benchmark's `pathfinding` baseline, for one) can use exactly the same successors.
///
/// ```
/// use hdnf_astar::{Lattice, Neighbourhood};
/// let lattice = Lattice::new(3, 3, 3, [50.0, 50.0, 10.0], 1)?;
/// let hood = Neighbourhood::new(&lattice)?;
/// let (mut fast, mut plain) = (Vec::new(), Vec::new());
/// hood.for_each(13, |v, len_m| fast.push((v, len_m)));
/// lattice.neighbours(13, &mut |v, len_m| plain.push((v, len_m)));
/// fast.sort_by_key(|&(v, _)| v);
/// plain.sort_by_key(|&(v, _)| v);
/// assert_eq!(fast, plain);
/// # Ok::<(), hdnf_astar::LatticeError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Neighbourhood {
    lattice: Lattice,
    moves: [Move; N_MOVES],
    /// Per axis, indexed by `can_decrease | can_increase << 1`: the moves allowed on that axis.
    axis_mask: [[u32; 4]; 3],
    /// Indexed by 0 = below `min_horizontal_layer`, 1 = at it, 2 = above it.
    layer_mask: [u32; 3],
}

impl Neighbourhood {
    /// Precomputes the neighbourhood of a (validated) lattice.
    pub fn new(lattice: &Lattice) -> Result<Self, LatticeError> {
        lattice.validate()?;
        let stride = [
            1isize,
            lattice.nx as isize,
            (lattice.nx * lattice.ny) as isize,
        ];
        let mut moves = [Move {
            delta: 0,
            d: [0; 3],
            len_m: 0.0,
        }; N_MOVES];
        let mut axis_mask = [[0u32; 4]; 3];
        let mut layer_mask = [0u32; 3];
        let mut k = 0;
        for dz in -1i64..=1 {
            for dy in -1i64..=1 {
                for dx in -1i64..=1 {
                    if dx == 0 && dy == 0 && dz == 0 {
                        continue;
                    }
                    let d = [dx, dy, dz];
                    let bit = 1u32 << k;
                    moves[k] = Move {
                        delta: dx as isize * stride[0]
                            + dy as isize * stride[1]
                            + dz as isize * stride[2],
                        d,
                        len_m: metric_length_m(lattice.cell_m, dx, dy, dz),
                    };
                    for (axis, masks) in axis_mask.iter_mut().enumerate() {
                        for (class, mask) in masks.iter_mut().enumerate() {
                            let can_decrease = class & 1 != 0;
                            let can_increase = class & 2 != 0;
                            let ok = match d[axis] {
                                -1 => can_decrease,
                                1 => can_increase,
                                _ => true,
                            };
                            if ok {
                                *mask |= bit;
                            }
                        }
                    }
                    let horizontal = dx != 0 || dy != 0;
                    if !horizontal {
                        layer_mask[0] |= bit;
                    }
                    if !horizontal || dz >= 0 {
                        layer_mask[1] |= bit;
                    }
                    layer_mask[2] |= bit;
                    k += 1;
                }
            }
        }
        Ok(Neighbourhood {
            lattice: *lattice,
            moves,
            axis_mask,
            layer_mask,
        })
    }

    /// The lattice this neighbourhood was built for.
    pub fn lattice(&self) -> &Lattice {
        &self.lattice
    }

    /// Coordinates of `idx` (which must be `< len`, checked by the callers) and the bit mask of
    /// its allowed moves.
    #[inline]
    fn coords_and_mask(&self, idx: usize) -> ([usize; 3], u32) {
        let l = &self.lattice;
        // Node indices fit in u32 (validated), and u32 division is cheaper than u64 division.
        let (nx, layer) = (l.nx as u32, (l.nx * l.ny) as u32);
        let i = idx as u32;
        let iz = i / layer;
        let rem = i - iz * layer;
        let iy = rem / nx;
        let ix = rem - iy * nx;
        let c = [ix as usize, iy as usize, iz as usize];
        let class = |c: usize, n: usize| (c > 0) as usize | ((c + 1 < n) as usize) << 1;
        let h = match c[2].cmp(&l.min_horizontal_layer) {
            Ordering::Less => 0,
            Ordering::Equal => 1,
            Ordering::Greater => 2,
        };
        let mask = self.axis_mask[0][class(c[0], l.nx)]
            & self.axis_mask[1][class(c[1], l.ny)]
            & self.axis_mask[2][class(c[2], l.nz)]
            & self.layer_mask[h];
        (c, mask)
    }

    /// Calls `out(v, length_m)` for every neighbour `v` of `idx`, exactly as
    /// [`Lattice::neighbours`] does (possibly in another order). Does nothing when `idx` is out
    /// of range.
    #[inline]
    pub fn for_each(&self, idx: usize, mut out: impl FnMut(usize, f64)) {
        if idx >= self.lattice.len() {
            return;
        }
        let (_, mut mask) = self.coords_and_mask(idx);
        while mask != 0 {
            let k = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            let mv = &self.moves[k];
            out(idx.wrapping_add_signed(mv.delta), mv.len_m);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Outages to go
// ---------------------------------------------------------------------------------------------

/// A lower bound on the blocked nodes that a path from each node to a goal still enters, for
/// the fallback run of [`Searcher::search_with_outage_bound`]: exact near the goal, and a
/// constant cap beyond.
///
/// [`OutagesToGo::run`] runs a 0-1 BFS backwards from the goal (moves are symmetric, and
/// entering `v` costs `[v blocked]`), settling nodes in order of their count. It stops when
/// it has settled `max_nodes` nodes, or `max_level0` nodes at count 0 (the goal lies in a
/// large open region, where the bound would be 0 anyway). So a leg that ends in a small dead
/// zone gets the exact count near its end for the price of that zone. With `L` the smallest
/// count among the nodes not settled, the bound is `min(d(v), L)`, where `d(v)` is the BFS
/// distance so far (`u32::MAX` for a node not reached). It is admissible, because every node
/// not settled has a true count of at least `L`, and consistent, because the exact count is,
/// and capping it at `L` keeps it so.
///
/// ```
/// use hdnf_astar::{Lattice, Neighbourhood, OutagesToGo};
///
/// // A 5 × 1 × 1 strip, horizontal moves allowed; cells 1 and 2 are blocked.
/// let lattice = Lattice::new(5, 1, 1, [10.0, 10.0, 10.0], 0)?;
/// let hood = Neighbourhood::new(&lattice)?;
/// let mut field = OutagesToGo::default();
/// field.run(&hood, 4, |v| v == 1 || v == 2, usize::MAX, usize::MAX);
/// assert_eq!((0..5).map(|v| field.at(v)).collect::<Vec<_>>(), [2, 1, 0, 0, 0]);
/// // Settling at most three nodes (4, 3 and 2, all at count 0): 1 beyond them.
/// field.run(&hood, 4, |v| v == 1 || v == 2, 3, usize::MAX);
/// assert_eq!((0..5).map(|v| field.at(v)).collect::<Vec<_>>(), [1, 1, 0, 0, 0]);
/// # Ok::<(), hdnf_astar::LatticeError>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct OutagesToGo {
    dist: Vec<u32>,
    settled: Vec<bool>,
    /// The nodes whose `dist` is set, to reset them for the next run.
    reached: Vec<u32>,
    deque: std::collections::VecDeque<u32>,
    cap: u32,
}

impl OutagesToGo {
    /// The backwards 0-1 BFS from `goal` over the classes `blocked(v)`, stopped after
    /// `max_nodes` settled nodes, or `max_level0` settled at count 0. `blocked` is asked at most
    /// once per node, only for the nodes the BFS settles. The buffers of the last run are
    /// reused.
    pub fn run(
        &mut self,
        hood: &Neighbourhood,
        goal: usize,
        mut blocked: impl FnMut(usize) -> bool,
        max_nodes: usize,
        max_level0: usize,
    ) {
        let len = hood.lattice().len();
        reset_marked(
            &mut self.dist,
            &mut self.settled,
            &mut self.reached,
            len,
            u32::MAX,
        );
        self.deque.clear();
        self.cap = 0;
        if goal >= len {
            return;
        }
        let (dist, settled, reached, deque) = (
            &mut self.dist,
            &mut self.settled,
            &mut self.reached,
            &mut self.deque,
        );
        dist[goal] = 0;
        reached.push(goal as u32);
        deque.push_back(goal as u32);
        let mut count = 0usize;
        while let Some(v) = deque.pop_front() {
            let v = v as usize;
            if settled[v] {
                continue;
            }
            let d = dist[v];
            if count >= max_nodes || (d == 0 && count >= max_level0) {
                // Every node with a count below `d` is settled (0-1 BFS order).
                self.cap = d;
                return;
            }
            settled[v] = true;
            count += 1;
            let w = u32::from(blocked(v));
            let next = d + w;
            hood.for_each(v, |u, _| {
                if !settled[u] && next < dist[u] {
                    if dist[u] == u32::MAX {
                        reached.push(u as u32);
                    }
                    dist[u] = next;
                    if w == 0 {
                        deque.push_front(u as u32);
                    } else {
                        deque.push_back(u as u32);
                    }
                }
            });
        }
        self.cap = u32::MAX;
    }

    /// The bound at node `v` (0 before a run, and out of range).
    #[inline]
    pub fn at(&self, v: usize) -> u32 {
        self.dist.get(v).map_or(0, |&d| d.min(self.cap))
    }
}

/// Makes per-node scratch arrays of `len` entries ready for a new run: resized (and filled with
/// `init` / `false`) when the length differs, else reset only where the last run `reached`.
fn reset_marked<T: Copy>(
    dist: &mut Vec<T>,
    settled: &mut Vec<bool>,
    reached: &mut Vec<u32>,
    len: usize,
    init: T,
) {
    if dist.len() != len {
        *dist = vec![init; len];
        *settled = vec![false; len];
        reached.clear();
    }
    for &v in reached.iter() {
        dist[v as usize] = init;
        settled[v as usize] = false;
    }
    reached.clear();
}

// ---------------------------------------------------------------------------------------------
// Cost to go over the columns
// ---------------------------------------------------------------------------------------------

/// A lower bound on the cost still to come (motion and penalties) from each node to a goal, for
/// the feasible run of [`Searcher::search_runs`]: a Dijkstra search backwards from the goal's
/// column over the lattice's columns, where entering a column costs the horizontal move's
/// motion term plus a lower bound on the penalty of any node of that column at a horizontal
/// layer.
///
/// The distance heuristic alone knows nothing of the penalties. With penalties far smaller
/// than a move's motion term, that leaves every node whose detour costs less than the penalties
/// still to come below the goal's key, and the search fills a band of columns and most layers
/// around long legs. This bound adds the penalties (by column) and the climb and descent that a
/// change of column needs, so the layers above the best ones fall out.
///
/// [`ColumnCostToGo::run`] settles columns in order of their cost until it passes the start's
/// column by a margin, then caps every column not settled at the smallest cost not settled
/// (admissible, because those columns cost at least that, and consistent, as for
/// [`OutagesToGo`]). A column whose `penalty` is `None` (no node at a horizontal layer can be
/// entered) is never entered, so with no such path the bound is infinite, and the feasible run
/// ends at once.
///
/// For a node `v` in column `c` at layer `z`, the bound is
/// `D(c) + w·(Δz·(a − z) + e·|a − b| + Δz·(b − z_goal))` with `a = max(z, m)`,
/// `b = max(z_goal, m)` (in the goal's column, `D` = 0 and at most `w·Δz·|z − z_goal|`): the column cost, the pure vertical
/// climb to the horizontal layer `m`, at least `e` (the smallest extra length of a move that
/// changes layer as it changes column, never more than `Δz`) for each layer between `a` and
/// `b`, and the pure vertical descent to the goal. It is consistent: a horizontal move changes
/// `D` by at most its horizontal motion and the penalty of the node it enters, and the
/// vertical term by at most what the move's length adds to its horizontal length.
///
/// ```
/// use hdnf_astar::{ColumnCostToGo, Lattice, NodeClass, Searcher};
///
/// // 6 × 1 columns, 3 layers, horizontal moves from layer 1; every node costs 1 to enter.
/// let lattice = Lattice::new(6, 1, 3, [10.0, 10.0, 5.0], 1)?;
/// let (start, goal) = (lattice.index(0, 0, 0).ok_or("s")?, lattice.index(5, 0, 0).ok_or("g")?);
/// let mut to_go = ColumnCostToGo::default();
/// to_go.run(&lattice, start, goal, 2.0, |_column| Some(1.0));
/// // Five moves of 10 m at weight 2, four penalties (the goal's column counts none), the
/// // climb and the descent of 5 m each.
/// assert!((to_go.bound(&lattice, start) - (100.0 + 4.0 + 20.0)).abs() < 1e-6);
/// let exact = Searcher::new(&lattice).search(&lattice, start, goal, 2.0, |_| NodeClass::Open { penalty: 1.0 })?;
/// assert!(to_go.bound(&lattice, start) <= exact.cost);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct ColumnCostToGo {
    dist: Vec<f64>,
    settled: Vec<bool>,
    /// The columns whose `dist` is set, to reset them for the next run.
    reached: Vec<u32>,
    heap: BinaryHeap<Reverse<(u64, u32)>>,
    /// The value of every column not settled.
    cap: f64,
    goal: usize,
    move_weight_per_m: f64,
    /// Per layer (below, at and above the horizontal layer) the vertical term, and the same
    /// for the goal's layer; see the type's documentation.
    vertical: Vec<f64>,
    /// The same in the goal's column, where a path may also just climb or come down.
    vertical_goal: Vec<f64>,
    /// Scratch space of [`Self::shadow`].
    shadow_b: Vec<f64>,
    shadow_done: Vec<bool>,
    shadow_touched: Vec<u32>,
}

impl ColumnCostToGo {
    /// The backwards search from `goal`'s column towards `start`'s, with weight
    /// `move_weight_per_m` (`ω_e·η·W_u`) on the horizontal lengths and `penalty(column)` (a
    /// lower bound, ≥ 0, on the penalty of any node of that column at a horizontal layer;
    /// `None` when none of them can be entered). `penalty` is asked at most once per column,
    /// only for the columns the search settles. The buffers of the last run are reused.
    pub fn run(
        &mut self,
        lattice: &Lattice,
        start: usize,
        goal: usize,
        move_weight_per_m: f64,
        mut penalty: impl FnMut(usize) -> Option<f64>,
    ) {
        let columns = lattice.nx * lattice.ny;
        reset_marked(
            &mut self.dist,
            &mut self.settled,
            &mut self.reached,
            columns,
            f64::INFINITY,
        );
        self.heap.clear();
        self.cap = f64::INFINITY;
        self.goal = goal;
        let w = move_weight_per_m + 0.0;
        self.move_weight_per_m = w;
        let (m, cz) = (lattice.min_horizontal_layer, lattice.cell_m[2]);
        let gz = goal / columns.max(1);
        // The smallest extra length that a change of layer adds to a move between columns.
        let extra = [(1, 0), (0, 1), (1, 1)]
            .iter()
            .map(|&(dx, dy)| {
                metric_length_m(lattice.cell_m, dx, dy, 1)
                    - metric_length_m(lattice.cell_m, dx, dy, 0)
            })
            .fold(f64::INFINITY, f64::min)
            .max(0.0);
        // As the distance heuristic: climb to `a = max(z, m)`, change layer to `b = max(z_goal, m)`
        // while crossing (at least `extra` per layer), come down to the goal.
        let b = gz.max(m);
        self.vertical = (0..lattice.nz.max(1))
            .map(|z| {
                let a = z.max(m);
                w * (cz * (a - z) as f64 + extra * a.abs_diff(b) as f64 + cz * (b - gz) as f64)
            })
            .collect();
        // In the goal's column a path may also stay in it.
        self.vertical_goal = self
            .vertical
            .iter()
            .enumerate()
            .map(|(z, &v)| v.min(w * cz * z.abs_diff(gz) as f64))
            .collect();
        if columns == 0 || goal >= lattice.len() || start >= lattice.len() {
            return;
        }
        let (gc, sc) = (goal % columns, start % columns);
        let lens = [
            metric_length_m(lattice.cell_m, 1, 0, 0),
            metric_length_m(lattice.cell_m, 0, 1, 0),
            metric_length_m(lattice.cell_m, 1, 1, 0),
        ];
        let margin = w * (2.0 * lens[2] + 2.0 * cz * m as f64);
        let mut stop = f64::INFINITY;
        self.dist[gc] = 0.0;
        self.reached.push(gc as u32);
        self.heap.push(Reverse((0, gc as u32)));
        while let Some(Reverse((key, c))) = self.heap.pop() {
            let c = c as usize;
            if self.settled[c] {
                continue;
            }
            let d = f64::from_bits(key);
            if d > stop {
                // Every column with a lower cost is settled (Dijkstra order).
                self.cap = d;
                return;
            }
            self.settled[c] = true;
            if c == sc {
                stop = d * 1.02 + margin;
            }
            // Entering `c` from a neighbour costs the move and `c`'s penalty (none for the goal's
            // column, which the distance heuristic covers).
            let p = if c == gc {
                0.0
            } else {
                match penalty(c) {
                    Some(p) => p.max(0.0),
                    None => continue,
                }
            };
            let (x, y) = (c % lattice.nx, c / lattice.nx);
            for v in y.saturating_sub(1)..=(y + 1).min(lattice.ny - 1) {
                for u in x.saturating_sub(1)..=(x + 1).min(lattice.nx - 1) {
                    let n = u + lattice.nx * v;
                    if n == c || self.settled[n] {
                        continue;
                    }
                    let len = lens[usize::from(u != x && v != y) * 2 + usize::from(u == x)];
                    // Rounded down, so that summing can never exceed a real path's cost.
                    let nd = (d + w * len + p) * (1.0 - 1e-12);
                    if nd < self.dist[n] {
                        if self.dist[n] == f64::INFINITY {
                            self.reached.push(n as u32);
                        }
                        self.dist[n] = nd;
                        self.heap.push(Reverse((nd.to_bits(), n as u32)));
                    }
                }
            }
        }
    }

    /// The bound at the column `c` (`INFINITY` where no path of enterable columns reaches the
    /// goal's; 0 before a run).
    #[inline]
    pub fn column(&self, c: usize) -> f64 {
        self.dist.get(c).map_or(0.0, |&d| d.min(self.cap))
    }

    /// The bound at node `v` of `lattice` (the lattice of the last run): see the type's
    /// documentation.
    #[inline]
    pub fn bound(&self, lattice: &Lattice, v: usize) -> f64 {
        let columns = lattice.nx * lattice.ny;
        let c = v % columns.max(1);
        if self.dist.is_empty() {
            return 0.0;
        }
        if c == self.goal % columns.max(1) {
            return self.vertical_goal.get(v / columns).copied().unwrap_or(0.0) * (1.0 - 1e-9);
        }
        let vertical = self.vertical.get(v / columns).copied().unwrap_or(0.0);
        (self.column(c) + vertical) * (1.0 - 1e-9)
    }

    /// Adds to `out` (one bit per column) every column `x` through which a change of the
    /// column penalties could lower the bound at one of `columns` (the columns a search asked
    /// for): a 2D path from `c` through `x` costs at least `w·(o(c, x) + o(x, goal))`, with `o`
    /// the octile length on the columns, so `x` counts when that is below the bound at `c`. If
    /// no penalty falls in any column of `out`, every bound the search used is still below the
    /// new one, and the search's result stands (`hdnf_core::replan` relies on this).
    pub fn shadow(
        &mut self,
        lattice: &Lattice,
        columns_asked: impl IntoIterator<Item = usize>,
        out: &mut [u64],
    ) {
        let columns = lattice.nx * lattice.ny;
        let w = self.move_weight_per_m;
        if self.dist.is_empty() || columns == 0 {
            return;
        }
        let gc = self.goal % columns;
        let (gx, gy) = (gc % lattice.nx, gc / lattice.nx);
        let (cx, cy) = (lattice.cell_m[0], lattice.cell_m[1]);
        let diag = metric_length_m(lattice.cell_m, 1, 1, 0);
        let octile = |c: usize| {
            let (a, b) = (
                (c % lattice.nx).abs_diff(gx) as f64,
                (c / lattice.nx).abs_diff(gy) as f64,
            );
            let k = a.min(b);
            k * diag + (a - k) * cx + (b - k) * cy
        };
        // B(x) = min over asked columns c of o(c, x) − bound(c)/w; x counts when
        // B(x) + o(x, goal) < 0 (with a relative slack, so rounding can only add columns).
        let mut b = std::mem::take(&mut self.shadow_b);
        let mut done = std::mem::take(&mut self.shadow_done);
        let mut touched = std::mem::take(&mut self.shadow_touched);
        reset_marked(&mut b, &mut done, &mut touched, columns, f64::INFINITY);
        let mut heap: BinaryHeap<Reverse<(i64, u32)>> = BinaryHeap::new();
        let scale = 1e6;
        let mut full = false;
        for c in columns_asked {
            if c >= columns || c == gc {
                continue;
            }
            let d = self.column(c);
            if w <= 0.0 || !d.is_finite() {
                // With no motion weight any column may matter; an infinite bound may fall anywhere.
                full = true;
                break;
            }
            let v = -d / w;
            if v < b[c] {
                if b[c] == f64::INFINITY {
                    touched.push(c as u32);
                }
                b[c] = v;
                heap.push(Reverse(((v * scale).floor() as i64, c as u32)));
            }
        }
        if full {
            heap.clear();
            out.iter_mut().for_each(|o| *o = u64::MAX);
        }
        let lens = [cx, cy, diag];
        while let Some(Reverse((_, c))) = heap.pop() {
            let c = c as usize;
            if done[c] {
                continue;
            }
            done[c] = true;
            let bc = b[c];
            let o = octile(c);
            if bc + o >= 1e-9 * o.max(1.0) {
                continue;
            }
            if let Some(word) = out.get_mut(c / 64) {
                *word |= 1 << (c % 64);
            }
            let (x, y) = (c % lattice.nx, c / lattice.nx);
            for v in y.saturating_sub(1)..=(y + 1).min(lattice.ny - 1) {
                for u in x.saturating_sub(1)..=(x + 1).min(lattice.nx - 1) {
                    let n = u + lattice.nx * v;
                    if n == c || done[n] {
                        continue;
                    }
                    let len = lens[usize::from(u != x && v != y) * 2 + usize::from(u == x)];
                    let nv = bc + len;
                    if nv < b[n] {
                        if b[n] == f64::INFINITY {
                            touched.push(n as u32);
                        }
                        b[n] = nv;
                        heap.push(Reverse(((nv * scale).floor() as i64, n as u32)));
                    }
                }
            }
        }
        self.shadow_b = b;
        self.shadow_done = done;
        self.shadow_touched = touched;
    }
}

// ---------------------------------------------------------------------------------------------
// Search API
// ---------------------------------------------------------------------------------------------

/// The C2 class of a node, supplied lazily by the caller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NodeClass {
    /// `S < Γ_ctrl`: never entered by the feasible search; entered by the fallback search at
    /// one outage each, with only the motion term as cost.
    Blocked,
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

// ---------------------------------------------------------------------------------------------
// Searcher
// ---------------------------------------------------------------------------------------------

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
};

/// The open list: binary min-heaps of packed integer keys, with lazy deletion (stale entries are
/// skipped when popped).
///
/// Keys are bit patterns of non-negative `f64`s, whose integer order is their numeric order, so
/// the heaps compare plain integers:
///
/// * feasible run: one `u128` per entry, `f_bits << 64 | tie << 32 | node`;
/// * fallback run: `(outages << 96 | f_bits << 32 | tie, node)`.
///
/// `tie = !(g_bits >> 31)` (the complement of `g`'s exponent and top 20 mantissa bits) breaks
/// exact `f` ties towards the larger `g`, i.e. the deeper node, which keeps plateaus of equal
/// `f` (zero penalties) from being explored breadth-first.
#[derive(Debug, Clone, Default)]
struct OpenList {
    feasible: BinaryHeap<Reverse<u128>>,
    fallback: BinaryHeap<Reverse<(u128, u32)>>,
}

impl OpenList {
    fn clear(&mut self) {
        self.feasible.clear();
        self.fallback.clear();
    }

    #[inline]
    fn push<const FALLBACK: bool>(&mut self, outages: u32, f: f64, g: f64, node: u32) {
        let tie = !((g.to_bits() >> 31) as u32);
        if FALLBACK {
            let key =
                (u128::from(outages) << 96) | (u128::from(f.to_bits()) << 32) | u128::from(tie);
            self.fallback.push(Reverse((key, node)));
        } else {
            let key = (u128::from(f.to_bits()) << 64) | (u128::from(tie) << 32) | u128::from(node);
            self.feasible.push(Reverse(key));
        }
    }

    #[inline]
    fn pop<const FALLBACK: bool>(&mut self) -> Option<u32> {
        if FALLBACK {
            self.fallback.pop().map(|Reverse((_, node))| node)
        } else {
            self.feasible.pop().map(|Reverse(key)| key as u32)
        }
    }
}

/// What a caller knows beyond the outage bound, for [`Searcher::search_runs`].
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
            self.distances = Some(std::sync::Arc::new(LatticeDistances::new(lattice)));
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
    /// the fewest blocked nodes and then the least cost, with `feasible = false`. When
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
        self.search_runs(
            lattice,
            start,
            goal,
            move_weight_per_m,
            class,
            outage_bound,
            |_| 0.0,
            |_| {},
            true,
            FallbackHint::default(),
        )
    }

    /// [`Self::search_with_outage_bound`], calling `on_expand(v)` for every node the search
    /// expands (closes), in either run, the goal included.
    ///
    /// With the nodes whose class was asked (the closure of `class`), this tells a caller
    /// which changes of the classes can change the result: the same search on new classes
    /// returns the same path if no expanded node changed class, and no other node asked for
    /// became cheaper (open with a lower penalty, or open where it was blocked). A node that
    /// was only generated sits in the open list with a key at least the goal's, and a higher
    /// cost only raises it.
    ///
    /// `cost_bound(v)` is a lower bound on the cost from `v` to `goal` for the first run (the
    /// feasible one), used where it exceeds the distance heuristic: it must be consistent
    /// (for every move `u → v` into an open node, `cost_bound(u) ≤ step cost + cost_bound(v)`,
    /// and 0 at the goal), and may be `INFINITY` where no feasible path reaches the goal
    /// ([`ColumnCostToGo::bound`] is one; `|_| 0.0` is none). The fallback run does not use
    /// it. The result is then the same optimum.
    ///
    /// The first run is made only if `feasible_run`. A caller that knows that every path from
    /// `start` to `goal` enters a blocked node (`outage_bound(start) > 0` proves it) passes
    /// `false`: the lexicographic run returns the same path, and the first run, which would
    /// search every open node reachable from `start` before it gave up, is saved. Should a path
    /// avoid every blocked node after all, the result is a cheapest such path, with
    /// `feasible = true`.
    ///
    /// `hint` gives the fallback run a floor on the optimum's outages, and both runs a budget
    /// ([`FallbackHint`]; `FallbackHint::default()` is neither).
    #[allow(clippy::too_many_arguments)]
    pub fn search_runs(
        &mut self,
        lattice: &Lattice,
        start: usize,
        goal: usize,
        move_weight_per_m: f64,
        mut class: impl FnMut(usize) -> NodeClass,
        outage_bound: impl Fn(usize) -> u32,
        cost_bound: impl Fn(usize) -> f64,
        mut on_expand: impl FnMut(usize),
        feasible_run: bool,
        hint: FallbackHint,
    ) -> Result<Path, SearchError> {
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

        // The goal must be entered by every path: if it is blocked, skip the feasible run.
        let goal_blocked = self.class_of(goal, &mut class)? == f64::INFINITY;
        let mut budget = hint.max_expansions;
        if feasible_run
            && !goal_blocked
            && let RunOutcome::Found = self.run::<false>(
                &ctx,
                start,
                &mut class,
                &|_| 0,
                &cost_bound,
                &mut on_expand,
                0,
                &mut budget,
            )?
        {
            return Ok(self.reconstruct(lattice, start, goal, true));
        }
        match self.run::<true>(
            &ctx,
            start,
            &mut class,
            &outage_bound,
            &|_| 0.0,
            &mut on_expand,
            hint.outage_floor,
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
        }
        Ok(st.penalty)
    }

    /// One A* run. `FALLBACK = false` (run 1): blocked nodes are skipped and the key is
    /// `g + h`. `FALLBACK = true` (run 2): blocked nodes cost one outage and their motion term,
    /// and the key is `(outages + outage_bound, g + h)` ordered lexicographically (the bound
    /// is an admissible, consistent outage heuristic; 0 is one).
    fn run<const FALLBACK: bool>(
        &mut self,
        ctx: &RunCtx,
        start: usize,
        class: &mut impl FnMut(usize) -> NodeClass,
        outage_bound: &impl Fn(usize) -> u32,
        cost_bound: &impl Fn(usize) -> f64,
        on_expand: &mut impl FnMut(usize),
        outage_floor: u32,
        budget: &mut usize,
    ) -> Result<RunOutcome, SearchError> {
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
                    o_v.saturating_add(outage_bound(v)).max(outage_floor)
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

/// Validates a class and turns it into a penalty (`INFINITY` = blocked).
#[inline]
fn penalty_of(node: usize, class: NodeClass) -> Result<f64, SearchError> {
    match class {
        NodeClass::Blocked => Ok(f64::INFINITY),
        NodeClass::Open { penalty } if penalty.is_finite() && penalty >= 0.0 => Ok(penalty + 0.0),
        NodeClass::Open { penalty } => Err(SearchError::BadPenalty { node, penalty }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
