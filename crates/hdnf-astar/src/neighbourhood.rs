//! The 26-neighbourhood with precomputed offsets, lengths and validity masks.

use std::cmp::Ordering;

use crate::N_MOVES;
use crate::lattice::{Lattice, LatticeError, metric_length_m};

/// One move of the 26-neighbourhood.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Move {
    /// Index offset of the move.
    pub(crate) delta: isize,
    /// Cell displacement.
    pub(crate) d: [i64; 3],
    /// Metric length, metres.
    pub(crate) len_m: f64,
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
    pub(crate) moves: [Move; N_MOVES],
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
    pub(crate) fn coords_and_mask(&self, idx: usize) -> ([usize; 3], u32) {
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
