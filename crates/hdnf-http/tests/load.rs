//! Load: 200 jobs over 20 concurrent connections on loopback against the real router. Every
//! submission is accepted or refused with 429, and every accepted job completes. Prints the
//! throughput and the p50/p99 job latencies (submission to result):
//! `cargo test --release -p hdnf-http --test load -- --nocapture`.

mod common;

use std::sync::Arc;
use std::time::{Duration, Instant};

use common::http;
use hdnf_http::jobs::{Config, Jobs};
use hdnf_http::store::Store;
use hdnf_http::{AppState, app};
use serde_json::{Value, json};
use tokio::sync::Mutex;

const JOBS: usize = 200;
const CONNECTIONS: usize = 20;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn two_hundred_jobs_over_twenty_connections() {
    let dir = std::env::temp_dir().join(format!("hdnf-load-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let workers = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(2);
    let jobs = Jobs::start(
        Store::open(&dir).unwrap(),
        Config {
            workers,
            max_queue: 64,
            job_timeout: Duration::from_secs(60),
            keep_finished: None,
            lease: Duration::from_secs(10),
        },
    )
    .unwrap();
    let (_tx, rx) = tokio::sync::watch::channel(false);
    let static_dir = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../static");
    let router = app(AppState {
        jobs: jobs.clone(),
        static_dir,
        shutdown: rx,
    });
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    tokio::spawn(async move { axum::serve(listener, router).await.unwrap() });

    // A small plan (1500 m, 6 tasks, K = 40), different per job.
    let body = |i: usize| {
        let mut s = hdnf_core::generator::generate(&hdnf_core::generator::GenSpec {
            area_m: 1500.0,
            tasks: 6,
            max_bs: 6,
            seed: i as u64,
        });
        s.sampling.grid_k = 40;
        json!({"scenario": s}).to_string()
    };
    let next = Arc::new(Mutex::new(0usize));
    let latencies = Arc::new(Mutex::new(Vec::new()));
    let refused = Arc::new(Mutex::new(0usize));
    let t0 = Instant::now();
    let mut tasks = Vec::new();
    for _ in 0..CONNECTIONS {
        let (next, latencies, refused) = (next.clone(), latencies.clone(), refused.clone());
        tasks.push(tokio::spawn(async move {
            loop {
                let i = {
                    let mut n = next.lock().await;
                    if *n >= JOBS {
                        return;
                    }
                    *n += 1;
                    *n - 1
                };
                let start = Instant::now();
                let (status, head, b) = http(addr, "POST", "/api/v1/jobs", Some(&body(i)))
                    .await
                    .unwrap();
                match status {
                    202 => {
                        let id = serde_json::from_str::<Value>(&b).unwrap()["id"]
                            .as_str()
                            .unwrap()
                            .to_string();
                        loop {
                            let (s, _, b) =
                                http(addr, "GET", &format!("/api/v1/jobs/{id}/result"), None)
                                    .await
                                    .unwrap();
                            if s == 200 {
                                break;
                            }
                            assert_eq!(s, 409, "job {id}: {b}");
                            tokio::time::sleep(Duration::from_millis(25)).await;
                        }
                        latencies.lock().await.push(start.elapsed().as_secs_f64());
                    }
                    429 => {
                        assert!(
                            common::header(&head, "retry-after").is_some(),
                            "429 carries Retry-After"
                        );
                        *refused.lock().await += 1;
                    }
                    other => panic!("submission {i}: status {other}: {b}"),
                }
            }
        }));
    }
    for t in tasks {
        t.await.unwrap();
    }
    let wall = t0.elapsed().as_secs_f64();
    let mut lat = latencies.lock().await.clone();
    let refused = *refused.lock().await;
    lat.sort_by(f64::total_cmp);
    assert_eq!(
        lat.len() + refused,
        JOBS,
        "every submission is accepted or refused with 429"
    );
    assert!(!lat.is_empty());
    let q = |p: f64| lat[((lat.len() as f64 - 1.0) * p).round() as usize];
    eprintln!(
        "load: {JOBS} submissions over {CONNECTIONS} connections, {workers} workers, queue 64: {} accepted and completed, {refused} refused (429); \
         {:.1} s wall, {:.1} completed jobs/s; latency p50 {:.0} ms, p99 {:.0} ms",
        lat.len(),
        wall,
        lat.len() as f64 / wall,
        q(0.5) * 1e3,
        q(0.99) * 1e3
    );
    jobs.shutdown(Duration::from_secs(1));
    let _ = std::fs::remove_dir_all(&dir);
}
