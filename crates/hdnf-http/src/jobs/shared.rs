//! The shared backend: replicas of the service over one PostgreSQL database ([`crate::pg`]).
//! Nothing about a job lives only in this process: the queue, the leases, the cancel requests
//! and the events are rows, so any replica answers for any job, and a replica that dies (even
//! by kill -9) loses nothing but the runs it held, which the others take over when their
//! leases run out.

use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

use tokio::sync::broadcast;

use super::run::{Outcome, execute};
use super::{
    Backend, Core, JobError, MAX_ATTEMPTS, Subscription, lock, now_s, poison_reason,
    terminal_event, view_of,
};
use crate::model::{JobEvent, JobLinks, JobView, PlanRequest};
use crate::pg::{Admitted, Cancelled, PgStore, off_runtime};
use crate::store::{JobRecord, JobStatus};

/// How often a stream of a running job looks for new events.
const POLL: Duration = Duration::from_millis(200);
/// How often an idle worker looks for queued jobs (a submission to this replica wakes one at
/// once).
const IDLE: Duration = Duration::from_millis(250);
/// How often retention runs.
const PRUNE_EVERY: Duration = Duration::from_secs(60);

struct Inner {
    core: Arc<Core>,
    store: PgStore,
    /// This replica's name in the leases (unique per start).
    replica: String,
    accepting: AtomicBool,
    stop: AtomicBool,
    abort: AtomicBool,
    running: AtomicUsize,
    wake: (Mutex<()>, Condvar),
    workers: Mutex<Vec<std::thread::JoinHandle<()>>>,
    /// One poller per job that a stream of this replica follows.
    watchers: Mutex<HashMap<String, broadcast::Sender<Arc<JobEvent>>>>,
}

/// The shared backend. Cheap to clone.
#[derive(Clone)]
pub(crate) struct SharedJobs {
    inner: Arc<Inner>,
}

impl SharedJobs {
    /// Connects, migrates, takes over the expired leases and starts the workers.
    pub(crate) fn start(
        url: &str,
        schema: Option<&str>,
        core: Arc<Core>,
    ) -> Result<Arc<SharedJobs>, JobError> {
        let conns = (2 * core.cfg.workers + 8).min(64) as u32;
        let store = off_runtime(|| PgStore::open(url, schema, conns))?;
        Self::start_on(store, core)
    }

    pub(crate) fn start_on(store: PgStore, core: Arc<Core>) -> Result<Arc<SharedJobs>, JobError> {
        let workers = core.cfg.workers;
        let jobs = SharedJobs {
            inner: Arc::new(Inner {
                core,
                store,
                replica: uuid::Uuid::new_v4().to_string(),
                accepting: AtomicBool::new(true),
                stop: AtomicBool::new(false),
                abort: AtomicBool::new(false),
                running: AtomicUsize::new(0),
                wake: (Mutex::new(()), Condvar::new()),
                workers: Mutex::new(Vec::new()),
                watchers: Mutex::new(HashMap::new()),
            }),
        };
        off_runtime(|| {
            jobs.expire_leases();
            jobs.prune_expired();
        });
        for i in 0..workers {
            let j = jobs.clone();
            let h = std::thread::Builder::new()
                .name(format!("plan-worker-{i}"))
                .spawn(move || j.worker(i))
                .map_err(|e| JobError::Store(e.to_string()))?;
            lock(&jobs.inner.workers).push(h);
        }
        tracing::info!(replica = %jobs.inner.replica, "job store: PostgreSQL, shared by replicas");
        Ok(Arc::new(jobs))
    }

    fn expire_leases(&self) {
        match self
            .inner
            .store
            .expire_leases(MAX_ATTEMPTS, now_s(), &poison_reason)
        {
            Ok(expired) => {
                for e in expired {
                    if e.failed_for_good {
                        tracing::error!(job = %e.id, "poison job failed for good");
                        let m = &self.inner.core.metrics;
                        m.finished(JobStatus::Failed, None);
                    } else {
                        tracing::warn!(job = %e.id, "lease ran out; the job is queued again");
                        self.inner.core.metrics.requeued.inc();
                    }
                }
            }
            Err(e) => tracing::error!(error = %e, "cannot expire the leases"),
        }
    }

    fn sleep_idle(&self) {
        let (m, cv) = &self.inner.wake;
        let g = lock(m);
        let _ = cv.wait_timeout(g, IDLE);
    }

