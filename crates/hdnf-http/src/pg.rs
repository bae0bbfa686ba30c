//! The shared job store: PostgreSQL, for replicas of the service (feature `postgres`).
//!
//! The shape is the one well-run job queues use: a `jobs` table with the status, the attempts
//! and the lease of the run in progress; workers claim the oldest queued job with
//! `FOR UPDATE SKIP LOCKED`, renew their lease by heartbeat, and every write a run makes is
//! fenced by its lease (a run whose lease was taken over writes nothing). A lease that runs out
//! queues the job again, and after [`crate::jobs::MAX_ATTEMPTS`] runs it fails for good. Each
//! job's events are rows of `job_events`, so any replica serves its streams; `job_runs` keeps
//! one row per run, the evidence that no two runs of a job overlapped.
//!
//! The client is the `postgres` crate (synchronous: the callers are worker threads and
//! `spawn_blocking`), pooled by r2d2. The schema is migrated at open by the numbered files of
//! `migrations/`, each applied once, in one transaction under an advisory lock so that
//! replicas starting together do not race: a tool such as refinery or sqlx would add a
//! dependency tree for these few lines.

use std::time::Duration;

use postgres::NoTls;
use r2d2_postgres::PostgresConnectionManager;

use crate::model::{JobEvent, PlanRequest};
use crate::store::{JobRecord, JobStatus, StoreError};

type Pool = r2d2::Pool<PostgresConnectionManager<NoTls>>;
type Conn = r2d2::PooledConnection<PostgresConnectionManager<NoTls>>;

/// The schema, in order: (version, SQL).
const MIGRATIONS: &[(i32, &str)] = &[(1, include_str!("../migrations/0001_jobs.sql"))];

/// How long one connection attempt may take where the URL sets no `connect_timeout`.
const CONNECT_TIMEOUT: Duration = Duration::from_secs(5);

/// The advisory lock keys: migrations, and the submissions (the queue bound is counted under
/// it, so that two replicas cannot both admit the last place).
const LOCK_MIGRATE: i64 = 0x6864_6e66_0001;
const LOCK_SUBMIT: i64 = 0x6864_6e66_0002;

const RECORD_COLUMNS: &str = "id, seq, status, submitted_at, started_at, finished_at, request, \
                              error, attempts";

/// Runs `f` where the synchronous client may block: on this thread, or on a scoped thread of
/// its own when this one belongs to a tokio runtime (an async handler, a test's runtime), where
/// the client's own `block_on` would panic.
pub(crate) fn off_runtime<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    if tokio::runtime::Handle::try_current().is_err() {
        return f();
    }
    std::thread::scope(|s| match s.spawn(f).join() {
        Ok(v) => v,
        Err(panic) => std::panic::resume_unwind(panic),
    })
}

fn err<E: std::fmt::Display>(e: E) -> StoreError {
    StoreError::new(format!("postgres: {e}"))
}

fn status_str(s: JobStatus) -> &'static str {
    match s {
        JobStatus::Queued => "queued",
        JobStatus::Running => "running",
        JobStatus::Done => "done",
        JobStatus::Failed => "failed",
        JobStatus::Cancelled => "cancelled",
    }
}

fn parse_status(s: &str) -> Result<JobStatus, StoreError> {
    Ok(match s {
        "queued" => JobStatus::Queued,
        "running" => JobStatus::Running,
        "done" => JobStatus::Done,
        "failed" => JobStatus::Failed,
        "cancelled" => JobStatus::Cancelled,
        other => return Err(StoreError::new(format!("postgres: unknown status {other}"))),
    })
}

fn record(row: &postgres::Row) -> Result<JobRecord, StoreError> {
    let request: &str = row.try_get("request").map_err(err)?;
    let request: PlanRequest = serde_json::from_str(request).map_err(err)?;
    Ok(JobRecord {
        id: row.try_get("id").map_err(err)?,
        seq: row.try_get::<_, i64>("seq").map_err(err)? as u64,
        status: parse_status(row.try_get("status").map_err(err)?)?,
        submitted_at: row.try_get("submitted_at").map_err(err)?,
        started_at: row.try_get("started_at").map_err(err)?,
        finished_at: row.try_get("finished_at").map_err(err)?,
        request,
        error: row.try_get("error").map_err(err)?,
        attempts: row.try_get::<_, i32>("attempts").map_err(err)?.max(0) as u32,
    })
}

