//! The HTTP API, versioned under `/api/v1`. Handlers only convert types and call the job system
//! or the domain crate.

use std::convert::Infallible;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use axum::Router;
use axum::body::Body;
use axum::extract::{DefaultBodyLimit, Path, Query, State};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use futures_util::Stream;
use hdnf_core::coverage::{self, Evaluation};
use hdnf_core::generator::{self, GenSpec};
use hdnf_core::plan::PlanResult;
use hdnf_core::scenario::{Scenario, limits};
use tokio::sync::{broadcast, mpsc, watch};
use tokio_stream::wrappers::ReceiverStream;
use tower_http::request_id::{MakeRequestUuid, PropagateRequestIdLayer, SetRequestIdLayer};
use tower_http::services::{ServeDir, ServeFile};

pub(crate) mod stream;
use tower_http::trace::TraceLayer;

use crate::jobs::{Jobs, deployer};
use crate::model::{
    DeployerInfo, EvaluateRequest, ExampleQuery, Health, JobEvent, JobList, JobView, ListQuery,
    PlanRequest,
};
use crate::problem::{ApiError, ApiJson, FieldProblem, Problem};

/// Everything the handlers share.
#[derive(Clone)]
pub struct AppState {
    /// The job system.
    pub jobs: Jobs,
    /// The built UI (`static/`).
    pub static_dir: PathBuf,
    /// Flips to `true` on shutdown: open streams end.
    pub shutdown: watch::Receiver<bool>,
}

/// Who may reach the service, beyond the socket it listens on.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Access {
    /// The host names (without port) a request's `Host` may carry; `None` answers every host.
    /// Against DNS rebinding, a service on loopback answers only its loopback names.
    pub allowed_hosts: Option<Vec<String>>,
    /// The origins that browsers may call the API from (CORS); empty: none but the service's
    /// own (the page is served from the same origin).
    pub cors_origins: Vec<String>,
    /// When set, every `/api/v1/…` route and `/metrics` ask for this token, as
    /// `Authorization: Bearer TOKEN` or as the `hdnf_token` cookie (the page's: a link or an
    /// event stream cannot send a header). The page, `/healthz`, `/readyz`, the OpenAPI document
    /// and its docs page stay open.
    pub auth_token: Option<String>,
}

/// The cookie that carries the token for the page.
pub const TOKEN_COOKIE: &str = "hdnf_token";

impl Access {
    /// Whether a request with these headers may pass the token check.
    ///
    /// ```
    /// use axum::http::{HeaderMap, HeaderValue, header};
    /// let a = hdnf_http::Access { auth_token: Some("s3cret".into()), ..Default::default() };
    /// let mut h = HeaderMap::new();
    /// assert!(!a.authorized(&h));
    /// h.insert(header::AUTHORIZATION, HeaderValue::from_static("Bearer s3cret"));
    /// assert!(a.authorized(&h));
    /// let mut c = HeaderMap::new();
    /// c.insert(header::COOKIE, HeaderValue::from_static("theme=dark; hdnf_token=s3cret"));
    /// assert!(a.authorized(&c));
    /// c.insert(header::COOKIE, HeaderValue::from_static("hdnf_token=s3cre"));
    /// assert!(!a.authorized(&c));
    /// ```
    pub fn authorized(&self, headers: &axum::http::HeaderMap) -> bool {
        let Some(want) = &self.auth_token else {
            return true;
        };
        let bearer = headers
            .get(header::AUTHORIZATION)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.strip_prefix("Bearer "))
            .map(str::trim);
        let cookie = headers
            .get_all(header::COOKIE)
            .iter()
            .filter_map(|v| v.to_str().ok())
            .flat_map(|v| v.split(';'))
            .filter_map(|kv| kv.trim().split_once('='))
            .find(|(k, _)| *k == TOKEN_COOKIE)
            .map(|(_, v)| v.trim());
        [bearer, cookie]
            .into_iter()
            .flatten()
            .any(|got| constant_time_eq(got.as_bytes(), want.as_bytes()))
    }
}

