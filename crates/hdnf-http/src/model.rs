//! The request and response bodies of the HTTP API (besides the domain types of `hdnf-core`).

use hdnf_core::deploy::PruneRule;
use hdnf_core::plan::PlanOptions;
use hdnf_core::scenario::{Deployment, Scenario};
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use crate::store::JobStatus;

/// A plan to compute: a scenario and the pipeline's options.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct PlanRequest {
    /// The scenario (SPEC §2).
    pub scenario: Scenario,
    /// Options; every field has a default.
    #[serde(default)]
    pub options: PlanRequestOptions,
}

/// The pipeline's options.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(default, deny_unknown_fields)]
pub struct PlanRequestOptions {
    /// Deployer name (see `GET /api/v1/deployers`).
    pub deployer: String,
    /// The paper's strict Stage One: fail if any task cannot be assigned.
    pub strict: bool,
    /// Local search after the sequential insertion.
    pub local_search: bool,
    /// Battery share Stage One keeps in reserve, in [0, 0.9].
    pub energy_reserve: f64,
    /// Most Stage One re-plans, in [0, 8].
    #[serde(deserialize_with = "hdnf_core::whole::usize")]
    pub max_replans: usize,
    /// The pruning rule after deployment (SPEC §9): `end_to_end` (default) or `paper`.
    pub prune: PruneRule,
}

impl Default for PlanRequestOptions {
    fn default() -> Self {
        let d = PlanOptions::default();
        PlanRequestOptions {
            deployer: hdnf_core::deploy::DEFAULT_DEPLOYER.to_string(),
            strict: d.strict,
            local_search: d.local_search,
            energy_reserve: d.energy_reserve,
            max_replans: d.max_replans,
            prune: d.prune,
        }
    }
}

impl PlanRequestOptions {
    /// The domain's options.
    pub fn plan_options(&self) -> PlanOptions {
        PlanOptions {
            strict: self.strict,
            local_search: self.local_search,
            energy_reserve: self.energy_reserve,
            max_replans: self.max_replans,
            prune: self.prune,
        }
    }
}

/// A deployment to evaluate against a scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct EvaluateRequest {
    /// The scenario.
    pub scenario: Scenario,
    /// The stations.
    pub deployment: Deployment,
}

/// Links of a job.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct JobLinks {
    /// The job's status.
    #[serde(rename = "self")]
    pub self_: String,
    /// Its events as Server-Sent Events.
    pub events: String,
    /// Its result, once done.
    pub result: String,
    /// Its mission recording (`.rrd`), once done.
    pub recording: String,
    /// Its plan as GeoJSON, once done (needs the scenario's `geo_origin`).
    pub geojson: String,
    /// Its QGroundControl missions, once done (needs the scenario's `geo_origin`).
    pub missions: String,
    /// Cancels it.
    pub cancel: String,
}

impl JobLinks {
    /// The links of job `id`.
    pub fn of(id: &str) -> JobLinks {
        let base = format!("/api/v1/jobs/{id}");
        JobLinks {
            events: format!("{base}/events"),
            result: format!("{base}/result"),
            recording: format!("{base}/recording.rrd"),
            geojson: format!("{base}/plan.geojson"),
            missions: format!("{base}/missions.json"),
            cancel: format!("{base}/cancel"),
            self_: base,
        }
    }
}

/// A job as the API shows it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct JobView {
    /// Id.
    pub id: String,
    /// Status.
    pub status: JobStatus,
    /// Unix time of submission, s.
    pub submitted_at: f64,
    /// Unix time the run started, s.
    pub started_at: Option<f64>,
    /// Unix time it finished, s.
    pub finished_at: Option<f64>,
    /// Why it failed or was cancelled.
    pub error: Option<String>,
    /// The last stage reported (`stage_one`, `deploy_snapshot`, …).
    pub last_stage: Option<String>,
    /// Events so far.
    pub events: usize,
    /// Links.
    pub links: JobLinks,
}

