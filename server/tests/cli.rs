//! The `hdnf` command line as a user meets it: exit codes, one-line errors that name the field,
//! and the documented keys of its JSON.

use std::path::{Path, PathBuf};
use std::process::Command;

fn hdnf(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_hdnf"))
        .args(args)
        .output()
        .expect("run hdnf");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn tmp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hdnf-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn shared() -> PathBuf {
    std::env::var_os("HDNF_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared"))
}

const GOOD: &str = r#"{"area_m": [3000, 3000], "depot_m": [200, 100, 0],
  "tasks": [{"id": 7, "pos_m": [900, 400], "payload_kg": 1.0, "window_s": [0, 2400]}]}"#;

/// Bad input: exit code 2 and exactly one stderr line that names the field (or flag).
fn check_bad(args: &[&str], names: &str) {
    let (code, out, err) = hdnf(args);
    assert_eq!(code, 2, "{args:?}: exit code (stderr: {err})");
    assert!(out.is_empty(), "{args:?}: nothing on stdout, got {out}");
    let lines: Vec<&str> = err.lines().filter(|l| !l.trim().is_empty()).collect();
    assert!(
        err.contains(names),
        "{args:?}: stderr should name `{names}`: {err}"
    );
    assert!(
        !err.contains("panicked") && !err.contains("backtrace"),
        "{args:?}: {err}"
    );
    assert_eq!(lines.len(), 1, "{args:?}: one stderr line, got {err}");
}

