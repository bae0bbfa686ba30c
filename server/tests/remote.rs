//! `hdnf compare --server`: the sweep's plans run as jobs of a real `hdnf serve`, and the CSV is
//! the local run's, the timing column aside; with a token, the sweep brings it.

// The small helpers the service tests share (one copy, in hdnf-http).
#[path = "../../crates/hdnf-http/tests/common/mod.rs"]
mod common;

use std::process::{Child, Command, Stdio};

use common::free_port;

mod sweep;
use std::time::{Duration, Instant};
use sweep::compare;

struct Server(Child);

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn serve(port: u16, dir: &std::path::Path, extra: &[&str]) -> Server {
    let child = Command::new(env!("CARGO_BIN_EXE_hdnf"))
        .args(["serve", "--addr", &format!("127.0.0.1:{port}"), "--data"])
        .arg(dir.join("data"))
        .args(extra)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("start hdnf serve");
    let t0 = Instant::now();
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(
            t0.elapsed() < Duration::from_secs(30),
            "the server did not come up"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    Server(child)
}

#[test]
fn a_sweep_on_a_service_gives_the_local_csv() {
    let dir = std::env::temp_dir().join(format!("hdnf-remote-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let local = compare(&dir, "local.csv", &[]).unwrap();
    assert_eq!(local.len(), 4);

    let port = free_port();
    let _open = serve(port, &dir, &[]);
    let url = format!("http://127.0.0.1:{port}");
    assert_eq!(
        compare(&dir, "remote.csv", &["--server", &url]).unwrap(),
        local
    );

    // A service with a token: the sweep needs it.
    let port = free_port();
    let token = dir.join("token");
    std::fs::write(&token, "remote-test-token-0123456789\n").unwrap();
    let _guarded = serve(
        port,
        &dir.join("guarded"),
        &["--auth-token-file", token.to_str().unwrap()],
    );
    let url = format!("http://127.0.0.1:{port}");
    let e = compare(&dir, "refused.csv", &["--server", &url]).unwrap_err();
    assert!(e.contains("401"), "{e}");
    let with = compare(
        &dir,
        "remote2.csv",
        &["--server", &url, "--token-file", token.to_str().unwrap()],
    );
    assert_eq!(with.unwrap(), local);
    // An https address is refused by name (no TLS in this client).
    let e = compare(&dir, "tls.csv", &["--server", "https://ops.example"]).unwrap_err();
    assert!(e.contains("exit Some(2)") && e.contains("--server"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `hdnf experiment --server`: an experiment's plans run as jobs of the service, and its CSVs
/// are the local run's, byte for byte.
#[test]
fn an_experiment_on_a_service_gives_the_local_csvs() {
    let dir = std::env::temp_dir().join(format!("hdnf-remote-exp-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let run = |out: &str, extra: &[&str]| {
        let o = Command::new(env!("CARGO_BIN_EXE_hdnf"))
            .args([
                "experiment",
                "sinr-phases",
                "--seeds",
                "0",
                "--quiet",
                "--out",
            ])
            .arg(dir.join(out))
            .args(extra)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let mut csvs: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir.join(out))
            .unwrap()
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "csv"))
            .map(|p| {
                let name = p.file_name().unwrap().to_string_lossy().into_owned();
                (name, std::fs::read(&p).unwrap())
            })
            .collect();
        csvs.sort();
        csvs
    };
    let local = run("local", &[]);
    assert!(!local.is_empty(), "the experiment wrote CSVs");
    let port = free_port();
    let _server = serve(port, &dir, &[]);
    let remote = run("remote", &["--server", &format!("http://127.0.0.1:{port}")]);
    assert_eq!(
        remote.iter().map(|(n, _)| n).collect::<Vec<_>>(),
        local.iter().map(|(n, _)| n).collect::<Vec<_>>()
    );
    for ((name, a), (_, b)) in local.iter().zip(&remote) {
        assert!(
            a == b,
            "{name} differs between the local and the service's run"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
