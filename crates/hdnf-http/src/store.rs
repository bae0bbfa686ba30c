//! The embedded job store: redb, one file under `--data`.
//!
//! Why redb: it is pure Rust (no C toolchain, unlike SQLite through rusqlite's bundled build),
//! ACID with crash safety (copy-on-write B-trees, a durable commit per transaction), one file,
//! and a small dependency. The service needs no queries beyond get-by-id and a scan for the
//! unfinished jobs at start-up, so SQL would buy nothing.

use std::path::Path;

use redb::{Database, ReadableTable, ReadableTableMetadata, TableDefinition};
use serde::{Deserialize, Serialize};

use crate::model::PlanRequest;

/// Job id → [`JobRecord`] as JSON.
const JOBS: TableDefinition<'_, &str, &[u8]> = TableDefinition::new("jobs");
/// Job id → the plan result as JSON.
const RESULTS: TableDefinition<'_, &str, &[u8]> = TableDefinition::new("results");
/// Job id → the job's event log as a JSON array.
const EVENTS: TableDefinition<'_, &str, &[u8]> = TableDefinition::new("events");
/// Job id → its mission recording (`.rrd`), made at the first request for it.
const RECORDINGS: TableDefinition<'_, &str, &[u8]> = TableDefinition::new("recordings");
/// Submission order → job id: the index that lists and retention walk.
const BY_SEQ: TableDefinition<'_, u64, &str> = TableDefinition::new("by_seq");
/// The store's counters by name (`opened`: how many times a process opened it).
const META: TableDefinition<'_, &str, u64> = TableDefinition::new("meta");

/// A job's lifecycle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum JobStatus {
    /// Accepted, waiting for a worker.
    Queued,
    /// A worker is planning it.
    Running,
    /// Finished; the result can be fetched.
    Done,
    /// The plan failed (see `error`).
    Failed,
    /// Cancelled by the client, or stopped by the time limit.
    Cancelled,
}

impl JobStatus {
    /// True once nothing more will happen to the job.
    pub fn is_terminal(self) -> bool {
        matches!(
            self,
            JobStatus::Done | JobStatus::Failed | JobStatus::Cancelled
        )
    }
}

/// What the store keeps of a job.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JobRecord {
    /// Id.
    pub id: String,
    /// Submission order.
    pub seq: u64,
    /// Status.
    pub status: JobStatus,
    /// Unix time of submission, s.
    pub submitted_at: f64,
    /// Unix time the last run started, s.
    pub started_at: Option<f64>,
    /// Unix time it finished, s.
    pub finished_at: Option<f64>,
    /// What was submitted.
    pub request: PlanRequest,
    /// Why it failed or was cancelled.
    pub error: Option<String>,
    /// How many times a worker started it (0 in a store written before the counter existed).
    #[serde(default)]
    pub attempts: u32,
}

/// A store failure.
#[derive(Debug, thiserror::Error)]
#[error("job store: {0}")]
pub struct StoreError(String);

impl StoreError {
    /// A failure, said in words.
    pub fn new(why: impl Into<String>) -> StoreError {
        StoreError(why.into())
    }

    /// What failed, without the `job store:` of its display.
    pub fn why(&self) -> &str {
        &self.0
    }
}

fn err<E: std::fmt::Display>(e: E) -> StoreError {
    StoreError(e.to_string())
}

/// The store.
pub struct Store {
    db: Database,
    opened: u64,
}

