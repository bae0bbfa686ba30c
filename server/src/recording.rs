//! The mission recording (`.rrd`) of a plan, for the Rerun viewer.

use hdnf_core::plan::PlanResult;
use hdnf_core::scenario::Scenario;

/// Records a planned mission; `snapshots` are the deployer's intermediate deployments.
pub fn record(s: &Scenario, r: &PlanResult, snapshots: &[Vec<[f64; 3]>]) -> Result<Vec<u8>, String> {
    let _ = (s, r, snapshots);
    Err("recordings are not available in this build".into())
}