/// Equality that takes the same time wherever the first difference is (a token check must not
/// tell an attacker how much of a guess was right).
fn constant_time_eq(a: &[u8], b: &[u8]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

/// Whether `path` asks for the token (when the service has one).
fn guarded(path: &str) -> bool {
    (path.starts_with("/api/v1/") || path == "/metrics")
        && path != "/api/v1/openapi.json"
        && path != "/api/v1/docs"
}

impl Access {
    /// The names a service listening on `ip` answers to by default: on loopback, `localhost`
    /// and the loopback addresses; elsewhere every host (a reverse proxy decides).
    pub fn default_for(ip: std::net::IpAddr) -> Access {
        let allowed_hosts = ip.is_loopback().then(|| {
            let mut v: Vec<String> = ["localhost", "127.0.0.1", "::1"]
                .iter()
                .map(|s| s.to_string())
                .collect();
            let own = ip.to_string();
            if !v.contains(&own) {
                v.push(own);
            }
            v
        });
        Access {
            allowed_hosts,
            cors_origins: Vec::new(),
            auth_token: None,
        }
    }

    /// Whether a `Host` header value (`name`, `name:port`, `[v6]:port`) is allowed.
    ///
    /// ```
    /// let a = hdnf_http::Access::default_for("127.0.0.1".parse().unwrap());
    /// assert!(a.host_allowed("localhost:8080") && a.host_allowed("[::1]:8080") && a.host_allowed("127.0.0.1"));
    /// assert!(!a.host_allowed("attacker.example:8080"));
    /// ```
    pub fn host_allowed(&self, host: &str) -> bool {
        let Some(list) = &self.allowed_hosts else {
            return true;
        };
        let host = host.trim().to_ascii_lowercase();
        let name = if let Some(rest) = host.strip_prefix('[') {
            rest.split(']').next().unwrap_or("")
        } else {
            match host.rsplit_once(':') {
                Some((n, port)) if port.chars().all(|c| c.is_ascii_digit()) => n,
                _ => host.as_str(),
            }
        };
        list.iter().any(|h| h.eq_ignore_ascii_case(name))
    }
}

/// The whole service, answering every host and no cross origin: see [`app_with`].
pub fn app(state: AppState) -> Router {
    app_with(state, &Access::default())
}

/// The whole service: the API, the OpenAPI document and its docs UI, and the static UI, from
/// one origin, behind the [`Access`] checks.
pub fn app_with(state: AppState, access: &Access) -> Router {
    let index = state.static_dir.join("index.html");
    let static_files = ServeDir::new(&state.static_dir).fallback(ServeFile::new(index));
    let api = Router::new()
        .route("/jobs", post(submit).get(list))
        .route("/jobs/{id}", get(job).delete(delete_job))
        .route("/jobs/{id}/result", get(result))
        .route("/jobs/{id}/events", get(stream::events))
        .route("/jobs/{id}/cancel", post(cancel))
        .route("/jobs/{id}/recording.rrd", get(recording))
        .route("/jobs/{id}/plan.geojson", get(plan_geojson))
        .route("/jobs/{id}/missions.json", get(missions))
        .route("/plan/stream", post(stream::plan_stream))
        .route("/evaluate", post(evaluate))
        .route("/scenarios/example", get(example))
        .route("/scenarios/from-geojson", post(from_geojson))
        .route("/deployers", get(deployers))
        .route("/openapi.json", get(openapi))
        .fallback(api_not_found)
        .method_not_allowed_fallback(method_not_allowed);
    let router = Router::new()
        .nest("/api/v1", api)
        .route("/healthz", get(healthz))
        .route("/readyz", get(readyz))
        .route("/metrics", get(metrics))
        .method_not_allowed_fallback(method_not_allowed)
        .route_service("/api/v1/docs", ServeFile::new(state.static_dir.join("vendor/api-docs.html")))
        .fallback_service(static_files)
        .layer(DefaultBodyLimit::max(limits::MAX_JSON_BYTES))
        .layer(PropagateRequestIdLayer::x_request_id())
        .layer(TraceLayer::new_for_http().make_span_with(|req: &axum::http::Request<Body>| {
            let rid = req.headers().get("x-request-id").and_then(|v| v.to_str().ok()).unwrap_or("-").to_string();
            tracing::info_span!("request", method = %req.method(), uri = %req.uri(), request_id = %rid)
        }))
        .layer(SetRequestIdLayer::x_request_id(MakeRequestUuid));
    let router = if access.cors_origins.is_empty() {
        router
    } else {
        let origins: Vec<HeaderValue> = access
            .cors_origins
            .iter()
            .filter_map(|o| HeaderValue::from_str(o).ok())
            .collect();
        router.layer(
            tower_http::cors::CorsLayer::new()
                .allow_origin(origins)
                .allow_methods([
                    axum::http::Method::GET,
                    axum::http::Method::POST,
                    axum::http::Method::DELETE,
                ])
                .allow_headers([header::CONTENT_TYPE, header::AUTHORIZATION]),
        )
    };
    let hosts = access.clone();
    router
        .layer(axum::middleware::from_fn(
            move |req: axum::extract::Request, next: axum::middleware::Next| {
                let hosts = hosts.clone();
                async move {
                    let host = req
                        .headers()
                        .get(header::HOST)
                        .map(|h| h.to_str().unwrap_or("\u{fffd}").to_string());
                    match host {
                        Some(h) if !hosts.host_allowed(&h) => {
                            ApiError::ForbiddenHost(h).into_response()
                        }
                        _ if req.method() != axum::http::Method::OPTIONS
                            && guarded(req.uri().path())
                            && !hosts.authorized(req.headers()) =>
                        {
                            ApiError::Unauthorized.into_response()
                        }
                        _ => next.run(req).await,
                    }
                }
            },
        ))
        .with_state(state)
}

async fn api_not_found() -> ApiError {
    ApiError::NotFound("no such API route".into())
}

async fn method_not_allowed() -> ApiError {
    ApiError::MethodNotAllowed
}

fn blocking_err(e: tokio::task::JoinError) -> ApiError {
    ApiError::Internal(format!("worker task failed: {e}"))
}

/// Submit a plan job.
#[utoipa::path(post, path = "/api/v1/jobs", tag = "jobs", request_body = PlanRequest,
    responses(
        (status = 202, description = "Accepted; follow `links`", body = JobView, links(
            ("GetJob" = (operation_id = "job", parameters(("id" = "$response.body#/id")))),
            ("GetResult" = (operation_id = "result", parameters(("id" = "$response.body#/id")))),
            ("GetEvents" = (operation_id = "events", parameters(("id" = "$response.body#/id")))),
            ("GetRecording" = (operation_id = "recording", parameters(("id" = "$response.body#/id")))),
            ("GetGeoJson" = (operation_id = "plan_geojson", parameters(("id" = "$response.body#/id")))),
            ("GetMissions" = (operation_id = "missions", parameters(("id" = "$response.body#/id")))),
            ("CancelJob" = (operation_id = "cancel", parameters(("id" = "$response.body#/id")))),
            ("DeleteJob" = (operation_id = "delete_job", parameters(("id" = "$response.body#/id")))),
        )),
        (status = 400, description = "Malformed JSON", body = Problem, content_type = "application/problem+json"),
        (status = 413, description = "Body too large", body = Problem, content_type = "application/problem+json"),
        (status = 415, description = "Not application/json", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "Invalid values, with a JSON pointer to each", body = Problem, content_type = "application/problem+json"),
        (status = 429, description = "Queue full; see Retry-After", body = Problem, content_type = "application/problem+json"),
        (status = 503, description = "Shutting down", body = Problem, content_type = "application/problem+json"),
    ))]
