//! Plans as jobs: a bounded queue, a pool of worker threads (CPU work stays off the async
//! runtime), per-job time limits and cancellation, events for streaming clients, and the store
//! that makes every accepted job survive a crash.
//!
//! Two backends behind one [`Jobs`]:
//! - [`local`]: one process over the embedded redb store, its queue and event streams in memory
//!   (`hdnf serve --data DIR`, the default);
//! - `shared` (feature `postgres`): any number of replicas over one PostgreSQL database, the
//!   queue, leases, cancellation and events in its tables (`hdnf serve --store postgres://…`).
//!
//! What a job is (its checks, how it runs, its events and its terminal states) is written here
//! once, in [`run`], for both.

use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use tokio::sync::broadcast;

use crate::model::{JobEvent, JobLinks, JobList, JobSummary, JobView, PlanRequest};
use crate::problem::FieldProblem;
use crate::store::{JobRecord, JobStatus, Store};

pub(crate) mod local;
mod run;
#[cfg(feature = "postgres")]
pub(crate) mod shared;

pub use run::{POISON_DEPLOYER, POISON_ENV, check_request, deployer};

/// What the job system refuses, and why; the HTTP layer maps it (`From<JobError> for ApiError`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum JobError {
    /// The request is well-formed but its values are not (each with its JSON pointer).
    #[error("invalid request")]
    Invalid(Vec<FieldProblem>),
    /// No such job.
    #[error("no job {0}")]
    NotFound(String),
    /// The job is not in a state for this (its result while it runs, a cancel once over).
    #[error("{0}")]
    Conflict(String),
    /// The queue is at its bound.
    #[error("queue full")]
    QueueFull {
        /// Seconds after which to try again.
        retry_after_s: u64,
    },
    /// The job system is draining for shutdown.
    #[error("shutting down")]
    ShuttingDown,
    /// The store failed.
    #[error("job store: {0}")]
    Store(String),
}

impl From<crate::store::StoreError> for JobError {
    fn from(e: crate::store::StoreError) -> Self {
        JobError::Store(e.why().to_string())
    }
}

/// Settings of the job system.
#[derive(Debug, Clone)]
pub struct Config {
    /// Worker threads: at most this many plans run at once (0: jobs only queue).
    pub workers: usize,
    /// Most jobs waiting; past it a submission gets 429.
    pub max_queue: usize,
    /// Time limit of one plan.
    pub job_timeout: Duration,
    /// Finished jobs older than this (since they finished) are deleted, at start and as
    /// later jobs finish; `None` keeps them.
    pub keep_finished: Option<Duration>,
    /// How long a replica's claim on a running job holds without a heartbeat (the shared
    /// backend; a worker renews it four times as often). Past it, the job is queued again.
    pub lease: Duration,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            workers: std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1),
            max_queue: 64,
            job_timeout: Duration::from_secs(120),
            keep_finished: None,
            lease: Duration::from_secs(10),
        }
    }
}

/// A job whose runs all ended with the process (or the replica) dying fails for good after
/// this many runs instead of being queued again: a job that kills the process is not a crash
/// loop.
pub const MAX_ATTEMPTS: u32 = 3;

/// Why a job whose [`MAX_ATTEMPTS`] runs all ended with their process fails for good.
pub(crate) fn poison_reason(attempts: u32) -> String {
    format!(
        "the service stopped unexpectedly during each of this job's {attempts} runs; it is not run again"
    )
}

/// The most jobs on one page of [`Jobs::list`].
pub const MAX_LIST: usize = 200;

/// The event a job's stream opens with.
pub const ACCEPTED: &str = "accepted";
/// The events that end a job's stream: its terminal states.
pub const TERMINAL_EVENTS: [&str; 3] = ["done", "failed", "cancelled"];

