//! The shared conformance vectors (an independent implementation of SPEC §3–5), checked
//! in-process. `../shared/conformance/check.py` checks the same vectors through the CLI.

use std::path::PathBuf;

use hdnf_core::coverage::evaluate;
use hdnf_core::scenario::{Deployment, Scenario};

fn shared() -> PathBuf {
    std::env::var_os("HDNF_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared"))
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol.max(1e-4 * a.abs().max(b.abs()))
}

#[test]
fn conformance_vectors() {
    let dir = shared().join("conformance/vectors");
    let mut cases: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e} (set HDNF_SHARED)", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    cases.sort();
    assert!(
        cases.len() >= 6,
        "expected the shared vectors in {}",
        dir.display()
    );
    for case in cases {
        let read = |f: &str| std::fs::read_to_string(case.join(f)).unwrap();
        let s = Scenario::from_json(&read("scenario.json")).unwrap();
        let d = Deployment::from_json(&read("deployment.json"), &s).unwrap();
        let exp: serde_json::Value = serde_json::from_str(&read("expected.json")).unwrap();
        let got = evaluate(&s, &d.bs);
        let got = serde_json::to_value(&got).unwrap();
        let name = case.file_name().unwrap().to_string_lossy().to_string();
        for layer in ["terminal", "vertical", "corridor"] {
            let (g, e) = (
                got["sinr_db"][layer].as_array().unwrap(),
                exp["sinr_db"][layer].as_array().unwrap(),
            );
            assert_eq!(g.len(), e.len(), "{name}: sinr_db.{layer} length");
            for (i, (g, e)) in g.iter().zip(e).enumerate() {
                let (g, e) = (g.as_f64().unwrap(), e.as_f64().unwrap());
                assert!(
                    close(g, e, 1e-3),
                    "{name}: sinr_db.{layer}[{i}] = {g}, expected {e}"
                );
            }
        }
        for k in [
            "c_term", "c_vert", "c_corr", "cap_term", "cap_vert", "cap_corr", "c_syn", "lambda2",
            "c_conn",
        ] {
            let (g, e) = (got[k].as_f64().unwrap(), exp[k].as_f64().unwrap());
            assert!(close(g, e, 1e-6), "{name}: {k} = {g}, expected {e}");
        }
    }
}
