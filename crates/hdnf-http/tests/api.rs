//! Every route and every error status of the API through `tower::ServiceExt::oneshot`, plus one
//! real-socket test that reads the SSE and the NDJSON streams to `done`.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use axum::Router;
use axum::body::{Body, to_bytes};
use axum::http::{Request, StatusCode, header};
use hdnf_http::jobs::{Config, Jobs};
use hdnf_http::store::Store;
use hdnf_http::{AppState, app};
use serde_json::{Value, json};
use tower::ServiceExt;

struct Fixture {
    app: Router,
    jobs: Jobs,
    _tx: tokio::sync::watch::Sender<bool>,
}

/// Where a test keeps its jobs: a fresh redb directory or, with `HDNF_TEST_API_STORE=postgres`,
/// a fresh schema of the database `HDNF_TEST_POSTGRES` names (`scripts/with-postgres.sh` sets
/// it), so that every test here runs against both stores (`scripts/test.sh` runs both).
#[derive(Clone)]
struct Place(String);

fn data_dir() -> Place {
    Place(format!("hdnf_api_test_{}", uuid_like().replace('-', "_")))
}

fn postgres_url() -> Option<String> {
    if std::env::var("HDNF_TEST_API_STORE").as_deref() != Ok("postgres") {
        return None;
    }
    let url = std::env::var("HDNF_TEST_POSTGRES")
        .ok()
        .filter(|u| !u.is_empty());
    Some(url.expect("HDNF_TEST_API_STORE=postgres needs HDNF_TEST_POSTGRES"))
}

fn open_jobs(place: &Place, cfg: Config) -> Jobs {
    match postgres_url() {
        #[cfg(feature = "postgres")]
        Some(url) => Jobs::start_postgres(&url, Some(&place.0), cfg).expect("jobs on postgres"),
        #[cfg(not(feature = "postgres"))]
        Some(_) => panic!("HDNF_TEST_POSTGRES needs the `postgres` feature"),
        None => {
            let store = Store::open(&std::env::temp_dir().join(&place.0)).expect("store");
            Jobs::start(store, cfg).expect("jobs")
        }
    }
}

fn uuid_like() -> String {
    use std::sync::atomic::{AtomicU64, Ordering};
    static N: AtomicU64 = AtomicU64::new(0);
    format!(
        "{}-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::SeqCst),
        Instant::now().elapsed().as_nanos()
    )
}

fn fixture(workers: usize, max_queue: usize) -> Fixture {
    let jobs = open_jobs(
        &data_dir(),
        Config {
            workers,
            max_queue,
            job_timeout: Duration::from_secs(60),
            keep_finished: None,
            lease: Duration::from_secs(10),
        },
    );
    let (tx, rx) = tokio::sync::watch::channel(false);
    let static_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../static");
    Fixture {
        app: app(AppState {
            jobs: jobs.clone(),
            static_dir,
            shutdown: rx,
        }),
        jobs,
        _tx: tx,
    }
}

/// A small, fast scenario.
fn scenario() -> Value {
    json!({"area_m": [1500, 1500], "depot_m": [200, 100, 0],
           "tasks": [{"id": 1, "pos_m": [700, 400], "payload_kg": 1.0, "window_s": [0, 2400]},
                     {"id": 2, "pos_m": [1100, 900], "payload_kg": 0.8, "window_s": [100, 2600]},
                     {"id": 3, "pos_m": [300, 1200], "payload_kg": 1.2, "window_s": [0, 2400]}],
           "ecsn": {"max_bs": 6}, "sampling": {"grid_k": 30}})
}

async fn call(
    app: &Router,
    method: &str,
    uri: &str,
    ctype: Option<&str>,
    body: Vec<u8>,
) -> (StatusCode, axum::http::HeaderMap, Vec<u8>) {
    let mut b = Request::builder().method(method).uri(uri);
    if let Some(c) = ctype {
        b = b.header(header::CONTENT_TYPE, c);
    }
    let resp = app
        .clone()
        .oneshot(b.body(Body::from(body)).unwrap())
        .await
        .unwrap();
    let (parts, body) = resp.into_parts();
    let bytes = to_bytes(body, 64 << 20).await.unwrap().to_vec();
    (parts.status, parts.headers, bytes)
}

async fn get(app: &Router, uri: &str) -> (StatusCode, axum::http::HeaderMap, Vec<u8>) {
    call(app, "GET", uri, None, Vec::new()).await
}

async fn post_json(
    app: &Router,
    uri: &str,
    v: &Value,
) -> (StatusCode, axum::http::HeaderMap, Vec<u8>) {
    call(
        app,
        "POST",
        uri,
        Some("application/json"),
        serde_json::to_vec(v).unwrap(),
    )
    .await
}

fn json_of(b: &[u8]) -> Value {
    serde_json::from_slice(b)
        .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(b)))
}

/// A problem+json answer with the given status, naming the given pointers.
fn check_problem(
    status: StatusCode,
    headers: &axum::http::HeaderMap,
    body: &[u8],
    expect: StatusCode,
    pointers: &[&str],
) {
    assert_eq!(status, expect, "{}", String::from_utf8_lossy(body));
    assert_eq!(
        headers.get(header::CONTENT_TYPE).unwrap(),
        "application/problem+json"
    );
    let p = json_of(body);
    assert_eq!(p["status"], expect.as_u16());
    assert!(p["type"].is_string() && p["title"].is_string() && p["detail"].is_string());
    let got: Vec<&str> = p["errors"]
        .as_array()
        .map(|a| a.iter().filter_map(|e| e["pointer"].as_str()).collect())
        .unwrap_or_default();
    for ptr in pointers {
        assert!(got.contains(ptr), "expected pointer {ptr} in {got:?}");
    }
}

