//! Validation: the current actor deployed, without noise, on fixed scenarios, and planned.

use super::*;

/// One validation's results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Validation {
    /// The mean noise-free episode return.
    pub ret: f64,
    /// The mean task success rate of the plans (under [`Select::PlanSuccess`]).
    pub success: Option<f64>,
    /// The mean outage slots of the plans (under [`Select::PlanSuccess`]).
    pub outage_slots: Option<f64>,
}

impl Validation {
    /// What ranks it: the return, or the success rate less 10⁻⁴ per outage slot, so that
    /// both of the paper's targets (every task completed, no outage) count: 1 000 outage slots
    /// per plan weigh as much as 10 points of success.
    ///
    /// ```
    /// use hdnf_train::train::Validation;
    /// assert_eq!(Validation { ret: 12.0, success: None, outage_slots: None }.score(), 12.0);
    /// let a = Validation { ret: 1.0, success: Some(0.5), outage_slots: Some(30.0) };
    /// let b = Validation { ret: 9.0, success: Some(0.5), outage_slots: Some(10.0) };
    /// let c = Validation { ret: 0.0, success: Some(0.6), outage_slots: Some(900.0) };
    /// assert!(b.score() > a.score() && c.score() > b.score());
    /// ```
    pub fn score(&self) -> f64 {
        match (self.success, self.outage_slots) {
            (Some(s), o) => s - 1e-4 * o.unwrap_or(0.0),
            (None, _) => self.ret,
        }
    }
}

/// A deployer that returns the stations it holds (the validated actor's deployment, so that
/// the validation plan runs the same pipeline as `hdnf plan`).
pub(super) struct Fixed(pub(super) Vec<[f64; 3]>);

impl hdnf_core::deploy::Deployer for Fixed {
    fn name(&self) -> &str {
        "validation"
    }
    fn deploy(
        &self,
        _: &hdnf_core::deploy::DeployContext<'_>,
        _: &mut hdnf_core::deploy::SnapshotFn<'_>,
    ) -> Result<Vec<[f64; 3]>, hdnf_core::deploy::DeployError> {
        Ok(self.0.clone())
    }
}

/// The actor's actions for one state: observations `[N][D]` and the grid, `[N][4]`.
pub fn policy_actions(
    actor: &Actor,
    obs: &[Vec<f64>],
    grid: &[f64],
    dev: &Device,
) -> Result<Vec<[f64; 4]>, TrainError> {
    let n = obs.len();
    if n == 0 {
        return Ok(Vec::new());
    }
    let d = actor.spec.obs_dim;
    let flat: Vec<f32> = obs
        .iter()
        .flat_map(|o| o.iter().map(|&x| x as f32))
        .collect();
    let o = tensor3(&flat, 1, n, d, dev)?;
    let g = Tensor::from_vec(
        grid.iter().map(|&x| x as f32).collect::<Vec<_>>(),
        (1, grid.len()),
        dev,
    )?;
    let a = actor.forward(&o, &g)?.flatten_all()?.to_vec1::<f32>()?;
    Ok(a.chunks_exact(4)
        .map(|c| [c[0] as f64, c[1] as f64, c[2] as f64, c[3] as f64])
        .collect())
}
