//! The `grid` baseline: a static lattice of all `max_bs` stations at one altitude.

use super::{DeployContext, DeployError, Deployer, SnapshotFn};

/// All `max_bs` stations on a near-square lattice of rows over the area, at the cruise altitude
/// (clamped into `ecsn.alt_m`). Rows are spaced evenly; each row's stations are spaced evenly
/// (the last row may hold fewer).
#[derive(Debug, Clone, Copy, Default)]
pub struct Grid;

impl Deployer for Grid {
    fn name(&self) -> &str {
        "grid"
    }

    fn uses_all_stations(&self) -> bool {
        true
    }

    fn deploy(&self, ctx: &DeployContext<'_>, snapshot: &mut SnapshotFn<'_>) -> Result<Vec<[f64; 3]>, DeployError> {
        let s = ctx.scenario;
        let q = grid_positions(s.area_m, s.ecsn.max_bs, s.fleet.cruise_alt_m.clamp(s.ecsn.alt_m[0], s.ecsn.alt_m[1]));
        snapshot(&q);
        Ok(q)
    }
}

/// `n` positions on a lattice of rows over `[0, W] × [0, H]` at altitude `h_m`.
///
/// ```
/// let q = hdnf_core::deploy::grid_positions([3000.0, 3000.0], 4, 100.0);
/// assert_eq!(q, vec![[750.0, 750.0, 100.0], [2250.0, 750.0, 100.0], [750.0, 2250.0, 100.0], [2250.0, 2250.0, 100.0]]);
/// ```
pub fn grid_positions(area_m: [f64; 2], n: usize, h_m: f64) -> Vec<[f64; 3]> {
    if n == 0 {
        return Vec::new();
    }
    let [w, h] = area_m;
    let rows = ((n as f64 * h / w).sqrt().round() as usize).clamp(1, n);
    let cols = n.div_ceil(rows);
    let mut out = Vec::with_capacity(n);
    for r in 0..rows {
        let in_row = cols.min(n - out.len());
        if in_row == 0 {
            break;
        }
        let y = (r as f64 + 0.5) * h / rows as f64;
        for c in 0..in_row {
            out.push([(c as f64 + 0.5) * w / in_row as f64, y, h_m]);
        }
    }
    out
}
