//! The lattice: its nodes, their coordinates and the moves between them, and the distances on
//! an empty lattice that the heuristic reads.

use std::fmt;

use crate::MAX_NODES;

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
        // The seven moves towards the origin, `m = 1..8` with `(dx, dy, dz)` its bits.
        let len: Vec<f64> = (0..8usize)
            .map(|m| {
                metric_length_m(
                    lattice.cell_m,
                    (m & 1) as i64,
                    ((m >> 1) & 1) as i64,
                    ((m >> 2) & 1) as i64,
                )
            })
            .collect();
        let mut table = vec![f64::INFINITY; nx * ny * nz];
        table[0] = 0.0;
        let layer = nx * ny;
        // Row by row: each cell from the cells a move before it, tried in the order of `m`
        // (this row, the row before, the layer before), so that ties fall as they always did.
        for z in 0..nz {
            for y in 0..ny {
                let base = nx * (y + ny * z);
                let (before, rest) = table.split_at_mut(base);
                let row = &mut rest[..nx];
                let prev_y = (y >= 1).then(|| &before[base - nx..base]);
                let prev_z = (z >= 1).then(|| &before[base - layer..base - layer + nx]);
                let prev_yz = (y >= 1 && z >= 1).then(|| &before[base - layer - nx..base - layer]);
                for x in 0..nx {
                    let mut best = row[x];
                    let mut relax = |from: f64, m: usize| {
                        let v = from + len[m];
                        if v < best {
                            best = v;
                        }
                    };
                    if x >= 1 {
                        relax(row[x - 1], 1);
                    }
                    if let Some(r) = prev_y {
                        relax(r[x], 2);
                        if x >= 1 {
                            relax(r[x - 1], 3);
                        }
                    }
                    if let Some(r) = prev_z {
                        relax(r[x], 4);
                        if x >= 1 {
                            relax(r[x - 1], 5);
                        }
                    }
                    if let Some(r) = prev_yz {
                        relax(r[x], 6);
                        if x >= 1 {
                            relax(r[x - 1], 7);
                        }
                    }
                    row[x] = best;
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

    pub(crate) fn fits(&self, lattice: &Lattice) -> bool {
        self.nx == lattice.nx.max(1)
            && self.ny == lattice.ny.max(1)
            && self.min_horizontal_layer == lattice.min_horizontal_layer
            && self.table.len() == self.nx * self.ny * lattice.nz.max(1)
            && self.cell_m == lattice.cell_m
    }
}

/// Signed difference `a − b` of two coordinates.
#[inline]
pub(crate) fn diff(a: usize, b: usize) -> i64 {
    a as i64 - b as i64
}

/// Metric length of the lattice displacement `(dx, dy, dz)` (in cells), metres. Every length and
/// every heuristic value in this crate goes through this one function, so they agree bit for bit.
#[inline]
pub(crate) fn metric_length_m(cell_m: [f64; 3], dx: i64, dy: i64, dz: i64) -> f64 {
    let x = dx as f64 * cell_m[0];
    let y = dy as f64 * cell_m[1];
    let z = dz as f64 * cell_m[2];
    (x * x + y * y + z * z).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table as first written: every cell from every move, with a test of the lattice's
    /// edge at each.
    fn table_reference(lattice: &Lattice) -> Vec<f64> {
        let (nx, ny, nz) = (lattice.nx.max(1), lattice.ny.max(1), lattice.nz.max(1));
        let moves: Vec<([usize; 3], f64)> = (1..8usize)
            .map(|m| {
                let d = [m & 1, (m >> 1) & 1, (m >> 2) & 1];
                let len = metric_length_m(lattice.cell_m, d[0] as i64, d[1] as i64, d[2] as i64);
                (d, len)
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
        table.iter().map(|v| v * (1.0 - 1e-12)).collect()
    }

    #[test]
    fn the_table_by_rows_is_the_table_cell_by_cell_bit_for_bit() {
        for (nx, ny, nz, cell_m) in [
            (1, 1, 1, [50.0, 50.0, 10.0]),
            (7, 1, 3, [10.0, 10.0, 5.0]),
            (1, 9, 4, [25.0, 40.0, 12.5]),
            (13, 11, 6, [50.0, 50.0, 10.0]),
            (40, 37, 9, [33.3, 47.1, 7.7]),
        ] {
            let lattice = Lattice::new(nx, ny, nz, cell_m, 1).unwrap();
            let got = LatticeDistances::new(&lattice);
            let want = table_reference(&lattice);
            assert_eq!(got.table.len(), want.len());
            for (i, (a, b)) in got.table.iter().zip(&want).enumerate() {
                assert_eq!(a.to_bits(), b.to_bits(), "{nx}×{ny}×{nz}, cell {i}");
            }
        }
    }
}
