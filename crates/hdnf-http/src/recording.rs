//! The mission recording (`.rrd`) of a plan, for the Rerun viewer (crate `hdnf-rrd`).

use hdnf_core::plan::PlanResult;
use hdnf_core::scenario::Scenario;

/// Records a planned mission; `snapshots` are the deployer's intermediate deployments.
pub fn record(
    s: &Scenario,
    r: &PlanResult,
    snapshots: &[Vec<[f64; 3]>],
) -> Result<Vec<u8>, hdnf_rrd::RrdError> {
    hdnf_rrd::record(s, r, snapshots)
}