    fn worker(&self, index: usize) {
        let lease = self.inner.core.cfg.lease;
        let mut last_expiry = Instant::now();
        let mut last_prune = Instant::now();
        loop {
            if self.inner.stop.load(Ordering::SeqCst) {
                return;
            }
            // One worker per replica looks after the leases and the retention.
            if index == 0 && last_expiry.elapsed() >= lease / 2 {
                self.expire_leases();
                last_expiry = Instant::now();
            }
            if index == 0 && last_prune.elapsed() >= PRUNE_EVERY {
                self.prune_expired();
                last_prune = Instant::now();
            }
            let owner = format!("{}/{index}/{}", self.inner.replica, uuid::Uuid::new_v4());
            self.inner.running.fetch_add(1, Ordering::SeqCst);
            match self.inner.store.claim(&owner, lease, now_s()) {
                Ok(Some(claimed)) => self.run(&owner, claimed.rec, claimed.next_event),
                Ok(None) => {
                    self.inner.running.fetch_sub(1, Ordering::SeqCst);
                    self.sleep_idle();
                    continue;
                }
                Err(e) => {
                    tracing::error!(error = %e, "cannot claim a job");
                    self.inner.running.fetch_sub(1, Ordering::SeqCst);
                    std::thread::sleep(IDLE * 4);
                    continue;
                }
            }
            self.inner.running.fetch_sub(1, Ordering::SeqCst);
        }
    }

    fn run(&self, owner: &str, rec: JobRecord, next_event: usize) {
        let id = rec.id.clone();
        let core = &self.inner.core;
        let store = &self.inner.store;
        tracing::info!(job = %id, attempt = rec.attempts, "plan started");
        core.metrics.started.inc();
        let run_t0 = Instant::now();
        let cancelled = AtomicBool::new(false);
        let lost = AtomicBool::new(false);
        let over = AtomicBool::new(false);
        let lease = core.cfg.lease;
        let beat = (lease / 4).min(Duration::from_millis(500));
        let outcome = std::thread::scope(|s| {
            // The heartbeat: renews the lease and reads a cancel request, until the run is over.
            s.spawn(|| {
                let mut last_ok = Instant::now();
                while !over.load(Ordering::SeqCst) {
                    let t = Instant::now();
                    while t.elapsed() < beat && !over.load(Ordering::SeqCst) {
                        std::thread::sleep(Duration::from_millis(20));
                    }
                    if over.load(Ordering::SeqCst) {
                        return;
                    }
                    match store.heartbeat(&id, owner, lease) {
                        Ok(Some(c)) => {
                            last_ok = Instant::now();
                            cancelled.store(c, Ordering::SeqCst);
                        }
                        Ok(None) => {
                            tracing::warn!(job = %id, "lease lost; the run stops");
                            lost.store(true, Ordering::SeqCst);
                            return;
                        }
                        Err(e) => {
                            tracing::error!(job = %id, error = %e, "heartbeat failed");
                            if last_ok.elapsed() >= lease {
                                lost.store(true, Ordering::SeqCst);
                                return;
                            }
                        }
                    }
                }
            });
            let mut seq = next_event;
            let outcome = execute(
                &id,
                &rec.request,
                core.cfg.job_timeout,
                &mut |name, data| {
                    let ev = JobEvent {
                        seq,
                        job_id: id.clone(),
                        event: name.to_string(),
                        data,
                    };
                    seq += 1;
                    match store.append_event(owner, &ev) {
                        Ok(true) => {}
                        Ok(false) => lost.store(true, Ordering::SeqCst),
                        Err(e) => tracing::error!(job = %id, error = %e, "cannot store an event"),
                    }
                },
                &|| cancelled.load(Ordering::SeqCst),
                &|| self.inner.abort.load(Ordering::SeqCst) || lost.load(Ordering::SeqCst),
            );
            over.store(true, Ordering::SeqCst);
            outcome
        });
        let (status, result, error) = match outcome {
            Outcome::Done(bytes) => (JobStatus::Done, Some(bytes), None),
            Outcome::Failed(why) => (JobStatus::Failed, None, Some(why)),
            Outcome::Cancelled(why) => (JobStatus::Cancelled, None, Some(why)),
            Outcome::Interrupted => {
                if !lost.load(Ordering::SeqCst)
                    && let Err(e) = store.release(&id, owner)
                {
                    tracing::error!(job = %id, error = %e, "cannot give the job back");
                }
                core.metrics.ran(run_t0.elapsed().as_secs_f64());
                return;
            }
        };
        self.finish(owner, &rec, status, result, error);
        core.metrics.ran(run_t0.elapsed().as_secs_f64());
    }

