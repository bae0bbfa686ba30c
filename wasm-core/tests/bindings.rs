//! The bindings on node (`wasm-bindgen-test-runner`; run by `scripts/wasm-test.sh`).
//!
//! - The WASM `evaluate` gives the native CLI's `hdnf evaluate` output on every shared
//!   conformance vector. The script runs the CLI first and names the files in a manifest
//!   (`HDNF_WASM_VECTORS`); the test reads them with node's `fs`.
//! - Bad input is refused with the offending field named.
//! - The `Replanner` binding matches the domain's re-planner after moves and drags, and
//!   `replay_session` times each step of a recorded session on it.
//! - The `Playback` puts each UAV where the simulation does at every slot, in outage exactly at
//!   the simulation's outage slots; `to_wgs84` is the domain's frame.
#![cfg(target_arch = "wasm32")]

use hdnf_wasm::{
    Playback, Replanner, evaluate, replay_session, sinr_slice, to_wgs84, validate_scenario,
};
use serde_json::Value;
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::*;

#[wasm_bindgen(module = "fs")]
extern "C" {
    #[wasm_bindgen(js_name = readFileSync, catch)]
    fn read_file_sync(path: &str, encoding: &str) -> Result<String, JsValue>;
}

fn read(path: &str) -> String {
    read_file_sync(path, "utf8").unwrap_or_else(|e| panic!("cannot read {path}: {e:?}"))
}

fn env(key: &str) -> Option<String> {
    let process = js_sys::Reflect::get(&js_sys::global(), &"process".into()).ok()?;
    let env = js_sys::Reflect::get(&process, &"env".into()).ok()?;
    js_sys::Reflect::get(&env, &key.into()).ok()?.as_string()
}

fn message(e: JsValue) -> String {
    js_sys::Error::from(e).message().into()
}

/// Largest absolute difference between two JSON documents of the same shape (panics when the
/// shapes differ).
fn max_diff(a: &Value, b: &Value, path: &str) -> f64 {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => (x.as_f64().unwrap() - y.as_f64().unwrap()).abs(),
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{path}: lengths differ");
            x.iter()
                .zip(y)
                .enumerate()
                .map(|(i, (p, q))| max_diff(p, q, &format!("{path}/{i}")))
                .fold(0.0, f64::max)
        }
        (Value::Object(x), Value::Object(y)) => {
            let (kx, ky): (Vec<_>, Vec<_>) = (x.keys().collect(), y.keys().collect());
            assert_eq!(kx, ky, "{path}: keys differ");
            x.iter()
                .map(|(k, v)| max_diff(v, &y[k], &format!("{path}/{k}")))
                .fold(0.0, f64::max)
        }
        _ => {
            assert_eq!(a, b, "{path}");
            0.0
        }
    }
}

#[wasm_bindgen_test]
fn evaluate_equals_native_cli_on_conformance_vectors() {
    let manifest = env("HDNF_WASM_VECTORS")
        .expect("HDNF_WASM_VECTORS must name the manifest that scripts/wasm-test.sh writes");
    let cases: Vec<Value> = serde_json::from_str(&read(&manifest)).unwrap();
    assert!(
        cases.len() >= 6,
        "expected the 6 shared vectors, got {}",
        cases.len()
    );
    for c in &cases {
        let name = c["name"].as_str().unwrap();
        let scenario = read(c["scenario"].as_str().unwrap());
        let deployment = read(c["deployment"].as_str().unwrap());
        let native: Value = serde_json::from_str(&read(c["native"].as_str().unwrap())).unwrap();
        let wasm: Value = serde_json::from_str(
            &evaluate(&scenario, &deployment)
                .map_err(|e| message(e.into()))
                .unwrap(),
        )
        .unwrap();
        let d = max_diff(&wasm, &native, name);
        // The same code, and the same `libm` on both targets: the same bits.
        assert!(d == 0.0, "{name}: WASM and native evaluate differ by {d}");
        console_log!("{name}: WASM evaluate = native CLI (max |diff| {d:e})");
    }
}

fn small_scenario() -> String {
    let mut s = hdnf_core::generator::generate(&hdnf_core::generator::GenSpec {
        area_m: 2000.0,
        tasks: 6,
        max_bs: 6,
        seed: 3,
    });
    s.sampling.grid_k = 30;
    serde_json::to_string(&s).unwrap()
}