/// A job in a list: what an operator scans for (the full view is at `links.self`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct JobSummary {
    /// Id.
    pub id: String,
    /// Submission order (the list's cursor: `before`).
    pub seq: u64,
    /// Status.
    pub status: JobStatus,
    /// The deployer asked for.
    pub deployer: String,
    /// How many times a worker started it.
    pub attempts: u32,
    /// Unix time of submission, s.
    pub submitted_at: f64,
    /// Unix time the run started, s.
    pub started_at: Option<f64>,
    /// Unix time it finished, s.
    pub finished_at: Option<f64>,
    /// Why it failed or was cancelled.
    pub error: Option<String>,
    /// Links.
    pub links: JobLinks,
}

/// A page of jobs, newest first.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct JobList {
    /// The jobs.
    pub jobs: Vec<JobSummary>,
    /// The next page (older jobs), when there may be one.
    pub next: Option<String>,
}

/// Query of the job list.
#[derive(Debug, Clone, PartialEq, Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
pub struct ListQuery {
    /// Most jobs on the page, 1 to 200 (default 50).
    #[param(minimum = 1, maximum = 200)]
    pub limit: Option<usize>,
    /// Only jobs submitted before this sequence number (the previous page's last `seq`).
    #[param(maximum = 9_223_372_036_854_775_807_u64)]
    pub before: Option<u64>,
}

/// One deployer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct DeployerInfo {
    /// Its name, as `options.deployer` takes it.
    pub name: String,
    /// `builtin` (no model), or `policy` (a loaded learned policy).
    pub kind: String,
    /// True for the default.
    pub default: bool,
    /// Whether it deploys every station (then pruning is skipped).
    pub uses_all_stations: bool,
    /// One line for a planner: what it optimises and what it costs.
    pub summary: String,
}

/// Liveness and readiness.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct Health {
    /// `ok`, or why not.
    pub status: String,
    /// Jobs waiting.
    pub queued: usize,
    /// Jobs running.
    pub running: usize,
    /// Worker threads.
    pub workers: usize,
}

/// Query of the example scenario.
#[derive(Debug, Clone, PartialEq, Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
pub struct ExampleQuery {
    /// Side of the square area, m (default 3000).
    #[param(minimum = 1, maximum = 20000)]
    pub area_m: Option<f64>,
    /// Number of tasks (default 30).
    #[param(minimum = 1, maximum = 200)]
    pub tasks: Option<usize>,
    /// Most stations (default: paired with the area).
    #[param(maximum = 64)]
    pub max_bs: Option<usize>,
    /// Seed (default 0).
    #[param(maximum = 9_223_372_036_854_775_807_u64)]
    pub seed: Option<u64>,
}

/// One Server-Sent Event of `GET /api/v1/jobs/{id}/events`, as a client's SSE parser reads it
/// (the OpenAPI 3.2 reading of `text/event-stream`): its name, its id, and its data, a
/// [`JobEvent`] as JSON.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct SseEvent {
    /// The JobEvent's `event`.
    pub event: String,
    /// The JobEvent's `seq`, in decimal: what `Last-Event-ID` gives back.
    pub id: String,
    /// The JobEvent, as JSON.
    pub data: String,
}

/// One event of a job's stream (SSE `data`, or one NDJSON line).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct JobEvent {
    /// Grows within the job, from 0: the SSE `id`. A job queued again when the service
    /// restarted numbers its new run's events above every earlier one (far above, on the
    /// embedded store, whose log of the run that died went with its process).
    pub seq: usize,
    /// The job.
    pub job_id: String,
    /// `accepted`, `stage_one`, `deploy_snapshot`, `deployed`, `pruned`, `trajectory`,
    /// `metrics`, then one of `done`, `failed`, `cancelled`.
    pub event: String,
    /// The event's payload: for the stages, the partial result (`hdnf_core::plan::PlanEvent`).
    #[schema(value_type = Object)]
    pub data: serde_json::Value,
}