/// Every event name of a job's SSE and NDJSON streams, in the order a job emits them: `accepted`,
/// the plan's events ([`hdnf_core::plan::PlanEvent::NAMES`]), then one terminal event. The
/// page's event types are generated from this list (`web/src/generated/contract.ts`).
pub fn event_names() -> Vec<&'static str> {
    let mut names = vec![ACCEPTED];
    names.extend_from_slice(hdnf_core::plan::PlanEvent::NAMES);
    names.extend_from_slice(&TERMINAL_EVENTS);
    names
}

/// Whether `event` ends a job's stream.
pub fn is_terminal(event: &str) -> bool {
    TERMINAL_EVENTS.contains(&event)
}

/// The terminal event of a job that ends in `status`, and its data.
pub(crate) fn terminal_event(
    id: &str,
    status: JobStatus,
    error: Option<&str>,
) -> (&'static str, serde_json::Value) {
    match status {
        JobStatus::Done => (
            TERMINAL_EVENTS[0],
            serde_json::json!({"links": JobLinks::of(id)}),
        ),
        JobStatus::Failed => (TERMINAL_EVENTS[1], serde_json::json!({"error": error})),
        _ => (TERMINAL_EVENTS[2], serde_json::json!({"error": error})),
    }
}

/// What a subscriber gets: the events so far, and a receiver for the rest unless the job is over.
pub struct Subscription {
    /// Events so far, in order.
    pub past: Vec<Arc<JobEvent>>,
    /// Later events (None when the job is over).
    pub rx: Option<broadcast::Receiver<Arc<JobEvent>>>,
}

/// What a backend does; [`Jobs`] adds what is the same for both (the checks, the pages, the
/// recordings).
pub(crate) trait Backend: Send + Sync {
    /// Enqueues a checked request; the record is durable before this returns. The id.
    fn submit(&self, req: PlanRequest) -> Result<String, JobError>;
    /// A job's view.
    fn view(&self, id: &str) -> Result<JobView, JobError>;
    /// A job's stored record.
    fn record(&self, id: &str) -> Result<Option<JobRecord>, JobError>;
    /// A finished job's result.
    fn result_bytes(&self, id: &str) -> Result<Option<Vec<u8>>, JobError>;
    /// The events so far and a receiver for the rest.
    fn subscribe(&self, id: &str) -> Result<Subscription, JobError>;
    /// Events after `seq` that a lagging subscriber missed.
    fn events_after(&self, id: &str, seq: Option<usize>) -> Vec<Arc<JobEvent>>;
    /// Cancels a queued job at once, a running one within about a second.
    fn cancel(&self, id: &str) -> Result<(), JobError>;
    /// Up to `limit` records, newest first, submitted before `before`.
    fn list(&self, before: Option<u64>, limit: usize) -> Result<Vec<JobRecord>, JobError>;
    /// Deletes a finished job; false when there was none.
    fn delete(&self, id: &str) -> Result<bool, JobError>;
    /// Deletes the finished jobs past the retention; the number deleted.
    fn prune_expired(&self) -> usize;
    /// A stored recording.
    fn get_recording(&self, id: &str) -> Result<Option<Vec<u8>>, JobError>;
    /// Stores a recording.
    fn put_recording(&self, id: &str, rrd: &[u8]) -> Result<(), JobError>;
    /// (queued, running).
    fn counts(&self) -> (usize, usize);
    /// True while submissions are accepted.
    fn accepting(&self) -> bool;
    /// Refuse submissions from now on.
    fn begin_drain(&self);
    /// Stops the workers (after up to `grace` for the running plans).
    fn shutdown(&self, grace: Duration);
}

/// What both backends share: the settings, the counters and the permits of the handlers' work.
pub(crate) struct Core {
    pub(crate) cfg: Config,
    pub(crate) metrics: crate::metrics::Metrics,
    /// Permits for the work the handlers run off the runtime (`/evaluate`, recordings): as
    /// many as plan workers.
    pub(crate) heavy: Arc<tokio::sync::Semaphore>,
}

impl Core {
    pub(crate) fn new(cfg: Config) -> Arc<Core> {
        Arc::new(Core {
            heavy: Arc::new(tokio::sync::Semaphore::new(cfg.workers.max(1))),
            metrics: crate::metrics::Metrics::new(),
            cfg,
        })
    }
}

