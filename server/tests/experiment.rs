//! `hdnf experiment` regenerates the committed numbers of docs/results/: the topologies
//! exactly, and one seed of `scaling` (which `distributions` draws), `sinr-phases`,
//! `heatmaps` and, for `models`, `sinr-phases` under co-channel interference, row by row
//! (docs/REPRODUCTION.md cites them).
//!
//! The learned deployers' rows are as exact as the others': their policies run on tract's
//! portable kernels, so their floats do not depend on the CPU (`hdnf_policy::kernels`,
//! tests/kernels.rs). The tolerances below are the CSVs' printed precision.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn run(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_hdnf"))
        .args(args)
        .current_dir(repo())
        .output()
        .expect("run hdnf");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn out_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "hdnf-experiment-test-{}-{name}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// The CSV's rows as maps from its header's names.
fn rows(path: &Path) -> Vec<HashMap<String, String>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap_or_default()
        .split(',')
        .map(str::to_string)
        .collect();
    lines
        .map(|l| {
            header
                .iter()
                .cloned()
                .zip(l.split(',').map(str::to_string))
                .collect()
        })
        .collect()
}

fn close(a: &str, b: &str, tol: f64) -> bool {
    match (a.parse::<f64>(), b.parse::<f64>()) {
        (Ok(x), Ok(y)) => (x - y).abs() <= tol * (1.0 + y.abs()),
        _ => a == b,
    }
}