    fn finish(
        &self,
        owner: &str,
        rec: &JobRecord,
        status: JobStatus,
        result: Option<Vec<u8>>,
        error: Option<String>,
    ) {
        let finished_at = now_s();
        let (name, data) = terminal_event(&rec.id, status, error.as_deref());
        let stored = self.inner.store.finish(
            &rec.id,
            owner,
            status,
            finished_at,
            error.as_deref(),
            result.as_deref(),
            (name, &data),
        );
        match stored {
            Ok(true) => {
                let latency = finished_at - rec.submitted_at;
                self.inner.core.metrics.finished(status, Some(latency));
            }
            Ok(false) => {
                tracing::warn!(job = %rec.id, "lease lost before the end; another run owns the job")
            }
            Err(e) => {
                tracing::error!(job = %rec.id, error = %e, "cannot store the finished job");
                if status == JobStatus::Done {
                    // A result that is not stored is not announced: the job fails instead.
                    let why = format!("the result could not be stored: {e}");
                    self.finish(owner, rec, JobStatus::Failed, None, Some(why));
                }
            }
        }
    }

    /// The poller that feeds this replica's streams of job `id`: it reads the new events every
    /// [`POLL`] and stops at the terminal one, or when no stream listens any more.
    fn watch(&self, id: &str) -> broadcast::Receiver<Arc<JobEvent>> {
        let mut watchers = lock(&self.inner.watchers);
        if let Some(tx) = watchers.get(id) {
            return tx.subscribe();
        }
        let (tx, rx) = broadcast::channel(1024);
        watchers.insert(id.to_string(), tx.clone());
        let me = self.clone();
        let id = id.to_string();
        let spawned = std::thread::Builder::new()
            .name("job-watch".into())
            .spawn(move || me.poll_events(&id, tx));
        if let Err(e) = spawned {
            tracing::error!(error = %e, "cannot follow a job's events");
        }
        rx
    }

    fn poll_events(&self, id: &str, tx: broadcast::Sender<Arc<JobEvent>>) {
        let mut last: Option<usize> = None;
        loop {
            std::thread::sleep(POLL);
            let done = match self.inner.store.events(id, last) {
                Ok(evs) => {
                    let mut done = false;
                    for e in evs {
                        last = Some(e.seq);
                        done |= super::is_terminal(&e.event);
                        let _ = tx.send(Arc::new(e));
                    }
                    done
                }
                Err(e) => {
                    tracing::error!(job = id, error = %e, "cannot read a job's events");
                    false
                }
            };
            let mut watchers = lock(&self.inner.watchers);
            if done || tx.receiver_count() == 0 || self.inner.stop.load(Ordering::SeqCst) {
                watchers.remove(id);
                return;
            }
        }
    }
}

impl Backend for SharedJobs {
    fn submit(&self, req: PlanRequest) -> Result<String, JobError> {
        off_runtime(|| {
            let core = &self.inner.core;
            let refused = |reason: &str| core.metrics.refused.with_label_values(&[reason]).inc();
            if !self.inner.accepting.load(Ordering::SeqCst) {
                refused("shutting_down");
                return Err(JobError::ShuttingDown);
            }
            let id = uuid::Uuid::new_v4().to_string();
            let accepted = serde_json::json!({"links": JobLinks::of(&id)});
            let admitted =
                self.inner
                    .store
                    .insert(&id, now_s(), &req, &accepted, core.cfg.max_queue)?;
            match admitted {
                Admitted::Queued => {
                    core.metrics.submitted.inc();
                    self.inner.wake.1.notify_one();
                    Ok(id)
                }
                Admitted::Full(queued, running) => {
                    refused("queue_full");
                    // Without the replicas' own means, a second per plan and worker of this one.
                    let workers = core.cfg.workers.max(1) as f64;
                    let wait = (queued + running) as f64 / workers;
                    Err(JobError::QueueFull {
                        retry_after_s: wait.ceil().clamp(1.0, 3600.0) as u64,
                    })
                }
            }
        })
    }

    fn view(&self, id: &str) -> Result<JobView, JobError> {
        off_runtime(|| match self.inner.store.get_view(id)? {
            Some((rec, n, last)) => Ok(view_of(&rec, n, last)),
            None => Err(JobError::NotFound(format!("no job {id}"))),
        })
    }