/// Blocks until job `id` of `jobs` is over.
fn wait_terminal(jobs: &Jobs, id: &str) {
    let t0 = Instant::now();
    while !jobs.view(id).unwrap().status.is_terminal() {
        assert!(
            t0.elapsed() < Duration::from_secs(60),
            "job {id} did not finish"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

async fn wait_done(app: &Router, id: &str) -> Value {
    let t0 = Instant::now();
    loop {
        let (s, _, b) = get(app, &format!("/api/v1/jobs/{id}")).await;
        assert_eq!(s, StatusCode::OK);
        let v = json_of(&b);
        if ["done", "failed", "cancelled"].contains(&v["status"].as_str().unwrap_or("")) {
            return v;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(60),
            "job {id} did not finish"
        );
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
}

#[tokio::test]
async fn health_model_and_docs_routes() {
    let f = fixture(1, 8);
    for uri in ["/healthz", "/readyz"] {
        let (s, _, b) = get(&f.app, uri).await;
        assert_eq!(s, StatusCode::OK);
        assert_eq!(json_of(&b)["status"], "ok");
    }
    let (s, _, b) = get(&f.app, "/api/v1/deployers").await;
    assert_eq!(s, StatusCode::OK);
    let d = json_of(&b);
    assert!(
        d.as_array()
            .unwrap()
            .iter()
            .any(|x| x["name"] == "mincover" && x["default"] == true)
    );
    assert!(
        d.as_array()
            .unwrap()
            .iter()
            .any(|x| x["name"] == "grid" && x["uses_all_stations"] == true)
    );
    // Every deployer says in a line what it does.
    for x in d.as_array().unwrap() {
        assert!(x["summary"].as_str().is_some_and(|s| s.len() > 20), "{x}");
    }
    for name in [
        "hdnf",
        "hdnf_no_per",
        "hdnf_no_backbone",
        "maddpg",
        "matd3_2d",
    ] {
        assert!(
            d.as_array()
                .unwrap()
                .iter()
                .any(|x| x["name"] == name && x["kind"] == "policy"),
            "{name} listed as a policy: {d}"
        );
    }

    let (s, _, b) = get(
        &f.app,
        "/api/v1/scenarios/example?area_m=4000&tasks=12&seed=3",
    )
    .await;
    assert_eq!(s, StatusCode::OK);
    let sc = json_of(&b);
    assert_eq!(sc["tasks"].as_array().unwrap().len(), 12);
    assert_eq!(sc["ecsn"]["max_bs"], 25);
    let (s, h, b) = get(&f.app, "/api/v1/scenarios/example?tasks=0&max_bs=1000").await;
    check_problem(
        s,
        &h,
        &b,
        StatusCode::UNPROCESSABLE_ENTITY,
        &["/tasks", "/max_bs"],
    );
    let (s, h, b) = get(&f.app, "/api/v1/scenarios/example?area_m=wide").await;
    check_problem(s, &h, &b, StatusCode::BAD_REQUEST, &[]);

    let (s, _, b) = get(&f.app, "/api/v1/openapi.json").await;
    assert_eq!(s, StatusCode::OK);
    let doc = json_of(&b);
    assert_eq!(doc["openapi"], "3.1.0");
    for p in [
        "/api/v1/jobs",
        "/api/v1/jobs/{id}",
        "/api/v1/jobs/{id}/result",
        "/api/v1/jobs/{id}/events",
        "/api/v1/jobs/{id}/cancel",
        "/api/v1/jobs/{id}/recording.rrd",
        "/api/v1/jobs/{id}/plan.geojson",
        "/api/v1/jobs/{id}/missions.json",
        "/api/v1/plan/stream",
        "/api/v1/evaluate",
        "/api/v1/scenarios/example",
        "/api/v1/deployers",
        "/healthz",
        "/readyz",
        "/api/v1/openapi.json",
    ] {
        assert!(doc["paths"].get(p).is_some(), "OpenAPI document lacks {p}");
    }
    let (s, h, b) = get(&f.app, "/api/v1/docs").await;
    assert_eq!(s, StatusCode::OK);
    assert!(
        h.get(header::CONTENT_TYPE)
            .unwrap()
            .to_str()
            .unwrap()
            .starts_with("text/html")
    );
    assert!(String::from_utf8_lossy(&b).contains("/vendor/swagger-ui/swagger-ui-bundle.js"));
    let (s, _, b) = get(&f.app, "/vendor/swagger-ui/swagger-ui-bundle.js").await;
    assert_eq!(s, StatusCode::OK);
    assert!(b.len() > 100_000, "the docs UI's script is vendored");
    let (s, _, b) = get(&f.app, "/").await;
    assert_eq!(s, StatusCode::OK);
    assert!(String::from_utf8_lossy(&b).contains("HDNF"));
    let (s, h, b) = get(&f.app, "/api/v1/no-such-route").await;
    check_problem(s, &h, &b, StatusCode::NOT_FOUND, &[]);
}

#[tokio::test]
async fn evaluate_and_its_errors() {
    let f = fixture(1, 8);
    let req = json!({"scenario": scenario(), "deployment": {"bs": [[600, 500, 100]]}});
    let (s, _, b) = post_json(&f.app, "/api/v1/evaluate", &req).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let v = json_of(&b);
    let sc: hdnf_core::scenario::Scenario = serde_json::from_value(scenario()).unwrap();
    let expect = hdnf_core::coverage::evaluate(&sc, &[[600.0, 500.0, 100.0]]);
    assert_eq!(v["c_syn"].as_f64().unwrap(), expect.c_syn);
    assert_eq!(v["sinr_db"]["vertical"].as_array().unwrap().len(), 3 * 16);

    let bad = json!({"scenario": scenario(), "deployment": {"bs": [[600, 500, -3]]}});
    let (s, h, b) = post_json(&f.app, "/api/v1/evaluate", &bad).await;
    check_problem(
        s,
        &h,
        &b,
        StatusCode::UNPROCESSABLE_ENTITY,
        &["/deployment/bs/0"],
    );
    let mut sc_bad = scenario();
    sc_bad["tasks"][1]["window_s"] = json!([500, 100]);
    let (s, h, b) = post_json(
        &f.app,
        "/api/v1/evaluate",
        &json!({"scenario": sc_bad, "deployment": {"bs": []}}),
    )
    .await;
    check_problem(
        s,
        &h,
        &b,
        StatusCode::UNPROCESSABLE_ENTITY,
        &["/scenario/tasks/1/window_s"],
    );
    let (s, h, b) = post_json(
        &f.app,
        "/api/v1/evaluate",
        &json!({"scenario": scenario(), "deployment": {"bs": []}, "extra": 1}),
    )
    .await;
    check_problem(s, &h, &b, StatusCode::UNPROCESSABLE_ENTITY, &["/extra"]);
    let (s, h, b) = call(
        &f.app,
        "POST",
        "/api/v1/evaluate",
        Some("text/plain"),
        b"{}".to_vec(),
    )
    .await;
    check_problem(s, &h, &b, StatusCode::UNSUPPORTED_MEDIA_TYPE, &[]);
    let (s, h, b) = call(&f.app, "POST", "/api/v1/evaluate", None, b"{}".to_vec()).await;
    check_problem(s, &h, &b, StatusCode::UNSUPPORTED_MEDIA_TYPE, &[]);
    let (s, h, b) = call(
        &f.app,
        "POST",
        "/api/v1/evaluate",
        Some("application/json"),
        b"{\"scenario\": [1, ".to_vec(),
    )
    .await;
    check_problem(s, &h, &b, StatusCode::BAD_REQUEST, &[]);
    let huge = vec![b' '; hdnf_core::scenario::limits::MAX_JSON_BYTES + 10];
    let (s, h, b) = call(
        &f.app,
        "POST",
        "/api/v1/evaluate",
        Some("application/json"),
        huge,
    )
    .await;
    check_problem(s, &h, &b, StatusCode::PAYLOAD_TOO_LARGE, &[]);
}

#[tokio::test]
async fn a_georeferenced_job_serves_its_plan_as_geojson() {
    let f = fixture(1, 8);
    let mut sc = scenario();
    sc["geo_origin"] = json!({"lat_deg": 60.0, "lon_deg": 10.0, "alt_m": 5});
    let (s, _, b) = post_json(&f.app, "/api/v1/jobs", &json!({"scenario": sc})).await;
    assert_eq!(s, StatusCode::ACCEPTED, "{}", String::from_utf8_lossy(&b));
    let id = json_of(&b)["id"].as_str().unwrap().to_string();
    let done = wait_done(&f.app, &id).await;
    assert_eq!(done["status"], "done", "{done}");
    let (s, h, b) = get(&f.app, &format!("/api/v1/jobs/{id}/plan.geojson")).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    assert_eq!(h.get(header::CONTENT_TYPE).unwrap(), "application/geo+json");
    let fc = json_of(&b);
    assert_eq!(fc["type"], "FeatureCollection");
    let depot = &fc["features"][1];
    assert_eq!(depot["properties"]["kind"], "depot");
    let c = &depot["geometry"]["coordinates"];
    // Longitude first: the depot is 200 m east and 100 m north of 60° N, 10° E.
    assert!((c[0].as_f64().unwrap() - 10.0036).abs() < 1e-3, "{c}");
    assert!((c[1].as_f64().unwrap() - 60.0009).abs() < 1e-3, "{c}");
    let (s, _, b) = get(&f.app, &format!("/api/v1/jobs/{id}/missions.json")).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let m = json_of(&b);
    let plans = m["missions"].as_object().unwrap();
    assert!(
        plans.contains_key("delivery-0.plan") && plans.contains_key("station-0.plan"),
        "{:?}",
        plans.keys()
    );
    for (name, p) in plans {
        assert_eq!(p["fileType"], "Plan", "{name}");
        assert_eq!(p["mission"]["items"][0]["command"], 22, "{name}");
    }
}

#[tokio::test]
async fn a_plans_geojson_imports_back_and_zones_are_kept_out_of() {
    let f = fixture(1, 8);
    let mut sc = scenario();
    sc["geo_origin"] = json!({"lat_deg": -33.9, "lon_deg": 151.2, "alt_m": 0});
    // A no-fly zone from the ground up across the area; tasks inside it are refused.
    let zone =
        json!([{"id": "fire", "polygon_m": [[900, 0], [1100, 0], [1100, 2000], [900, 2000]]}]);
    sc["no_fly"] = zone.clone();
    let inside = sc["tasks"].as_array().unwrap().iter().position(|t| {
        let p = &t["pos_m"];
        (900.0..=1100.0).contains(&p[0].as_f64().unwrap()) && p[1].as_f64().unwrap() <= 2000.0
    });
    if let Some(i) = inside {
        let (s, h, b) = post_json(&f.app, "/api/v1/jobs", &json!({"scenario": sc})).await;
        let want = format!("/scenario/tasks/{i}/pos_m");
        check_problem(
            s,
            &h,
            &b,
            StatusCode::UNPROCESSABLE_ENTITY,
            &[want.as_str()],
        );
        let kept: Vec<Value> = sc["tasks"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|t| {
                let p = &t["pos_m"];
                !((890.0..=1110.0).contains(&p[0].as_f64().unwrap())
                    && p[1].as_f64().unwrap() <= 2010.0)
            })
            .cloned()
            .collect();
        sc["tasks"] = json!(kept);
    }
    let (s, _, b) = post_json(&f.app, "/api/v1/jobs", &json!({"scenario": sc})).await;
    assert_eq!(s, StatusCode::ACCEPTED, "{}", String::from_utf8_lossy(&b));
    let id = json_of(&b)["id"].as_str().unwrap().to_string();
    let done = wait_done(&f.app, &id).await;
    assert_eq!(done["status"], "done", "{done}");
    let (_, _, b) = get(&f.app, &format!("/api/v1/jobs/{id}/result")).await;
    let r = json_of(&b);
    assert_eq!(r["metrics"]["no_fly_slots"], 0, "{}", r["metrics"]);
    let (s, _, b) = get(&f.app, &format!("/api/v1/jobs/{id}/plan.geojson")).await;
    assert_eq!(s, StatusCode::OK);
    let fc = json_of(&b);
    // The plan's GeoJSON imports back to its scenario, the zone with it.
    let (s, h, b) = call(
        &f.app,
        "POST",
        "/api/v1/scenarios/from-geojson",
        Some("application/geo+json"),
        fc.to_string().into_bytes(),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    assert_eq!(h.get(header::CONTENT_TYPE).unwrap(), "application/json");
    let back = json_of(&b);
    assert_eq!(
        back["tasks"].as_array().unwrap().len(),
        sc["tasks"].as_array().unwrap().len()
    );
    assert_eq!(back["no_fly"][0]["id"], "fire");
    let ring = back["no_fly"][0]["polygon_m"].as_array().unwrap();
    assert_eq!(ring.len(), 4);
    for v in ring {
        let x = v[0].as_f64().unwrap();
        assert!((x - 900.0).abs() < 0.01 || (x - 1100.0).abs() < 0.01, "{v}");
    }
    // A problem points at the member.
    let mut bad = fc.clone();
    let task = bad["features"]
        .as_array()
        .unwrap()
        .iter()
        .position(|f| f["properties"]["kind"] == "task")
        .unwrap();
    bad["features"][task]["properties"]
        .as_object_mut()
        .unwrap()
        .remove("payload_kg");
    let (s, h, b) = post_json(&f.app, "/api/v1/scenarios/from-geojson", &bad).await;
    let want = format!("/features/{task}/properties/payload_kg");
    check_problem(
        s,
        &h,
        &b,
        StatusCode::UNPROCESSABLE_ENTITY,
        &[want.as_str()],
    );
    let (s, h, b) = post_json(
        &f.app,
        "/api/v1/scenarios/from-geojson",
        &json!({"type": "Point", "coordinates": [1, 2]}),
    )
    .await;
    check_problem(s, &h, &b, StatusCode::UNPROCESSABLE_ENTITY, &["/type"]);
}

#[tokio::test]
async fn jobs_lifecycle_events_result_and_errors() {
    let f = fixture(1, 8);
    let (s, h, b) = post_json(
        &f.app,
        "/api/v1/jobs",
        &json!({"scenario": scenario(), "options": {"deployer": "greedy3d"}}),
    )
    .await;
    assert_eq!(s, StatusCode::ACCEPTED, "{}", String::from_utf8_lossy(&b));
    let v = json_of(&b);
    let id = v["id"].as_str().unwrap().to_string();
    assert_eq!(
        h.get(header::LOCATION).unwrap().to_str().unwrap(),
        format!("/api/v1/jobs/{id}")
    );
    assert_eq!(v["links"]["result"], format!("/api/v1/jobs/{id}/result"));
    let done = wait_done(&f.app, &id).await;
    assert_eq!(done["status"], "done", "{done}");
    let (s, _, b) = get(&f.app, &format!("/api/v1/jobs/{id}/result")).await;
    assert_eq!(s, StatusCode::OK);
    let r = json_of(&b);
    for k in [
        "deployment",
        "uavs",
        "unassigned",
        "metrics",
        "models",
        "timings_ms",
    ] {
        assert!(r.get(k).is_some(), "result.{k}");
    }
    assert_eq!(r["metrics"]["success_rate"], 1.0);
    // The SSE stream of a finished job replays every event and ends.
    let (s, h, b) = get(&f.app, &format!("/api/v1/jobs/{id}/events")).await;
    assert_eq!(s, StatusCode::OK);
    assert!(
        h.get(header::CONTENT_TYPE)
            .unwrap()
            .to_str()
            .unwrap()
            .starts_with("text/event-stream")
    );
    let text = String::from_utf8_lossy(&b);
    // Every event a job that succeeds sends: all of them but the other terminal states.
    let sent = hdnf_http::jobs::event_names()
        .into_iter()
        .filter(|e| !matches!(*e, "failed" | "cancelled"));
    for e in sent {
        assert!(text.contains(&format!("event: {e}\n")), "SSE lacks {e}");
    }
    // A client that reconnects with Last-Event-ID gets only the later events.
    let ids = |t: &str| -> Vec<usize> {
        t.lines()
            .filter_map(|l| l.strip_prefix("id: ").and_then(|v| v.parse().ok()))
            .collect()
    };
    let all = ids(&text);
    assert_eq!(all, (0..all.len()).collect::<Vec<_>>(), "ids 0, 1, 2, …");
    let req = Request::builder()
        .uri(format!("/api/v1/jobs/{id}/events"))
        .header("last-event-id", "2")
        .body(Body::empty())
        .unwrap();
    let resp = f.app.clone().oneshot(req).await.unwrap();
    let b = to_bytes(resp.into_body(), usize::MAX).await.unwrap();
    assert_eq!(ids(&String::from_utf8_lossy(&b)), all[3..].to_vec());
    let (s, h, b) = call(
        &f.app,
        "POST",
        &format!("/api/v1/jobs/{id}/cancel"),
        None,
        Vec::new(),
    )
    .await;
    check_problem(s, &h, &b, StatusCode::CONFLICT, &[]);
    let (s, h, b) = get(&f.app, &format!("/api/v1/jobs/{id}/recording.rrd")).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    assert_eq!(
        h.get(header::CONTENT_TYPE).unwrap(),
        "application/octet-stream"
    );
    assert!(b.starts_with(&hdnf_rrd::RRD_MAGIC), "an .rrd file");
    // No geo_origin: no representation in degrees, a 409 that names the field.
    for what in ["plan.geojson", "missions.json"] {
        let (s, h, b) = get(&f.app, &format!("/api/v1/jobs/{id}/{what}")).await;
        check_problem(s, &h, &b, StatusCode::CONFLICT, &[]);
        let detail = json_of(&b)["detail"]
            .as_str()
            .unwrap_or_default()
            .to_string();
        assert!(
            detail.contains(what) && detail.contains("geo_origin"),
            "{detail}"
        );
    }

    // Unknown jobs.
    for uri in [
        "/api/v1/jobs/nope",
        "/api/v1/jobs/nope/result",
        "/api/v1/jobs/nope/events",
        "/api/v1/jobs/nope/recording.rrd",
        "/api/v1/jobs/nope/plan.geojson",
        "/api/v1/jobs/nope/missions.json",
    ] {
        let (s, h, b) = get(&f.app, uri).await;
        check_problem(s, &h, &b, StatusCode::NOT_FOUND, &[]);
    }
    let (s, h, b) = call(&f.app, "POST", "/api/v1/jobs/nope/cancel", None, Vec::new()).await;
    check_problem(s, &h, &b, StatusCode::NOT_FOUND, &[]);

    // Bad submissions.
    let mut bad = scenario();
    bad["tasks"][2]["pos_m"] = json!([9000, 1]);
    bad["fleet"] = json!({"uavs": 0});
    let (s, h, b) = post_json(
        &f.app,
        "/api/v1/jobs",
        &json!({"scenario": bad, "options": {"deployer": "nope", "energy_reserve": 3}}),
    )
    .await;
    check_problem(
        s,
        &h,
        &b,
        StatusCode::UNPROCESSABLE_ENTITY,
        &[
            "/scenario/tasks/2/pos_m",
            "/scenario/fleet/uavs",
            "/options/deployer",
            "/options/energy_reserve",
        ],
    );
    let (s, h, b) = post_json(
        &f.app,
        "/api/v1/jobs",
        &json!({"scenario": {"area_m": [10, "x"]}}),
    )
    .await;
    check_problem(
        s,
        &h,
        &b,
        StatusCode::UNPROCESSABLE_ENTITY,
        &["/scenario/area_m/1"],
    );
    let (s, h, b) = post_json(
        &f.app,
        "/api/v1/plan/stream",
        &json!({"scenario": scenario(), "colour": "red"}),
    )
    .await;
    check_problem(s, &h, &b, StatusCode::UNPROCESSABLE_ENTITY, &["/colour"]);
    let (s, h, b) = post_json(
        &f.app,
        "/api/v1/jobs",
        &json!({"scenario": scenario(), "options": {"prune": "sometimes"}}),
    )
    .await;
    check_problem(
        s,
        &h,
        &b,
        StatusCode::UNPROCESSABLE_ENTITY,
        &["/options/prune"],
    );
    let (s, h, b) = call(
        &f.app,
        "POST",
        "/api/v1/jobs",
        Some("application/json"),
        b"{,}".to_vec(),
    )
    .await;
    check_problem(s, &h, &b, StatusCode::BAD_REQUEST, &[]);
    let (s, h, b) = call(
        &f.app,
        "POST",
        "/api/v1/plan/stream",
        Some("text/csv"),
        b"a,b".to_vec(),
    )
    .await;
    check_problem(s, &h, &b, StatusCode::UNSUPPORTED_MEDIA_TYPE, &[]);
    let huge = format!(
        "{{\"scenario\": {{\"pad\": \"{}\"}}}}",
        "x".repeat(hdnf_core::scenario::limits::MAX_JSON_BYTES)
    );
    let (s, h, b) = call(
        &f.app,
        "POST",
        "/api/v1/jobs",
        Some("application/json"),
        huge.into_bytes(),
    )
    .await;
    check_problem(s, &h, &b, StatusCode::PAYLOAD_TOO_LARGE, &[]);
}

#[tokio::test]
async fn ndjson_stream_runs_to_done() {
    let f = fixture(1, 8);
    let (s, h, b) = post_json(
        &f.app,
        "/api/v1/plan/stream",
        &json!({"scenario": scenario()}),
    )
    .await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(h.get(header::CONTENT_TYPE).unwrap(), "application/x-ndjson");
    let lines: Vec<Value> = String::from_utf8_lossy(&b)
        .lines()
        .map(|l| json_of(l.as_bytes()))
        .collect();
    assert_eq!(lines.first().unwrap()["event"], "accepted");
    assert_eq!(lines.last().unwrap()["event"], "done");
    let seqs: Vec<u64> = lines.iter().map(|l| l["seq"].as_u64().unwrap()).collect();
    assert_eq!(
        seqs,
        (0..lines.len() as u64).collect::<Vec<_>>(),
        "every event once, in order"
    );
    assert!(lines.iter().any(|l| l["event"] == "deploy_snapshot"));
    assert_eq!(
        lines.iter().filter(|l| l["event"] == "trajectory").count(),
        7
    );
}

/// A 5000 m scenario that keeps a worker busy for a while.
fn big_scenario() -> Value {
    let mut big = scenario();
    big["area_m"] = json!([5000, 5000]);
    big["sampling"] = json!({"grid_k": 100});
    big["ecsn"] = json!({"max_bs": 35});
    big
}

#[tokio::test]
async fn a_full_queue_refuses_and_a_queued_job_cancels_at_once() {
    // No worker, so nothing leaves the queue while the test fills it: of 6 submissions exactly
    // the first 2 fit.
    let f = fixture(0, 2);
    let mut ids = Vec::new();
    let mut refused = 0;
    for _ in 0..6 {
        let (s, h, b) =
            post_json(&f.app, "/api/v1/jobs", &json!({"scenario": big_scenario()})).await;
        if s == StatusCode::TOO_MANY_REQUESTS {
            check_problem(s, &h, &b, StatusCode::TOO_MANY_REQUESTS, &[]);
            let ra: u64 = h
                .get(header::RETRY_AFTER)
                .unwrap()
                .to_str()
                .unwrap()
                .parse()
                .unwrap();
            assert!(ra >= 1);
            refused += 1;
        } else {
            assert_eq!(s, StatusCode::ACCEPTED);
            ids.push(json_of(&b)["id"].as_str().unwrap().to_string());
        }
    }
    assert_eq!(
        (ids.len(), refused),
        (2, 4),
        "a queue of 2 takes 2 of 6 and refuses 4"
    );
    // Cancel a queued job: at once, and it frees its place.
    let last = ids.last().unwrap().clone();
    let (s, _, b) = call(
        &f.app,
        "POST",
        &format!("/api/v1/jobs/{last}/cancel"),
        None,
        Vec::new(),
    )
    .await;
    assert_eq!(s, StatusCode::ACCEPTED);
    assert_eq!(json_of(&b)["status"], "cancelled");
    let (s, h, b) = get(&f.app, &format!("/api/v1/jobs/{last}/result")).await;
    check_problem(s, &h, &b, StatusCode::CONFLICT, &[]);
    let (s, _, _) = post_json(&f.app, "/api/v1/jobs", &json!({"scenario": scenario()})).await;
    assert_eq!(
        s,
        StatusCode::ACCEPTED,
        "the cancelled job's place is free again"
    );
    // A job that has not run: its result is not there yet.
    let (s, h, b) = get(&f.app, &format!("/api/v1/jobs/{}/result", ids[0])).await;
    check_problem(s, &h, &b, StatusCode::CONFLICT, &[]);
}

#[tokio::test]
async fn a_running_job_cancels_and_shutdown_refuses() {
    let f = fixture(1, 2);
    let (s, _, b) = post_json(&f.app, "/api/v1/jobs", &json!({"scenario": big_scenario()})).await;
    assert_eq!(s, StatusCode::ACCEPTED);
    let id = json_of(&b)["id"].as_str().unwrap().to_string();
    // Cancel it once the worker has it (or it is already over): the worker stops at the next
    // stage boundary.
    let t0 = Instant::now();
    loop {
        let (_, _, b) = get(&f.app, &format!("/api/v1/jobs/{id}")).await;
        if json_of(&b)["status"] != "queued" {
            break;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(60),
            "the worker never took job {id}"
        );
        tokio::time::sleep(Duration::from_millis(5)).await;
    }
    let (s, _, _) = call(
        &f.app,
        "POST",
        &format!("/api/v1/jobs/{id}/cancel"),
        None,
        Vec::new(),
    )
    .await;
    assert!(
        s == StatusCode::ACCEPTED || s == StatusCode::CONFLICT,
        "{s}"
    );
    let v = wait_done(&f.app, &id).await;
    assert!(v["status"] == "cancelled" || v["status"] == "done", "{v}");
    // Shutdown: not ready, and submissions get 503.
    let jobs = f.jobs.clone();
    tokio::task::spawn_blocking(move || jobs.shutdown(Duration::from_millis(10)))
        .await
        .unwrap();
    let (s, _, _) = get(&f.app, "/readyz").await;
    assert_eq!(s, StatusCode::SERVICE_UNAVAILABLE);
    let (s, h, b) = post_json(&f.app, "/api/v1/jobs", &json!({"scenario": scenario()})).await;
    check_problem(s, &h, &b, StatusCode::SERVICE_UNAVAILABLE, &[]);
}

#[tokio::test]
async fn jobs_survive_a_restart() {
    let dir = data_dir();
    let cfg = |workers| Config {
        workers,
        max_queue: 8,
        job_timeout: Duration::from_secs(60),
        keep_finished: None,
        lease: Duration::from_secs(10),
    };
    let id = {
        // No worker: the job stays queued, as when the process dies before running it.
        let jobs = open_jobs(&dir, cfg(0));
        let req: hdnf_http::model::PlanRequest =
            serde_json::from_value(json!({"scenario": scenario()})).unwrap();
        jobs.submit(req).unwrap().id
    };
    let jobs = open_jobs(&dir, cfg(1));
    let t0 = Instant::now();
    while jobs.view(&id).unwrap().status != hdnf_http::store::JobStatus::Done {
        assert!(
            t0.elapsed() < Duration::from_secs(60),
            "the re-queued job did not finish"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    assert!(jobs.result(&id).is_ok());
    jobs.shutdown(Duration::from_millis(0));
}

/// A stream that resumes with `Last-Event-ID` after the service restarted gets every event of
/// the job's next run: the numbers of the new run lie above those of the run that was cut
/// short (the embedded store starts the log anew, PostgreSQL keeps it).
#[test]
fn a_stream_resumed_across_a_restart_misses_no_event_of_the_next_run() {
    let dir = data_dir();
    let cfg = |workers| Config {
        workers,
        max_queue: 8,
        job_timeout: Duration::from_secs(120),
        keep_finished: None,
        lease: Duration::from_secs(10),
    };
    let (id, last) = {
        let jobs = open_jobs(&dir, cfg(1));
        let req: hdnf_http::model::PlanRequest =
            serde_json::from_value(json!({"scenario": big_scenario()})).unwrap();
        let id = jobs.submit(req).unwrap().id;
        // Stopped during its run, after Stage One: what a client had seen is its last number.
        let t0 = Instant::now();
        let seen = loop {
            let evs = jobs.subscribe(&id).unwrap().past;
            if evs.iter().any(|e| e.event == "stage_one") {
                break evs;
            }
            assert!(t0.elapsed() < Duration::from_secs(60), "no stage_one");
            std::thread::sleep(Duration::from_millis(2));
        };
        jobs.shutdown(Duration::ZERO);
        let over = jobs.view(&id).unwrap().status.is_terminal();
        assert!(
            !over,
            "the job finished before the stop; the test needs a longer plan"
        );
        (id, seen.last().unwrap().seq)
    };
    {
        let jobs = open_jobs(&dir, cfg(1));
        wait_terminal(&jobs, &id);
        jobs.shutdown(Duration::ZERO);
    }
    // Opened once more: the job's log as the store keeps it, its terminal event included.
    let jobs = open_jobs(&dir, cfg(0));
    assert_eq!(
        jobs.view(&id).unwrap().status,
        hdnf_http::store::JobStatus::Done
    );
    let all = jobs.subscribe(&id).unwrap().past;
    let resumed: Vec<&str> = all
        .iter()
        .filter(|e| e.seq > last)
        .map(|e| e.event.as_str())
        .collect();
    // What a client resuming after `last` receives: the next run, from its Stage One to its end.
    assert!(
        resumed.contains(&"stage_one") && resumed.last() == Some(&"done"),
        "after {last}: {resumed:?}"
    );
    assert!(
        all.windows(2).all(|w| w[0].seq < w[1].seq),
        "the numbers grow: {:?}",
        all.iter().map(|e| e.seq).collect::<Vec<_>>()
    );
    jobs.shutdown(Duration::ZERO);
}

/// A real socket: the SSE stream and the NDJSON stream, read to `done`.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn real_socket_streams_to_done() {
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    let f = fixture(2, 8);
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    let app = f.app.clone();
    tokio::spawn(async move { axum::serve(listener, app).await.unwrap() });

    async fn http(addr: std::net::SocketAddr, req: String) -> String {
        let mut s = tokio::net::TcpStream::connect(addr).await.unwrap();
        s.write_all(req.as_bytes()).await.unwrap();
        let mut out = Vec::new();
        tokio::time::timeout(Duration::from_secs(60), s.read_to_end(&mut out))
            .await
            .expect("stream ended in time")
            .unwrap();
        String::from_utf8_lossy(&out).into_owned()
    }
    let body = serde_json::to_string(&json!({"scenario": scenario()})).unwrap();
    let post = |path: &str| {
        format!(
            "POST {path} HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\ncontent-length: {}\r\nconnection: close\r\n\r\n{body}",
            body.len()
        )
    };
    let resp = http(addr, post("/api/v1/jobs")).await;
    assert!(resp.starts_with("HTTP/1.1 202"), "{resp}");
    let id = resp
        .split("\"id\":\"")
        .nth(1)
        .unwrap()
        .split('"')
        .next()
        .unwrap()
        .to_string();
    let sse = http(addr, format!("GET /api/v1/jobs/{id}/events HTTP/1.1\r\nhost: x\r\naccept: text/event-stream\r\nconnection: close\r\n\r\n")).await;
    assert!(sse.starts_with("HTTP/1.1 200"), "{sse}");
    for e in [
        "event: accepted",
        "event: stage_one",
        "event: deploy_snapshot",
        "event: trajectory",
        "event: metrics",
        "event: done",
    ] {
        assert!(sse.contains(e), "SSE over a socket lacks `{e}`");
    }
    let nd = http(addr, post("/api/v1/plan/stream")).await;
    assert!(nd.starts_with("HTTP/1.1 200"), "{nd}");
    assert!(
        nd.contains("\"event\":\"accepted\"") && nd.contains("\"event\":\"done\""),
        "NDJSON over a socket runs to done"
    );
}

#[tokio::test]
async fn the_time_limit_stops_a_plan() {
    let jobs = open_jobs(
        &data_dir(),
        Config {
            workers: 1,
            max_queue: 8,
            job_timeout: Duration::from_millis(1),
            keep_finished: None,
            lease: Duration::from_secs(10),
        },
    );
    let (_tx, rx) = tokio::sync::watch::channel(false);
    let static_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../static");
    let app = app(AppState {
        jobs: jobs.clone(),
        static_dir,
        shutdown: rx,
    });
    let (s, _, b) = post_json(&app, "/api/v1/jobs", &json!({"scenario": scenario()})).await;
    assert_eq!(s, StatusCode::ACCEPTED);
    let id = json_of(&b)["id"].as_str().unwrap().to_string();
    let v = wait_done(&app, &id).await;
    assert_eq!(v["status"], "cancelled", "{v}");
    assert!(v["error"].as_str().unwrap().contains("time limit"), "{v}");
    let (s, h, b) = get(&app, &format!("/api/v1/jobs/{id}/result")).await;
    check_problem(s, &h, &b, StatusCode::CONFLICT, &[]);
}

#[tokio::test]
async fn a_wrong_method_is_a_problem_document() {
    let f = fixture(1, 4);
    for (method, uri) in [
        ("PUT", "/api/v1/jobs"),
        ("PUT", "/api/v1/evaluate"),
        ("DELETE", "/api/v1/deployers"),
        ("GET", "/api/v1/jobs/abc/cancel"),
        ("POST", "/healthz"),
        ("DELETE", "/readyz"),
    ] {
        let (s, h, b) = call(&f.app, method, uri, None, Vec::new()).await;
        check_problem(s, &h, &b, StatusCode::METHOD_NOT_ALLOWED, &[]);
        assert_eq!(
            json_of(&b)["type"],
            "/api/v1/problems/method-not-allowed",
            "{method} {uri}"
        );
    }
    // An unknown API route stays a 404 problem.
    let (s, h, b) = call(&f.app, "GET", "/api/v1/nothing", None, Vec::new()).await;
    check_problem(s, &h, &b, StatusCode::NOT_FOUND, &[]);
}

#[tokio::test]
async fn a_drain_is_not_ready_at_once_and_lets_running_jobs_finish() {
    let f = fixture(1, 4);
    let (s, _, b) = post_json(&f.app, "/api/v1/jobs", &json!({"scenario": scenario()})).await;
    assert_eq!(s, StatusCode::ACCEPTED);
    let id = json_of(&b)["id"].as_str().unwrap().to_string();
    f.jobs.begin_drain();
    let (s, _, b) = get(&f.app, "/readyz").await;
    assert_eq!(s, StatusCode::SERVICE_UNAVAILABLE);
    assert_eq!(json_of(&b)["status"], "shutting down");
    let (s, h, b) = post_json(&f.app, "/api/v1/jobs", &json!({"scenario": scenario()})).await;
    check_problem(s, &h, &b, StatusCode::SERVICE_UNAVAILABLE, &[]);
    // The job accepted before the drain still runs to its end.
    let v = wait_done(&f.app, &id).await;
    assert_eq!(v["status"], "done", "{v}");
    let (s, _, _) = get(&f.app, "/healthz").await;
    assert_eq!(s, StatusCode::OK, "alive while draining");
}

/// The value of the sample `name` (with its labels, `name{k="v"}`) in Prometheus text.
fn sample(text: &str, name: &str) -> Option<f64> {
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .find_map(|l| l.strip_prefix(name)?.strip_prefix(' ')?.trim().parse().ok())
}

#[tokio::test]
async fn metrics_count_the_jobs_and_parse_as_prometheus_text() {
    let f = fixture(1, 4);
    let mut ids = Vec::new();
    for _ in 0..2 {
        let (s, _, b) = post_json(&f.app, "/api/v1/jobs", &json!({"scenario": scenario()})).await;
        assert_eq!(s, StatusCode::ACCEPTED);
        ids.push(json_of(&b)["id"].as_str().unwrap().to_string());
    }
    let mut bad = scenario();
    bad["area_m"] = json!([-1, 1500]);
    let (s, _, _) = post_json(&f.app, "/api/v1/jobs", &json!({"scenario": bad})).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    for id in &ids {
        assert_eq!(wait_done(&f.app, id).await["status"], "done");
    }
    let (s, h, b) = get(&f.app, "/metrics").await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(
        h.get(header::CONTENT_TYPE).unwrap(),
        hdnf_http::metrics::CONTENT_TYPE
    );
    let text = String::from_utf8(b).unwrap();
    for (name, want) in [
        ("hdnf_jobs_submitted_total", 2.0),
        ("hdnf_jobs_started_total", 2.0),
        ("hdnf_jobs_finished_total{outcome=\"done\"}", 2.0),
        ("hdnf_jobs_finished_total{outcome=\"failed\"}", 0.0),
        ("hdnf_jobs_refused_total{reason=\"invalid\"}", 1.0),
        ("hdnf_job_latency_seconds_count", 2.0),
        ("hdnf_job_run_seconds_count", 2.0),
        ("hdnf_jobs_queued", 0.0),
        ("hdnf_jobs_running", 0.0),
    ] {
        assert_eq!(sample(&text, name), Some(want), "{name} in\n{text}");
    }
    // The reference parser: prometheus-client's (PyPI), from scripts/setup-tools.sh.
    let parse = r#"
import json, sys
from prometheus_client.parser import text_string_to_metric_families
out = {}
for fam in text_string_to_metric_families(sys.stdin.read()):
    for s in fam.samples:
        key = s.name + "".join(f"{{{k}={v}}}" for k, v in sorted(s.labels.items()) if k != "le")
        if "le" not in s.labels:
            out[key] = s.value
print(json.dumps(out))
"#;
    use std::io::Write;
    let child = std::process::Command::new("python3")
        .args(["-c", parse])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn();
    let out = child.and_then(|mut c| {
        c.stdin.take().expect("stdin").write_all(text.as_bytes())?;
        c.wait_with_output()
    });
    match out {
        Ok(o) if o.status.success() => {
            let v: Value = serde_json::from_slice(&o.stdout).unwrap();
            assert_eq!(v["hdnf_jobs_submitted_total"], 2.0, "{v}");
            assert_eq!(v["hdnf_jobs_finished_total{outcome=done}"], 2.0, "{v}");
            assert_eq!(v["hdnf_jobs_refused_total{reason=invalid}"], 1.0, "{v}");
            assert_eq!(v["hdnf_job_latency_seconds_count"], 2.0, "{v}");
        }
        other => {
            let why = match other {
                Ok(o) => String::from_utf8_lossy(&o.stderr).into_owned(),
                Err(e) => e.to_string(),
            };
            if std::env::var_os("HDNF_REQUIRE_PY_TOOLS").is_some() {
                panic!("prometheus-client's parser is required (HDNF_REQUIRE_PY_TOOLS): {why}");
            }
            eprintln!("skipping prometheus-client's parser: {why}");
        }
    }
}

#[tokio::test]
async fn jobs_are_listed_newest_first_a_page_at_a_time_and_deleted() {
    let f = fixture(1, 8);
    let mut ids = Vec::new();
    for _ in 0..3 {
        let (s, _, b) = post_json(&f.app, "/api/v1/jobs", &json!({"scenario": scenario()})).await;
        assert_eq!(s, StatusCode::ACCEPTED);
        ids.push(json_of(&b)["id"].as_str().unwrap().to_string());
    }
    for id in &ids {
        wait_done(&f.app, id).await;
    }
    let (s, _, b) = get(&f.app, "/api/v1/jobs?limit=2").await;
    assert_eq!(s, StatusCode::OK);
    let page = json_of(&b);
    let got: Vec<&str> = page["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j["id"].as_str().unwrap())
        .collect();
    assert_eq!(got, [ids[2].as_str(), ids[1].as_str()]);
    assert_eq!(page["jobs"][0]["status"], "done");
    assert_eq!(page["jobs"][0]["deployer"], "mincover");
    let next = page["next"].as_str().expect("a next page").to_string();
    let (_, _, b) = get(&f.app, &next).await;
    let page = json_of(&b);
    assert_eq!(page["jobs"].as_array().unwrap().len(), 1);
    assert_eq!(page["jobs"][0]["id"], ids[0].as_str());
    assert!(page["next"].is_null());
    for (uri, status, pointer) in [
        (
            "/api/v1/jobs?limit=0",
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/limit"),
        ),
        (
            "/api/v1/jobs?limit=201",
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/limit"),
        ),
        ("/api/v1/jobs?limit=x", StatusCode::BAD_REQUEST, None),
        ("/api/v1/jobs?colour=red", StatusCode::BAD_REQUEST, None),
    ] {
        let (s, h, b) = get(&f.app, uri).await;
        check_problem(s, &h, &b, status, pointer.as_slice());
    }
    // Delete one: gone from its routes and from the list.
    let uri = format!("/api/v1/jobs/{}", ids[1]);
    let (s, _, _) = call(&f.app, "DELETE", &uri, None, Vec::new()).await;
    assert_eq!(s, StatusCode::NO_CONTENT);
    for u in [
        uri.clone(),
        format!("{uri}/result"),
        format!("{uri}/recording.rrd"),
    ] {
        let (s, h, b) = get(&f.app, &u).await;
        check_problem(s, &h, &b, StatusCode::NOT_FOUND, &[]);
    }
    let (s, h, b) = call(&f.app, "DELETE", &uri, None, Vec::new()).await;
    check_problem(s, &h, &b, StatusCode::NOT_FOUND, &[]);
    let (_, _, b) = get(&f.app, "/api/v1/jobs").await;
    let left: Vec<String> = json_of(&b)["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j["id"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(left, [ids[2].clone(), ids[0].clone()]);
}

#[tokio::test]
async fn a_queued_job_is_not_deleted_and_retention_deletes_old_finished_ones() {
    let dir = data_dir();
    let cfg = |workers, keep| Config {
        workers,
        max_queue: 8,
        job_timeout: Duration::from_secs(60),
        keep_finished: keep,
        lease: Duration::from_secs(10),
    };
    let req = || -> hdnf_http::model::PlanRequest {
        serde_json::from_value(json!({"scenario": scenario()})).unwrap()
    };
    let (done, queued) = {
        let jobs = open_jobs(&dir, cfg(1, None));
        let id = jobs.submit(req()).unwrap().id;
        wait_terminal(&jobs, &id);
        jobs.shutdown(Duration::from_millis(0));
        drop(jobs);
        // A second process with no worker queues one more and dies.
        let jobs = open_jobs(&dir, cfg(0, None));
        let q = jobs.submit(req()).unwrap().id;
        assert!(
            matches!(jobs.delete(&q), Err(hdnf_http::jobs::JobError::Conflict(_))),
            "a queued job is cancelled first, not deleted"
        );
        (id, q)
    };
    // Retention of zero days: at start, the finished job goes, the queued one stays.
    let jobs = open_jobs(&dir, cfg(0, Some(Duration::ZERO)));
    assert!(matches!(
        jobs.view(&done),
        Err(hdnf_http::jobs::JobError::NotFound(_))
    ));
    let page = jobs.list(None, 10).unwrap();
    let ids: Vec<&str> = page.jobs.iter().map(|j| j.id.as_str()).collect();
    assert_eq!(ids, [queued.as_str()]);
}

/// The numbers the OpenAPI document states as literals (utoipa's attributes take no constant)
/// are the limits the code enforces.
#[tokio::test]
async fn the_openapi_documents_the_limits_the_code_enforces() {
    use hdnf_core::scenario::limits;
    let f = fixture(0, 1);
    let (_, _, b) = get(&f.app, "/api/v1/openapi.json").await;
    let d = json_of(&b);
    let s = &d["components"]["schemas"];
    let max_int = limits::MAX_INTEGER as f64;
    assert_eq!(
        s["Scenario"]["properties"]["tasks"]["maxItems"],
        limits::MAX_TASKS
    );
    assert_eq!(
        s["Scenario"]["properties"]["seed"]["maximum"].as_f64(),
        Some(max_int)
    );
    assert_eq!(
        s["Task"]["properties"]["id"]["maximum"].as_f64(),
        Some(max_int)
    );
    assert_eq!(
        s["Scenario"]["properties"]["area_m"]["items"]["maximum"],
        limits::MAX_AREA_M
    );
    assert_eq!(
        s["Deployment"]["properties"]["bs"]["maxItems"],
        limits::MAX_BS
    );
    let param = |path: &str, name: &str| {
        d["paths"][path]["get"]["parameters"]
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["name"] == name)
            .unwrap_or_else(|| panic!("{path} has no parameter {name}"))
            .clone()
    };
    let ex = "/api/v1/scenarios/example";
    for name in ["area_m", "tasks", "max_bs", "seed"] {
        assert_eq!(param(ex, name)["in"], "query", "{name}");
    }
    assert_eq!(
        param(ex, "area_m")["schema"]["maximum"].as_f64(),
        Some(limits::MAX_AREA_M)
    );
    assert_eq!(param(ex, "tasks")["schema"]["maximum"], limits::MAX_TASKS);
    assert_eq!(param(ex, "max_bs")["schema"]["maximum"], limits::MAX_BS);
    assert_eq!(
        param(ex, "seed")["schema"]["maximum"].as_f64(),
        Some(max_int)
    );
    assert_eq!(
        param("/api/v1/jobs", "limit")["schema"]["maximum"],
        hdnf_http::jobs::MAX_LIST
    );
    assert_eq!(
        param("/api/v1/jobs", "before")["schema"]["maximum"].as_f64(),
        Some(max_int)
    );
}

#[tokio::test]
async fn a_recording_is_made_once_and_stored_with_its_job() {
    let dir = data_dir();
    let cfg = Config {
        workers: 1,
        max_queue: 4,
        job_timeout: Duration::from_secs(60),
        keep_finished: None,
        lease: Duration::from_secs(10),
    };
    let req: hdnf_http::model::PlanRequest =
        serde_json::from_value(json!({"scenario": scenario()})).unwrap();
    let (id, first) = {
        let jobs = open_jobs(&dir, cfg.clone());
        let id = jobs.submit(req).unwrap().id;
        wait_terminal(&jobs, &id);
        let first = jobs.recording(&id).unwrap();
        assert_eq!(
            jobs.recording(&id).unwrap(),
            first,
            "read back, not made again"
        );
        jobs.shutdown(Duration::from_millis(0));
        (id, first)
    };
    // The next process reads it from the store, and deletes it with its job.
    let jobs = open_jobs(&dir, Config { workers: 0, ..cfg });
    assert_eq!(jobs.recording(&id).unwrap(), first, "kept in the store");
    jobs.delete(&id).unwrap();
    assert!(matches!(
        jobs.recording(&id),
        Err(hdnf_http::jobs::JobError::NotFound(_))
    ));
}

#[tokio::test]
async fn a_loopback_service_answers_only_its_own_host_names_and_allowed_origins() {
    let f = fixture(0, 4);
    let state = AppState {
        jobs: f.jobs.clone(),
        static_dir: PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../static"),
        shutdown: f._tx.subscribe(),
    };
    let mut access = hdnf_http::Access::default_for("127.0.0.1".parse().unwrap());
    access.cors_origins = vec!["https://ops.example".into()];
    let app = hdnf_http::app_with(state, &access);
    let send = |host: Option<&str>, origin: Option<&str>, method: &str| {
        let mut b = Request::builder().method(method).uri("/api/v1/deployers");
        if let Some(h) = host {
            b = b.header(header::HOST, h);
        }
        if let Some(o) = origin {
            b = b
                .header(header::ORIGIN, o)
                .header(header::ACCESS_CONTROL_REQUEST_METHOD, "GET");
        }
        b.body(Body::empty()).unwrap()
    };
    for host in [
        "localhost:8080",
        "127.0.0.1:8080",
        "[::1]:8080",
        "LOCALHOST",
    ] {
        let r = app
            .clone()
            .oneshot(send(Some(host), None, "GET"))
            .await
            .unwrap();
        assert_eq!(r.status(), StatusCode::OK, "{host}");
    }
    // A rebinding name that resolves to 127.0.0.1 is refused, as problem+json.
    let r = app
        .clone()
        .oneshot(send(Some("attacker.example:8080"), None, "GET"))
        .await
        .unwrap();
    let (s, h) = (r.status(), r.headers().clone());
    let b = to_bytes(r.into_body(), 1 << 20).await.unwrap();
    check_problem(s, &h, &b, StatusCode::FORBIDDEN, &[]);
    // CORS: the allowed origin's preflight is answered, another origin's is not, and the
    // default service grants no origin at all.
    let granted = |app: Router, origin: &'static str| {
        let req = send(Some("localhost"), Some(origin), "OPTIONS");
        async move {
            let r = app.oneshot(req).await.unwrap();
            r.headers()
                .get(header::ACCESS_CONTROL_ALLOW_ORIGIN)
                .map(|v| v.to_str().unwrap().to_string())
        }
    };
    assert_eq!(
        granted(app.clone(), "https://ops.example").await.as_deref(),
        Some("https://ops.example")
    );
    assert_eq!(granted(app.clone(), "https://evil.example").await, None);
    assert_eq!(granted(f.app.clone(), "https://ops.example").await, None);
    // Listening beyond loopback, every host is answered (a reverse proxy decides).
    assert!(
        hdnf_http::Access::default_for("0.0.0.0".parse().unwrap()).host_allowed("planner.example")
    );
}

/// The plan at the input limits (200 tasks, 64 stations, 50 UAVs, a 200 × 200 lattice over
/// 10 km).
fn plan_at_the_limits() -> hdnf_http::model::PlanRequest {
    let mut s = hdnf_core::generator::generate(&hdnf_core::generator::GenSpec {
        area_m: 10_000.0,
        tasks: 200,
        max_bs: 64,
        seed: 3,
    });
    s.sampling.grid_k = 200;
    s.fleet.uavs = 50;
    serde_json::from_value(json!({"scenario": s})).unwrap()
}

/// A cancel stops the plan at the input limits within a second whatever stage it is in: Stage
/// One's search (cancelled as soon as the job runs), the deployer (after its first snapshot),
/// and the A* with the simulation (after the pruned deployment). None of these stages emits an
/// event for seconds; the worker's stop probe is asked inside them.
#[test]
fn a_cancel_stops_the_plan_at_the_limits_within_a_second_in_every_stage() {
    // (the last event when the cancel is sent, the stage that then runs)
    let stages = [
        (hdnf_http::jobs::ACCEPTED, "Stage One"),
        ("deploy_snapshot", "the deployer"),
        ("pruned", "the A* and the simulation"),
    ];
    for (after, stage) in stages {
        let jobs = open_jobs(
            &data_dir(),
            Config {
                workers: 1,
                max_queue: 2,
                job_timeout: Duration::from_secs(120),
                keep_finished: None,
                // The shared store's heartbeat, which carries the cancel: every 0.25 s.
                lease: Duration::from_secs(1),
            },
        );
        let id = jobs.submit(plan_at_the_limits()).unwrap().id;
        let t0 = Instant::now();
        loop {
            let v = jobs.view(&id).unwrap();
            if v.status == hdnf_http::store::JobStatus::Running
                && v.last_stage.as_deref() == Some(after)
            {
                break;
            }
            assert!(
                !v.status.is_terminal() && t0.elapsed() < Duration::from_secs(100),
                "the plan never reached {stage}: {v:?}"
            );
            std::thread::sleep(Duration::from_millis(2));
        }
        let sent = Instant::now();
        jobs.cancel(&id).unwrap();
        wait_terminal(&jobs, &id);
        let v = jobs.view(&id).unwrap();
        assert_eq!(v.status, hdnf_http::store::JobStatus::Cancelled, "{v:?}");
        let stop_s = sent.elapsed().as_secs_f64();
        assert!(stop_s < 1.0, "a cancel during {stage} took {stop_s:.3} s");
        eprintln!("cancel during {stage}: stopped after {stop_s:.3} s");
        jobs.shutdown(Duration::from_millis(0));
    }
}

/// A plan at the input limits (200 tasks, 64 stations, 50 UAVs, a 200 × 200 lattice over
/// 10 km; about 24 s unlimited) with a 2 s limit stops within 1 s of it, although Stage One's
/// search and the A* emit no event for seconds: the worker's stop probe is asked inside them.
#[test]
fn a_plan_at_the_input_limits_stops_within_a_second_of_its_time_limit() {
    let jobs = open_jobs(
        &data_dir(),
        Config {
            workers: 1,
            max_queue: 2,
            job_timeout: Duration::from_secs(2),
            keep_finished: None,
            lease: Duration::from_secs(10),
        },
    );
    let id = jobs.submit(plan_at_the_limits()).unwrap().id;
    wait_terminal(&jobs, &id);
    let v = jobs.view(&id).unwrap();
    assert_eq!(v.status, hdnf_http::store::JobStatus::Cancelled);
    assert!(
        v.error.as_deref().is_some_and(|e| e.contains("time limit")),
        "{v:?}"
    );
    let ran_s = v.finished_at.unwrap() - v.started_at.unwrap();
    assert!(
        ran_s < 3.0,
        "a 2 s limit stopped the plan after {ran_s:.3} s"
    );
    jobs.shutdown(Duration::from_millis(0));
}

/// A job found running at start is queued again, unless it has run `MAX_ATTEMPTS` times
/// already: then the process died during each run, and it fails for good (no crash loop).
#[test]
fn a_job_that_took_the_process_down_every_time_fails_for_good() {
    use hdnf_http::store::{JobRecord, JobStatus};
    if postgres_url().is_some() {
        // The shared store's poison jobs are replicas killed for real: server/tests/replicas.rs.
        return;
    }
    let dir = std::env::temp_dir().join(data_dir().0);
    let req: hdnf_http::model::PlanRequest =
        serde_json::from_value(json!({"scenario": scenario()})).unwrap();
    let record = |id: &str, seq: u64, attempts: u32| JobRecord {
        id: id.into(),
        seq,
        status: JobStatus::Running,
        submitted_at: 1.0,
        started_at: Some(2.0),
        finished_at: None,
        request: req.clone(),
        error: None,
        attempts,
    };
    {
        // As a process that died while both ran leaves them.
        let store = Store::open(&dir).unwrap();
        store
            .put_job(&record("poison", 1, hdnf_http::jobs::MAX_ATTEMPTS))
            .unwrap();
        store.put_job(&record("unlucky", 2, 1)).unwrap();
    }
    let jobs = Jobs::start(
        Store::open(&dir).unwrap(),
        Config {
            workers: 1,
            max_queue: 4,
            job_timeout: Duration::from_secs(60),
            keep_finished: None,
            lease: Duration::from_secs(10),
        },
    )
    .unwrap();
    let v = jobs.view("poison").unwrap();
    assert_eq!(v.status, JobStatus::Failed);
    assert!(
        v.error
            .as_deref()
            .is_some_and(|e| e.contains("each of this job's 3 runs")),
        "{v:?}"
    );
    wait_terminal(&jobs, "unlucky");
    assert_eq!(jobs.view("unlucky").unwrap().status, JobStatus::Done);
    let page = jobs.list(None, 10).unwrap();
    let attempts: Vec<(String, u32)> = page
        .jobs
        .iter()
        .map(|j| (j.id.clone(), j.attempts))
        .collect();
    assert_eq!(
        attempts,
        [("unlucky".to_string(), 2), ("poison".to_string(), 3)]
    );
    assert!(
        jobs.metrics_text()
            .contains("hdnf_jobs_finished_total{outcome=\"failed\"} 1")
    );
    jobs.shutdown(Duration::from_millis(0));
}

#[tokio::test]
async fn with_a_token_the_api_asks_for_it_and_the_page_and_health_stay_open() {
    let f = fixture(1, 4);
    let state = AppState {
        jobs: f.jobs.clone(),
        static_dir: PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../static"),
        shutdown: f._tx.subscribe(),
    };
    let access = hdnf_http::Access {
        auth_token: Some("0123456789abcdef-token".into()),
        ..hdnf_http::Access::default_for("127.0.0.1".parse().unwrap())
    };
    let app = hdnf_http::app_with(state, &access);
    let send = |method: &str, uri: &str, auth: Option<(&str, &str)>, body: Option<Value>| {
        let mut b = Request::builder()
            .method(method)
            .uri(uri)
            .header(header::HOST, "localhost");
        if let Some((k, v)) = auth {
            b = b.header(k, v);
        }
        let body = match body {
            Some(v) => {
                b = b.header(header::CONTENT_TYPE, "application/json");
                Body::from(v.to_string())
            }
            None => Body::empty(),
        };
        app.clone().oneshot(b.body(body).unwrap())
    };
    // Without the token, or with another: 401 problem+json with a Bearer challenge.
    for auth in [
        None,
        Some(("authorization", "Bearer wrong-token-0123456")),
        Some(("cookie", "hdnf_token=nope")),
    ] {
        for (m, uri, body) in [
            ("GET", "/api/v1/deployers", None),
            ("GET", "/api/v1/jobs", None),
            (
                "POST",
                "/api/v1/jobs",
                Some(json!({"scenario": scenario()})),
            ),
            ("GET", "/metrics", None),
        ] {
            let r = send(m, uri, auth, body).await.unwrap();
            let (s, h) = (r.status(), r.headers().clone());
            assert_eq!(
                h.get(header::WWW_AUTHENTICATE).unwrap(),
                "Bearer realm=\"hdnf\"",
                "{m} {uri}"
            );
            let b = to_bytes(r.into_body(), 1 << 20).await.unwrap();
            check_problem(s, &h, &b, StatusCode::UNAUTHORIZED, &[]);
        }
    }
    // The page, health, readiness and the OpenAPI document stay open.
    for uri in ["/", "/healthz", "/readyz", "/api/v1/openapi.json"] {
        let r = send("GET", uri, None, None).await.unwrap();
        assert_eq!(r.status(), StatusCode::OK, "{uri}");
    }
    // With the token, as a header or as the page's cookie, a job runs to its end.
    let bearer = Some(("authorization", "Bearer 0123456789abcdef-token"));
    let r = send(
        "POST",
        "/api/v1/jobs",
        bearer,
        Some(json!({"scenario": scenario()})),
    )
    .await
    .unwrap();
    assert_eq!(r.status(), StatusCode::ACCEPTED);
    let id = json_of(&to_bytes(r.into_body(), 1 << 20).await.unwrap())["id"]
        .as_str()
        .unwrap()
        .to_string();
    wait_terminal(&f.jobs, &id);
    let cookie = Some(("cookie", "theme=dark; hdnf_token=0123456789abcdef-token"));
    let r = send("GET", &format!("/api/v1/jobs/{id}/result"), cookie, None)
        .await
        .unwrap();
    assert_eq!(r.status(), StatusCode::OK);
    let r = send("GET", "/metrics", bearer, None).await.unwrap();
    assert_eq!(r.status(), StatusCode::OK);
}
