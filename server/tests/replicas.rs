//! Replicas of `hdnf serve` over one PostgreSQL database (docs/DEPLOY.md): the scale-out test.
//!
//! Runs when `HDNF_TEST_POSTGRES` names a database (`scripts/with-postgres.sh` starts a
//! throwaway server and sets it; `scripts/test.sh` does so and sets `HDNF_REQUIRE_POSTGRES=1`,
//! so that CI cannot skip it). It proves, with real processes:
//! - a load of 2 000 jobs over 200 concurrent connections, spread over two replicas, one of
//!   them killed with SIGKILL in the middle and restarted: every accepted job completes
//!   exactly once, with the result of a single-process run, and the attempts and the lease
//!   records show that no two runs of a job overlapped;
//! - the throughput and the latency (p50, p99) with one replica and with two, printed;
//! - a poison job (a deployer that aborts its process) fails for good after three runs, while
//!   the replicas, restarted as a supervisor would, keep serving;
//! - `hdnf compare --server` against the replicas gives the local CSV, the timing column aside.
#![cfg(feature = "postgres")]

// The small helpers the service tests share (one copy, in hdnf-http).
#[path = "../../crates/hdnf-http/tests/common/mod.rs"]
mod common;

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use common::free_port;

mod sweep;
use hdnf_http::jobs::{Config, Jobs};
use hdnf_http::pg::PgStore;
use hdnf_http::store::Store;
use serde_json::{Value, json};
use sweep::compare;

/// Distinct requests of the load (each job is one of them).
const VARIANTS: usize = 8;

