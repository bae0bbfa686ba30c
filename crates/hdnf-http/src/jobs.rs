//! Plans as jobs: a bounded queue, a pool of worker threads (CPU work stays off the async
//! runtime), per-job time limits and cancellation, events for streaming clients, and the store
//! that makes every accepted job survive a crash.

use std::collections::{HashMap, VecDeque};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use hdnf_core::deploy::Deployer;
use hdnf_core::plan::{self, PlanError, PlanEvent};
use tokio::sync::broadcast;

use crate::model::{JobEvent, JobLinks, JobList, JobSummary, JobView, PlanRequest};
use crate::problem::{ApiError, FieldProblem};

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
use crate::store::{JobRecord, JobStatus, Store};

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
        }
    }
}

/// A job found running at start (the process died while it ran) after this many runs fails
/// for good instead of being queued again: a job that kills the process is not a crash loop.
pub const MAX_ATTEMPTS: u32 = 3;

/// The most jobs on one page of [`Jobs::list`].
pub const MAX_LIST: usize = 200;

/// Retention runs after every this many finished jobs (and at start).
const PRUNE_EVERY: u64 = 16;

/// Events kept per finished job in memory before the oldest are evicted (they stay in the store).
const LIVE_FINISHED: usize = 256;

/// The event a job's stream opens with.
pub const ACCEPTED: &str = "accepted";
/// The events that end a job's stream: its terminal states.
pub const TERMINAL_EVENTS: [&str; 3] = ["done", "failed", "cancelled"];

/// Every event name of a job's SSE and NDJSON streams, in the order a job emits them: `accepted`,
/// the plan's events ([`PlanEvent::NAMES`]), then one terminal event. The page's event types
/// are generated from this list (`web/src/generated/contract.ts`).
pub fn event_names() -> Vec<&'static str> {
    let mut names = vec![ACCEPTED];
    names.extend_from_slice(PlanEvent::NAMES);
    names.extend_from_slice(&TERMINAL_EVENTS);
    names
}

/// Whether `event` ends a job's stream.
pub fn is_terminal(event: &str) -> bool {
    TERMINAL_EVENTS.contains(&event)
}

/// The in-memory state of one job.
struct Live {
    events: Mutex<Vec<Arc<JobEvent>>>,
    tx: broadcast::Sender<Arc<JobEvent>>,
    cancel: AtomicBool,
    rec: Mutex<JobRecord>,
}

struct Queue {
    waiting: VecDeque<String>,
    running: usize,
    next_seq: u64,
    accepting: bool,
    stop: bool,
    finished: VecDeque<String>,
    finished_count: u64,
    mean_job_s: f64,
}

struct Inner {
    store: Store,
    /// Permits for the work the handlers run off the runtime (`/evaluate`, recordings): as
    /// many as plan workers.
    heavy: Arc<tokio::sync::Semaphore>,
    metrics: crate::metrics::Metrics,
    cfg: Config,
    q: Mutex<Queue>,
    cv: Condvar,
    live: Mutex<HashMap<String, Arc<Live>>>,
    abort: AtomicBool,
    workers: Mutex<Vec<std::thread::JoinHandle<()>>>,
}

/// The job system. Cheap to clone.
#[derive(Clone)]
pub struct Jobs {
    inner: Arc<Inner>,
}

fn now_s() -> f64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_secs_f64())
        .unwrap_or(0.0)
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// What a subscriber gets: the events so far, and a receiver for the rest unless the job is over.
pub struct Subscription {
    /// Events so far, in order.
    pub past: Vec<Arc<JobEvent>>,
    /// Later events (None when the job is over).
    pub rx: Option<broadcast::Receiver<Arc<JobEvent>>>,
}

