//! The local backend: one process over the embedded redb store. The queue, the cancel flags
//! and the event streams live in this process's memory; the store keeps every accepted job, so
//! that a restart queues the unfinished ones again.

use std::collections::{HashMap, VecDeque};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

use tokio::sync::broadcast;

use super::run::{Outcome, execute};
use super::{
    ACCEPTED, Backend, Core, JobError, MAX_ATTEMPTS, Subscription, lock, now_s, poison_reason,
    terminal_event, view_of,
};
use crate::model::{JobEvent, JobLinks, JobView, PlanRequest};
use crate::store::{JobRecord, JobStatus, Store};

/// Retention runs after every this many finished jobs (and at start).
const PRUNE_EVERY: u64 = 16;

/// Events kept per finished job in memory before the oldest are evicted (they stay in the store).
const LIVE_FINISHED: usize = 256;

/// The in-memory state of one job.
struct Live {
    events: Mutex<Vec<Arc<JobEvent>>>,
    /// The number of the first event: 0, or for a job queued again at start-up
    /// [`requeued_event_base`].
    event_base: usize,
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
    core: Arc<Core>,
    store: Store,
    q: Mutex<Queue>,
    cv: Condvar,
    live: Mutex<HashMap<String, Arc<Live>>>,
    abort: AtomicBool,
    workers: Mutex<Vec<std::thread::JoinHandle<()>>>,
}

/// How far apart the event numbers of two openings of the store lie: far more events than a
/// run gives (a few per stage, one per deployment step and per UAV: a few hundred at the input
/// limits).
const EVENTS_PER_OPENING: usize = 1 << 20;

/// The first event number of a job queued again by the `opened`-th opening of the store: above
/// every number that an earlier opening gave (at most `(opened - 1) · EVENTS_PER_OPENING` plus
/// one run's events), and below 2^53, which a page's JavaScript reads exactly, for 2^33
/// openings.
fn requeued_event_base(opened: u64) -> usize {
    (opened as usize).saturating_mul(EVENTS_PER_OPENING)
}

/// The local backend. Cheap to clone.
#[derive(Clone)]
pub(crate) struct LocalJobs {
    inner: Arc<Inner>,
}

impl LocalJobs {
    /// Queues again every job the store holds unfinished, in submission order (a job that was
    /// running at each of its [`MAX_ATTEMPTS`] starts fails for good); then starts the workers.
    pub(crate) fn start(store: Store, core: Arc<Core>) -> Result<Arc<LocalJobs>, JobError> {
        let (unfinished, max_seq) = store.unfinished()?;
        core.metrics.requeued.inc_by(unfinished.len() as u64);
        let workers = core.cfg.workers;
        let inner = Arc::new(Inner {
            core,
            store,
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
            cv: Condvar::new(),
            live: Mutex::new(HashMap::new()),
            abort: AtomicBool::new(false),
            workers: Mutex::new(Vec::new()),
        });
        let jobs = LocalJobs { inner };
        for mut rec in unfinished {
            if rec.status == JobStatus::Running && rec.attempts >= MAX_ATTEMPTS {
                // The process died during each of its runs: a poison job, not run again.
                let why = poison_reason(rec.attempts);
                tracing::error!(job = %rec.id, attempts = rec.attempts, "poison job failed for good");
                let live = jobs.new_live(rec);
                jobs.finish(&live, JobStatus::Failed, None, Some(why));
                continue;
            }
            rec.status = JobStatus::Queued;
            rec.started_at = None;
            jobs.inner.store.put_job(&rec)?;
            let id = rec.id.clone();
            // The log of the run that died lived in that process; this one's numbers start
            // above any it gave, so a stream resumed with `Last-Event-ID` misses none.
            let live = jobs.new_live_from(rec, requeued_event_base(jobs.inner.store.opened()));
            jobs.push_event(&live, ACCEPTED, serde_json::json!({"requeued": true}));
            lock(&jobs.inner.q).waiting.push_back(id);
        }
        jobs.prune_expired();
        // Zero workers is allowed (a queue that only fills, for tests and tools).
        for i in 0..workers {
            let j = jobs.clone();
            let h = std::thread::Builder::new()
                .name(format!("plan-worker-{i}"))
                .spawn(move || j.worker())
                .map_err(|e| JobError::Store(e.to_string()))?;
            lock(&jobs.inner.workers).push(h);
        }
        Ok(Arc::new(jobs))
    }

    fn new_live(&self, rec: JobRecord) -> Arc<Live> {
        self.new_live_from(rec, 0)
    }

    /// A live job whose first event is numbered `event_base`.
    fn new_live_from(&self, rec: JobRecord, event_base: usize) -> Arc<Live> {
        let (tx, _) = broadcast::channel(1024);
        let id = rec.id.clone();
        let live = Arc::new(Live {
            events: Mutex::new(Vec::new()),
            event_base,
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
            seq: live.event_base + events.len(),
            job_id: lock(&live.rec).id.clone(),
            event: event.to_string(),
            data,
        });
        events.push(ev.clone());
        let _ = live.tx.send(ev);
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
            let why = Some("cancelled by the client".into());
            self.finish(&live, JobStatus::Cancelled, None, why);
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
        let metrics = &self.inner.core.metrics;
        metrics.started.inc();
        let run_t0 = Instant::now();
        let outcome = execute(
            id,
            &req,
            self.inner.core.cfg.job_timeout,
            &mut |name, data| self.push_event(&live, name, data),
            &|| live.cancel.load(Ordering::SeqCst),
            &|| self.inner.abort.load(Ordering::SeqCst),
        );
        match outcome {
            Outcome::Done(bytes) => self.finish(&live, JobStatus::Done, Some(bytes), None),
            Outcome::Failed(why) => self.finish(&live, JobStatus::Failed, None, Some(why)),
            Outcome::Cancelled(why) => self.finish(&live, JobStatus::Cancelled, None, Some(why)),
            Outcome::Interrupted => {
                // Shutting down: leave it queued for the next start.
                let mut rec = lock(&live.rec);
                rec.status = JobStatus::Queued;
                rec.started_at = None;
                let _ = self.inner.store.put_job(&rec);
            }
        }
        metrics.ran(run_t0.elapsed().as_secs_f64());
    }