pub(crate) async fn submit(
    State(st): State<AppState>,
    ApiJson(req): ApiJson<PlanRequest>,
) -> Result<Response, ApiError> {
    let jobs = st.jobs.clone();
    let view = tokio::task::spawn_blocking(move || jobs.submit(req))
        .await
        .map_err(blocking_err)??;
    let mut resp = (StatusCode::ACCEPTED, axum::Json(&view)).into_response();
    if let Ok(v) = HeaderValue::from_str(&view.links.self_) {
        resp.headers_mut().insert(header::LOCATION, v);
    }
    Ok(resp)
}

/// The jobs the store holds, newest first, a page at a time (`next` links the older page).
#[utoipa::path(get, path = "/api/v1/jobs", tag = "jobs", params(ListQuery),
    responses((status = 200, body = JobList),
        (status = 400, description = "A bad query", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "A value out of range, with its pointer", body = Problem, content_type = "application/problem+json")))]
pub(crate) async fn list(
    State(st): State<AppState>,
    q: Result<Query<ListQuery>, axum::extract::rejection::QueryRejection>,
) -> Result<axum::Json<JobList>, ApiError> {
    let Query(q) = q.map_err(|e| {
        ApiError::Malformed(vec![FieldProblem {
            pointer: String::new(),
            detail: format!("query: {}", e.body_text()),
        }])
    })?;
    let limit = q.limit.unwrap_or(50);
    let mut bad = Vec::new();
    if !(1..=crate::jobs::MAX_LIST).contains(&limit) {
        bad.push(FieldProblem {
            pointer: "/limit".into(),
            detail: format!("must be in 1..={}", crate::jobs::MAX_LIST),
        });
    }
    if q.before
        .is_some_and(|b| b > hdnf_core::scenario::limits::MAX_INTEGER)
    {
        bad.push(FieldProblem {
            pointer: "/before".into(),
            detail: format!("at most {}", hdnf_core::scenario::limits::MAX_INTEGER),
        });
    }
    if !bad.is_empty() {
        return Err(ApiError::Invalid(bad));
    }
    let jobs = st.jobs.clone();
    let page = tokio::task::spawn_blocking(move || jobs.list(q.before, limit))
        .await
        .map_err(blocking_err)??;
    Ok(axum::Json(page))
}

