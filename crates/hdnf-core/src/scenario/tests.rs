use super::*;

const BASE: &str = r#"{"area_m": [3000, 3000], "depot_m": [200, 100, 0],
    "tasks": [{"id": 0, "pos_m": [1520.5, 830.0], "payload_kg": 1.2, "window_s": [120, 2400]},
              {"id": 1, "pos_m": [10, 20], "payload_kg": 0.7, "window_s": [0, 1800]}]"#;

fn check(extra: &str, expect: &str) {
    let doc = format!("{BASE}{extra}}}");
    let got = match Scenario::from_json(&doc) {
        Ok(_) => "ok".to_string(),
        Err(e) => e
            .errors
            .iter()
            .map(|e| e.to_string())
            .collect::<Vec<_>>()
            .join(" | "),
    };
    assert_eq!(got, expect, "for extra = {extra}");
}

#[test]
fn validation_names_the_field() {
    check("", "ok");
    check(r#", "seed": 4"#, "ok");
    check(
        r#", "fleet": {"uavs": 0}"#,
        "fleet.uavs: 0 is outside [1, 50]",
    );
    check(
        r#", "fleet": {"wings": 2}"#,
        "fleet.wings: unknown field `wings`, expected one of `uavs`, `speed_mps`, `cruise_alt_m`, `min_flight_alt_m`, `max_payload_kg`, `battery_kj`, `energy_j_per_m_kg`, `energy_model`, `service_s`",
    );
    check(
        r#", "ecsn": {"alt_m": [200, 30]}"#,
        "ecsn.alt_m: h_min must not exceed h_max",
    );
    check(
        r#", "ecsn": {"alt_m": [10, 20]}"#,
        "fleet.min_flight_alt_m: must not exceed ecsn.alt_m[1], the top of the lattice",
    );
    check(
        r#", "ecsn": {"max_bs": 1000}"#,
        "ecsn.max_bs: 1000 is outside [0, 64]",
    );
    check(
        r#", "sampling": {"grid_k": 100000}"#,
        "sampling.grid_k: 100000 is outside [4, 200]",
    );
    check(
        r#", "sampling": {"mv": 5000, "corridor_density": 0}"#,
        "sampling.mv: 5000 is outside [0, 100] | sampling.corridor_density: 0 is outside [1, 200]",
    );
    check(
        r#", "radio": {"interference": "loud"}"#,
        "radio.interference: unknown variant `loud`, expected `orthogonal` or `co_channel`",
    );
    check(
        r#", "weights": {"phase": [0.5, 0.5, 0.5]}"#,
        "weights.phase: ω_t + ω_v + ω_c must equal 1",
    );
    check(
        r#", "fleet": {"speed_mps": -3}"#,
        "fleet.speed_mps: -3 is outside [0.1, 1000]",
    );
    check(
        r#", "geo_origin": {"lat_deg": 37.77, "lon_deg": -122.42, "alt_m": 10}"#,
        "ok",
    );
    check(
        r#", "geo_origin": {"lat_deg": 91, "lon_deg": 200}"#,
        "geo_origin.lat_deg: 91 is outside [-90, 90] | geo_origin.lon_deg: 200 is outside [-180, 180]",
    );
    check(
        r#", "geo_origin": {"lat": 1, "lon_deg": 2}"#,
        "geo_origin.lat: unknown field `lat`, expected one of `lat_deg`, `lon_deg`, `alt_m`",
    );
}

#[test]
fn task_errors_have_indexed_paths() {
    let doc = r#"{"area_m": [3000, 3000], "depot_m": [200, 100, 0], "tasks": [
        {"id": 0, "pos_m": [1, 1], "payload_kg": 1, "window_s": [0, 10]},
        {"id": 0, "pos_m": [3100, 1], "payload_kg": 0, "window_s": [10, 0]}]}"#;
    let e = Scenario::from_json(doc).unwrap_err();
    let paths: Vec<_> = e.errors.iter().map(|e| e.path.as_str()).collect();
    assert_eq!(
        paths,
        [
            "tasks[1].id",
            "tasks[1].pos_m",
            "tasks[1].payload_kg",
            "tasks[1].window_s"
        ]
    );
    assert_eq!(e.errors[3].pointer(), "/tasks/1/window_s");
    let e = Scenario::from_json(r#"{"area_m": [3000, 3000], "depot_m": [200, 100, 0], "tasks": [{"id": 0, "pos_m": [1, "x"]}]}"#).unwrap_err();
    assert_eq!(e.errors[0].path, "tasks[0].pos_m[1]");
    assert_eq!(e.errors[0].pointer(), "/tasks/0/pos_m/1");
    assert!(!e.syntax);
    let e = Scenario::from_json(r#"{"area_m": [3000, "#).unwrap_err();
    assert!(e.syntax);
    let e = Scenario::from_json(r#"{"depot_m": [200, 100, 0], "tasks": []}"#).unwrap_err();
    assert_eq!(e.errors[0].message, "missing field `area_m`");
}

#[test]
fn pointer_conversion() {
    assert_eq!(path_to_pointer("tasks[3].window_s"), "/tasks/3/window_s");
    assert_eq!(path_to_pointer("area_m"), "/area_m");
    assert_eq!(path_to_pointer("bs[2][1]"), "/bs/2/1");
    assert_eq!(path_to_pointer(""), "");
}

#[test]
fn defaults_round_trip() {
    let s = Scenario::from_json(&format!("{BASE}}}")).unwrap();
    let text = serde_json::to_string(&s).unwrap();
    assert_eq!(Scenario::from_json(&text).unwrap(), s);
}

#[test]
fn bounds_read_as_intervals_and_a_long_window_is_a_value_error() {
    let e = Scenario::from_json(r#"{"area_m": [3000, 3000], "depot_m": [200, 100, 0], "tasks": [{"id": 0, "pos_m": [1, 2], "payload_kg": 0, "window_s": [0, 100]}]}"#).unwrap_err();
    assert_eq!(e.errors[0].message, "0 is outside (0, 1000000]");
    let e = Scenario::from_json(r#"{"area_m": [3000, 3000], "depot_m": [200, 100, 0], "tasks": [{"id": 0, "pos_m": [1, 2], "payload_kg": 1, "window_s": [0, 1, 2, 3, 4, 5, 6]}]}"#).unwrap_err();
    assert!(
        !e.syntax,
        "well-formed JSON: a value error (422), not a syntax error"
    );
    assert_eq!(e.errors[0].pointer(), "/tasks/0/window_s");
    assert_eq!(
        e.errors[0].message,
        "too many items: this array has a fixed length"
    );
    let e = Scenario::from_json(r#"{"area_m": [3000, 3000], "depot_m": [200, 100, 0], "tasks": [{"id": 9223372036854775808, "pos_m": [1, 2], "payload_kg": 1, "window_s": [0, 100]}], "seed": 18446744073709551615}"#).unwrap_err();
    let paths: Vec<&str> = e.errors.iter().map(|f| f.path.as_str()).collect();
    assert_eq!(paths, ["seed", "tasks[0].id"]);
}

#[test]
fn whole_numbers_may_be_written_as_floats_and_fractions_are_refused_by_name() {
    let s = Scenario::from_json(r#"{"area_m": [3000, 3000], "depot_m": [200, 100, 0], "seed": 7.0, "sampling": {"grid_k": 40.0}, "tasks": [{"id": 3.0, "pos_m": [1, 2], "payload_kg": 1, "window_s": [0, 100]}]}"#).unwrap();
    assert_eq!((s.seed, s.sampling.grid_k, s.tasks[0].id), (7, 40, 3));
    let e = Scenario::from_json(r#"{"area_m": [3000, 3000], "depot_m": [200, 100, 0], "tasks": [{"id": 3.5, "pos_m": [1, 2], "payload_kg": 1, "window_s": [0, 100]}]}"#).unwrap_err();
    assert_eq!(e.errors[0].pointer(), "/tasks/0/id");
    assert!(
        e.errors[0].message.contains("a whole number"),
        "{}",
        e.errors[0].message
    );
    let e = Scenario::from_json(r#"{"area_m": [3000, 3000], "depot_m": [200, 100, 0], "fleet": {"uavs": -2}, "tasks": [{"id": 1, "pos_m": [1, 2], "payload_kg": 1, "window_s": [0, 100]}]}"#).unwrap_err();
    assert_eq!(e.errors[0].pointer(), "/fleet/uavs");
    // Above 2^53 a float no longer holds every whole number: written so, it is refused.
    let e = Scenario::from_json(r#"{"area_m": [3000, 3000], "depot_m": [200, 100, 0], "seed": 9007199254740993.0, "tasks": [{"id": 1, "pos_m": [1, 2], "payload_kg": 1, "window_s": [0, 100]}]}"#).unwrap_err();
    assert_eq!(e.errors[0].pointer(), "/seed");
    let s = Scenario::from_json(r#"{"area_m": [3000, 3000], "depot_m": [200, 100, 0], "seed": 9007199254740993, "tasks": [{"id": 1, "pos_m": [1, 2], "payload_kg": 1, "window_s": [0, 100]}]}"#).unwrap();
    assert_eq!(s.seed, 9_007_199_254_740_993);
}