impl Store {
    /// Opens (or creates) `DIR/jobs.redb`.
    pub fn open(dir: &Path) -> Result<Store, StoreError> {
        std::fs::create_dir_all(dir).map_err(|e| StoreError(format!("{}: {e}", dir.display())))?;
        let db = Database::create(dir.join("jobs.redb")).map_err(err)?;
        let w = db.begin_write().map_err(err)?;
        {
            let jobs = w.open_table(JOBS).map_err(err)?;
            w.open_table(RESULTS).map_err(err)?;
            w.open_table(EVENTS).map_err(err)?;
            w.open_table(RECORDINGS).map_err(err)?;
            let mut by_seq = w.open_table(BY_SEQ).map_err(err)?;
            // A store written before the index existed gets it, in one scan.
            if by_seq.is_empty().map_err(err)? {
                for item in jobs.iter().map_err(err)? {
                    let (k, v) = item.map_err(err)?;
                    let rec: JobRecord = serde_json::from_slice(v.value()).map_err(err)?;
                    by_seq.insert(rec.seq, k.value()).map_err(err)?;
                }
            }
        }
        let opened = {
            let mut meta = w.open_table(META).map_err(err)?;
            let n = meta.get("opened").map_err(err)?.map_or(0, |v| v.value()) + 1;
            meta.insert("opened", n).map_err(err)?;
            n
        };
        w.commit().map_err(err)?;
        Ok(Store { db, opened })
    }

    /// How many times a process has opened this store, this opening included (1 for a new
    /// store): what makes the event numbers of a job queued again at start-up ([`crate::jobs`])
    /// greater than any that the process before gave it.
    pub fn opened(&self) -> u64 {
        self.opened
    }

    /// Writes a job record (durably).
    pub fn put_job(&self, rec: &JobRecord) -> Result<(), StoreError> {
        let bytes = serde_json::to_vec(rec).map_err(err)?;
        let w = self.db.begin_write().map_err(err)?;
        {
            let mut t = w.open_table(JOBS).map_err(err)?;
            t.insert(rec.id.as_str(), bytes.as_slice()).map_err(err)?;
            let mut t = w.open_table(BY_SEQ).map_err(err)?;
            t.insert(rec.seq, rec.id.as_str()).map_err(err)?;
        }
        w.commit().map_err(err)
    }

    /// Writes a finished job: its record, its result and its events, in one transaction.
    pub fn put_finished(
        &self,
        rec: &JobRecord,
        result: Option<&[u8]>,
        events: &[u8],
    ) -> Result<(), StoreError> {
        let bytes = serde_json::to_vec(rec).map_err(err)?;
        let w = self.db.begin_write().map_err(err)?;
        {
            let mut t = w.open_table(JOBS).map_err(err)?;
            t.insert(rec.id.as_str(), bytes.as_slice()).map_err(err)?;
            if let Some(r) = result {
                let mut t = w.open_table(RESULTS).map_err(err)?;
                t.insert(rec.id.as_str(), r).map_err(err)?;
            }
            let mut t = w.open_table(EVENTS).map_err(err)?;
            t.insert(rec.id.as_str(), events).map_err(err)?;
        }
        w.commit().map_err(err)
    }

    /// A job record.
    pub fn get_job(&self, id: &str) -> Result<Option<JobRecord>, StoreError> {
        let r = self.db.begin_read().map_err(err)?;
        let t = r.open_table(JOBS).map_err(err)?;
        match t.get(id).map_err(err)? {
            Some(v) => serde_json::from_slice(v.value()).map(Some).map_err(err),
            None => Ok(None),
        }
    }

    fn get_bytes(
        &self,
        table: TableDefinition<'_, &str, &[u8]>,
        id: &str,
    ) -> Result<Option<Vec<u8>>, StoreError> {
        let r = self.db.begin_read().map_err(err)?;
        let t = r.open_table(table).map_err(err)?;
        Ok(t.get(id).map_err(err)?.map(|v| v.value().to_vec()))
    }

    /// A finished job's result (JSON).
    pub fn get_result(&self, id: &str) -> Result<Option<Vec<u8>>, StoreError> {
        self.get_bytes(RESULTS, id)
    }

    /// A finished job's recording, once made.
    pub fn get_recording(&self, id: &str) -> Result<Option<Vec<u8>>, StoreError> {
        self.get_bytes(RECORDINGS, id)
    }

    /// Stores a finished job's recording (durably).
    pub fn put_recording(&self, id: &str, rrd: &[u8]) -> Result<(), StoreError> {
        let w = self.db.begin_write().map_err(err)?;
        w.open_table(RECORDINGS)
            .map_err(err)?
            .insert(id, rrd)
            .map_err(err)?;
        w.commit().map_err(err)
    }

