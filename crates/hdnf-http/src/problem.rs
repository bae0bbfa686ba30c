//! The service's one error type, answered as `application/problem+json` (RFC 9457), and the
//! JSON body extractor that produces it.

use axum::body::Bytes;
use axum::extract::{FromRequest, Request};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use hdnf_core::scenario::{FieldError, InputError, path_to_pointer};
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

/// One offending field.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct FieldProblem {
    /// RFC 6901 JSON pointer into the request body (`/scenario/tasks/3/window_s`).
    pub pointer: String,
    /// What is wrong.
    pub detail: String,
}

/// An RFC 9457 problem document.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct Problem {
    /// A URI reference naming the problem type.
    #[serde(rename = "type")]
    pub type_: String,
    /// Short summary.
    pub title: String,
    /// The HTTP status.
    pub status: u16,
    /// What happened.
    pub detail: String,
    /// Every offending field (for 400 and 422).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub errors: Vec<FieldProblem>,
}

/// Everything a handler can fail with.
#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// The body is not well-formed JSON.
    #[error("malformed JSON")]
    Malformed(Vec<FieldProblem>),
    /// Wrong or missing content type.
    #[error("unsupported media type")]
    UnsupportedMediaType,
    /// The body is over the cap.
    #[error("body too large")]
    TooLarge,
    /// Well-formed, but invalid values.
    #[error("invalid request")]
    Invalid(Vec<FieldProblem>),
    /// No such resource.
    #[error("not found: {0}")]
    NotFound(String),
    /// The request's `Host` is not one the service answers to (DNS rebinding).
    #[error("host not allowed: {0}")]
    ForbiddenHost(String),
    /// The service asks for a bearer token, and the request brought none or another.
    #[error("unauthorized")]
    Unauthorized,
    /// The route exists, but not for this method.
    #[error("method not allowed")]
    MethodNotAllowed,
    /// The resource is not in a state for this (a result of a job still running, say).
    #[error("conflict: {0}")]
    Conflict(String),
    /// The queue is full.
    #[error("queue full")]
    QueueFull {
        /// Seconds after which to try again.
        retry_after_s: u64,
    },
    /// The service is shutting down.
    #[error("shutting down")]
    Unavailable,
    /// Our fault.
    #[error("internal error: {0}")]
    Internal(String),
}

impl From<crate::jobs::JobError> for ApiError {
    fn from(e: crate::jobs::JobError) -> ApiError {
        use crate::jobs::JobError as J;
        match e {
            J::Invalid(f) => ApiError::Invalid(f),
            J::NotFound(what) => ApiError::NotFound(what),
            J::Conflict(why) => ApiError::Conflict(why),
            J::QueueFull { retry_after_s } => ApiError::QueueFull { retry_after_s },
            J::ShuttingDown => ApiError::Unavailable,
            J::Store(why) => ApiError::Internal(why),
        }
    }
}

impl ApiError {
    /// The errors of an [`InputError`], their paths prefixed (`scenario.` for a nested body).
    pub fn from_input(e: InputError, prefix: &str) -> ApiError {
        let fields = e.errors.iter().map(|f| field_problem(f, prefix)).collect();
        if e.syntax {
            ApiError::Malformed(fields)
        } else {
            ApiError::Invalid(fields)
        }
    }

    fn parts(&self) -> (StatusCode, &'static str, &'static str, String) {
        match self {
            ApiError::Malformed(f) => (
                StatusCode::BAD_REQUEST,
                "malformed-json",
                "Malformed JSON",
                summary(f, "the body is not well-formed JSON"),
            ),
            ApiError::UnsupportedMediaType => (
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                "unsupported-media-type",
                "Unsupported media type",
                "send the body as application/json".into(),
            ),
            ApiError::TooLarge => (
                StatusCode::PAYLOAD_TOO_LARGE,
                "body-too-large",
                "Body too large",
                format!(
                    "the body exceeds {} bytes",
                    hdnf_core::scenario::limits::MAX_JSON_BYTES
                ),
            ),
            ApiError::Invalid(f) => (
                StatusCode::UNPROCESSABLE_ENTITY,
                "invalid-request",
                "Invalid request",
                summary(f, "invalid values"),
            ),
            ApiError::NotFound(w) => (StatusCode::NOT_FOUND, "not-found", "Not found", w.clone()),
            ApiError::ForbiddenHost(h) => (
                StatusCode::FORBIDDEN,
                "forbidden-host",
                "Host not allowed",
                format!(
                    "this service does not answer to the host {h:?} (hdnf serve --allowed-hosts)"
                ),
            ),
            ApiError::Unauthorized => (
                StatusCode::UNAUTHORIZED,
                "unauthorized",
                "Token required",
                "this service asks for its token: `Authorization: Bearer TOKEN` (or the page's \
                 hdnf_token cookie); see hdnf serve --auth-token-file"
                    .into(),
            ),
            ApiError::MethodNotAllowed => (
                StatusCode::METHOD_NOT_ALLOWED,
                "method-not-allowed",
                "Method not allowed",
                "this route does not answer this method (the OpenAPI document lists each route's)"
                    .into(),
            ),
            ApiError::Conflict(w) => (
                StatusCode::CONFLICT,
                "conflict",
                "Not available in this state",
                w.clone(),
            ),
            ApiError::QueueFull { retry_after_s } => (
                StatusCode::TOO_MANY_REQUESTS,
                "queue-full",
                "Queue full",
                format!("the plan queue is full; try again in {retry_after_s} s"),
            ),
            ApiError::Unavailable => (
                StatusCode::SERVICE_UNAVAILABLE,
                "shutting-down",
                "Shutting down",
                "the service is shutting down".into(),
            ),
            ApiError::Internal(w) => (
                StatusCode::INTERNAL_SERVER_ERROR,
                "internal",
                "Internal error",
                w.clone(),
            ),
        }
    }