/// The job system. Cheap to clone.
#[derive(Clone)]
pub struct Jobs {
    core: Arc<Core>,
    backend: Arc<dyn Backend>,
}

pub(crate) fn now_s() -> f64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_secs_f64())
        .unwrap_or(0.0)
}

pub(crate) fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

impl Jobs {
    /// Opens the job system on the embedded store: every job the store holds unfinished
    /// (queued, or running when the last process died) is queued again, in submission order;
    /// then the workers start.
    pub fn start(store: Store, cfg: Config) -> Result<Jobs, JobError> {
        let core = Core::new(cfg);
        let backend = local::LocalJobs::start(store, core.clone())?;
        Ok(Jobs { core, backend })
    }

    /// Opens the job system on a PostgreSQL database shared by any number of replicas
    /// (`postgres://user@host:port/db`; the schema is migrated first). A job running on a
    /// replica that died is queued again when its lease runs out. With `schema`, the tables
    /// live in that schema (created if missing), not in `public`.
    #[cfg(feature = "postgres")]
    pub fn start_postgres(url: &str, schema: Option<&str>, cfg: Config) -> Result<Jobs, JobError> {
        let core = Core::new(cfg);
        let backend = shared::SharedJobs::start(url, schema, core.clone())?;
        Ok(Jobs { core, backend })
    }

    /// The settings.
    pub fn config(&self) -> &Config {
        &self.core.cfg
    }

    /// Validates and enqueues a plan; the record is durable before this returns.
    pub fn submit(&self, mut req: PlanRequest) -> Result<JobView, JobError> {
        req.scenario.resolve_degrees();
        if let Err(e) = check_request(&req) {
            self.core
                .metrics
                .refused
                .with_label_values(&["invalid"])
                .inc();
            return Err(e);
        }
        let id = self.backend.submit(req)?;
        self.view(&id)
    }

    /// A job's view.
    pub fn view(&self, id: &str) -> Result<JobView, JobError> {
        self.backend.view(id)
    }

    /// A finished job's request and result (JSON bytes).
    pub fn result(&self, id: &str) -> Result<(PlanRequest, Vec<u8>), JobError> {
        let v = self.view(id)?;
        match v.status {
            JobStatus::Done => {}
            JobStatus::Failed | JobStatus::Cancelled => {
                return Err(JobError::Conflict(format!(
                    "job {id} is {}: {}",
                    serde_json::to_value(v.status)
                        .ok()
                        .and_then(|s| s.as_str().map(String::from))
                        .unwrap_or_default(),
                    v.error.unwrap_or_default()
                )));
            }
            _ => return Err(JobError::Conflict(format!("job {id} is not done yet"))),
        }
        let rec = self
            .backend
            .record(id)?
            .ok_or_else(|| JobError::NotFound(id.into()))?;
        let bytes = self
            .backend
            .result_bytes(id)?
            .ok_or_else(|| JobError::Store(format!("job {id} is done but has no stored result")))?;
        Ok((rec.request, bytes))
    }

    /// The events so far and a receiver for the rest.
    pub fn subscribe(&self, id: &str) -> Result<Subscription, JobError> {
        self.backend.subscribe(id)
    }

    /// Events after `seq` that a lagging subscriber missed.
    pub fn events_after(&self, id: &str, seq: Option<usize>) -> Vec<Arc<JobEvent>> {
        self.backend.events_after(id, seq)
    }

    /// Cancels a job: a queued one at once, a running one at its next check (within about a
    /// second).
    pub fn cancel(&self, id: &str) -> Result<JobView, JobError> {
        self.backend.cancel(id)?;
        self.view(id)
    }