    /// A finished job's events (a JSON array).
    pub fn get_events(&self, id: &str) -> Result<Option<Vec<u8>>, StoreError> {
        self.get_bytes(EVENTS, id)
    }

    /// Up to `limit` jobs, newest first, submitted before sequence number `before` (all when
    /// `None`).
    pub fn list(&self, before: Option<u64>, limit: usize) -> Result<Vec<JobRecord>, StoreError> {
        let r = self.db.begin_read().map_err(err)?;
        let idx = r.open_table(BY_SEQ).map_err(err)?;
        let jobs = r.open_table(JOBS).map_err(err)?;
        let mut out = Vec::new();
        let range = idx.range(..before.unwrap_or(u64::MAX)).map_err(err)?;
        for item in range.rev() {
            if out.len() >= limit {
                break;
            }
            let (_, id) = item.map_err(err)?;
            if let Some(v) = jobs.get(id.value()).map_err(err)? {
                out.push(serde_json::from_slice(v.value()).map_err(err)?);
            }
        }
        Ok(out)
    }

    /// Deletes a job, its result and its events, in one transaction; false when there was no
    /// such job.
    pub fn delete(&self, id: &str) -> Result<bool, StoreError> {
        let w = self.db.begin_write().map_err(err)?;
        let found;
        {
            let mut jobs = w.open_table(JOBS).map_err(err)?;
            let seq = match jobs.remove(id).map_err(err)? {
                Some(v) => Some(
                    serde_json::from_slice::<JobRecord>(v.value())
                        .map_err(err)?
                        .seq,
                ),
                None => None,
            };
            found = seq.is_some();
            if let Some(seq) = seq {
                w.open_table(BY_SEQ)
                    .map_err(err)?
                    .remove(seq)
                    .map_err(err)?;
            }
            w.open_table(RESULTS)
                .map_err(err)?
                .remove(id)
                .map_err(err)?;
            w.open_table(EVENTS).map_err(err)?.remove(id).map_err(err)?;
            w.open_table(RECORDINGS)
                .map_err(err)?
                .remove(id)
                .map_err(err)?;
        }
        w.commit().map_err(err)?;
        Ok(found)
    }

    /// The ids of the finished jobs that finished before Unix time `cutoff_s`, oldest first,
    /// from the oldest submission up to the first job submitted at or after the cutoff.
    pub fn finished_before(&self, cutoff_s: f64) -> Result<Vec<String>, StoreError> {
        let r = self.db.begin_read().map_err(err)?;
        let idx = r.open_table(BY_SEQ).map_err(err)?;
        let jobs = r.open_table(JOBS).map_err(err)?;
        let mut out = Vec::new();
        for item in idx.iter().map_err(err)? {
            let (_, id) = item.map_err(err)?;
            let Some(v) = jobs.get(id.value()).map_err(err)? else {
                continue;
            };
            let rec: JobRecord = serde_json::from_slice(v.value()).map_err(err)?;
            if rec.submitted_at >= cutoff_s {
                break;
            }
            if rec.status.is_terminal() && rec.finished_at.is_some_and(|f| f < cutoff_s) {
                out.push(rec.id);
            }
        }
        Ok(out)
    }

    /// Every job not finished yet (queued or running), in submission order, and the highest
    /// sequence number seen.
    pub fn unfinished(&self) -> Result<(Vec<JobRecord>, u64), StoreError> {
        let r = self.db.begin_read().map_err(err)?;
        let t = r.open_table(JOBS).map_err(err)?;
        let mut out = Vec::new();
        let mut max_seq = 0;
        for item in t.iter().map_err(err)? {
            let (_, v) = item.map_err(err)?;
            let rec: JobRecord = serde_json::from_slice(v.value()).map_err(err)?;
            max_seq = max_seq.max(rec.seq);
            if !rec.status.is_terminal() {
                out.push(rec);
            }
        }
        out.sort_by_key(|r| r.seq);
        Ok((out, max_seq))
    }
}
