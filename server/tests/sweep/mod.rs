//! `hdnf compare` on a small grid, for the tests that compare a sweep on a service with a local
//! one (remote.rs, replicas.rs).

use std::process::Command;

/// `hdnf compare` on a small grid, with `extra` flags; the CSV's rows without `plan_ms`.
pub fn compare(dir: &std::path::Path, name: &str, extra: &[&str]) -> Result<Vec<String>, String> {
    let csv = dir.join(name);
    let out = Command::new(env!("CARGO_BIN_EXE_hdnf"))
        .args([
            "compare",
            "--seeds",
            "0..1",
            "--areas",
            "3000",
            "--interference",
            "orthogonal",
            "--deployers",
            "greedy3d,mincover",
            "--threads",
            "2",
            "--csv",
        ])
        .arg(&csv)
        .args(extra)
        .output()
        .unwrap();
    if !out.status.success() {
        return Err(format!(
            "exit {:?}: {}",
            out.status.code(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let t = header
        .iter()
        .position(|h| *h == "plan_ms")
        .expect("a plan_ms column");
    Ok(lines
        .map(|l| {
            let mut f: Vec<&str> = l.split(',').collect();
            f.remove(t);
            f.join(",")
        })
        .collect())
}