impl Jobs {
    /// Opens the job system on a store: every job the store holds unfinished (queued, or running
    /// when the last process died) is queued again, in submission order; then the workers start.
    pub fn start(store: Store, cfg: Config) -> Result<Jobs, JobError> {
        let (unfinished, max_seq) = store
            .unfinished()
            .map_err(|e| JobError::Store(e.to_string()))?;
        let metrics = crate::metrics::Metrics::new();
        metrics.requeued.inc_by(unfinished.len() as u64);
        let inner = Arc::new(Inner {
            heavy: Arc::new(tokio::sync::Semaphore::new(cfg.workers.max(1))),
            store,
            metrics,
            q: Mutex::new(Queue {
                waiting: VecDeque::new(),
                running: 0,
                next_seq: max_seq + 1,
                accepting: true,
                stop: false,
                finished: VecDeque::new(),
                finished_count: 0,
                mean_job_s: 1.0,
            }),
            cfg: cfg.clone(),
            cv: Condvar::new(),
            live: Mutex::new(HashMap::new()),
            abort: AtomicBool::new(false),
            workers: Mutex::new(Vec::new()),
        });
        let jobs = Jobs { inner };
        for mut rec in unfinished {
            if rec.status == JobStatus::Running && rec.attempts >= MAX_ATTEMPTS {
                // The process died during each of its runs: a poison job, not run again.
                let why = format!(
                    "the service stopped unexpectedly during each of this job's {} runs; it is not run again",
                    rec.attempts
                );
                tracing::error!(job = %rec.id, attempts = rec.attempts, "poison job failed for good");
                let live = jobs.new_live(rec);
                jobs.finish(&live, JobStatus::Failed, None, Some(why));
                continue;
            }
            rec.status = JobStatus::Queued;
            rec.started_at = None;
            jobs.inner
                .store
                .put_job(&rec)
                .map_err(|e| JobError::Store(e.to_string()))?;
            let id = rec.id.clone();
            let live = jobs.new_live(rec);
            jobs.push_event(&live, ACCEPTED, serde_json::json!({"requeued": true}));
            lock(&jobs.inner.q).waiting.push_back(id);
        }
        jobs.prune_expired();
        // Zero workers is allowed (a queue that only fills, for tests and tools).
        for i in 0..cfg.workers {
            let j = jobs.clone();
            let h = std::thread::Builder::new()
                .name(format!("plan-worker-{i}"))
                .spawn(move || j.worker())
                .map_err(|e| JobError::Store(e.to_string()))?;
            lock(&jobs.inner.workers).push(h);
        }
        Ok(jobs)
    }

    /// The settings.
    pub fn config(&self) -> &Config {
        &self.inner.cfg
    }

    fn new_live(&self, rec: JobRecord) -> Arc<Live> {
        let (tx, _) = broadcast::channel(1024);
        let id = rec.id.clone();
        let live = Arc::new(Live {
            events: Mutex::new(Vec::new()),
            tx,
            cancel: AtomicBool::new(false),
            rec: Mutex::new(rec),
        });
        lock(&self.inner.live).insert(id, live.clone());
        live
    }

    fn push_event(&self, live: &Live, event: &str, data: serde_json::Value) {
        let mut events = lock(&live.events);
        let ev = Arc::new(JobEvent {
            seq: events.len(),
            job_id: lock(&live.rec).id.clone(),
            event: event.to_string(),
            data,
        });
        events.push(ev.clone());
        let _ = live.tx.send(ev);
    }

    /// Validates and enqueues a plan; the record is durable before this returns.
    pub fn submit(&self, mut req: PlanRequest) -> Result<JobView, JobError> {
        req.scenario.resolve_degrees();
        let refused = |reason: &str| {
            self.inner
                .metrics
                .refused
                .with_label_values(&[reason])
                .inc()
        };
        if let Err(e) = check_request(&req) {
            refused("invalid");
            return Err(e);
        }
        let mut q = lock(&self.inner.q);
        if !q.accepting {
            refused("shutting_down");
            return Err(JobError::ShuttingDown);
        }
        if q.waiting.len() >= self.inner.cfg.max_queue {
            refused("queue_full");
            let workers = self.inner.cfg.workers.max(1) as f64;
            let wait = (q.waiting.len() as f64 + q.running as f64) * q.mean_job_s / workers;
            return Err(JobError::QueueFull {
                retry_after_s: wait.ceil().clamp(1.0, 3600.0) as u64,
            });
        }
        let rec = JobRecord {
            id: uuid::Uuid::new_v4().to_string(),
            seq: q.next_seq,
            status: JobStatus::Queued,
            submitted_at: now_s(),
            started_at: None,
            finished_at: None,
            request: req,
            error: None,
            attempts: 0,
        };
        self.inner
            .store
            .put_job(&rec)
            .map_err(|e| JobError::Store(e.to_string()))?;
        q.next_seq += 1;
        self.inner.metrics.submitted.inc();
        let id = rec.id.clone();
        let live = self.new_live(rec);
        self.push_event(
            &live,
            ACCEPTED,
            serde_json::json!({"links": JobLinks::of(&id)}),
        );
        q.waiting.push_back(id.clone());
        drop(q);
        self.inner.cv.notify_one();
        self.view(&id)
    }