    fn record(&self, id: &str) -> Result<Option<JobRecord>, JobError> {
        off_runtime(|| Ok(self.inner.store.get_job(id)?))
    }

    fn result_bytes(&self, id: &str) -> Result<Option<Vec<u8>>, JobError> {
        off_runtime(|| Ok(self.inner.store.get_result(id)?))
    }

    fn subscribe(&self, id: &str) -> Result<Subscription, JobError> {
        off_runtime(|| {
            let Some(rec) = self.inner.store.get_job(id)? else {
                return Err(JobError::NotFound(format!("no job {id}")));
            };
            // Listen first, then read: every event is in what was read or in what is heard.
            let rx = (!rec.status.is_terminal()).then(|| self.watch(id));
            let past = self.inner.store.events(id, None)?;
            let over = past.last().is_some_and(|e| super::is_terminal(&e.event));
            Ok(Subscription {
                past: past.into_iter().map(Arc::new).collect(),
                rx: if over { None } else { rx },
            })
        })
    }

    fn events_after(&self, id: &str, seq: Option<usize>) -> Vec<Arc<JobEvent>> {
        off_runtime(|| match self.inner.store.events(id, seq) {
            Ok(evs) => evs.into_iter().map(Arc::new).collect(),
            Err(e) => {
                tracing::error!(job = id, error = %e, "cannot read a job's events");
                Vec::new()
            }
        })
    }

    fn cancel(&self, id: &str) -> Result<(), JobError> {
        off_runtime(|| {
            match self
                .inner
                .store
                .cancel(id, now_s(), "cancelled by the client")?
            {
                Cancelled::NotFound => Err(JobError::NotFound(format!("no job {id}"))),
                Cancelled::Over => Err(JobError::Conflict(format!("job {id} is already over"))),
                Cancelled::Now => {
                    self.inner.core.metrics.finished(JobStatus::Cancelled, None);
                    Ok(())
                }
                Cancelled::Requested => Ok(()),
            }
        })
    }

    fn list(&self, before: Option<u64>, limit: usize) -> Result<Vec<JobRecord>, JobError> {
        off_runtime(|| Ok(self.inner.store.list(before, limit)?))
    }

    fn delete(&self, id: &str) -> Result<bool, JobError> {
        off_runtime(|| Ok(self.inner.store.delete(id)?))
    }

    fn prune_expired(&self) -> usize {
        off_runtime(|| {
            let Some(keep) = self.inner.core.cfg.keep_finished else {
                return 0;
            };
            match self
                .inner
                .store
                .delete_finished_before(now_s() - keep.as_secs_f64())
            {
                Ok(n) => {
                    if n > 0 {
                        tracing::info!(deleted = n, "retention: finished jobs deleted");
                    }
                    n as usize
                }
                Err(e) => {
                    tracing::error!(error = %e, "retention: cannot delete");
                    0
                }
            }
        })
    }

    fn get_recording(&self, id: &str) -> Result<Option<Vec<u8>>, JobError> {
        off_runtime(|| Ok(self.inner.store.get_recording(id)?))
    }

    fn put_recording(&self, id: &str, rrd: &[u8]) -> Result<(), JobError> {
        off_runtime(|| Ok(self.inner.store.put_recording(id, rrd)?))
    }

    fn counts(&self) -> (usize, usize) {
        off_runtime(|| {
            self.inner.store.counts().unwrap_or_else(|e| {
                tracing::error!(error = %e, "cannot count the jobs");
                (0, 0)
            })
        })
    }

    fn accepting(&self) -> bool {
        self.inner.accepting.load(Ordering::SeqCst)
    }

    fn begin_drain(&self) {
        self.inner.accepting.store(false, Ordering::SeqCst);
    }

    fn shutdown(&self, grace: Duration) {
        self.inner.accepting.store(false, Ordering::SeqCst);
        self.inner.stop.store(true, Ordering::SeqCst);
        self.inner.wake.1.notify_all();
        let t0 = Instant::now();
        while self.inner.running.load(Ordering::SeqCst) > 0 && t0.elapsed() < grace {
            std::thread::sleep(Duration::from_millis(20));
        }
        self.inner.abort.store(true, Ordering::SeqCst);
        let handles: Vec<_> = lock(&self.inner.workers).drain(..).collect();
        for h in handles {
            let _ = h.join();
        }
    }
}
