-- The shared job store (hdnf serve --store postgres://...): the queue, the leases, the events
-- and the record of every run. Applied once, by the first replica that starts (src/pg.rs).

CREATE TABLE jobs (
    id               text PRIMARY KEY,
    seq              bigint GENERATED ALWAYS AS IDENTITY UNIQUE,
    status           text NOT NULL
                     CHECK (status IN ('queued', 'running', 'done', 'failed', 'cancelled')),
    submitted_at     double precision NOT NULL,
    started_at       double precision,
    finished_at      double precision,
    -- The request as submitted (JSON text: its numbers and key order exactly as parsed).
    request          text NOT NULL,
    error            text,
    attempts         integer NOT NULL DEFAULT 0,
    -- The claim of the run in progress: who holds it, and until when without a heartbeat.
    lease_owner      text,
    lease_until      timestamptz,
    cancel_requested boolean NOT NULL DEFAULT false,
    result           bytea,
    recording        bytea
);

-- The queue, in submission order; the leases to expire; retention.
CREATE INDEX jobs_queued ON jobs (seq) WHERE status = 'queued';
CREATE INDEX jobs_running ON jobs (lease_until) WHERE status = 'running';
CREATE INDEX jobs_finished ON jobs (finished_at) WHERE finished_at IS NOT NULL;

-- Every event of every job, so that any replica serves its SSE and NDJSON streams.
CREATE TABLE job_events (
    job_id text NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
    seq    integer NOT NULL,
    event  text NOT NULL,
    data   text NOT NULL,
    PRIMARY KEY (job_id, seq)
);

-- One row per run of a job: who ran it, from when, its last lease, and how it ended (NULL
-- while it runs, or when its replica died and the lease ran out).
CREATE TABLE job_runs (
    job_id      text NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
    attempt     integer NOT NULL,
    owner       text NOT NULL,
    started_at  timestamptz NOT NULL,
    lease_until timestamptz NOT NULL,
    ended_at    timestamptz,
    outcome     text,
    PRIMARY KEY (job_id, attempt)
);