    /// A job's view.
    pub fn view(&self, id: &str) -> Result<JobView, JobError> {
        let live = lock(&self.inner.live).get(id).cloned();
        if let Some(live) = live {
            let rec = lock(&live.rec).clone();
            let events = lock(&live.events);
            return Ok(view_of(
                &rec,
                events.len(),
                events.last().map(|e| e.event.clone()),
            ));
        }
        match self
            .inner
            .store
            .get_job(id)
            .map_err(|e| JobError::Store(e.to_string()))?
        {
            Some(rec) => {
                let events = self.stored_events(id);
                Ok(view_of(
                    &rec,
                    events.len(),
                    events.last().map(|e| e.event.clone()),
                ))
            }
            None => Err(JobError::NotFound(format!("no job {id}"))),
        }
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
            .inner
            .store
            .get_job(id)
            .map_err(|e| JobError::Store(e.to_string()))?
            .ok_or_else(|| JobError::NotFound(id.into()))?;
        let bytes = self
            .inner
            .store
            .get_result(id)
            .map_err(|e| JobError::Store(e.to_string()))?
            .ok_or_else(|| JobError::Store(format!("job {id} is done but has no stored result")))?;
        Ok((rec.request, bytes))
    }

    /// The events so far and a receiver for the rest.
    pub fn subscribe(&self, id: &str) -> Result<Subscription, JobError> {
        let live = lock(&self.inner.live).get(id).cloned();
        if let Some(live) = live {
            let events = lock(&live.events);
            let over = lock(&live.rec).status.is_terminal();
            let rx = if over {
                None
            } else {
                Some(live.tx.subscribe())
            };
            return Ok(Subscription {
                past: events.clone(),
                rx,
            });
        }
        let rec = self
            .inner
            .store
            .get_job(id)
            .map_err(|e| JobError::Store(e.to_string()))?;
        if rec.is_none() {
            return Err(JobError::NotFound(format!("no job {id}")));
        }
        let events = self.stored_events(id);
        Ok(Subscription {
            past: events.into_iter().map(Arc::new).collect(),
            rx: None,
        })
    }

    /// The event log of a finished job, from the store (empty when there is none).
    fn stored_events(&self, id: &str) -> Vec<JobEvent> {
        self.inner
            .store
            .get_events(id)
            .ok()
            .flatten()
            .and_then(|b| serde_json::from_slice(&b).ok())
            .unwrap_or_default()
    }

    /// Events after `seq` that a lagging subscriber missed.
    pub fn events_after(&self, id: &str, seq: Option<usize>) -> Vec<Arc<JobEvent>> {
        let live = lock(&self.inner.live).get(id).cloned();
        match live {
            Some(l) => lock(&l.events)
                .iter()
                .filter(|e| seq.is_none_or(|s| e.seq > s))
                .cloned()
                .collect(),
            None => Vec::new(),
        }
    }

    /// Cancels a job: a queued one at once, a running one at its next stage boundary.
    pub fn cancel(&self, id: &str) -> Result<JobView, JobError> {
        let live = lock(&self.inner.live).get(id).cloned();
        let Some(live) = live else {
            let v = self.view(id)?;
            return Err(JobError::Conflict(format!(
                "job {id} is already over ({:?})",
                v.status
            )));
        };
        let status = lock(&live.rec).status;
        if status.is_terminal() {
            return Err(JobError::Conflict(format!("job {id} is already over")));
        }
        live.cancel.store(true, Ordering::SeqCst);
        let removed = {
            let mut q = lock(&self.inner.q);
            let before = q.waiting.len();
            q.waiting.retain(|j| j != id);
            before != q.waiting.len()
        };
        if removed {
            self.finish(
                &live,
                JobStatus::Cancelled,
                None,
                Some("cancelled by the client".into()),
            );
        }
        self.view(id)
    }

