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

    fn summary(&self) -> &str {
        "a uniform grid over the area with every station (the paper's baseline; with end-to-end \
         C2 its stations are too far apart to relay to the depot)"
    }

    fn uses_all_stations(&self) -> bool {
        true
    }

    fn deploy(
        &self,
        ctx: &DeployContext<'_>,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<Vec<[f64; 3]>, DeployError> {
        let s = ctx.scenario;
        let q = grid_positions(
            s.area_m,
            s.ecsn.max_bs,
            s.fleet.cruise_alt_m.clamp(s.ecsn.alt_m[0], s.ecsn.alt_m[1]),
        );
        snapshot(&q);
        Ok(q)
    }
}

/// All `max_bs` stations on a 500 m lattice over the depot at the middle of `ecsn.alt_m`, one
/// cluster linked to the depot: where the learned deployers' episodes start
/// (`hdnf_core::env::EnvConfig::start_pitch_m`), left unmoved. A reference for what their
/// motion adds; Algorithm 3 prunes it as it prunes theirs.
#[derive(Debug, Clone, Copy, Default)]
pub struct DepotLattice;

/// The pitch of [`DepotLattice`] and of the learned deployers' episode start
/// (`hdnf_train::train::TrainConfig::new`), m.
pub const DEPOT_LATTICE_PITCH_M: f64 = 500.0;

impl Deployer for DepotLattice {
    fn name(&self) -> &str {
        "depot_lattice"
    }

    fn summary(&self) -> &str {
        "every station on a 500 m lattice over the depot: where the learned deployers start"
    }

    fn deploy(
        &self,
        ctx: &DeployContext<'_>,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<Vec<[f64; 3]>, DeployError> {
        let s = ctx.scenario;
        let h_m = 0.5 * (s.ecsn.alt_m[0] + s.ecsn.alt_m[1]);
        let q = depot_lattice_positions(
            s.area_m,
            [s.depot_m[0], s.depot_m[1]],
            s.ecsn.max_bs,
            DEPOT_LATTICE_PITCH_M,
            h_m,
        );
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

/// `n` positions at altitude `h_m` on a square lattice of pitch `pitch_m` through the depot's
/// ground point `depot_xy_m`, inside `[0, W] × [0, H]`: the `n` lattice points nearest to the
/// depot (ties in lattice order). Each chosen point but the depot's has a lattice neighbour
/// nearer to the depot, so with a pitch below the backhaul's reach the stations form one
/// connected cluster over the depot. When the area holds fewer than `n` points they repeat.
///
/// ```
/// let q = hdnf_core::deploy::depot_lattice_positions([3000.0, 3000.0], [200.0, 100.0], 4, 500.0, 100.0);
/// assert_eq!(q, vec![[200.0, 100.0, 100.0], [700.0, 100.0, 100.0], [200.0, 600.0, 100.0], [700.0, 600.0, 100.0]]);
/// ```
pub fn depot_lattice_positions(
    area_m: [f64; 2],
    depot_xy_m: [f64; 2],
    n: usize,
    pitch_m: f64,
    h_m: f64,
) -> Vec<[f64; 3]> {
    if n == 0 || !(pitch_m.is_finite() && pitch_m > 0.0) {
        return Vec::new();
    }
    let [w, h] = area_m;
    let [dx, dy] = [depot_xy_m[0].clamp(0.0, w), depot_xy_m[1].clamp(0.0, h)];
    let steps = |from: f64, to: f64| (((to - from) / pitch_m).floor() as i64).max(0);
    let (i_lo, i_hi) = (-steps(0.0, dx), steps(dx, w));
    let (j_lo, j_hi) = (-steps(0.0, dy), steps(dy, h));
    let mut pts: Vec<(i64, i64, i64)> = Vec::new();
    for j in j_lo..=j_hi {
        for i in i_lo..=i_hi {
            pts.push((i * i + j * j, j, i));
        }
    }
    pts.sort();
    (0..n)
        .map(|k| {
            let (_, j, i) = pts[k % pts.len()];
            [dx + i as f64 * pitch_m, dy + j as f64 * pitch_m, h_m]
        })
        .collect()
}