#[wasm_bindgen_test]
fn bad_input_names_the_field() {
    let mut s: Value = serde_json::from_str(&small_scenario()).unwrap();
    s["fleet"]["uavs"] = 0.into();
    s["tasks"][1]["window_s"] = serde_json::json!([500.0, 100.0]);
    let text = s.to_string();
    let errors: Value = serde_json::from_str(&validate_scenario(&text)).unwrap();
    let pointers: Vec<&str> = errors
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["pointer"].as_str().unwrap())
        .collect();
    assert!(pointers.contains(&"/fleet/uavs"), "{pointers:?}");
    assert!(pointers.contains(&"/tasks/1/window_s"), "{pointers:?}");
    assert_eq!(validate_scenario(&small_scenario()), "[]");
    let e = message(evaluate(&text, r#"{"bs": []}"#).unwrap_err().into());
    assert!(
        e.contains("/fleet/uavs") || e.contains("/tasks/1/window_s"),
        "{e}"
    );
    let e = message(
        Replanner::new(&small_scenario(), "[[1, 2]]", "[]")
            .err()
            .unwrap()
            .into(),
    );
    assert!(e.starts_with("bs"), "{e}");
    let e = message(
        Replanner::new(&small_scenario(), "[]", "[[999]]")
            .err()
            .unwrap()
            .into(),
    );
    assert!(e.contains("999"), "{e}");
}

#[wasm_bindgen_test]
fn replanner_binding_matches_the_domain() {
    let text = small_scenario();
    let s = hdnf_core::scenario::Scenario::from_json(&text).unwrap();
    let bs = vec![
        [500.0, 500.0, 100.0],
        [1200.0, 900.0, 120.0],
        [1500.0, 1500.0, 80.0],
    ];
    let routes: Vec<Vec<u64>> = vec![
        s.tasks.iter().map(|t| t.id).take(3).collect(),
        s.tasks.iter().map(|t| t.id).skip(3).collect(),
    ];
    let mut r = Replanner::new(
        &text,
        &serde_json::to_string(&bs).unwrap(),
        &serde_json::to_string(&routes).unwrap(),
    )
    .unwrap();
    let mut native = hdnf_core::replan::Replanner::new(&s, &bs, &routes).unwrap();
    let same = |js: String, n: &hdnf_core::replan::Replanned| {
        let a: Value = serde_json::from_str(&js).unwrap();
        let b = serde_json::to_value(n).unwrap();
        assert_eq!(a, b);
    };
    same(r.result().unwrap(), native.result());
    same(
        r.move_station(1, 1300.0, 950.0, 110.0).unwrap(),
        native.move_station(1, [1300.0, 950.0, 110.0]).unwrap(),
    );
    same(
        r.drag_station(0, 560.0, 470.0, 90.0).unwrap(),
        native.drag_station(0, [560.0, 470.0, 90.0]).unwrap(),
    );
    same(r.end_drag().unwrap(), native.end_drag());
    let z = r.sinr_slice(100.0, 20);
    assert_eq!(z.len(), 400);
    let z2 = sinr_slice(
        &text,
        &serde_json::to_string(native.stations()).unwrap(),
        100.0,
        20,
    )
    .unwrap();
    assert_eq!(z, z2);
}

#[wasm_bindgen_test]
fn replay_session_times_each_recorded_step_on_the_domains_replanner() {
    let text = small_scenario();
    let s = hdnf_core::scenario::Scenario::from_json(&text).unwrap();
    let bs = vec![[500.0, 500.0, 100.0], [1200.0, 900.0, 120.0]];
    let routes: Vec<Vec<u64>> = vec![s.tasks.iter().map(|t| t.id).collect()];
    let session = r#"{"slice_alt_m": 100, "moves": [
        {"kind": "drag", "move": {"i": 0, "x": 560, "y": 470, "h": 90}},
        {"kind": "drag", "move": {"i": 0, "x": 620, "y": 440, "h": 90}},
        {"kind": "end", "move": null},
        {"kind": "move", "move": {"i": 1, "x": 1300, "y": 950, "h": 110}}]}"#;
    // A clock that advances 2 ms a reading: every step reads it twice per round.
    let clock = js_sys::Function::new_no_args("this.t = (this.t || 0) + 2; return this.t;");
    let out = replay_session(
        &text,
        &serde_json::to_string(&bs).unwrap(),
        &serde_json::to_string(&routes).unwrap(),
        session,
        3,
        &clock,
    )
    .unwrap();
    let steps: Vec<Value> = serde_json::from_str(&out).unwrap();
    let mut native = hdnf_core::replan::Replanner::new(&s, &bs, &routes).unwrap();
    let legs = [
        native
            .drag_station(0, [560.0, 470.0, 90.0])
            .unwrap()
            .stats
            .legs_replanned,
        native
            .drag_station(0, [620.0, 440.0, 90.0])
            .unwrap()
            .stats
            .legs_replanned,
        native.end_drag().stats.legs_replanned,
        native
            .move_station(1, [1300.0, 950.0, 110.0])
            .unwrap()
            .stats
            .legs_replanned,
    ];
    assert_eq!(steps.len(), 4);
    for (step, legs) in steps.iter().zip(legs) {
        assert_eq!(step["ms"], 2.0, "{out}");
        assert_eq!(step["legs"], legs, "{out}");
    }
    let e = message(
        replay_session(&text, "[]", "[]", r#"{"moves": []}"#, 1, &clock)
            .unwrap_err()
            .into(),
    );
    assert!(e.starts_with("session"), "{e}");
}