    /// A page of jobs, newest first: at most `limit` (1 to [`MAX_LIST`]) submitted before
    /// `before`.
    pub fn list(&self, before: Option<u64>, limit: usize) -> Result<JobList, JobError> {
        let limit = limit.clamp(1, MAX_LIST);
        let recs = self
            .inner
            .store
            .list(before, limit)
            .map_err(|e| JobError::Store(e.to_string()))?;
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
        lock(&self.inner.live).remove(id);
        match self.inner.store.delete(id) {
            Ok(true) => Ok(()),
            Ok(false) => Err(JobError::NotFound(format!("no job {id}"))),
            Err(e) => Err(JobError::Store(e.to_string())),
        }
    }

    /// Deletes the finished jobs past [`Config::keep_finished`]; the number deleted.
    pub fn prune_expired(&self) -> usize {
        let Some(keep) = self.inner.cfg.keep_finished else {
            return 0;
        };
        let cutoff = now_s() - keep.as_secs_f64();
        let ids = match self.inner.store.finished_before(cutoff) {
            Ok(ids) => ids,
            Err(e) => {
                tracing::error!(error = %e, "retention: cannot scan the store");
                return 0;
            }
        };
        let mut n = 0;
        for id in ids {
            lock(&self.inner.live).remove(&id);
            match self.inner.store.delete(&id) {
                Ok(true) => n += 1,
                Ok(false) => {}
                Err(e) => tracing::error!(job = %id, error = %e, "retention: cannot delete"),
            }
        }
        if n > 0 {
            tracing::info!(deleted = n, "retention: finished jobs deleted");
        }
        n
    }

    /// The permits that bound the handlers' blocking work (as many as plan workers).
    pub fn heavy(&self) -> Arc<tokio::sync::Semaphore> {
        self.inner.heavy.clone()
    }

