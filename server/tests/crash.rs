//! Crash test: kill -9 the real server while jobs are queued and running, restart it on the same
//! store, and check that every accepted job completes with the result a run without the crash
//! gives (timings aside).

// The small HTTP client the service tests share (one copy, in hdnf-http).
#[path = "../../crates/hdnf-http/tests/common/mod.rs"]
mod common;

use std::net::SocketAddr;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use common::{free_port, http};
use serde_json::{Value, json};

fn start(addr: SocketAddr, data: &std::path::Path) -> Child {
    serve(addr, data, &["--workers", "2"], Stdio::null())
}

/// `hdnf serve` on `addr` and `data`, with `extra` flags and its log to `stderr`.
fn serve(addr: SocketAddr, data: &std::path::Path, extra: &[&str], stderr: Stdio) -> Child {
    Command::new(env!("CARGO_BIN_EXE_hdnf"))
        .args([
            "serve",
            "--addr",
            &addr.to_string(),
            "--data",
            data.to_str().unwrap(),
        ])
        .args(extra)
        .stdout(Stdio::null())
        .stderr(stderr)
        .spawn()
        .expect("start hdnf serve")
}

async fn wait_up(addr: SocketAddr) {
    let t0 = Instant::now();
    while http(addr, "GET", "/healthz", None).await.map(|r| r.0).ok() != Some(200) {
        assert!(
            t0.elapsed() < Duration::from_secs(30),
            "server did not come up"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

/// Submits a job (202 expected); its id.
async fn submit(addr: SocketAddr, request: Value) -> String {
    let (status, _, b) = http(addr, "POST", "/api/v1/jobs", Some(&request.to_string()))
        .await
        .unwrap();
    assert_eq!(status, 202, "{b}");
    serde_json::from_str::<Value>(&b).unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string()
}

/// Waits for job `id`'s result (409 until then), at most `limit`.
async fn wait_result(addr: SocketAddr, id: &str, limit: Duration) -> Value {
    let t0 = Instant::now();
    loop {
        let (status, _, b) = http(addr, "GET", &format!("/api/v1/jobs/{id}/result"), None)
            .await
            .unwrap();
        if status == 200 {
            return serde_json::from_str(&b).unwrap();
        }
        assert_eq!(status, 409, "job {id}: {b}");
        assert!(t0.elapsed() < limit, "job {id} never completed");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

fn scenario(seed: u64) -> Value {
    let s = hdnf_core::generator::generate(&hdnf_core::generator::GenSpec {
        area_m: 3000.0,
        tasks: 20,
        max_bs: 12,
        seed,
    });
    serde_json::to_value(s).unwrap()
}

/// A result without its wall times.
fn strip(mut v: Value) -> Value {
    if let Some(o) = v.as_object_mut() {
        o.remove("timings_ms");
    }
    v
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn kill_9_loses_no_accepted_job() {
    let data = std::env::temp_dir().join(format!("hdnf-crash-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&data);
    let addr: SocketAddr = format!("127.0.0.1:{}", free_port()).parse().unwrap();
    let mut server = start(addr, &data);
    wait_up(addr).await;
    let mut jobs = Vec::new();
    for seed in 0..8u64 {
        let id = submit(addr, json!({"scenario": scenario(seed)})).await;
        jobs.push((seed, id));
    }
    // Wait until something runs, then crash.
    let t0 = Instant::now();
    loop {
        let (_, _, b) = http(addr, "GET", "/healthz", None).await.unwrap();
        let h: Value = serde_json::from_str(&b).unwrap();
        if h["running"].as_u64().unwrap_or(0) > 0 {
            assert!(
                h["queued"].as_u64().unwrap_or(0) > 0,
                "jobs are still queued at the crash"
            );
            break;
        }
        assert!(t0.elapsed() < Duration::from_secs(30));
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    server.kill().unwrap(); // SIGKILL
    server.wait().unwrap();

    let mut server = start(addr, &data);
    wait_up(addr).await;
    for (seed, id) in &jobs {
        let t0 = Instant::now();
        let got = loop {
            let (status, _, b) = http(addr, "GET", &format!("/api/v1/jobs/{id}/result"), None)
                .await
                .unwrap();
            if status == 200 {
                break serde_json::from_str::<Value>(&b).unwrap();
            }
            assert_eq!(status, 409, "job {id}: {b}");
            assert!(
                t0.elapsed() < Duration::from_secs(120),
                "job {id} never completed after the restart"
            );
            tokio::time::sleep(Duration::from_millis(50)).await;
        };
        let s: hdnf_core::scenario::Scenario = serde_json::from_value(scenario(*seed)).unwrap();
        let dep = hdnf_core::deploy::builtin(hdnf_core::deploy::DEFAULT_DEPLOYER).unwrap();
        let clean =
            hdnf_core::plan::plan(&s, dep.as_ref(), &Default::default(), &mut |_| true).unwrap();
        // Both through the same JSON text, so that only the plans can differ.
        let clean: Value = serde_json::from_str(&serde_json::to_string(&clean).unwrap()).unwrap();
        let (got, clean) = (strip(got), strip(clean));
        if got != clean {
            let (g, c) = (got.to_string(), clean.to_string());
            let at = g
                .bytes()
                .zip(c.bytes())
                .position(|(a, b)| a != b)
                .unwrap_or(0);
            panic!(
                "job {id} (seed {seed}) differs from a run without the crash at byte {at}: {} vs {}",
                &g[at.saturating_sub(80)..(at + 80).min(g.len())],
                &c[at.saturating_sub(80)..(at + 80).min(c.len())]
            );
        }
    }
    server.kill().unwrap();
    let _ = server.wait();
    let _ = std::fs::remove_dir_all(&data);
}

/// SIGTERM: the server ends open streams, refuses new work, stops within its grace period and
/// keeps the unfinished jobs queued; a restart completes every one of them.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sigterm_is_graceful_and_keeps_the_queue() {
    let data = std::env::temp_dir().join(format!("hdnf-sigterm-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&data);
    let addr: SocketAddr = format!("127.0.0.1:{}", free_port()).parse().unwrap();
    let mut server = start(addr, &data);
    wait_up(addr).await;
    let mut ids = Vec::new();
    for seed in 10..16u64 {
        ids.push(submit(addr, json!({"scenario": scenario(seed)})).await);
    }
    // An open SSE stream on the last job (still queued): the shutdown must end it.
    let last = ids.last().unwrap().clone();
    let stream = tokio::spawn(async move {
        http(addr, "GET", &format!("/api/v1/jobs/{last}/events"), None).await
    });
    tokio::time::sleep(Duration::from_millis(200)).await;
    let t0 = Instant::now();
    let status = Command::new("kill")
        .args(["-TERM", &server.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let exit = tokio::task::spawn_blocking(move || server.wait())
        .await
        .unwrap()
        .unwrap();
    assert!(exit.success(), "graceful exit, got {exit:?}");
    assert!(
        t0.elapsed() < Duration::from_secs(15),
        "stopped within the grace period"
    );
    let (code, _, _) = tokio::time::timeout(Duration::from_secs(5), stream)
        .await
        .expect("the SSE stream ended")
        .unwrap()
        .unwrap();
    assert_eq!(code, 200);

    let mut server = start(addr, &data);
    wait_up(addr).await;
    for id in &ids {
        wait_result(addr, id, Duration::from_secs(120)).await;
    }
    server.kill().unwrap();
    let _ = server.wait();
    let _ = std::fs::remove_dir_all(&data);
}

/// `--log-format json`: every line the server logs is one JSON object with a level, a target
/// and the message, including the drain at SIGTERM.
#[tokio::test]
async fn json_logs_are_one_object_per_line() {
    let addr: SocketAddr = format!("127.0.0.1:{}", free_port()).parse().unwrap();
    let data = std::env::temp_dir().join(format!("hdnf-json-logs-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&data);
    let child = serve(
        addr,
        &data,
        &["--workers", "1", "--log-format", "json"],
        Stdio::piped(),
    );
    wait_up(addr).await;
    let (status, _, _) = http(addr, "GET", "/readyz", None).await.unwrap();
    assert_eq!(status, 200);
    let pid = child.id().to_string();
    let killed = Command::new("kill").args(["-TERM", &pid]).status().unwrap();
    assert!(killed.success());
    let out = tokio::task::spawn_blocking(move || child.wait_with_output())
        .await
        .unwrap()
        .unwrap();
    let text = String::from_utf8(out.stderr).unwrap();
    let lines: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("not JSON ({e}): {l}")))
        .collect();
    assert!(lines.len() >= 3, "{text}");
    for l in &lines {
        assert!(l["level"].is_string() && l["target"].is_string(), "{l}");
        assert!(l["fields"]["message"].is_string(), "{l}");
    }
    let said = |what: &str| {
        lines.iter().any(|l| {
            l["fields"]["message"]
                .as_str()
                .is_some_and(|m| m.contains(what))
        })
    };
    assert!(said("listening"), "{text}");
    assert!(said("shutting down"), "{text}");
    let _ = std::fs::remove_dir_all(&data);
}

/// A job whose deployer aborts the process (the test-only `test_abort_process`) takes the
/// service down at each of its runs; after `MAX_ATTEMPTS` of them it fails for good, with its
/// reason, and the service stays up and plans the next job.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_poison_job_fails_for_good_and_the_service_stays_up() {
    let data = std::env::temp_dir().join(format!("hdnf-poison-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&data);
    std::fs::create_dir_all(&data).unwrap();
    let addr: SocketAddr = format!("127.0.0.1:{}", free_port()).parse().unwrap();
    let start_poisoned = || {
        Command::new(env!("CARGO_BIN_EXE_hdnf"))
            .args([
                "serve",
                "--addr",
                &addr.to_string(),
                "--data",
                data.to_str().unwrap(),
                "--workers",
                "1",
            ])
            .env(hdnf_http::jobs::POISON_ENV, "1")
            // A core file, where the machine writes them, lands with the store, not in the tree.
            .current_dir(&data)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("start hdnf serve")
    };
    let mut server = start_poisoned();
    wait_up(addr).await;
    let poison = hdnf_http::jobs::POISON_DEPLOYER;
    let id = submit(
        addr,
        json!({"scenario": scenario(0), "options": {"deployer": poison}}),
    )
    .await;
    // Each start runs it again, and it aborts the process: MAX_ATTEMPTS crashes.
    let mut crashes = 0;
    for _ in 0..hdnf_http::jobs::MAX_ATTEMPTS {
        let t0 = Instant::now();
        let code = loop {
            if let Some(s) = server.try_wait().unwrap() {
                break s;
            }
            assert!(
                t0.elapsed() < Duration::from_secs(60),
                "the poison job did not abort the service"
            );
            tokio::time::sleep(Duration::from_millis(20)).await;
        };
        assert!(!code.success(), "aborted: {code}");
        crashes += 1;
        // Restarted, it runs the job again at once, and may go down before it answers.
        server = start_poisoned();
    }
    wait_up(addr).await;
    // The start after the last crash fails it for good, and does not run it again.
    let (status, _, b) = http(addr, "GET", &format!("/api/v1/jobs/{id}"), None)
        .await
        .unwrap();
    assert_eq!(status, 200, "{b}");
    let v: Value = serde_json::from_str(&b).unwrap();
    assert_eq!(v["status"], "failed", "{v}");
    assert!(
        v["error"].as_str().unwrap_or("").contains("not run again"),
        "{v}"
    );
    assert_eq!(crashes, hdnf_http::jobs::MAX_ATTEMPTS);
    // The service stays up, and plans the next job.
    let next = submit(addr, json!({"scenario": scenario(1)})).await;
    wait_result(addr, &next, Duration::from_secs(60)).await;
    assert!(
        server.try_wait().unwrap().is_none(),
        "the service is still up"
    );
    server.kill().unwrap();
    server.wait().unwrap();
    let _ = std::fs::remove_dir_all(&data);
}
