//! The job system's counters for `GET /metrics`, in the Prometheus text format (version 0.0.4),
//! with the `prometheus` crate. Each [`crate::jobs::Jobs`] has its own registry, so that two job
//! systems in one process (the tests) do not share counters.
//!
//! ```
//! let m = hdnf_http::metrics::Metrics::new();
//! m.submitted.inc();
//! m.finished(hdnf_http::store::JobStatus::Done, Some(1.5));
//! let text = m.encode(2, 1);
//! assert!(text.contains("hdnf_jobs_submitted_total 1"));
//! assert!(text.contains("hdnf_jobs_finished_total{outcome=\"done\"} 1"));
//! assert!(text.contains("hdnf_jobs_queued 2"));
//! ```

use prometheus::{
    Encoder, Histogram, HistogramOpts, IntCounter, IntCounterVec, IntGauge, Opts, Registry,
    TextEncoder,
};

use crate::store::JobStatus;

/// The content type of [`Metrics::encode`]'s text.
pub const CONTENT_TYPE: &str = "text/plain; version=0.0.4; charset=utf-8";

/// The buckets of the job-latency histogram, s: a plan takes 0.1–2 s, a queue can add minutes.
const LATENCY_BUCKETS_S: &[f64] = &[
    0.05, 0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0, 60.0, 120.0, 300.0,
];

/// The counters, gauges and histograms.
pub struct Metrics {
    registry: Registry,
    /// Jobs accepted.
    pub submitted: IntCounter,
    /// Submissions refused, by reason (`invalid`, `queue_full`, `shutting_down`).
    pub refused: IntCounterVec,
    finished: IntCounterVec,
    /// Jobs queued again at start, unfinished by the last process.
    pub requeued: IntCounter,
    /// Plans started by a worker (a job queued again is started again).
    pub started: IntCounter,
    latency: Histogram,
    run_time: Histogram,
    queued: IntGauge,
    running: IntGauge,
}

impl Default for Metrics {
    fn default() -> Self {
        Metrics::new()
    }
}

impl Metrics {
    /// Every metric, registered and at zero.
    pub fn new() -> Metrics {
        let registry = Registry::new();
        // The names and help texts are constants, so registration cannot fail but by a bug.
        fn reg<C: prometheus::core::Collector + Clone + 'static>(r: &Registry, c: C) -> C {
            r.register(Box::new(c.clone()))
                .expect("metric names are unique");
            c
        }
        let counter = |name: &str, help: &str| {
            reg(
                &registry,
                IntCounter::new(name, help).expect("valid metric"),
            )
        };
        let submitted = counter("hdnf_jobs_submitted_total", "Plan jobs accepted.");
        let requeued = counter(
            "hdnf_jobs_requeued_total",
            "Jobs queued again at start, left unfinished by the previous process.",
        );
        let started = counter(
            "hdnf_jobs_started_total",
            "Plans started by a worker (a job queued again is started again).",
        );
        let refused = reg(
            &registry,
            IntCounterVec::new(
                Opts::new("hdnf_jobs_refused_total", "Submissions refused, by reason."),
                &["reason"],
            )
            .expect("valid metric"),
        );
        let finished = reg(
            &registry,
            IntCounterVec::new(
                Opts::new("hdnf_jobs_finished_total", "Jobs finished, by outcome."),
                &["outcome"],
            )
            .expect("valid metric"),
        );
        for outcome in ["done", "failed", "cancelled"] {
            finished.with_label_values(&[outcome]);
        }
        for reason in ["invalid", "queue_full", "shutting_down"] {
            refused.with_label_values(&[reason]);
        }
        let histogram = |name: &str, help: &str| {
            reg(
                &registry,
                Histogram::with_opts(
                    HistogramOpts::new(name, help).buckets(LATENCY_BUCKETS_S.to_vec()),
                )
                .expect("valid metric"),
            )
        };
        let latency = histogram(
            "hdnf_job_latency_seconds",
            "From submission to the end of a job (queue wait included), s.",
        );
        let run_time = histogram(
            "hdnf_job_run_seconds",
            "From a worker's start of a plan to its end, s.",
        );
        let gauge = |name: &str, help: &str| {
            reg(&registry, IntGauge::new(name, help).expect("valid metric"))
        };
        let queued = gauge("hdnf_jobs_queued", "Jobs waiting for a worker.");
        let running = gauge("hdnf_jobs_running", "Plans running now.");
        Metrics {
            registry,
            submitted,
            refused,
            finished,
            requeued,
            started,
            latency,
            run_time,
            queued,
            running,
        }
    }

    /// Counts a finished job, and its latency from submission when known.
    pub fn finished(&self, outcome: JobStatus, latency_s: Option<f64>) {
        let label = match outcome {
            JobStatus::Done => "done",
            JobStatus::Failed => "failed",
            _ => "cancelled",
        };
        self.finished.with_label_values(&[label]).inc();
        if let Some(s) = latency_s.filter(|s| s.is_finite() && *s >= 0.0) {
            self.latency.observe(s);
        }
    }

    /// Records how long a worker ran a plan.
    pub fn ran(&self, seconds: f64) {
        if seconds.is_finite() && seconds >= 0.0 {
            self.run_time.observe(seconds);
        }
    }

    /// The text format, with the queue's gauges as of now.
    pub fn encode(&self, queued: usize, running: usize) -> String {
        self.queued.set(queued as i64);
        self.running.set(running as i64);
        let mut buf = Vec::new();
        if TextEncoder::new()
            .encode(&self.registry.gather(), &mut buf)
            .is_err()
        {
            return String::new();
        }
        String::from_utf8(buf).unwrap_or_default()
    }
}