    /// A finished job's mission recording: made at the first request and stored, then read.
    pub fn recording(&self, id: &str) -> Result<Vec<u8>, JobError> {
        let store_err = |e: crate::store::StoreError| JobError::Store(e.to_string());
        if let Some(rrd) = self.inner.store.get_recording(id).map_err(store_err)? {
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
        self.inner
            .store
            .put_recording(id, &rrd)
            .map_err(store_err)?;
        Ok(rrd)
    }

    /// `GET /metrics`: the counters in the Prometheus text format ([`crate::metrics`]).
    pub fn metrics_text(&self) -> String {
        let (queued, running) = self.counts();
        self.inner.metrics.encode(queued, running)
    }

    /// Counts for health checks: (queued, running).
    pub fn counts(&self) -> (usize, usize) {
        let q = lock(&self.inner.q);
        (q.waiting.len(), q.running)
    }

    /// True while submissions are accepted.
    pub fn accepting(&self) -> bool {
        lock(&self.inner.q).accepting
    }

    /// The first moment of a drain: from now on submissions are refused and `/readyz` answers
    /// 503, while the workers go on ([`Jobs::shutdown`] stops them).
    pub fn begin_drain(&self) {
        lock(&self.inner.q).accepting = false;
    }

    /// Graceful shutdown: refuse new jobs, let running plans finish for up to `grace`, then
    /// stop them and leave them queued in the store (the next start runs them again); queued
    /// jobs stay queued in the store. Blocks until the workers are gone.
    pub fn shutdown(&self, grace: Duration) {
        {
            let mut q = lock(&self.inner.q);
            q.accepting = false;
            q.stop = true;
        }
        self.inner.cv.notify_all();
        let t0 = Instant::now();
        while self.counts().1 > 0 && t0.elapsed() < grace {
            std::thread::sleep(Duration::from_millis(20));
        }
        self.inner.abort.store(true, Ordering::SeqCst);
        let handles: Vec<_> = lock(&self.inner.workers).drain(..).collect();
        for h in handles {
            let _ = h.join();
        }
    }

    fn worker(&self) {
        loop {
            let id = {
                let mut q = lock(&self.inner.q);
                loop {
                    if q.stop {
                        return;
                    }
                    if let Some(id) = q.waiting.pop_front() {
                        q.running += 1;
                        break id;
                    }
                    q = self.inner.cv.wait(q).unwrap_or_else(|p| p.into_inner());
                }
            };
            let t0 = Instant::now();
            self.run(&id);
            let mut q = lock(&self.inner.q);
            q.running -= 1;
            q.mean_job_s = 0.8 * q.mean_job_s + 0.2 * t0.elapsed().as_secs_f64();
        }
    }

    fn run(&self, id: &str) {
        let Some(live) = lock(&self.inner.live).get(id).cloned() else {
            return;
        };
        if live.cancel.load(Ordering::SeqCst) {
            self.finish(
                &live,
                JobStatus::Cancelled,
                None,
                Some("cancelled by the client".into()),
            );
            return;
        }
        let req = {
            let mut rec = lock(&live.rec);
            rec.status = JobStatus::Running;
            rec.started_at = Some(now_s());
            rec.attempts += 1;
            if let Err(e) = self.inner.store.put_job(&rec) {
                tracing::error!(job = id, error = %e, "cannot mark the job running");
            }
            rec.request.clone()
        };
        tracing::info!(job = id, "plan started");
        self.inner.metrics.started.inc();
        let run_t0 = Instant::now();
        self.plan_job(id, &live, req);
        self.inner.metrics.ran(run_t0.elapsed().as_secs_f64());
    }

    fn plan_job(&self, id: &str, live: &Live, req: PlanRequest) {
        let Some(dep) = deployer(&req.options.deployer) else {
            self.finish(
                live,
                JobStatus::Failed,
                None,
                Some(format!("unknown deployer {}", req.options.deployer)),
            );
            return;
        };
        let deadline = Instant::now() + self.inner.cfg.job_timeout;
        let mut timed_out = false;
        let mut observer = |ev: PlanEvent| -> bool {
            let data = serde_json::to_value(&ev).unwrap_or(serde_json::Value::Null);
            self.push_event(live, ev.name(), data);
            if Instant::now() > deadline {
                timed_out = true;
            }
            !(timed_out
                || live.cancel.load(Ordering::SeqCst)
                || self.inner.abort.load(Ordering::SeqCst))
        };
        // Asked inside the long stages too (Stage One's search, every A* leg), so that a time
        // limit or a cancel stops a plan within about a second whatever stage it is in.
        let stop = || {
            Instant::now() > deadline
                || live.cancel.load(Ordering::SeqCst)
                || self.inner.abort.load(Ordering::SeqCst)
        };
        let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            plan::plan_until(
                &req.scenario,
                dep.as_ref(),
                &req.options.plan_options(),
                &mut observer,
                &stop,
            )
        }));
        let timed_out = timed_out || Instant::now() > deadline;
        match outcome {
            Ok(Ok(result)) => match serde_json::to_vec(&result) {
                Ok(bytes) => {
                    tracing::info!(
                        job = id,
                        ms = result.timings_ms.total,
                        success = result.metrics.success_rate,
                        "plan done"
                    );
                    self.finish(live, JobStatus::Done, Some(bytes), None)
                }
                Err(e) => self.finish(
                    live,
                    JobStatus::Failed,
                    None,
                    Some(format!("cannot serialise the result: {e}")),
                ),
            },
            Ok(Err(PlanError::Cancelled))
            | Ok(Err(PlanError::Deploy(hdnf_core::deploy::DeployError::Cancelled))) => {
                if self.inner.abort.load(Ordering::SeqCst) && !live.cancel.load(Ordering::SeqCst) {
                    // Shutting down: leave it queued for the next start.
                    let mut rec = lock(&live.rec);
                    rec.status = JobStatus::Queued;
                    rec.started_at = None;
                    let _ = self.inner.store.put_job(&rec);
                    tracing::warn!(job = id, "plan interrupted by shutdown; it stays queued");
                } else if timed_out {
                    let secs = self.inner.cfg.job_timeout.as_secs_f64();
                    self.finish(
                        live,
                        JobStatus::Cancelled,
                        None,
                        Some(format!("stopped by the time limit of {secs} s")),
                    );
                } else {
                    self.finish(
                        live,
                        JobStatus::Cancelled,
                        None,
                        Some("cancelled by the client".into()),
                    );
                }
            }
            Ok(Err(e)) => self.finish(live, JobStatus::Failed, None, Some(e.to_string())),
            Err(_) => {
                tracing::error!(job = id, "plan panicked");
                self.finish(
                    live,
                    JobStatus::Failed,
                    None,
                    Some("internal error while planning".into()),
                )
            }
        }
    }

    fn finish(
        &self,
        live: &Live,
        status: JobStatus,
        result: Option<Vec<u8>>,
        error: Option<String>,
    ) {
        let id = lock(&live.rec).id.clone();
        let (event, data) = match status {
            JobStatus::Done => (
                TERMINAL_EVENTS[0],
                serde_json::json!({"links": JobLinks::of(&id)}),
            ),
            JobStatus::Failed => (TERMINAL_EVENTS[1], serde_json::json!({"error": error})),
            _ => (TERMINAL_EVENTS[2], serde_json::json!({"error": error})),
        };
        // Durable first: the stored record, result and event log (with the terminal event)
        // are written before the event is published and the status flips, so that a client
        // that sees `done` can always fetch the result.
        let mut rec = lock(&live.rec).clone();
        rec.status = status;
        rec.finished_at = Some(now_s());
        rec.error = error;
        let events = {
            let evs = lock(&live.events);
            let terminal = JobEvent {
                seq: evs.len(),
                job_id: id.clone(),
                event: event.to_string(),
                data: data.clone(),
            };
            let mut refs: Vec<&JobEvent> = evs.iter().map(|e| e.as_ref()).collect();
            refs.push(&terminal);
            serde_json::to_vec(&refs).unwrap_or_else(|_| b"[]".to_vec())
        };
        if let Err(e) = self
            .inner
            .store
            .put_finished(&rec, result.as_deref(), &events)
        {
            tracing::error!(job = %id, error = %e, "cannot store the finished job");
            if status == JobStatus::Done {
                // A result that is not stored is not announced: the job fails instead.
                return self.finish(
                    live,
                    JobStatus::Failed,
                    None,
                    Some(format!("the result could not be stored: {e}")),
                );
            }
        }
        self.inner
            .metrics
            .finished(status, rec.finished_at.map(|f| f - rec.submitted_at));
        self.push_event(live, event, data);
        *lock(&live.rec) = rec;
        let due = {
            let mut q = lock(&self.inner.q);
            q.finished.push_back(id);
            while q.finished.len() > LIVE_FINISHED {
                if let Some(old) = q.finished.pop_front() {
                    lock(&self.inner.live).remove(&old);
                }
            }
            q.finished_count += 1;
            q.finished_count.is_multiple_of(PRUNE_EVERY)
        };
        if due {
            self.prune_expired();
        }
    }
}