/// Deletes a finished job, with its result, events and recording.
#[utoipa::path(delete, path = "/api/v1/jobs/{id}", tag = "jobs", params(("id" = String, Path, description = "Job id")),
    responses((status = 204, description = "Deleted"),
        (status = 404, body = Problem, content_type = "application/problem+json"),
        (status = 409, description = "Queued or running: cancel it first", body = Problem, content_type = "application/problem+json")))]
pub(crate) async fn delete_job(
    State(st): State<AppState>,
    Path(id): Path<String>,
) -> Result<StatusCode, ApiError> {
    let jobs = st.jobs.clone();
    tokio::task::spawn_blocking(move || jobs.delete(&id))
        .await
        .map_err(blocking_err)??;
    Ok(StatusCode::NO_CONTENT)
}

/// A job's status.
#[utoipa::path(get, path = "/api/v1/jobs/{id}", tag = "jobs", params(("id" = String, Path, description = "Job id")),
    responses((status = 200, body = JobView), (status = 404, body = Problem, content_type = "application/problem+json")))]
pub(crate) async fn job(
    State(st): State<AppState>,
    Path(id): Path<String>,
) -> Result<axum::Json<JobView>, ApiError> {
    let jobs = st.jobs.clone();
    Ok(axum::Json(
        tokio::task::spawn_blocking(move || jobs.view(&id))
            .await
            .map_err(blocking_err)??,
    ))
}

/// A finished job's result: the schema of `hdnf plan` (docs/PLAN_SCHEMA.md).
#[utoipa::path(get, path = "/api/v1/jobs/{id}/result", tag = "jobs", params(("id" = String, Path, description = "Job id")),
    responses(
        (status = 200, body = PlanResult),
        (status = 404, body = Problem, content_type = "application/problem+json"),
        (status = 409, description = "Not done (yet)", body = Problem, content_type = "application/problem+json"),
    ))]
pub(crate) async fn result(
    State(st): State<AppState>,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    let jobs = st.jobs.clone();
    let (_, bytes) = tokio::task::spawn_blocking(move || jobs.result(&id))
        .await
        .map_err(blocking_err)??;
    Ok(([(header::CONTENT_TYPE, "application/json")], bytes).into_response())
}