fn event(job_id: &str, row: &postgres::Row) -> Result<JobEvent, StoreError> {
    let data: &str = row.try_get("data").map_err(err)?;
    Ok(JobEvent {
        seq: row.try_get::<_, i32>("seq").map_err(err)?.max(0) as usize,
        job_id: job_id.to_string(),
        event: row.try_get("event").map_err(err)?,
        data: serde_json::from_str(data).map_err(err)?,
    })
}

/// Sets the schema every pooled connection works in (the tests' isolation; `public` otherwise).
#[derive(Debug)]
struct SearchPath(String);

impl r2d2::CustomizeConnection<postgres::Client, postgres::Error> for SearchPath {
    fn on_acquire(&self, conn: &mut postgres::Client) -> Result<(), postgres::Error> {
        conn.batch_execute(&format!("SET search_path TO \"{}\"", self.0))
    }
}

/// What a submission found.
pub(crate) enum Admitted {
    /// Queued.
    Queued,
    /// The queue is at its bound: (queued, running) over every replica.
    Full(usize, usize),
}

/// A claimed job: its record and the sequence number its next event takes.
pub(crate) struct Claimed {
    pub(crate) rec: JobRecord,
    pub(crate) next_event: usize,
}

/// What a cancel found.
pub(crate) enum Cancelled {
    /// No such job.
    NotFound,
    /// Already over.
    Over,
    /// It was queued: cancelled now (its terminal event written).
    Now,
    /// It runs: its worker reads the request at its next heartbeat.
    Requested,
}

/// A job whose lease ran out, and what became of it.
pub(crate) struct Expired {
    pub(crate) id: String,
    pub(crate) failed_for_good: bool,
}

/// The PostgreSQL store.
pub struct PgStore {
    /// Always `Some` but in `drop`, which closes the connections off any async runtime.
    pool: Option<Pool>,
}

impl Drop for PgStore {
    fn drop(&mut self) {
        // Closing a connection blocks on the client's own runtime, which cannot run on a
        // thread of another (the last `Jobs` may be dropped in an async handler or test).
        if let Some(pool) = self.pool.take() {
            off_runtime(move || drop(pool));
        }
    }
}

impl PgStore {
    /// Connects (`postgres://user@host:port/db`, or a libpq key=value string) with a pool of
    /// at most `max_conns`, and migrates the schema. With `schema`, everything lives in that
    /// schema (created if missing) instead of `public`.
    pub fn open(url: &str, schema: Option<&str>, max_conns: u32) -> Result<PgStore, StoreError> {
        let mut config: postgres::Config = url.parse().map_err(err)?;
        if config.get_connect_timeout().is_none() {
            config.connect_timeout(CONNECT_TIMEOUT);
        }
        let mut builder = r2d2::Pool::builder()
            .max_size(max_conns.max(2))
            .min_idle(Some(1))
            .connection_timeout(Duration::from_secs(10));
        if let Some(s) = schema
            && !s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        {
            return Err(StoreError::new(format!("postgres: bad schema name {s}")));
        }
        // One connection first, outside the pool: a database that cannot be reached is said at
        // once, with the reason (r2d2 would retry for its whole timeout, then say "timed out").
        let mut first = config.connect(NoTls).map_err(err)?;
        if let Some(s) = schema {
            // The schema must exist before a connection can be customised into it.
            first
                .batch_execute(&format!("CREATE SCHEMA IF NOT EXISTS \"{s}\""))
                .map_err(err)?;
            builder = builder.connection_customizer(Box::new(SearchPath(s.to_string())));
        }
        drop(first);
        let manager = PostgresConnectionManager::new(config, NoTls);
        let pool = builder.build(manager).map_err(err)?;
        let store = PgStore { pool: Some(pool) };
        store.migrate()?;
        Ok(store)
    }

