//! A learned policy's plan does not depend on the CPU (docs/DECISIONS.md, *Policy kernels*).
//!
//! tract picks its kernels by the instruction sets the CPU offers, and different kernels give
//! actions that differ in the last bits, which move a deployment. `hdnf` therefore runs the
//! policies with tract restricted to the x86-64 baseline (`hdnf_policy::kernels`, portable).
//! Every shipped policy plans the five configurations of the paper (seed 0) under:
//! - the portable kernels, as shipped;
//! - tract's own choice on a CPU that offers nothing beyond the baseline, emulated with
//!   tract's `TRACT_CPU_ISA` (what every x86-64 CPU can run): the plans must be identical, so
//!   the portable plans are what any x86-64 CPU computes;
//! - tract's own choice on this CPU (AVX2 and FMA here, AVX-512 elsewhere): the deployments
//!   differ, which is why the portable kernels are pinned (and shows that this test can fail).

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::Command;

use hdnf_core::generator::PAPER_CONFIGS;

fn hdnf(args: &[&str], env: &[(&str, &str)]) -> String {
    let mut c = Command::new(env!("CARGO_BIN_EXE_hdnf"));
    c.args(args)
        .env_remove("HDNF_POLICY_KERNELS")
        .env_remove("TRACT_CPU_ISA");
    for (k, v) in env {
        c.env(k, v);
    }
    let out = c.output().expect("run hdnf");
    assert!(
        out.status.success(),
        "hdnf {args:?} {env:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// tract's `TRACT_CPU_ISA` edit that leaves an x86-64 CPU with its baseline only.
const X86_BASELINE: &str =
    "-avx,-avx2,-fma,-f16c,-avx512f,-avx512vnni,-avx512fp16,-avxvnni,-amx-int8,-amx-bf16";

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("hdnf-kernels-test-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// Every shipped policy's plan of every configuration (seed 0) under `env`, its timings removed.
fn plans(env: &[(&str, &str)]) -> BTreeMap<(String, u32), serde_json::Value> {
    let d = dir();
    let policies: Vec<String> = hdnf(&["deployers"], &[])
        .lines()
        .filter_map(|l| l.split_once('\t'))
        .filter(|(_, kind)| kind.starts_with("policy"))
        .map(|(n, _)| n.to_string())
        .collect();
    assert_eq!(policies.len(), 5, "{policies:?}");
    let mut jobs = Vec::new();
    for (area, max_bs) in PAPER_CONFIGS {
        let s = d.join(format!("s{area}.json"));
        let text = hdnf(
            &[
                "scenario",
                "--area",
                &area.to_string(),
                "--max-bs",
                &max_bs.to_string(),
                "--seed",
                "0",
            ],
            &[],
        );
        std::fs::write(&s, text).expect("write scenario");
        for p in &policies {
            jobs.push((p.clone(), area as u32, s.clone()));
        }
    }
    let out = std::sync::Mutex::new(BTreeMap::new());
    let next = std::sync::atomic::AtomicUsize::new(0);
    std::thread::scope(|sc| {
        for _ in 0..2 {
            sc.spawn(|| {
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some((p, area, s)) = jobs.get(i) else {
                        break;
                    };
                    let text = hdnf(
                        &["plan", "--scenario", s.to_str().unwrap(), "--deployer", p],
                        env,
                    );
                    let mut v: serde_json::Value = serde_json::from_str(&text).expect("plan JSON");
                    v.as_object_mut().expect("object").remove("timings_ms");
                    out.lock().unwrap().insert((p.clone(), *area), v);
                }
            });
        }
    });
    out.into_inner().unwrap()
}

#[test]
fn policy_plans_are_the_same_on_every_x86_64_cpu() {
    let portable = plans(&[]);
    assert_eq!(portable.len(), 25);
    if cfg!(target_arch = "x86_64") {
        let baseline = plans(&[
            ("HDNF_POLICY_KERNELS", "native"),
            ("TRACT_CPU_ISA", X86_BASELINE),
        ]);
        for (k, v) in &portable {
            assert!(
                baseline[k] == *v,
                "{k:?}: the portable plan differs from tract's on a baseline x86-64 CPU"
            );
        }
    }
    // This CPU's own kernels: other last bits, so other deployments. (If tract ever ignored
    // the portable selection, the two would agree and this would fail.)
    let native = plans(&[("HDNF_POLICY_KERNELS", "native")]);
    let moved = portable
        .iter()
        .filter(|(k, v)| native[*k]["deployment"] != v["deployment"])
        .count();
    eprintln!(
        "with this CPU's own kernels, {moved} of 25 deployments differ from the portable ones"
    );
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        assert!(
            moved > 0,
            "the native kernels gave the portable deployments: is the selection in force?"
        );
    }
}

#[test]
fn a_bad_kernel_selection_exits_2() {
    let out = Command::new(env!("CARGO_BIN_EXE_hdnf"))
        .args(["deployers"])
        .env("HDNF_POLICY_KERNELS", "fast")
        .output()
        .expect("run hdnf");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("HDNF_POLICY_KERNELS") && err.lines().count() == 1,
        "{err}"
    );
}