    /// The problem document.
    pub fn problem(&self) -> Problem {
        let (status, kind, title, detail) = self.parts();
        let errors = match self {
            ApiError::Malformed(f) | ApiError::Invalid(f) => f.clone(),
            _ => Vec::new(),
        };
        Problem {
            type_: format!("/api/v1/problems/{kind}"),
            title: title.into(),
            status: status.as_u16(),
            detail,
            errors,
        }
    }
}

fn summary(f: &[FieldProblem], fallback: &str) -> String {
    match f.first() {
        Some(p) if p.pointer.is_empty() => p.detail.clone(),
        Some(p) => format!(
            "{}: {}{}",
            p.pointer,
            p.detail,
            if f.len() > 1 {
                format!(" (and {} more)", f.len() - 1)
            } else {
                String::new()
            }
        ),
        None => fallback.into(),
    }
}

/// A domain check's field error as a problem, its path prefixed (`options.max_replans`).
pub fn field_problem(f: &FieldError, prefix: &str) -> FieldProblem {
    let path = match (prefix.is_empty(), f.path.is_empty()) {
        (true, _) => f.path.clone(),
        (false, true) => prefix.to_string(),
        (false, false) => format!("{prefix}.{}", f.path),
    };
    FieldProblem {
        pointer: path_to_pointer(&path),
        detail: f.message.clone(),
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let p = self.problem();
        let status = StatusCode::from_u16(p.status).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
        if status.is_server_error() {
            tracing::error!(status = p.status, detail = %p.detail, "request failed");
        } else {
            tracing::info!(status = p.status, detail = %p.detail, "request refused");
        }
        let body = serde_json::to_vec(&p).unwrap_or_default();
        let mut resp = (status, body).into_response();
        resp.headers_mut().insert(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/problem+json"),
        );
        if let ApiError::QueueFull { retry_after_s } = self
            && let Ok(v) = HeaderValue::from_str(&retry_after_s.to_string())
        {
            resp.headers_mut().insert(header::RETRY_AFTER, v);
        }
        if let ApiError::Unauthorized = self {
            resp.headers_mut().insert(
                header::WWW_AUTHENTICATE,
                HeaderValue::from_static("Bearer realm=\"hdnf\""),
            );
        }
        resp
    }
}

/// A JSON body, parsed with the domain's parser so that every error names its field: 415 for a
/// wrong content type, 413 over the cap, 400 for malformed JSON, 422 for invalid values.
pub struct ApiJson<T>(pub T);

impl<S: Send + Sync, T: serde::de::DeserializeOwned> FromRequest<S> for ApiJson<T> {
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &S) -> Result<Self, ApiError> {
        let ok_type = req
            .headers()
            .get(header::CONTENT_TYPE)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.split(';').next())
            .map(|v| {
                let v = v.trim().to_ascii_lowercase();
                v == "application/json" || (v.starts_with("application/") && v.ends_with("+json"))
            })
            .unwrap_or(false);
        if !ok_type {
            return Err(ApiError::UnsupportedMediaType);
        }
        let bytes = Bytes::from_request(req, state).await.map_err(|e| {
            if e.status() == StatusCode::PAYLOAD_TOO_LARGE {
                ApiError::TooLarge
            } else {
                ApiError::Malformed(vec![])
            }
        })?;
        if bytes.len() > hdnf_core::scenario::limits::MAX_JSON_BYTES {
            return Err(ApiError::TooLarge);
        }
        let text = std::str::from_utf8(&bytes).map_err(|_| {
            ApiError::Malformed(vec![FieldProblem {
                pointer: String::new(),
                detail: "the body is not UTF-8".into(),
            }])
        })?;
        hdnf_core::scenario::parse_json::<T>(text)
            .map(ApiJson)
            .map_err(|e| ApiError::from_input(e, ""))
    }
}