    fn conn(&self) -> Result<Conn, StoreError> {
        match &self.pool {
            Some(pool) => pool.get().map_err(err),
            None => Err(StoreError::new("postgres: the store is closed")),
        }
    }

    /// Applies the migrations this database has not seen, each once, in order.
    fn migrate(&self) -> Result<(), StoreError> {
        let mut c = self.conn()?;
        let mut t = c.transaction().map_err(err)?;
        t.execute("SELECT pg_advisory_xact_lock($1)", &[&LOCK_MIGRATE])
            .map_err(err)?;
        t.batch_execute(
            "CREATE TABLE IF NOT EXISTS hdnf_migrations (version integer PRIMARY KEY, \
             applied_at timestamptz NOT NULL DEFAULT now())",
        )
        .map_err(err)?;
        let done: i32 = t
            .query_one("SELECT coalesce(max(version), 0) FROM hdnf_migrations", &[])
            .map_err(err)?
            .get(0);
        for (version, sql) in MIGRATIONS.iter().filter(|(v, _)| *v > done) {
            t.batch_execute(sql).map_err(err)?;
            t.execute(
                "INSERT INTO hdnf_migrations (version) VALUES ($1)",
                &[version],
            )
            .map_err(err)?;
            tracing::info!(version, "job store: migration applied");
        }
        t.commit().map_err(err)
    }

    /// The schema version (the last migration applied).
    pub fn schema_version(&self) -> Result<i32, StoreError> {
        let mut c = self.conn()?;
        let row = c
            .query_one("SELECT coalesce(max(version), 0) FROM hdnf_migrations", &[])
            .map_err(err)?;
        Ok(row.get(0))
    }

    /// Queues a job with its `accepted` event, unless `max_queue` jobs are queued already
    /// (counted in the same transaction, under the submission lock).
    pub(crate) fn insert(
        &self,
        id: &str,
        submitted_at: f64,
        request: &PlanRequest,
        accepted: &serde_json::Value,
        max_queue: usize,
    ) -> Result<Admitted, StoreError> {
        let request = serde_json::to_string(request).map_err(err)?;
        let accepted = accepted.to_string();
        let mut c = self.conn()?;
        let mut t = c.transaction().map_err(err)?;
        t.execute("SELECT pg_advisory_xact_lock($1)", &[&LOCK_SUBMIT])
            .map_err(err)?;
        let (queued, running) = counts_in(&mut t)?;
        if queued >= max_queue {
            return Ok(Admitted::Full(queued, running));
        }
        t.execute(
            "INSERT INTO jobs (id, status, submitted_at, request) VALUES ($1, 'queued', $2, $3)",
            &[&id, &submitted_at, &request],
        )
        .map_err(err)?;
        t.execute(
            "INSERT INTO job_events (job_id, seq, event, data) VALUES ($1, 0, $2, $3)",
            &[&id, &crate::jobs::ACCEPTED, &accepted],
        )
        .map_err(err)?;
        t.commit().map_err(err)?;
        Ok(Admitted::Queued)
    }