fn pg_url() -> Option<String> {
    let url = std::env::var("HDNF_TEST_POSTGRES")
        .ok()
        .filter(|u| !u.is_empty());
    if url.is_none() {
        assert!(
            std::env::var("HDNF_REQUIRE_POSTGRES").as_deref() != Ok("1"),
            "HDNF_REQUIRE_POSTGRES=1 but no HDNF_TEST_POSTGRES: run under scripts/with-postgres.sh"
        );
        eprintln!("replicas: no HDNF_TEST_POSTGRES; skipped (scripts/with-postgres.sh runs it)");
    }
    url
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hdnf-replicas-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A fresh schema of the test database, migrated, and the URL that puts a replica in it.
fn schema(url: &str, name: &str) -> (PgStore, String) {
    let schema = format!("{name}_{}", std::process::id());
    let store = PgStore::open(url, Some(&schema), 4).expect("the test database");
    let sep = if url.contains('?') { '&' } else { '?' };
    (store, format!("{url}{sep}options=-csearch_path%3D{schema}"))
}

/// One replica: its port, its arguments, and its process while it runs.
struct Replica {
    port: u16,
    store_url: String,
    extra: Vec<String>,
    env: Vec<(String, String)>,
    log: PathBuf,
    child: Option<Child>,
    starts: usize,
}

impl Replica {
    fn new(store_url: &str, dir: &Path, name: &str, extra: &[&str]) -> Replica {
        Replica {
            port: free_port(),
            store_url: store_url.to_string(),
            extra: extra.iter().map(|s| s.to_string()).collect(),
            env: Vec::new(),
            log: dir.join(format!("{name}.log")),
            child: None,
            starts: 0,
        }
    }

    fn base(&self) -> String {
        format!("http://127.0.0.1:{}", self.port)
    }

    fn start(&mut self) {
        let log = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&self.log)
            .unwrap();
        let child = Command::new(env!("CARGO_BIN_EXE_hdnf"))
            .args(["serve", "--addr", &format!("127.0.0.1:{}", self.port)])
            .args(["--store", &self.store_url])
            .args(&self.extra)
            .envs(self.env.iter().map(|(k, v)| (k, v)))
            .stdout(Stdio::null())
            .stderr(log)
            .spawn()
            .expect("start hdnf serve");
        self.child = Some(child);
        self.starts += 1;
        let t0 = Instant::now();
        while std::net::TcpStream::connect(("127.0.0.1", self.port)).is_err() {
            let exited = self
                .child
                .as_mut()
                .and_then(|c| c.try_wait().ok().flatten());
            assert!(
                exited.is_none() && t0.elapsed() < Duration::from_secs(30),
                "replica on {} did not come up ({exited:?}); see {}",
                self.port,
                self.log.display()
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    /// SIGKILL: nothing of the process runs after it.
    fn kill9(&mut self) {
        if let Some(mut c) = self.child.take() {
            let _ = c.kill();
            let _ = c.wait();
        }
    }

    /// The name this start of the replica gives its leases (its log's last `replica=`).
    fn replica_name(&self) -> String {
        let log = std::fs::read_to_string(&self.log).unwrap_or_default();
        let at = log
            .rfind("replica=")
            .expect("the replica logs its name at start");
        log[at + "replica=".len()..]
            .split(|c: char| c.is_whitespace())
            .next()
            .unwrap_or_default()
            .to_string()
    }

    /// Whether the process has exited by itself.
    fn died(&mut self) -> bool {
        match self.child.as_mut().map(|c| c.try_wait()) {
            Some(Ok(Some(_))) => {
                self.child = None;
                true
            }
            _ => false,
        }
    }
}

impl Drop for Replica {
    fn drop(&mut self) {
        self.kill9();
    }
}

fn agent() -> ureq::Agent {
    ureq::Agent::config_builder()
        .http_status_as_error(false)
        .timeout_global(Some(Duration::from_secs(30)))
        .build()
        .into()
}

/// A call; `Err` when the replica cannot be reached (killed, restarting).
fn call(
    agent: &ureq::Agent,
    method: &str,
    url: &str,
    body: Option<&Value>,
) -> Result<(u16, Value), String> {
    let resp = match body {
        Some(b) => agent.post(url).send_json(b),
        None if method == "GET" => agent.get(url).call(),
        None => agent.post(url).send_empty(),
    }
    .map_err(|e| e.to_string())?;
    let status = resp.status().as_u16();
    let text = resp
        .into_body()
        .read_to_string()
        .map_err(|e| e.to_string())?;
    Ok((
        status,
        serde_json::from_str(&text).unwrap_or(Value::String(text)),
    ))
}

/// The request of variant `v`: a small, fast plan, different per variant.
fn request(v: usize) -> Value {
    json!({"scenario": {"area_m": [1500, 1500], "depot_m": [200, 100, 0],
        "tasks": [{"id": 1, "pos_m": [700 + 40 * v, 400], "payload_kg": 1.0, "window_s": [0, 2400]},
                  {"id": 2, "pos_m": [1100, 900 - 30 * v], "payload_kg": 0.8, "window_s": [100, 2600]},
                  {"id": 3, "pos_m": [300, 1200], "payload_kg": 1.2, "window_s": [0, 2400]}],
        "ecsn": {"max_bs": 6}, "sampling": {"grid_k": 16}},
        // The quickest deployer (about 10 ms a plan here): the load measures the service.
        "options": {"deployer": "grid"}})
}

/// A plan result without its timings (the only part that depends on the run).
fn comparable(mut result: Value) -> Value {
    if let Some(o) = result.as_object_mut() {
        o.remove("timings_ms");
    }
    result
}

/// Each variant's result from a single process (the embedded store, in this process).
fn single_process_results() -> Vec<Value> {
    let jobs = Jobs::start(
        Store::open(&scratch("single")).unwrap(),
        Config {
            workers: 1,
            ..Config::default()
        },
    )
    .unwrap();
    let out = (0..VARIANTS)
        .map(|v| {
            let req = serde_json::from_value(request(v)).unwrap();
            let id = jobs.submit(req).unwrap().id;
            let t0 = Instant::now();
            loop {
                match jobs.result(&id) {
                    Ok((_, bytes)) => break comparable(serde_json::from_slice(&bytes).unwrap()),
                    Err(_) => {
                        assert!(t0.elapsed() < Duration::from_secs(60));
                        std::thread::sleep(Duration::from_millis(10));
                    }
                }
            }
        })
        .collect();
    jobs.shutdown(Duration::ZERO);
    out
}

/// One accepted job of a load.
#[derive(Debug, Clone)]
struct Accepted {
    id: String,
    variant: usize,
}

/// Submits `n` jobs over `conns` concurrent connections, spread over `bases` (a refused or
/// unreachable call goes to the next replica), then waits for each to be over. `on_progress`
/// sees the number of jobs over so far. The accepted jobs, and the wall time.
fn load(
    bases: &[String],
    n: usize,
    conns: usize,
    on_progress: &(dyn Fn(usize) + Sync),
) -> (Vec<Accepted>, Duration) {
    let over = AtomicUsize::new(0);
    let accepted = Mutex::new(Vec::new());
    let t0 = Instant::now();
    std::thread::scope(|s| {
        for t in 0..conns {
            let (over, accepted) = (&over, &accepted);
            s.spawn(move || {
                let agent = agent();
                let mine: Vec<usize> = (t..n).step_by(conns).collect();
                let mut ids = Vec::new();
                for &j in &mine {
                    let variant = j % VARIANTS;
                    let body = request(variant);
                    let mut k = j;
                    let id = loop {
                        let url = format!("{}/api/v1/jobs", bases[k % bases.len()]);
                        match call(&agent, "POST", &url, Some(&body)) {
                            Ok((202, v)) => break v["id"].as_str().unwrap().to_string(),
                            Ok((429, _)) => std::thread::sleep(Duration::from_millis(200)),
                            Ok((503, _)) | Err(_) => {
                                k += 1;
                                std::thread::sleep(Duration::from_millis(100));
                            }
                            Ok((s, v)) => panic!("submission refused: {s} {v}"),
                        }
                        assert!(
                            t0.elapsed() < Duration::from_secs(600),
                            "the load did not finish"
                        );
                    };
                    ids.push(Accepted { id, variant });
                }
                for (i, a) in ids.iter().enumerate() {
                    let mut k = i;
                    // As a client would: polls further apart the longer a job takes.
                    let mut wait = Duration::from_millis(100);
                    loop {
                        let url = format!("{}/api/v1/jobs/{}", bases[k % bases.len()], a.id);
                        match call(&agent, "GET", &url, None) {
                            Ok((200, v)) => match v["status"].as_str() {
                                Some("done") => break,
                                Some("failed") | Some("cancelled") => {
                                    panic!("job {} ended {v}", a.id)
                                }
                                _ => {
                                    std::thread::sleep(wait);
                                    wait = (wait * 2).min(Duration::from_secs(1));
                                }
                            },
                            Ok((s, v)) => panic!("job {}: {s} {v}", a.id),
                            Err(_) => {
                                k += 1;
                                std::thread::sleep(Duration::from_millis(100));
                            }
                        }
                        assert!(
                            t0.elapsed() < Duration::from_secs(600),
                            "the load did not finish"
                        );
                    }
                    on_progress(over.fetch_add(1, Ordering::SeqCst) + 1);
                }
                accepted.lock().unwrap().extend(ids);
            });
        }
    });
    (accepted.into_inner().unwrap(), t0.elapsed())
}

/// Throughput (jobs/s, from the first submission to the last end) and latency (submission to
/// end, s: p50, p99) of jobs, from the times the store recorded.
fn figures(base: &str, jobs: &[Accepted]) -> (f64, f64, f64) {
    let agent = agent();
    let mut lat = Vec::new();
    let (mut first, mut last) = (f64::INFINITY, 0.0f64);
    for a in jobs {
        let (_, v) = call(&agent, "GET", &format!("{base}/api/v1/jobs/{}", a.id), None).unwrap();
        let (s, f) = (
            v["submitted_at"].as_f64().unwrap(),
            v["finished_at"].as_f64().unwrap(),
        );
        first = first.min(s);
        last = last.max(f);
        lat.push(f - s);
    }
    lat.sort_by(|a, b| a.total_cmp(b));
    let q = |p: f64| lat[((lat.len() - 1) as f64 * p).round() as usize];
    (jobs.len() as f64 / (last - first), q(0.5), q(0.99))
}

#[test]
fn replicas_share_the_work_survive_a_kill_and_stop_a_poison_job() {
    let Some(url) = pg_url() else { return };
    let dir = scratch("load");
    let reference = single_process_results();

    // Throughput with one replica, then with two (one plan worker each).
    let (bench, bench_url) = schema(&url, "bench");
    let args = ["--workers", "1", "--max-queue", "5000", "--lease-s", "5"];
    let mut a = Replica::new(&bench_url, &dir, "bench-a", &args);
    let mut b = Replica::new(&bench_url, &dir, "bench-b", &args);
    a.start();
    let (one, _) = load(&[a.base()], 300, 100, &|_| {});
    let (tp1, p50_1, p99_1) = figures(&a.base(), &one);
    b.start();
    let (two, _) = load(&[a.base(), b.base()], 300, 100, &|_| {});
    let (tp2, p50_2, p99_2) = figures(&a.base(), &two);
    eprintln!(
        "replicas: 300 jobs over 100 connections; one replica: {tp1:.1} jobs/s, latency p50 \
         {p50_1:.2} s, p99 {p99_1:.2} s; two replicas: {tp2:.1} jobs/s, p50 {p50_2:.2} s, p99 \
         {p99_2:.2} s"
    );
    drop((a, b, bench));

    // 2 000 jobs over 200 connections; replica A killed with SIGKILL a third of the way in,
    // then restarted. A kill that lands between two runs (a plan takes about 10 ms, its claim
    // and its commit a few) interrupts nothing: the store says so, and A is killed again, a
    // hundred jobs later, until one kill has cut a run short.
    let (store, store_url) = schema(&url, "scale");
    let a = Arc::new(Mutex::new(Replica::new(&store_url, &dir, "a", &args)));
    let mut b = Replica::new(&store_url, &dir, "b", &args);
    a.lock().unwrap().start();
    b.start();
    let bases = [a.lock().unwrap().base(), b.base()];
    let (kills, interrupted) = (AtomicUsize::new(0), AtomicUsize::new(0));
    let (jobs, wall) = std::thread::scope(|s| {
        let (tx, rx) = std::sync::mpsc::channel::<()>();
        let (a2, store, kills, interrupted) = (a.clone(), &store, &kills, &interrupted);
        s.spawn(move || {
            while rx.recv().is_ok() {
                if interrupted.load(Ordering::SeqCst) > 0 {
                    continue;
                }
                let name = a2.lock().unwrap().replica_name();
                a2.lock().unwrap().kill9();
                kills.fetch_add(1, Ordering::SeqCst);
                // Nothing of A commits after the kill: a run of A still open was cut short.
                let open = store
                    .runs()
                    .unwrap()
                    .iter()
                    .filter(|r| r.2.starts_with(&format!("{name}/")) && r.5.is_none())
                    .count();
                interrupted.fetch_add(open, Ordering::SeqCst);
                std::thread::sleep(Duration::from_secs(2));
                a2.lock().unwrap().start();
                // The progress signals that came while A was down: the next kill waits for
                // the next one.
                while rx.try_recv().is_ok() {}
            }
        });
        let tx = Mutex::new(tx);
        load(&bases, 2000, 200, &|over| {
            if (700..=1500).contains(&over) && over % 100 == 0 {
                let _ = tx.lock().unwrap().send(());
            }
        })
    });
    let kills = kills.into_inner();
    assert!(kills >= 1, "replica A was killed");
    assert!(
        interrupted.into_inner() >= 1,
        "none of {kills} kills cut a run short"
    );
    assert_eq!(
        a.lock().unwrap().starts,
        kills + 1,
        "replica A was restarted"
    );
    assert_eq!(jobs.len(), 2000);
    let (tp, p50, p99) = figures(&bases[1], &jobs);
    eprintln!(
        "replicas: 2000 jobs over 200 connections, two replicas, one killed (SIGKILL) and \
         restarted (kills: {kills}; the last cut a run short): {:.1} s, {tp:.1} jobs/s, latency \
         p50 {p50:.2} s, p99 {p99:.2} s",
        wall.as_secs_f64()
    );

    // Exactly once, with the single process's result.
    let agent = agent();
    let mut seen = std::collections::HashSet::new();
    for j in &jobs {
        assert!(seen.insert(j.id.clone()), "job {} accepted twice", j.id);
        let (s, v) = call(
            &agent,
            "GET",
            &format!("{}/api/v1/jobs/{}/result", bases[0], j.id),
            None,
        )
        .unwrap();
        assert_eq!(s, 200, "{v}");
        assert!(
            comparable(v) == reference[j.variant],
            "job {}: not the single-process result",
            j.id
        );
    }
    // What the store holds: every accepted job, done (and at most the few submissions whose
    // 202 was lost with the killed replica, done as well).
    let mut stored = Vec::new();
    let mut attempts = HashMap::new();
    let mut next = Some("/api/v1/jobs?limit=200".to_string());
    while let Some(page) = next {
        let (s, v) = call(&agent, "GET", &format!("{}{page}", bases[1]), None).unwrap();
        assert_eq!(s, 200, "{v}");
        for job in v["jobs"].as_array().unwrap() {
            assert_eq!(job["status"], "done", "{job}");
            let id = job["id"].as_str().unwrap().to_string();
            attempts.insert(id.clone(), job["attempts"].as_u64().unwrap() as usize);
            stored.push(id);
        }
        next = v["next"].as_str().map(String::from);
    }
    let stored_set: std::collections::HashSet<&str> = stored.iter().map(|s| s.as_str()).collect();
    assert!(
        jobs.iter().all(|j| stored_set.contains(j.id.as_str())),
        "an accepted job is missing"
    );
    let lost_answers = stored.len() - jobs.len();
    assert!(
        lost_answers <= 5 * kills,
        "{lost_answers} jobs the clients never heard of, over {kills} kills"
    );
    // The runs: one that ended `done` per job, the others ended by the kill (their lease ran
    // out); each run started after the one before it had ended or lost its lease.
    let runs = store.runs().unwrap();
    let mut by_job: HashMap<&str, Vec<_>> = HashMap::new();
    for r in &runs {
        by_job.entry(r.0.as_str()).or_default().push(r);
    }
    assert_eq!(by_job.len(), stored.len(), "every job ran");
    let mut rerun = 0;
    for (id, rs) in &by_job {
        assert_eq!(
            attempts[*id],
            rs.len(),
            "job {id}: its attempts are its runs: {rs:?}"
        );
        let done = rs.iter().filter(|r| r.6.as_deref() == Some("done")).count();
        assert_eq!(done, 1, "job {id} completed {done} times: {rs:?}");
        for w in rs.windows(2) {
            let (prev, next) = (w[0], w[1]);
            assert_eq!(next.1, prev.1 + 1, "attempts in order: {rs:?}");
            assert_eq!(prev.6.as_deref(), Some("lease_expired"), "{rs:?}");
            let prev_end = prev.5.unwrap_or(prev.4);
            assert!(
                next.3 >= prev_end,
                "job {id}: run {} started before run {} ended: {rs:?}",
                next.1,
                prev.1
            );
        }
        rerun += rs.len() - 1;
    }
    eprintln!(
        "replicas: {} jobs stored ({lost_answers} whose answer was lost with the kill), {} runs; \
         {rerun} ran again after the kill, none twice at once",
        stored.len(),
        runs.len()
    );
    assert!(rerun >= 1, "the kill interrupted a run");
    drop((a, b));

    // A poison job: every replica that runs it dies; restarted as a supervisor would, the
    // replicas serve on, and the job fails for good after three runs.
    let (_poison, poison_url) = schema(&url, "poison");
    let args = ["--workers", "1", "--lease-s", "2"];
    let mut rs: Vec<Replica> = ["p1", "p2"]
        .iter()
        .map(|n| {
            let mut r = Replica::new(&poison_url, &dir, n, &args);
            r.env.push((hdnf_http::jobs::POISON_ENV.into(), "1".into()));
            r.start();
            r
        })
        .collect();
    let mut body = request(0);
    body["options"]["deployer"] = json!(hdnf_http::jobs::POISON_DEPLOYER);
    let (s, v) = call(
        &agent,
        "POST",
        &format!("{}/api/v1/jobs", rs[0].base()),
        Some(&body),
    )
    .unwrap();
    assert_eq!(s, 202, "{v}");
    let id = v["id"].as_str().unwrap().to_string();
    let t0 = Instant::now();
    let mut crashes = 0;
    let view = loop {
        for r in rs.iter_mut() {
            if r.died() {
                crashes += 1;
                r.start();
            }
        }
        let up = rs.iter().find(|r| r.child.is_some()).map(|r| r.base());
        if let Some(base) = up
            && let Ok((200, v)) = call(&agent, "GET", &format!("{base}/api/v1/jobs/{id}"), None)
            && v["status"] == "failed"
        {
            break v;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(90),
            "the poison job did not fail for good"
        );
        std::thread::sleep(Duration::from_millis(100));
    };
    assert_eq!(
        crashes, 3,
        "three runs, each of which took its replica down"
    );
    assert!(
        view["error"]
            .as_str()
            .unwrap_or("")
            .contains("each of this job's 3 runs"),
        "{view}"
    );
    // The service stays up: both replicas answer, and a sound job completes.
    std::thread::sleep(Duration::from_millis(500));
    for r in rs.iter_mut() {
        assert!(!r.died(), "a replica died after the poison job failed");
        let (s, _) = call(&agent, "GET", &format!("{}/healthz", r.base()), None).unwrap();
        assert_eq!(s, 200);
    }
    let (ok, _) = load(&[rs[0].base(), rs[1].base()], 4, 2, &|_| {});
    assert_eq!(ok.len(), 4);

    // A research sweep on the replicas: the local CSV, the timing column aside.
    let local = compare(&dir, "local.csv", &[]).unwrap();
    assert_eq!(local.len(), 4);
    let remote = compare(&dir, "remote.csv", &["--server", &rs[1].base()]).unwrap();
    assert_eq!(remote, local);
    let _ = std::fs::remove_dir_all(&dir);
}