    /// A page of jobs, newest first: at most `limit` (1 to [`MAX_LIST`]) submitted before
    /// `before`.
    pub fn list(&self, before: Option<u64>, limit: usize) -> Result<JobList, JobError> {
        let limit = limit.clamp(1, MAX_LIST);
        let recs = self.backend.list(before, limit)?;
        let next = match recs.last() {
            Some(last) if recs.len() == limit => {
                Some(format!("/api/v1/jobs?limit={limit}&before={}", last.seq))
            }
            _ => None,
        };
        let jobs = recs
            .into_iter()
            .map(|rec| JobSummary {
                links: JobLinks::of(&rec.id),
                deployer: rec.request.options.deployer.clone(),
                attempts: rec.attempts,
                id: rec.id,
                seq: rec.seq,
                status: rec.status,
                submitted_at: rec.submitted_at,
                started_at: rec.started_at,
                finished_at: rec.finished_at,
                error: rec.error,
            })
            .collect();
        Ok(JobList { jobs, next })
    }

    /// Deletes a finished job with its result and events; a queued or running one is a
    /// conflict (cancel it first).
    pub fn delete(&self, id: &str) -> Result<(), JobError> {
        let status = self.view(id)?.status;
        if !status.is_terminal() {
            return Err(JobError::Conflict(format!(
                "job {id} is still queued or running; cancel it first"
            )));
        }
        match self.backend.delete(id)? {
            true => Ok(()),
            false => Err(JobError::NotFound(format!("no job {id}"))),
        }
    }

    /// Deletes the finished jobs past [`Config::keep_finished`]; the number deleted.
    pub fn prune_expired(&self) -> usize {
        self.backend.prune_expired()
    }

    /// The permits that bound the handlers' blocking work (as many as plan workers).
    pub fn heavy(&self) -> Arc<tokio::sync::Semaphore> {
        self.core.heavy.clone()
    }

    /// A finished job's mission recording: made at the first request and stored, then read.
    pub fn recording(&self, id: &str) -> Result<Vec<u8>, JobError> {
        if let Some(rrd) = self.backend.get_recording(id)? {
            return Ok(rrd);
        }
        let (req, bytes) = self.result(id)?;
        let result: hdnf_core::plan::PlanResult = serde_json::from_slice(&bytes)
            .map_err(|e| JobError::Store(format!("the stored result: {e}")))?;
        let snapshots = self
            .subscribe(id)
            .map(|s| crate::recording::deploy_snapshots(&s.past))
            .unwrap_or_default();
        let rrd = crate::recording::record(&req.scenario, &result, &snapshots)
            .map_err(|e| JobError::Store(format!("recording: {e}")))?;
        self.backend.put_recording(id, &rrd)?;
        Ok(rrd)
    }

    /// `GET /metrics`: the counters in the Prometheus text format ([`crate::metrics`]).
    pub fn metrics_text(&self) -> String {
        let (queued, running) = self.counts();
        self.core.metrics.encode(queued, running)
    }

    /// Counts for health checks: (queued, running); with the shared backend, over every
    /// replica.
    pub fn counts(&self) -> (usize, usize) {
        self.backend.counts()
    }

    /// True while submissions are accepted.
    pub fn accepting(&self) -> bool {
        self.backend.accepting()
    }

    /// The first moment of a drain: from now on submissions are refused and `/readyz` answers
    /// 503, while the workers go on ([`Jobs::shutdown`] stops them).
    pub fn begin_drain(&self) {
        self.backend.begin_drain()
    }

    /// Graceful shutdown: refuse new jobs, let running plans finish for up to `grace`, then
    /// stop them and leave them queued in the store (the next start, or another replica, runs
    /// them again); queued jobs stay queued. Blocks until the workers are gone.
    pub fn shutdown(&self, grace: Duration) {
        self.backend.shutdown(grace)
    }
}

pub(crate) fn view_of(rec: &JobRecord, events: usize, last: Option<String>) -> JobView {
    JobView {
        id: rec.id.clone(),
        status: rec.status,
        submitted_at: rec.submitted_at,
        started_at: rec.started_at,
        finished_at: rec.finished_at,
        error: rec.error.clone(),
        last_stage: last,
        events,
        links: JobLinks::of(&rec.id),
    }
}
