//! The result of a plan (schema version 1, docs/PLAN_SCHEMA.md) and the events of a plan
//! being made.

use serde::{Deserialize, Serialize};

use crate::sim;

/// The deployment part of a result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct DeploymentOut {
    /// Final stations `[x, y, h]`, m.
    pub bs: Vec<[f64; 3]>,
    /// The deployer's output before pruning.
    pub initial_bs: Vec<[f64; 3]>,
    /// Stations removed by pruning, in removal order.
    pub pruned_bs: Vec<[f64; 3]>,
    /// For each final station, whether the backhaul joins it to the depot.
    pub reaches_depot: Vec<bool>,
    /// Backhaul links `[i, j]` between final stations (0 is the depot, station k is k + 1).
    pub links: Vec<[usize; 2]>,
}

/// One delivery UAV of a result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct UavOut {
    /// Index of the UAV.
    pub id: usize,
    /// Task ids in visit order.
    pub tasks: Vec<u64>,
    /// `[x, y, z, t]` (m, s), from the depot back to the depot.
    pub trajectory: Vec<[f64; 4]>,
    /// Energy spent, kJ.
    pub energy_kj: f64,
    /// 3D length flown, m.
    pub distance_m: f64,
    /// Slots in outage.
    pub outage_slots: usize,
    /// The outage slots as closed time intervals `[first, last]`, s: slot `k` (at `t = k`) is
    /// in outage when `S < Γ_ctrl` at the UAV's position then. Empty without outage.
    #[serde(default)]
    pub outage_intervals_s: Vec<[f64; 2]>,
    /// Slots inside a no-fly zone (SPEC §2: violations; 0 on every plan this planner makes).
    #[serde(default)]
    pub no_fly_slots: usize,
    /// Task ids delivered.
    pub completed: Vec<u64>,
    /// Task ids failed.
    pub failed: Vec<u64>,
    /// Per task: arrival, drop and outcome.
    pub deliveries: Vec<sim::Delivery>,
    /// Every leg of the route found a path with no outage node.
    pub c2_feasible: bool,
    /// The UAV's total payload, kg.
    pub payload_kg: f64,
}

/// A task Stage One could not assign.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct UnassignedOut {
    /// Task id.
    pub id: u64,
    /// `payload`, `time_window` or `energy`.
    pub reason: String,
}

/// The metrics of SPEC §11.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Metrics {
    /// Outage slots over every slot of every planned path.
    pub outage_slots: usize,
    /// Slots inside a no-fly zone over every planned path (SPEC §2: violations).
    #[serde(default)]
    pub no_fly_slots: usize,
    /// Deployed stations.
    pub bs_count: usize,
    /// Completed tasks / all tasks (unassigned ones count as failed).
    pub success_rate: f64,
    /// Completed tasks.
    pub completed: usize,
    /// Mean arrival time of the completed tasks, s (null when none).
    pub mean_delivery_s: Option<f64>,
    /// Energy spent by all UAVs / completed tasks, kJ (null when none).
    pub energy_per_success_kj: Option<f64>,
    /// Total energy, kJ.
    pub energy_kj: f64,
    /// Terminal coverage.
    pub c_term: f64,
    /// Vertical coverage.
    pub c_vert: f64,
    /// Corridor coverage.
    pub c_corr: f64,
    /// Coordinated C2 metric.
    pub c_syn: f64,
    /// Algebraic connectivity.
    pub lambda2: f64,
    /// `min(1, λ2/λ_req)`.
    pub c_conn: f64,
}

/// Which models a result used.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Models {
    /// `orthogonal` or `co_channel`.
    pub interference: String,
    /// `carried_payload` or `paper_linear`.
    pub energy_model: String,
    /// The deployer's name.
    pub deployer: String,
    /// Whether only depot-connected stations served C2 in A* and the simulation.
    pub c2_end_to_end: bool,
    /// Strict Stage One.
    pub strict: bool,
    /// Local search in Stage One.
    pub local_search: bool,
    /// Battery share Stage One kept in reserve.
    pub energy_reserve: f64,
    /// The pruning rule: `end_to_end` or `paper` (SPEC §9).
    pub prune: String,
}

/// Wall time of each stage, ms.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Timings {
    /// Stage One.
    pub stage_one: f64,
    /// Deployment.
    pub deploy: f64,
    /// Pruning.
    pub prune: f64,
    /// A* for every UAV.
    pub astar: f64,
    /// Mission simulation.
    pub simulate: f64,
    /// Link-level metrics.
    pub evaluate: f64,
    /// Everything.
    pub total: f64,
}

/// The result of `hdnf plan`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct PlanResult {
    /// [`SCHEMA_VERSION`].
    pub schema_version: u32,
    /// The deployment.
    pub deployment: DeploymentOut,
    /// One per delivery UAV.
    pub uavs: Vec<UavOut>,
    /// Tasks Stage One could not assign.
    pub unassigned: Vec<UnassignedOut>,
    /// Metrics.
    pub metrics: Metrics,
    /// Models used.
    pub models: Models,
    /// Stage wall times, ms.
    pub timings_ms: Timings,
}

/// What the pipeline reports as it goes; the observer returns `false` to cancel.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(tag = "stage", rename_all = "snake_case")]
pub enum PlanEvent {
    /// Stage One is done: task ids per UAV, and the unassigned tasks.
    StageOne {
        /// Task ids per UAV in visit order.
        routes: Vec<Vec<u64>>,
        /// Unassigned tasks.
        unassigned: Vec<UnassignedOut>,
    },
    /// An intermediate deployment while the deployer iterates.
    DeploySnapshot {
        /// 0, 1, 2, ...
        step: usize,
        /// Stations so far.
        bs: Vec<[f64; 3]>,
    },
    /// The deployer is done.
    Deployed {
        /// Its stations.
        bs: Vec<[f64; 3]>,
    },
    /// Pruning is done.
    Pruned {
        /// Kept stations.
        bs: Vec<[f64; 3]>,
        /// Removed stations.
        removed: Vec<[f64; 3]>,
    },
    /// One UAV's trajectory is planned and simulated.
    Trajectory {
        /// The UAV.
        uav: Box<UavOut>,
    },
    /// The metrics.
    Metrics {
        /// Metrics.
        metrics: Box<Metrics>,
    },
}

impl PlanEvent {
    /// Every event's name (its `stage` tag), in the order a plan emits them.
    pub const NAMES: &'static [&'static str] = &[
        "stage_one",
        "deploy_snapshot",
        "deployed",
        "pruned",
        "trajectory",
        "metrics",
    ];

    /// Its name: the `stage` tag of its JSON, and the SSE event name of the job streams.
    ///
    /// ```
    /// use hdnf_core::plan::PlanEvent;
    /// let e = PlanEvent::Deployed { bs: vec![] };
    /// assert_eq!(e.name(), "deployed");
    /// assert_eq!(serde_json::to_value(&e).unwrap()["stage"], "deployed");
    /// assert!(PlanEvent::NAMES.contains(&e.name()));
    /// ```
    pub fn name(&self) -> &'static str {
        let i = match self {
            PlanEvent::StageOne { .. } => 0,
            PlanEvent::DeploySnapshot { .. } => 1,
            PlanEvent::Deployed { .. } => 2,
            PlanEvent::Pruned { .. } => 3,
            PlanEvent::Trajectory { .. } => 4,
            PlanEvent::Metrics { .. } => 5,
        };
        Self::NAMES[i]
    }
}
