//! The mission recording (`.rrd`) of a plan, for the Rerun viewer (crate `hdnf-rrd`).

use std::sync::Arc;

use hdnf_core::plan::PlanResult;
use hdnf_core::scenario::Scenario;

use crate::model::JobEvent;

/// Records a planned mission; `snapshots` are the deployer's intermediate deployments.
pub fn record(
    s: &Scenario,
    r: &PlanResult,
    snapshots: &[Vec<[f64; 3]>],
) -> Result<Vec<u8>, hdnf_rrd::RrdError> {
    hdnf_rrd::record(s, r, snapshots)
}

/// The deployment snapshots of a job's events.
pub fn deploy_snapshots(events: &[Arc<JobEvent>]) -> Vec<Vec<[f64; 3]>> {
    events
        .iter()
        .filter(|e| e.event == "deploy_snapshot")
        .filter_map(|e| serde_json::from_value::<Vec<[f64; 3]>>(e.data.get("bs")?.clone()).ok())
        .collect()
}