fn view_of(rec: &JobRecord, events: usize, last: Option<String>) -> JobView {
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

/// A deployer by name.
pub fn deployer(name: &str) -> Option<Box<dyn Deployer>> {
    if name == POISON_DEPLOYER && std::env::var_os(POISON_ENV).is_some_and(|v| v == "1") {
        return Some(Box::new(Poison));
    }
    hdnf_policy::registry::deployer(name)
}

/// The name of the test-only deployer that aborts the process (a poison job), known only when
/// the service was started with [`POISON_ENV`]` = 1`: the crash tests prove with it that such a
/// job fails for good after [`MAX_ATTEMPTS`] runs instead of crashing every start.
pub const POISON_DEPLOYER: &str = "test_abort_process";

/// The environment variable that makes [`POISON_DEPLOYER`] known.
pub const POISON_ENV: &str = "HDNF_TEST_POISON_DEPLOYER";

struct Poison;

impl Deployer for Poison {
    fn name(&self) -> &str {
        POISON_DEPLOYER
    }

    fn deploy(
        &self,
        _ctx: &hdnf_core::deploy::DeployContext<'_>,
        _snapshot: &mut hdnf_core::deploy::SnapshotFn<'_>,
    ) -> Result<Vec<[f64; 3]>, hdnf_core::deploy::DeployError> {
        tracing::error!("the test-only deployer {POISON_DEPLOYER} aborts the process");
        std::process::abort()
    }
}

/// Checks what the scenario's own validation does not: the options, with pointers.
pub fn check_request(req: &PlanRequest) -> Result<(), JobError> {
    let mut errors = Vec::new();
    if let Err(e) = req.scenario.validate()
        && let ApiError::Invalid(f) = ApiError::from_input(e, "scenario")
    {
        errors.extend(f);
    }
    let o = &req.options;
    if deployer(&o.deployer).is_none() {
        errors.push(FieldProblem {
            pointer: "/options/deployer".into(),
            detail: format!(
                "unknown deployer `{}`; known: {}",
                o.deployer,
                hdnf_policy::registry::known()
            ),
        });
    }
    if let Err(e) = o.plan_options().validate() {
        errors.extend(
            e.iter()
                .map(|f| crate::problem::field_problem(f, "options")),
        );
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(JobError::Invalid(errors))
    }
}