/// Cancel a job (queued: at once; running: at its next stage boundary).
#[utoipa::path(post, path = "/api/v1/jobs/{id}/cancel", tag = "jobs", params(("id" = String, Path, description = "Job id")),
    responses(
        (status = 202, body = JobView),
        (status = 404, body = Problem, content_type = "application/problem+json"),
        (status = 409, description = "Already over", body = Problem, content_type = "application/problem+json"),
    ))]
pub(crate) async fn cancel(
    State(st): State<AppState>,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    let jobs = st.jobs.clone();
    let v = tokio::task::spawn_blocking(move || jobs.cancel(&id))
        .await
        .map_err(blocking_err)??;
    Ok((StatusCode::ACCEPTED, axum::Json(v)).into_response())
}

/// The mission recording of a finished job, for the Rerun viewer.
#[utoipa::path(get, path = "/api/v1/jobs/{id}/recording.rrd", tag = "jobs", params(("id" = String, Path, description = "Job id")),
    responses(
        (status = 200, description = "A Rerun recording", content_type = "application/octet-stream", body = Vec<u8>),
        (status = 404, body = Problem, content_type = "application/problem+json"),
        (status = 409, description = "Not done (yet)", body = Problem, content_type = "application/problem+json"),
    ))]
pub(crate) async fn recording(
    State(st): State<AppState>,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    let permit = st.jobs.heavy().acquire_owned().await;
    let jobs = st.jobs.clone();
    let bytes = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        jobs.recording(&id)
    })
    .await
    .map_err(blocking_err)??;
    Ok(([(header::CONTENT_TYPE, "application/octet-stream")], bytes).into_response())
}

/// A finished job's plan as GeoJSON (RFC 7946, WGS 84; docs/PLAN_SCHEMA.md), when its
/// scenario has a `geo_origin`.
#[utoipa::path(get, path = "/api/v1/jobs/{id}/plan.geojson", tag = "jobs", params(("id" = String, Path, description = "Job id")),
    responses(
        (status = 200, description = "A GeoJSON FeatureCollection", content_type = "application/geo+json", body = Object),
        (status = 404, body = Problem, content_type = "application/problem+json"),
        (status = 409, description = "Not done (yet), or the job's scenario has no geo_origin (so no positions in degrees)", body = Problem, content_type = "application/problem+json"),
    ))]
pub(crate) async fn plan_geojson(
    State(st): State<AppState>,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    let text = georeferenced(&st, id, |s, r| {
        let fc = hdnf_geo::plan_geojson(s, r).map_err(|e| no_origin("plan.geojson", e))?;
        serde_json::to_string(&fc).map_err(|e| ApiError::Internal(format!("GeoJSON: {e}")))
    })
    .await?;
    Ok(([(header::CONTENT_TYPE, "application/geo+json")], text).into_response())
}

/// A finished job's QGroundControl missions, one per vehicle (docs/FIELD.md), as one JSON
/// object: `{"missions": {"delivery-0.plan": PLAN, …, "station-0.plan": PLAN, …}}`, each value
/// a whole Plan file. Needs a `geo_origin`, as the GeoJSON does.
#[utoipa::path(get, path = "/api/v1/jobs/{id}/missions.json", tag = "jobs", params(("id" = String, Path, description = "Job id")),
    responses(
        (status = 200, description = "The missions by file name", content_type = "application/json", body = Object),
        (status = 404, body = Problem, content_type = "application/problem+json"),
        (status = 409, description = "Not done (yet), or the job's scenario has no geo_origin (so no positions in degrees)", body = Problem, content_type = "application/problem+json"),
    ))]
pub(crate) async fn missions(
    State(st): State<AppState>,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    let text = georeferenced(&st, id, |s, r| {
        let plans: serde_json::Map<String, serde_json::Value> = hdnf_geo::qgc_plans(s, r)
            .map_err(|e| no_origin("missions.json", e))?
            .into_iter()
            .collect();
        Ok(serde_json::json!({ "missions": plans }).to_string())
    })
    .await?;
    Ok(([(header::CONTENT_TYPE, "application/json")], text).into_response())
}