#[test]
fn topologies_match_the_committed_csv() {
    let out = out_dir("topologies");
    let (code, err) = run(&["experiment", "topologies", "--out", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let got = rows(&out.join("topologies.csv"));
    let want = rows(&repo().join("docs/results/topologies/topologies.csv"));
    assert_eq!(got, want);
    // The closed forms: λ2 of the path on 7 nodes is 2 − 2 cos(π/7).
    let chain: f64 = got[0]["lambda2"].parse().unwrap();
    assert!(
        (chain - (2.0 - 2.0 * (std::f64::consts::PI / 7.0).cos())).abs() < 1e-6,
        "{chain}"
    );
    for f in ["topologies.png", "topologies.svg", "topologies.md"] {
        assert!(
            out.join(f)
                .metadata()
                .map(|m| m.len() > 200)
                .unwrap_or(false),
            "{f}"
        );
    }
}

/// Seed 0 of `scaling`, every scheme and both C2 models, against the committed runs.
#[test]
fn scaling_seed_0_matches_the_committed_csv() {
    let out = out_dir("scaling");
    let (code, err) = run(&[
        "experiment",
        "scaling",
        "--seeds",
        "0",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let got = rows(&out.join("scaling.csv"));
    let want: Vec<_> = rows(&repo().join("docs/results/scaling/scaling.csv"))
        .into_iter()
        .filter(|r| r["seed"] == "0")
        .collect();
    assert_eq!(got.len(), 80, "5 areas × 8 schemes × 2 C2 models");
    assert_eq!(got.len(), want.len());
    let key = |r: &HashMap<String, String>| {
        (
            r["c2_model"].clone(),
            r["area_m"].clone(),
            r["scheme"].clone(),
        )
    };
    let want: HashMap<_, _> = want.into_iter().map(|r| (key(&r), r)).collect();
    for g in &got {
        let w = want
            .get(&key(g))
            .unwrap_or_else(|| panic!("no committed row for {:?}", key(g)));
        for (col, tol) in [
            ("success_rate", 1e-9),
            ("outage_slots", 0.0),
            ("bs_count", 0.0),
            ("c_syn", 1e-6),
            ("c_conn", 1e-6),
            ("mean_delivery_s", 1e-6),
            ("energy_per_success_kj", 1e-6),
        ] {
            assert!(
                close(&g[col], &w[col], tol),
                "{:?} {col}: {} now, {} committed",
                key(g),
                g[col],
                w[col]
            );
        }
    }
    for f in [
        "success_rate_end_to_end.png",
        "bs_count_link_level.svg",
        "scaling.md",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
}

/// Seed 0 of `sinr-phases` (10 plans) against the committed values.
#[test]
fn sinr_phases_seed_0_matches_the_committed_csv() {
    let out = out_dir("sinr-phases");
    let (code, err) = run(&[
        "experiment",
        "sinr-phases",
        "--seeds",
        "0",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let got = rows(&out.join("sinr_phases.csv"));
    let want: Vec<_> = rows(&repo().join("docs/results/sinr-phases/sinr_phases.csv"))
        .into_iter()
        .filter(|r| r["seed"] == "0")
        .collect();
    assert_eq!(
        got.len(),
        5 * 2 * 3 * 6,
        "5 areas × 2 schemes × 3 phases × 6 thresholds"
    );
    assert_eq!(got.len(), want.len());
    for (g, w) in got.iter().zip(&want) {
        for col in ["area_m", "scheme", "phase", "threshold_db"] {
            assert_eq!(g[col], w[col]);
        }
        assert!(
            close(&g["probability"], &w["probability"], 1e-9),
            "{g:?} against {w:?}"
        );
        let p: f64 = g["probability"].parse().unwrap();
        assert!((0.0..=1.0).contains(&p));
    }
}

/// Seed 0 of `heatmaps` (28 plans): each panel's plan and the covered share of its map.
#[test]
fn heatmaps_seed_0_match_the_committed_csv() {
    let out = out_dir("heatmaps");
    let (code, err) = run(&[
        "experiment",
        "heatmaps",
        "--seeds",
        "0",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let got = rows(&out.join("heatmaps.csv"));
    let want = rows(&repo().join("docs/results/heatmaps/heatmaps.csv"));
    assert_eq!(got.len(), 2 * 2 * 8, "2 areas × 2 C2 models × 8 schemes");
    assert_eq!(got.len(), want.len());
    for (g, w) in got.iter().zip(&want) {
        for (col, tol) in [
            ("area_m", 0.0),
            ("c2_model", 0.0),
            ("scheme", 0.0),
            ("bs_count", 0.0),
            ("outage_slots", 0.0),
            ("uavs_with_outage", 0.0),
            ("success_rate", 1e-9),
            ("covered_share_cruise", 1e-6),
            ("tasks_uncovered_cruise", 0.0),
        ] {
            assert!(close(&g[col], &w[col], tol), "{col}: {g:?} against {w:?}");
        }
    }
    // The non-learned optimiser flies no outage slot at either area (SPEC §11, end-to-end).
    assert!(
        got.iter()
            .filter(|r| r["scheme"] == "greedy3d" && r["c2_model"] == "end_to_end")
            .all(|r| r["outage_slots"] == "0")
    );
    for f in [
        "heatmap_3000m_end_to_end.png",
        "heatmap_5000m_link_level.svg",
        "heatmaps.md",
    ] {
        assert!(
            out.join(f)
                .metadata()
                .map(|m| m.len() > 1000)
                .unwrap_or(false),
            "{f}"
        );
    }
}

/// `models`' numbers come from the same code under other models: seed 0 of `sinr-phases` under
/// co-channel interference against `models`' committed CSV.
#[test]
fn co_channel_sinr_phases_seed_0_match_the_committed_csv() {
    let out = out_dir("models-co-channel");
    let (code, err) = run(&[
        "experiment",
        "sinr-phases",
        "--seeds",
        "0",
        "--interference",
        "co_channel",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let got = rows(&out.join("sinr_phases.csv"));
    let want: Vec<_> = rows(
        &repo().join("docs/results/models/co_channel-carried_payload/sinr-phases/sinr_phases.csv"),
    )
    .into_iter()
    .filter(|r| r["seed"] == "0")
    .collect();
    assert_eq!(got.len(), want.len());
    assert!(!got.is_empty());
    for (g, w) in got.iter().zip(&want) {
        assert!(
            close(&g["probability"], &w["probability"], 1e-9),
            "{g:?} against {w:?}"
        );
    }
    // For each area, scheme and phase, the probability falls as the threshold rises.
    for w in got.windows(2) {
        if w[0]["area_m"] == w[1]["area_m"]
            && w[0]["scheme"] == w[1]["scheme"]
            && w[0]["phase"] == w[1]["phase"]
        {
            let (a, b): (f64, f64) = (
                w[0]["probability"].parse().unwrap(),
                w[1]["probability"].parse().unwrap(),
            );
            assert!(b <= a + 1e-12, "{:?} then {:?}", w[0], w[1]);
        }
    }
}

#[test]
fn bad_experiment_input_exits_2() {
    for (args, names) in [
        (vec!["experiment", "nonsense"], "nonsense"),
        (vec!["experiment", "scaling", "--seeds", "x"], "--seeds"),
        (vec!["experiment", "scaling", "--threads", "0"], "--threads"),
        (
            vec!["experiment", "scaling", "--interference", "loud"],
            "--interference",
        ),
        (
            vec!["experiment", "scaling", "--energy-model", "x"],
            "--energy-model",
        ),
    ] {
        let (code, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(names), "{args:?}: {err}");
    }
}

/// `docs/compare.csv` and `scaling.csv` share the runs of `grid`, `greedy3d` and `mincover` under
/// orthogonal interference and end-to-end C2: they must agree there, and seed 0 of
/// `hdnf compare` must reproduce `docs/compare.csv` (the timing column aside).
#[test]
fn compare_csv_matches_scaling_and_a_fresh_run() {
    let compare = rows(&repo().join("docs/compare.csv"));
    let scaling = rows(&repo().join("docs/results/scaling/scaling.csv"));
    let key = |a: &str, s: &str, d: &str| (a.to_string(), s.to_string(), d.to_string());
    let sc: HashMap<_, _> = scaling
        .iter()
        .filter(|r| r["c2_model"] == "end_to_end")
        .map(|r| (key(&r["area_m"], &r["seed"], &r["scheme"]), r))
        .collect();
    let mut shared = 0;
    for r in compare.iter().filter(|r| r["interference"] == "orthogonal") {
        let Some(w) = sc.get(&key(&r["area_m"], &r["seed"], &r["deployer"])) else {
            continue;
        };
        shared += 1;
        for col in [
            "success_rate",
            "outage_slots",
            "bs_count",
            "c_syn",
            "c_conn",
        ] {
            assert!(
                close(&r[col], &w[col], 1e-9),
                "{} {} {} {col}: compare.csv {}, scaling.csv {}",
                r["area_m"],
                r["seed"],
                r["deployer"],
                r[col],
                w[col]
            );
        }
    }
    assert_eq!(shared, 150, "5 areas × 10 seeds × 3 deployers");
    let out = out_dir("compare");
    std::fs::create_dir_all(&out).unwrap();
    let csv = out.join("compare.csv");
    let (code, err) = run(&["compare", "--seeds", "0", "--csv", csv.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let got = rows(&csv);
    let want: Vec<_> = compare.into_iter().filter(|r| r["seed"] == "0").collect();
    assert_eq!(
        got.len(),
        30,
        "5 areas × 3 deployers × 2 interference modes"
    );
    assert_eq!(got.len(), want.len());
    for (mut g, mut w) in got.into_iter().zip(want) {
        g.remove("plan_ms");
        w.remove("plan_ms");
        assert_eq!(g, w);
    }
    assert!(
        out.join("compare.machine.json").exists(),
        "the machine sidecar"
    );
}