    /// Claims the oldest queued job for `owner`, for `lease`: running, one more attempt, and a
    /// row in `job_runs`.
    pub(crate) fn claim(
        &self,
        owner: &str,
        lease: Duration,
        started_at: f64,
    ) -> Result<Option<Claimed>, StoreError> {
        let lease_s = lease.as_secs_f64();
        let mut c = self.conn()?;
        let mut t = c.transaction().map_err(err)?;
        let rows = t
            .query(
                &format!(
                    "WITH next AS (SELECT id FROM jobs WHERE status = 'queued' ORDER BY seq \
                     LIMIT 1 FOR UPDATE SKIP LOCKED) \
                     UPDATE jobs j SET status = 'running', attempts = j.attempts + 1, \
                     lease_owner = $1, lease_until = clock_timestamp() + make_interval(secs => $2), \
                     started_at = $3 FROM next WHERE j.id = next.id RETURNING {}",
                    RECORD_COLUMNS
                        .split(", ")
                        .map(|c| format!("j.{c}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
                &[&owner, &lease_s, &started_at],
            )
            .map_err(err)?;
        let Some(row) = rows.first() else {
            return Ok(None);
        };
        let rec = record(row)?;
        t.execute(
            "INSERT INTO job_runs (job_id, attempt, owner, started_at, lease_until) \
             VALUES ($1, $2, $3, clock_timestamp(), clock_timestamp() + make_interval(secs => $4))",
            &[&rec.id, &(rec.attempts as i32), &owner, &lease_s],
        )
        .map_err(err)?;
        let next: i32 = t
            .query_one(
                "SELECT coalesce(max(seq), -1) + 1 FROM job_events WHERE job_id = $1",
                &[&rec.id],
            )
            .map_err(err)?
            .get(0);
        t.commit().map_err(err)?;
        Ok(Some(Claimed {
            rec,
            next_event: next.max(0) as usize,
        }))
    }

    /// Renews `owner`'s lease on a running job: `Some(cancel requested)`, or `None` when the
    /// lease is no longer its own.
    pub(crate) fn heartbeat(
        &self,
        id: &str,
        owner: &str,
        lease: Duration,
    ) -> Result<Option<bool>, StoreError> {
        let lease_s = lease.as_secs_f64();
        let mut c = self.conn()?;
        let rows = c
            .query(
                "WITH j AS (UPDATE jobs SET lease_until = clock_timestamp() + make_interval(secs => $3) \
                 WHERE id = $1 AND lease_owner = $2 AND status = 'running' \
                 RETURNING cancel_requested), \
                 r AS (UPDATE job_runs SET lease_until = clock_timestamp() + make_interval(secs => $3) \
                 WHERE job_id = $1 AND owner = $2 AND EXISTS (SELECT 1 FROM j)) \
                 SELECT cancel_requested FROM j",
                &[&id, &owner, &lease_s],
            )
            .map_err(err)?;
        Ok(rows.first().map(|r| r.get(0)))
    }

    /// Writes one event of the run that `owner` holds (nothing when the lease is lost).
    pub(crate) fn append_event(&self, owner: &str, ev: &JobEvent) -> Result<bool, StoreError> {
        let mut c = self.conn()?;
        let n = c
            .execute(
                "INSERT INTO job_events (job_id, seq, event, data) \
                 SELECT $1, $2, $3, $4 WHERE EXISTS \
                 (SELECT 1 FROM jobs WHERE id = $1 AND lease_owner = $5 AND status = 'running')",
                &[
                    &ev.job_id,
                    &(ev.seq as i32),
                    &ev.event,
                    &ev.data.to_string(),
                    &owner,
                ],
            )
            .map_err(err)?;
        Ok(n == 1)
    }

    /// Ends `owner`'s run: the status, the result, the terminal event and the run's row, in one
    /// transaction. False (and nothing written) when the lease is no longer its own.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn finish(
        &self,
        id: &str,
        owner: &str,
        status: JobStatus,
        finished_at: f64,
        error: Option<&str>,
        result: Option<&[u8]>,
        terminal: (&str, &serde_json::Value),
    ) -> Result<bool, StoreError> {
        let mut c = self.conn()?;
        let mut t = c.transaction().map_err(err)?;
        let n = t
            .execute(
                "UPDATE jobs SET status = $3, finished_at = $4, error = $5, result = $6, \
                 lease_owner = NULL, lease_until = NULL \
                 WHERE id = $1 AND lease_owner = $2 AND status = 'running'",
                &[
                    &id,
                    &owner,
                    &status_str(status),
                    &finished_at,
                    &error,
                    &result,
                ],
            )
            .map_err(err)?;
        if n != 1 {
            return Ok(false);
        }
        append_last(&mut t, id, terminal.0, terminal.1)?;
        t.execute(
            "UPDATE job_runs SET ended_at = clock_timestamp(), outcome = $3 \
             WHERE job_id = $1 AND owner = $2",
            &[&id, &owner, &status_str(status)],
        )
        .map_err(err)?;
        t.commit().map_err(err)?;
        Ok(true)
    }

    /// Gives back `owner`'s run unfinished (a shutdown): queued again, with an `accepted`
    /// event that says so.
    pub(crate) fn release(&self, id: &str, owner: &str) -> Result<(), StoreError> {
        let mut c = self.conn()?;
        let mut t = c.transaction().map_err(err)?;
        let n = t
            .execute(
                "UPDATE jobs SET status = 'queued', started_at = NULL, lease_owner = NULL, \
                 lease_until = NULL WHERE id = $1 AND lease_owner = $2 AND status = 'running'",
                &[&id, &owner],
            )
            .map_err(err)?;
        if n == 1 {
            append_last(
                &mut t,
                id,
                crate::jobs::ACCEPTED,
                &serde_json::json!({"requeued": true}),
            )?;
            t.execute(
                "UPDATE job_runs SET ended_at = clock_timestamp(), outcome = 'interrupted' \
                 WHERE job_id = $1 AND owner = $2",
                &[&id, &owner],
            )
            .map_err(err)?;
        }
        t.commit().map_err(err)
    }

    /// Queues again every running job whose lease ran out (its replica died or hangs); one
    /// that has had `max_attempts` runs fails for good with `poison_reason`.
    pub(crate) fn expire_leases(
        &self,
        max_attempts: u32,
        now_s: f64,
        poison_reason: &dyn Fn(u32) -> String,
    ) -> Result<Vec<Expired>, StoreError> {
        let mut c = self.conn()?;
        let mut t = c.transaction().map_err(err)?;
        let rows = t
            .query(
                "SELECT id, attempts, lease_owner FROM jobs WHERE status = 'running' \
                 AND lease_until < clock_timestamp() FOR UPDATE SKIP LOCKED",
                &[],
            )
            .map_err(err)?;
        let mut out = Vec::new();
        for row in rows {
            let id: String = row.get(0);
            let attempts = row.get::<_, i32>(1).max(0) as u32;
            let owner: Option<String> = row.get(2);
            t.execute(
                "UPDATE job_runs SET outcome = 'lease_expired' \
                 WHERE job_id = $1 AND owner = $2 AND ended_at IS NULL",
                &[&id, &owner],
            )
            .map_err(err)?;
            let failed_for_good = attempts >= max_attempts;
            if failed_for_good {
                let why = poison_reason(attempts);
                t.execute(
                    "UPDATE jobs SET status = 'failed', finished_at = $2, error = $3, \
                     lease_owner = NULL, lease_until = NULL WHERE id = $1",
                    &[&id, &now_s, &why],
                )
                .map_err(err)?;
                let (name, data) = crate::jobs::terminal_event(&id, JobStatus::Failed, Some(&why));
                append_last(&mut t, &id, name, &data)?;
            } else {
                t.execute(
                    "UPDATE jobs SET status = 'queued', started_at = NULL, lease_owner = NULL, \
                     lease_until = NULL WHERE id = $1",
                    &[&id],
                )
                .map_err(err)?;
                let data = serde_json::json!({"requeued": true});
                append_last(&mut t, &id, crate::jobs::ACCEPTED, &data)?;
            }
            out.push(Expired {
                id,
                failed_for_good,
            });
        }
        t.commit().map_err(err)?;
        Ok(out)
    }

    /// Cancels a queued job now (with its terminal event), or asks a running one's worker to
    /// stop.
    pub(crate) fn cancel(&self, id: &str, now_s: f64, why: &str) -> Result<Cancelled, StoreError> {
        let mut c = self.conn()?;
        let mut t = c.transaction().map_err(err)?;
        let rows = t
            .query("SELECT status FROM jobs WHERE id = $1 FOR UPDATE", &[&id])
            .map_err(err)?;
        let Some(row) = rows.first() else {
            return Ok(Cancelled::NotFound);
        };
        let outcome = match parse_status(row.get(0))? {
            s if s.is_terminal() => return Ok(Cancelled::Over),
            JobStatus::Queued => {
                t.execute(
                    "UPDATE jobs SET status = 'cancelled', finished_at = $2, error = $3, \
                     cancel_requested = true WHERE id = $1",
                    &[&id, &now_s, &why],
                )
                .map_err(err)?;
                let (name, data) = crate::jobs::terminal_event(id, JobStatus::Cancelled, Some(why));
                append_last(&mut t, id, name, &data)?;
                Cancelled::Now
            }
            _ => {
                t.execute(
                    "UPDATE jobs SET cancel_requested = true WHERE id = $1",
                    &[&id],
                )
                .map_err(err)?;
                Cancelled::Requested
            }
        };
        t.commit().map_err(err)?;
        Ok(outcome)
    }

    /// A job record.
    pub(crate) fn get_job(&self, id: &str) -> Result<Option<JobRecord>, StoreError> {
        let mut c = self.conn()?;
        let rows = c
            .query(
                &format!("SELECT {RECORD_COLUMNS} FROM jobs WHERE id = $1"),
                &[&id],
            )
            .map_err(err)?;
        rows.first().map(record).transpose()
    }

    /// A job's record with its number of events and its last event's name.
    pub(crate) fn get_view(
        &self,
        id: &str,
    ) -> Result<Option<(JobRecord, usize, Option<String>)>, StoreError> {
        let mut c = self.conn()?;
        let rows = c
            .query(
                &format!(
                    "SELECT {RECORD_COLUMNS}, \
                     (SELECT count(*) FROM job_events e WHERE e.job_id = jobs.id) AS n_events, \
                     (SELECT event FROM job_events e WHERE e.job_id = jobs.id \
                      ORDER BY seq DESC LIMIT 1) AS last_event \
                     FROM jobs WHERE id = $1"
                ),
                &[&id],
            )
            .map_err(err)?;
        let Some(row) = rows.first() else {
            return Ok(None);
        };
        let n: i64 = row.try_get("n_events").map_err(err)?;
        let last: Option<String> = row.try_get("last_event").map_err(err)?;
        Ok(Some((record(row)?, n.max(0) as usize, last)))
    }

    /// A job's events after `after` (all with `None`), in order.
    pub(crate) fn events(
        &self,
        id: &str,
        after: Option<usize>,
    ) -> Result<Vec<JobEvent>, StoreError> {
        let after = after.map_or(-1, |a| a as i32);
        let mut c = self.conn()?;
        let rows = c
            .query(
                "SELECT seq, event, data FROM job_events WHERE job_id = $1 AND seq > $2 \
                 ORDER BY seq",
                &[&id, &after],
            )
            .map_err(err)?;
        rows.iter().map(|r| event(id, r)).collect()
    }

    fn get_bytes(&self, column: &str, id: &str) -> Result<Option<Vec<u8>>, StoreError> {
        let mut c = self.conn()?;
        let rows = c
            .query(&format!("SELECT {column} FROM jobs WHERE id = $1"), &[&id])
            .map_err(err)?;
        Ok(rows.first().and_then(|r| r.get::<_, Option<Vec<u8>>>(0)))
    }

    /// A finished job's result (JSON).
    pub(crate) fn get_result(&self, id: &str) -> Result<Option<Vec<u8>>, StoreError> {
        self.get_bytes("result", id)
    }

    /// A finished job's recording, once made.
    pub(crate) fn get_recording(&self, id: &str) -> Result<Option<Vec<u8>>, StoreError> {
        self.get_bytes("recording", id)
    }

    /// Stores a finished job's recording.
    pub(crate) fn put_recording(&self, id: &str, rrd: &[u8]) -> Result<(), StoreError> {
        let mut c = self.conn()?;
        c.execute("UPDATE jobs SET recording = $2 WHERE id = $1", &[&id, &rrd])
            .map_err(err)?;
        Ok(())
    }

    /// Up to `limit` jobs, newest first, submitted before `before`.
    pub(crate) fn list(
        &self,
        before: Option<u64>,
        limit: usize,
    ) -> Result<Vec<JobRecord>, StoreError> {
        let before = before.map_or(i64::MAX, |b| b.min(i64::MAX as u64) as i64);
        let limit = limit as i64;
        let mut c = self.conn()?;
        let rows = c
            .query(
                &format!(
                    "SELECT {RECORD_COLUMNS} FROM jobs WHERE seq < $1 ORDER BY seq DESC LIMIT $2"
                ),
                &[&before, &limit],
            )
            .map_err(err)?;
        rows.iter().map(record).collect()
    }

    /// Deletes a job with its events and runs; false when there was none.
    pub(crate) fn delete(&self, id: &str) -> Result<bool, StoreError> {
        let mut c = self.conn()?;
        let n = c
            .execute("DELETE FROM jobs WHERE id = $1", &[&id])
            .map_err(err)?;
        Ok(n == 1)
    }

    /// Deletes the finished jobs that finished before Unix time `cutoff_s`; how many.
    pub(crate) fn delete_finished_before(&self, cutoff_s: f64) -> Result<u64, StoreError> {
        let mut c = self.conn()?;
        c.execute(
            "DELETE FROM jobs WHERE status IN ('done', 'failed', 'cancelled') \
             AND finished_at < $1",
            &[&cutoff_s],
        )
        .map_err(err)
    }

    /// (queued, running), over every replica.
    pub(crate) fn counts(&self) -> Result<(usize, usize), StoreError> {
        let mut c = self.conn()?;
        let mut t = c.transaction().map_err(err)?;
        let out = counts_in(&mut t)?;
        t.commit().map_err(err)?;
        Ok(out)
    }

    /// Every run of every job, as (job id, attempt, owner, started, lease until, ended,
    /// outcome), the times in Unix seconds: the evidence a test reads.
    #[allow(clippy::type_complexity)]
    pub fn runs(
        &self,
    ) -> Result<Vec<(String, i32, String, f64, f64, Option<f64>, Option<String>)>, StoreError> {
        let mut c = self.conn()?;
        let rows = c
            .query(
                "SELECT job_id, attempt, owner, extract(epoch FROM started_at)::float8, \
                 extract(epoch FROM lease_until)::float8, extract(epoch FROM ended_at)::float8, \
                 outcome FROM job_runs ORDER BY job_id, attempt",
                &[],
            )
            .map_err(err)?;
        Ok(rows
            .iter()
            .map(|r| {
                (
                    r.get(0),
                    r.get(1),
                    r.get(2),
                    r.get(3),
                    r.get(4),
                    r.get(5),
                    r.get(6),
                )
            })
            .collect())
    }
}

fn counts_in(t: &mut postgres::Transaction<'_>) -> Result<(usize, usize), StoreError> {
    let row = t
        .query_one(
            "SELECT count(*) FILTER (WHERE status = 'queued'), \
             count(*) FILTER (WHERE status = 'running') FROM jobs \
             WHERE status IN ('queued', 'running')",
            &[],
        )
        .map_err(err)?;
    let q: i64 = row.get(0);
    let r: i64 = row.get(1);
    Ok((q.max(0) as usize, r.max(0) as usize))
}

/// Appends an event after the job's last one.
fn append_last(
    t: &mut postgres::Transaction<'_>,
    id: &str,
    name: &str,
    data: &serde_json::Value,
) -> Result<(), StoreError> {
    t.execute(
        "INSERT INTO job_events (job_id, seq, event, data) VALUES \
         ($1, (SELECT coalesce(max(seq), -1) + 1 FROM job_events WHERE job_id = $1), $2, $3)",
        &[&id, &name, &data.to_string()],
    )
    .map_err(err)?;
    Ok(())
}