/// A job whose scenario has no `geo_origin` has no `what` (a representation in degrees): a
/// 409 that says why. The request is valid (not a 422) and the job exists (not a 404).
fn no_origin(what: &str, e: hdnf_geo::GeoError) -> ApiError {
    ApiError::Conflict(format!("this job has no {what}: {e}"))
}

/// `f` of a finished job's scenario and result, off the async threads.
async fn georeferenced(
    st: &AppState,
    id: String,
    f: impl FnOnce(
        &hdnf_core::scenario::Scenario,
        &hdnf_core::plan::PlanResult,
    ) -> Result<String, ApiError>
    + Send
    + 'static,
) -> Result<String, ApiError> {
    let jobs = st.jobs.clone();
    tokio::task::spawn_blocking(move || -> Result<String, ApiError> {
        let (req, bytes) = jobs.result(&id)?;
        let r: hdnf_core::plan::PlanResult = serde_json::from_slice(&bytes)
            .map_err(|e| ApiError::Internal(format!("stored result: {e}")))?;
        f(&req.scenario, &r)
    })
    .await
    .map_err(blocking_err)?
}

/// Evaluate a deployment: the CLI's `evaluate` (SPEC §12).
#[utoipa::path(post, path = "/api/v1/evaluate", tag = "model", request_body = EvaluateRequest,
    responses(
        (status = 200, body = Evaluation),
        (status = 400, body = Problem, content_type = "application/problem+json"),
        (status = 413, body = Problem, content_type = "application/problem+json"),
        (status = 415, body = Problem, content_type = "application/problem+json"),
        (status = 422, body = Problem, content_type = "application/problem+json"),
    ))]
pub(crate) async fn evaluate(
    State(st): State<AppState>,
    ApiJson(mut req): ApiJson<EvaluateRequest>,
) -> Result<axum::Json<Evaluation>, ApiError> {
    req.scenario.resolve_degrees();
    let mut errors = Vec::new();
    if let Err(e) = req.scenario.validate()
        && let ApiError::Invalid(f) = ApiError::from_input(e, "scenario")
    {
        errors.extend(f);
    }
    if errors.is_empty()
        && let Err(e) = req.deployment.validate(&req.scenario)
        && let ApiError::Invalid(f) = ApiError::from_input(e, "deployment")
    {
        errors.extend(f);
    }
    if !errors.is_empty() {
        return Err(ApiError::Invalid(errors));
    }
    let permit = st.jobs.heavy().acquire_owned().await;
    let ev = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        coverage::evaluate(&req.scenario, &req.deployment.bs)
    })
    .await
    .map_err(blocking_err)?;
    Ok(axum::Json(ev))
}

/// A scenario from a GeoJSON FeatureCollection drawn in a GIS (`hdnf import-geojson`,
/// docs/FIELD.md): the area Polygon, the depot and task Points, the no-fly Polygons. A plan's
/// own `plan.geojson` imports back to its scenario. A problem points at the member, as
/// `/features/2/properties/payload_kg`.
#[utoipa::path(post, path = "/api/v1/scenarios/from-geojson", tag = "model",
    request_body(content = Object, content_type = "application/geo+json", description = "An RFC 7946 FeatureCollection"),
    responses(
        (status = 200, body = Scenario),
        (status = 400, body = Problem, content_type = "application/problem+json"),
        (status = 413, body = Problem, content_type = "application/problem+json"),
        (status = 415, body = Problem, content_type = "application/problem+json"),
        (status = 422, body = Problem, content_type = "application/problem+json"),
    ))]
pub(crate) async fn from_geojson(
    State(st): State<AppState>,
    ApiJson(doc): ApiJson<serde_json::Value>,
) -> Result<axum::Json<Scenario>, ApiError> {
    let permit = st.jobs.heavy().acquire_owned().await;
    let out = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        hdnf_geo::scenario_from_geojson(&doc.to_string())
    })
    .await
    .map_err(blocking_err)?;
    out.map(axum::Json).map_err(|e| {
        let pointer = match e.path.as_str() {
            "$" | "scenario" => String::new(),
            p => hdnf_core::scenario::path_to_pointer(p),
        };
        ApiError::Invalid(vec![FieldProblem {
            pointer,
            detail: e.to_string(),
        }])
    })
}