#[wasm_bindgen_test]
fn playback_follows_the_simulation_slot_by_slot() {
    let mut s = hdnf_core::plan::example_scenario();
    // Few stations, so that some slots are in outage.
    s.ecsn.max_bs = 4;
    let text = serde_json::to_string(&s).unwrap();
    let d = hdnf_core::deploy::builtin("grid").unwrap();
    let r = hdnf_core::plan::plan(&s, d.as_ref(), &Default::default(), &mut |_| true).unwrap();
    let flown = serde_json::json!({
        "bs": r.deployment.bs,
        "trajectories": r.uavs.iter().map(|u| &u.trajectory).collect::<Vec<_>>(),
    });
    let pb = Playback::new(&text, &flown.to_string()).unwrap();
    let end = r
        .uavs
        .iter()
        .filter_map(|u| u.trajectory.last())
        .map(|p| p[3])
        .fold(0.0, f64::max);
    assert_eq!(pb.end_s(), end);
    let (mut outages, mut slots) = (0, 0);
    for k in 0..=(end as usize) {
        let at = pb.at(k as f64);
        for (u, uav) in r.uavs.iter().enumerate() {
            let positions = hdnf_core::sim::slot_positions(&uav.trajectory);
            let Some(p) = positions.get(k) else { continue };
            slots += 1;
            assert_eq!(&at[4 * u..4 * u + 3], p.as_slice(), "UAV {u} at {k} s");
            let in_outage = uav
                .outage_intervals_s
                .iter()
                .any(|iv| iv[0] <= k as f64 && k as f64 <= iv[1]);
            assert_eq!(
                at[4 * u + 3] < s.radio.ctrl_sinr_db,
                in_outage,
                "UAV {u} at {k} s: {} dB",
                at[4 * u + 3]
            );
            outages += usize::from(in_outage);
        }
    }
    assert_eq!(outages, r.metrics.outage_slots);
    assert!(outages > 0 && slots > outages, "{outages} of {slots}");
    // A bad document names its field.
    let e = Playback::new(&text, r#"{"bs": [], "trajectories": [], "extra": 1}"#)
        .err()
        .unwrap();
    assert!(message(e.into()).contains("extra"));
    // The frame is the domain's.
    let mut g = s.clone();
    g.geo_origin = Some(hdnf_core::scenario::GeoOrigin {
        lat_deg: 60.0,
        lon_deg: 10.0,
        alt_m: 0.0,
    });
    let ll = to_wgs84(&serde_json::to_string(&g).unwrap(), 1000.0, 0.0, 0.0).unwrap();
    let want = hdnf_core::georef::Georef::of_scenario(&g)
        .unwrap()
        .to_wgs84([1000.0, 0.0, 0.0]);
    assert_eq!(ll, want.to_vec());
    assert!(to_wgs84(&text, 0.0, 0.0, 0.0).is_err());
}