    fn finish(
        &self,
        live: &Live,
        status: JobStatus,
        result: Option<Vec<u8>>,
        error: Option<String>,
    ) {
        let id = lock(&live.rec).id.clone();
        let (event, data) = terminal_event(&id, status, error.as_deref());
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
                seq: live.event_base + evs.len(),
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
            .core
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

impl Backend for LocalJobs {
    fn submit(&self, req: PlanRequest) -> Result<String, JobError> {
        let metrics = &self.inner.core.metrics;
        let refused = |reason: &str| metrics.refused.with_label_values(&[reason]).inc();
        let mut q = lock(&self.inner.q);
        if !q.accepting {
            refused("shutting_down");
            return Err(JobError::ShuttingDown);
        }
        let cfg = &self.inner.core.cfg;
        if q.waiting.len() >= cfg.max_queue {
            refused("queue_full");
            let workers = cfg.workers.max(1) as f64;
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
        self.inner.store.put_job(&rec)?;
        q.next_seq += 1;
        metrics.submitted.inc();
        let id = rec.id.clone();
        let live = self.new_live(rec);
        let links = serde_json::json!({"links": JobLinks::of(&id)});
        self.push_event(&live, ACCEPTED, links);
        q.waiting.push_back(id.clone());
        drop(q);
        self.inner.cv.notify_one();
        Ok(id)
    }

    fn view(&self, id: &str) -> Result<JobView, JobError> {
        let live = lock(&self.inner.live).get(id).cloned();
        if let Some(live) = live {
            let rec = lock(&live.rec).clone();
            let events = lock(&live.events);
            let last = events.last().map(|e| e.event.clone());
            return Ok(view_of(&rec, events.len(), last));
        }
        match self.inner.store.get_job(id)? {
            Some(rec) => {
                let events = self.stored_events(id);
                let last = events.last().map(|e| e.event.clone());
                Ok(view_of(&rec, events.len(), last))
            }
            None => Err(JobError::NotFound(format!("no job {id}"))),
        }
    }

    fn record(&self, id: &str) -> Result<Option<JobRecord>, JobError> {
        Ok(self.inner.store.get_job(id)?)
    }

    fn result_bytes(&self, id: &str) -> Result<Option<Vec<u8>>, JobError> {
        Ok(self.inner.store.get_result(id)?)
    }

    fn subscribe(&self, id: &str) -> Result<Subscription, JobError> {
        let live = lock(&self.inner.live).get(id).cloned();
        if let Some(live) = live {
            let events = lock(&live.events);
            let over = lock(&live.rec).status.is_terminal();
            let rx = (!over).then(|| live.tx.subscribe());
            return Ok(Subscription {
                past: events.clone(),
                rx,
            });
        }
        if self.inner.store.get_job(id)?.is_none() {
            return Err(JobError::NotFound(format!("no job {id}")));
        }
        let events = self.stored_events(id);
        Ok(Subscription {
            past: events.into_iter().map(Arc::new).collect(),
            rx: None,
        })
    }

    fn events_after(&self, id: &str, seq: Option<usize>) -> Vec<Arc<JobEvent>> {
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

    fn cancel(&self, id: &str) -> Result<(), JobError> {
        let live = lock(&self.inner.live).get(id).cloned();
        let Some(live) = live else {
            let v = self.view(id)?;
            return Err(JobError::Conflict(format!(
                "job {id} is already over ({:?})",
                v.status
            )));
        };
        if lock(&live.rec).status.is_terminal() {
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
            let why = Some("cancelled by the client".into());
            self.finish(&live, JobStatus::Cancelled, None, why);
        }
        Ok(())
    }

    fn list(&self, before: Option<u64>, limit: usize) -> Result<Vec<JobRecord>, JobError> {
        Ok(self.inner.store.list(before, limit)?)
    }

    fn delete(&self, id: &str) -> Result<bool, JobError> {
        lock(&self.inner.live).remove(id);
        Ok(self.inner.store.delete(id)?)
    }

    fn prune_expired(&self) -> usize {
        let Some(keep) = self.inner.core.cfg.keep_finished else {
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

    fn get_recording(&self, id: &str) -> Result<Option<Vec<u8>>, JobError> {
        Ok(self.inner.store.get_recording(id)?)
    }

    fn put_recording(&self, id: &str, rrd: &[u8]) -> Result<(), JobError> {
        Ok(self.inner.store.put_recording(id, rrd)?)
    }

    fn counts(&self) -> (usize, usize) {
        let q = lock(&self.inner.q);
        (q.waiting.len(), q.running)
    }

    fn accepting(&self) -> bool {
        lock(&self.inner.q).accepting
    }

    fn begin_drain(&self) {
        lock(&self.inner.q).accepting = false;
    }

    fn shutdown(&self, grace: Duration) {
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
}