/// A generated example scenario (SPEC §7).
#[utoipa::path(get, path = "/api/v1/scenarios/example", tag = "model", params(ExampleQuery),
    responses((status = 200, body = Scenario), (status = 400, body = Problem, content_type = "application/problem+json"), (status = 422, body = Problem, content_type = "application/problem+json")))]
pub(crate) async fn example(
    q: Result<Query<ExampleQuery>, axum::extract::rejection::QueryRejection>,
) -> Result<axum::Json<Scenario>, ApiError> {
    let Query(q) = q.map_err(|e| {
        ApiError::Malformed(vec![FieldProblem {
            pointer: String::new(),
            detail: e.body_text(),
        }])
    })?;
    let area_m = q.area_m.unwrap_or(3000.0);
    let spec = GenSpec {
        area_m,
        tasks: q.tasks.unwrap_or(30),
        max_bs: q.max_bs.unwrap_or_else(|| generator::paired_max_bs(area_m)),
        seed: q.seed.unwrap_or(0),
    };
    spec.validate().map_err(|e| {
        ApiError::Invalid(
            e.iter()
                .map(|f| crate::problem::field_problem(f, ""))
                .collect(),
        )
    })?;
    Ok(axum::Json(generator::generate(&spec)))
}

/// The deployers, with the policies loaded.
#[utoipa::path(get, path = "/api/v1/deployers", tag = "model", responses((status = 200, body = Vec<DeployerInfo>)))]
pub(crate) async fn deployers() -> axum::Json<Vec<DeployerInfo>> {
    let list = hdnf_policy::registry::names()
        .into_iter()
        .filter_map(|(n, kind)| deployer(&n).map(|d| (n, kind, d)))
        .map(|(n, kind, d)| DeployerInfo {
            default: n == hdnf_core::deploy::DEFAULT_DEPLOYER,
            name: n,
            kind: kind.into(),
            uses_all_stations: d.uses_all_stations(),
            summary: d.summary().to_string(),
        })
        .collect();
    axum::Json(list)
}

fn health(st: &AppState) -> Health {
    let (queued, running) = st.jobs.counts();
    Health {
        status: "ok".into(),
        queued,
        running,
        workers: st.jobs.config().workers,
    }
}

/// Liveness: the process answers.
#[utoipa::path(get, path = "/healthz", tag = "health", responses((status = 200, body = Health)))]
pub(crate) async fn healthz(State(st): State<AppState>) -> axum::Json<Health> {
    axum::Json(health(&st))
}

/// Readiness: the process accepts jobs (503 while shutting down).
#[utoipa::path(get, path = "/readyz", tag = "health", responses((status = 200, body = Health), (status = 503, body = Health)))]
pub(crate) async fn readyz(State(st): State<AppState>) -> Response {
    let mut h = health(&st);
    if st.jobs.accepting() {
        (StatusCode::OK, axum::Json(h)).into_response()
    } else {
        h.status = "shutting down".into();
        (StatusCode::SERVICE_UNAVAILABLE, axum::Json(h)).into_response()
    }
}

/// The job system's counters, in the Prometheus text format (0.0.4): jobs submitted, refused
/// by reason, finished by outcome, requeued at start and started; the queue and the running
/// plans; the job-latency and run-time histograms.
#[utoipa::path(get, path = "/metrics", tag = "health", responses((status = 200, description = "Prometheus text format", content_type = "text/plain")))]
pub(crate) async fn metrics(State(st): State<AppState>) -> Response {
    (
        [(header::CONTENT_TYPE, crate::metrics::CONTENT_TYPE)],
        st.jobs.metrics_text(),
    )
        .into_response()
}

/// The OpenAPI 3.1 document.
#[utoipa::path(get, path = "/api/v1/openapi.json", tag = "health", responses((status = 200, description = "This document", content_type = "application/json")))]
pub(crate) async fn openapi() -> Response {
    (
        [(header::CONTENT_TYPE, "application/json")],
        crate::openapi::document().to_string(),
    )
        .into_response()
}