#[test]
fn bad_input_exits_2_and_names_the_field() {
    let dep = tmp("dep.json", r#"{"bs": [[100, 100, 100]]}"#);
    let dep = dep.to_str().unwrap();
    let cases: Vec<(String, &str)> = vec![
        (GOOD.replace("[0, 2400]", "[2400, 0]"), "tasks[0].window_s"),
        (GOOD.replace("[900, 400]", "[9000, 400]"), "tasks[0].pos_m"),
        (
            GOOD.replace("\"payload_kg\": 1.0", "\"payload_kg\": \"heavy\""),
            "tasks[0].payload_kg",
        ),
        (
            GOOD.replace("\"depot_m\"", "\"fleet\": {\"uavs\": 0}, \"depot_m\""),
            "fleet.uavs",
        ),
        (
            GOOD.replace(
                "\"depot_m\"",
                "\"sampling\": {\"grid_k\": 5000}, \"depot_m\"",
            ),
            "sampling.grid_k",
        ),
        (
            GOOD.replace("\"depot_m\"", "\"colour\": 3, \"depot_m\""),
            "colour",
        ),
        (GOOD.replace("\"area_m\": [3000, 3000],", ""), "area_m"),
        (GOOD[..40].to_string(), "scenario"),
    ];
    for (i, (text, names)) in cases.iter().enumerate() {
        let p = tmp(&format!("bad{i}.json"), text);
        let p = p.to_str().unwrap();
        check_bad(&["evaluate", "--scenario", p, "--deployment", dep], names);
        check_bad(&["plan", "--scenario", p], names);
    }
    let good = tmp("good.json", GOOD);
    let good = good.to_str().unwrap();
    let bad_dep = tmp("bad_dep.json", r#"{"bs": [[100, 100, -5]]}"#);
    check_bad(
        &[
            "evaluate",
            "--scenario",
            good,
            "--deployment",
            bad_dep.to_str().unwrap(),
        ],
        "bs[0]",
    );
    check_bad(
        &[
            "evaluate",
            "--scenario",
            "/no/such/file.json",
            "--deployment",
            dep,
        ],
        "--scenario",
    );
    check_bad(
        &["plan", "--scenario", good, "--deployer", "nope"],
        "--deployer",
    );
    check_bad(
        &["plan", "--scenario", good, "--energy-reserve", "2"],
        "--energy-reserve",
    );
    check_bad(&["plan", "--scenario", good, "--prune", "nope"], "--prune");
    check_bad(&["scenario", "--area=-5"], "--area");
    check_bad(&["scenario", "--area", "wide"], "--area");
    check_bad(&["scenario", "--tasks", "100000"], "--tasks");
    check_bad(&["compare", "--seeds", "9..1"], "--seeds");
    check_bad(&["vrptw", "/no/such/C101.txt"], "C101.txt");
    check_bad(&["vrptw", good], "line");
    check_bad(&["plan", "--no-such-flag"], "--no-such-flag");
    check_bad(&["serve", "--store", "mysql://db.internal/hdnf"], "--store");
    check_bad(&["serve", "--lease-s", "0"], "--lease-s");
}

#[test]
fn scenario_is_seeded_and_valid() {
    let (code, a, _) = hdnf(&[
        "scenario", "--area", "3000", "--tasks", "30", "--max-bs", "15", "--seed", "0",
    ]);
    assert_eq!(code, 0);
    let (_, b, _) = hdnf(&[
        "scenario", "--area", "3000", "--tasks", "30", "--max-bs", "15", "--seed", "0",
    ]);
    assert_eq!(a, b, "same seed, same scenario");
    let v: serde_json::Value = serde_json::from_str(&a).unwrap();
    assert_eq!(v["tasks"].as_array().unwrap().len(), 30);
    assert_eq!(v["ecsn"]["max_bs"], 15);
}

#[test]
fn plan_has_the_documented_keys() {
    let p = tmp("plan.json", GOOD);
    let out = p.with_extension("result.json");
    let (code, summary, err) = hdnf(&[
        "plan",
        "--scenario",
        p.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        summary.contains("success"),
        "a readable summary on stdout: {summary}"
    );
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert!(r["deployment"]["bs"].is_array());
    for k in [
        "outage_slots",
        "bs_count",
        "success_rate",
        "mean_delivery_s",
        "energy_per_success_kj",
        "c_term",
        "c_vert",
        "c_corr",
        "c_syn",
        "lambda2",
        "c_conn",
    ] {
        assert!(r["metrics"].get(k).is_some(), "metrics.{k}");
    }
    for k in ["interference", "energy_model", "deployer", "prune"] {
        assert!(r["models"][k].is_string(), "models.{k}");
    }
    assert_eq!(r["models"]["prune"], "end_to_end", "SPEC §9's default rule");
    for k in ["stage_one", "deploy", "prune", "astar", "simulate", "total"] {
        assert!(r["timings_ms"][k].is_number(), "timings_ms.{k}");
    }
    assert!(r["unassigned"].is_array());
    let uavs = r["uavs"].as_array().unwrap();
    assert_eq!(uavs.len(), 7);
    let mut served = 0;
    for u in uavs {
        for k in [
            "id",
            "tasks",
            "trajectory",
            "energy_kj",
            "outage_slots",
            "completed",
            "failed",
        ] {
            assert!(u.get(k).is_some(), "uavs[].{k}");
        }
        let traj = u["trajectory"].as_array().unwrap();
        let last = traj.last().unwrap().as_array().unwrap();
        // Ends at the depot's cell node, on the ground, at the latest time.
        assert!(
            (last[0].as_f64().unwrap() - 200.0).abs() <= 15.0
                && (last[1].as_f64().unwrap() - 100.0).abs() <= 15.0
        );
        assert_eq!(last[2].as_f64().unwrap(), 0.0);
        let ts: Vec<f64> = traj.iter().map(|p| p[3].as_f64().unwrap()).collect();
        assert!(
            ts.windows(2).all(|w| w[0] <= w[1]),
            "time never runs backwards"
        );
        served += u["tasks"].as_array().unwrap().len();
    }
    assert_eq!(served, 1);
    assert_eq!(r["metrics"]["success_rate"], 1.0);
}

#[test]
fn plan_writes_geojson_only_with_a_geo_origin() {
    let out = std::env::temp_dir().join(format!("hdnf-cli-{}-plan.geojson", std::process::id()));
    let path = out.to_str().unwrap();
    check_bad(&["plan", "--example", "--geojson", path], "geo_origin");
    check_bad(&["plan", "--example", "--qgc", path], "geo_origin");
    assert!(!out.exists(), "no file without a geo_origin");
    let (code, scen, err) = hdnf(&["scenario", "--area", "3000", "--seed", "1"]);
    assert_eq!(code, 0, "{err}");
    let mut s: serde_json::Value = serde_json::from_str(&scen).unwrap();
    s["geo_origin"] = serde_json::json!({"lat_deg": -33.9, "lon_deg": 151.2, "alt_m": 20});
    let sp = tmp("geo-scenario.json", &s.to_string());
    let (code, _, err) = hdnf(&[
        "plan",
        "--scenario",
        sp.to_str().unwrap(),
        "--geojson",
        path,
    ]);
    assert_eq!(code, 0, "{err}");
    let fc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(fc["type"], "FeatureCollection");
    let kinds: Vec<&str> = fc["features"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["properties"]["kind"].as_str().unwrap())
        .collect();
    for k in ["area", "depot", "station", "route", "task"] {
        assert!(kinds.contains(&k), "a {k} feature: {kinds:?}");
    }
    // It imports back to the scenario it came from.
    let (code, back, err) = hdnf(&["import-geojson", path]);
    assert_eq!(code, 0, "{err}");
    let back: serde_json::Value = serde_json::from_str(&back).unwrap();
    assert_eq!(
        back["tasks"].as_array().unwrap().len(),
        s["tasks"].as_array().unwrap().len()
    );
    for k in ["lat_deg", "lon_deg", "alt_m"] {
        assert_eq!(
            back["geo_origin"][k].as_f64(),
            s["geo_origin"][k].as_f64(),
            "{k}"
        );
    }
    let bad = tmp(
        "bad.geojson",
        r#"{"type": "FeatureCollection", "features": []}"#,
    );
    check_bad(&["import-geojson", bad.to_str().unwrap()], "features");
    // Longitude first: Sydney is at about 151° E, 34° S.
    let depot = &fc["features"][1]["geometry"]["coordinates"];
    assert!((depot[0].as_f64().unwrap() - 151.2).abs() < 0.1, "{depot}");
    assert!((depot[1].as_f64().unwrap() + 33.9).abs() < 0.1, "{depot}");
    let _ = std::fs::remove_file(&out);
}

#[test]
fn evaluate_prints_the_spec_keys() {
    let s = tmp("eval.json", GOOD);
    let d = tmp("eval_dep.json", r#"{"bs": [[500, 300, 100]]}"#);
    let (code, out, err) = hdnf(&[
        "evaluate",
        "--scenario",
        s.to_str().unwrap(),
        "--deployment",
        d.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for k in [
        "c_term", "c_vert", "c_corr", "cap_term", "cap_vert", "cap_corr", "c_syn", "lambda2",
        "c_conn",
    ] {
        assert!(v[k].is_number(), "{k}");
    }
    assert_eq!(v["sinr_db"]["vertical"].as_array().unwrap().len(), 16);
    assert_eq!(v["sinr_db"]["corridor"].as_array().unwrap().len(), 21);
}

#[test]
fn vrptw_on_c101() {
    let file = shared().join("data/solomon/C101.txt");
    if !Path::new(&file).exists() {
        panic!("{} is missing (set HDNF_SHARED)", file.display());
    }
    let (code, out, err) = hdnf(&["vrptw", file.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let routes = v["routes"].as_array().unwrap();
    assert_eq!(v["vehicles"].as_u64().unwrap() as usize, routes.len());
    let mut seen: Vec<u64> = routes
        .iter()
        .flat_map(|r| r.as_array().unwrap().iter().map(|c| c.as_u64().unwrap()))
        .collect();
    seen.sort();
    assert_eq!(seen, (1..=100).collect::<Vec<u64>>());
    assert!(v["distance"].as_f64().unwrap() < 828.94 * 1.05);
    let (code, out, _) = hdnf(&["vrptw", file.to_str().unwrap(), "--fleet", "3"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["vehicles"].as_u64().unwrap() <= 3);
    assert!(
        v["unassigned"].as_array().is_some_and(|u| !u.is_empty()),
        "3 vehicles cannot serve C101: {out}"
    );
}

#[test]
fn learned_deployers_are_listed_and_plan() {
    let (code, out, err) = hdnf(&["deployers"]);
    assert_eq!(code, 0, "{err}");
    for name in [
        "mincover\tbuiltin (default)",
        "mincover_detour\tbuiltin",
        "greedy3d\tbuiltin",
        "grid\tbuiltin",
        "depot_lattice\tbuiltin",
        "hdnf\tpolicy",
        "hdnf_no_per\tpolicy",
        "hdnf_no_backbone\tpolicy",
        "maddpg\tpolicy",
        "matd3_2d\tpolicy",
    ] {
        // Name, kind, then the planner's line, never empty.
        assert!(
            out.lines().any(|l| l
                .strip_prefix(name)
                .and_then(|rest| rest.strip_prefix('\t'))
                .is_some_and(|summary| summary.len() > 20)),
            "`hdnf deployers` lists {name:?} with its summary: {out}"
        );
    }
    // The shipped policy plans the embedded example at 5000 m with 35 stations.
    let s = tmp(
        "learned.json",
        &hdnf(&[
            "scenario", "--area", "5000", "--tasks", "30", "--seed", "100",
        ])
        .1,
    );
    let (code, out, err) = hdnf(&[
        "plan",
        "--scenario",
        s.to_str().unwrap(),
        "--deployer",
        "hdnf",
    ]);
    assert_eq!(code, 0, "{err}");
    let r: serde_json::Value = serde_json::from_str(&out).unwrap();
    let bs = r["deployment"]["bs"].as_array().unwrap().len();
    assert!(bs <= 35, "{bs} stations");
    assert!(r["metrics"]["success_rate"].as_f64().unwrap() >= 0.0);
}

#[test]
fn a_policy_file_plans_as_the_shipped_policy_it_holds() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/../models/hdnf.onnx");
    let s = tmp(
        "file-policy.json",
        &hdnf(&["scenario", "--area", "3000", "--tasks", "10", "--seed", "7"]).1,
    );
    let plan = |deployer: &str| -> serde_json::Value {
        let (code, out, err) = hdnf(&[
            "plan",
            "--scenario",
            s.to_str().unwrap(),
            "--deployer",
            deployer,
        ]);
        assert_eq!(code, 0, "{deployer}: {err}");
        serde_json::from_str(&out).unwrap()
    };
    let (named, from_file) = (plan("hdnf"), plan(file));
    assert_eq!(named["deployment"], from_file["deployment"]);
    assert_eq!(
        named["metrics"]["success_rate"],
        from_file["metrics"]["success_rate"]
    );
    // A missing file, and a file that is no ONNX model, are input errors.
    check_bad(
        &["plan", "--example", "--deployer", "/nonexistent/p.onnx"],
        "--deployer",
    );
    let junk = tmp("junk.onnx", "not a model");
    check_bad(
        &["plan", "--example", "--deployer", junk.to_str().unwrap()],
        "--deployer",
    );
    check_bad(
        &[
            "compare",
            "--seeds",
            "1",
            "--deployers",
            junk.to_str().unwrap(),
        ],
        "--deployers",
    );
}

#[test]
fn train_rejects_bad_flags_with_exit_2() {
    check_bad(&["train", "--deployer", "nope"], "--deployer");
    check_bad(
        &["train", "--deployer", "hdnf", "--episodes", "0"],
        "--episodes",
    );
    check_bad(&["train", "--deployer", "hdnf", "--out", "x.txt"], "--out");
    check_bad(
        &["train", "--deployer", "hdnf", "--reward-scale", "0"],
        "--reward-scale",
    );
    check_bad(
        &["train", "--deployer", "hdnf", "--sigma-final", "2"],
        "--sigma-final",
    );
    check_bad(
        &["train", "--deployer", "hdnf", "--priority-cap", "0"],
        "--priority-cap",
    );
    check_bad(
        &["train", "--deployer", "hdnf", "--actor-lr-final", "2"],
        "--actor-lr-final",
    );
    check_bad(
        &["train", "--deployer", "hdnf", "--guide", "north"],
        "--guide",
    );
    check_bad(
        &["train", "--deployer", "hdnf", "--start-pitch-m", "0"],
        "--start-pitch-m",
    );
    check_bad(
        &["train", "--deployer", "hdnf", "--delta-safe-m", "0"],
        "--delta-safe-m",
    );
    check_bad(
        &["train", "--deployer", "hdnf", "--select", "best"],
        "--select",
    );
    check_bad(
        &["train", "--deployer", "hdnf", "--station-cost", "4"],
        "--station-cost",
    );
    check_bad(
        &[
            "train",
            "--deployer",
            "hdnf",
            "--reward",
            "plan",
            "--station-cost",
            "2000",
        ],
        "--station-cost",
    );
    check_bad(
        &[
            "train",
            "--deployer",
            "hdnf",
            "--actor-lr-decay-episodes",
            "0",
        ],
        "--actor-lr-decay-episodes",
    );
    check_bad(
        &["train", "--deployer", "hdnf", "--validation-scenarios", "0"],
        "--validation-scenarios",
    );
    let empty = std::env::temp_dir().join(format!("hdnf-no-logs-{}", std::process::id()));
    std::fs::create_dir_all(&empty).unwrap();
    check_bad(
        &["train-figures", "--logs", empty.to_str().unwrap()],
        "--logs",
    );
}

#[test]
fn compare_can_use_the_link_level_c2_model() {
    let dir = std::env::temp_dir().join(format!("hdnf-cmp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let success = |extra: &[&str], name: &str| -> f64 {
        let csv = dir.join(name);
        let mut args = vec![
            "compare",
            "--seeds",
            "3",
            "--areas",
            "3000",
            "--deployers",
            "grid",
            "--interference",
            "orthogonal",
            "--csv",
            csv.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let (code, _, err) = hdnf(&args);
        assert_eq!(code, 0, "{err}");
        let text = std::fs::read_to_string(&csv).unwrap();
        let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
        let k = header.iter().position(|h| *h == "success_rate").unwrap();
        text.lines()
            .nth(1)
            .unwrap()
            .split(',')
            .nth(k)
            .unwrap()
            .parse()
            .unwrap()
    };
    // The grid's stations do not reach the depot: end to end they relay nothing, link-level
    // they serve.
    let e2e = success(&[], "e2e.csv");
    let link = success(&["--link-level-c2"], "link.csv");
    assert!(link > e2e + 0.3, "link-level {link} vs end-to-end {e2e}");
}

/// A PostgreSQL store that cannot be reached: exit 2 at once, with the reason, not after the
/// pool's 10 s of retries.
#[cfg(feature = "postgres")]
#[test]
fn serve_on_an_unreachable_database_exits_2_at_once_and_says_why() {
    // Port 1 on loopback: nothing listens there, so the connection is refused.
    let t0 = std::time::Instant::now();
    let (code, out, err) = hdnf(&[
        "serve",
        "--addr",
        "127.0.0.1:0",
        "--store",
        "postgres://hdnf@127.0.0.1:1/hdnf",
    ]);
    let took = t0.elapsed();
    assert_eq!(code, 2, "exit code (stderr: {err})");
    assert!(out.is_empty(), "{out}");
    assert!(
        err.contains("--store") && err.contains("connect"),
        "names the flag and the reason: {err}"
    );
    assert!(took.as_secs_f64() < 5.0, "took {took:?}: {err}");
}
