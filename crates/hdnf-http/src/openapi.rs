//! The OpenAPI 3.1 document, generated from the handlers' annotations.

use utoipa::OpenApi;

/// The API's document.
#[derive(OpenApi)]
#[openapi(
    info(
        title = "HDNF planner API",
        version = "1",
        description = "Plans as jobs over the HDNF pipeline: submit a scenario, follow its \
                       progress (SSE or NDJSON), fetch the result (docs/PLAN_SCHEMA.md) and the \
                       mission recording. Errors are application/problem+json (RFC 9457) with a \
                       JSON pointer to each offending field."
    ),
    paths(
        crate::api::submit, crate::api::job, crate::api::result, crate::api::events, crate::api::cancel,
        crate::api::recording, crate::api::plan_stream, crate::api::evaluate, crate::api::example,
        crate::api::deployers, crate::api::healthz, crate::api::readyz, crate::api::metrics, crate::api::openapi,
    ),
    tags(
        (name = "jobs", description = "Plan jobs"),
        (name = "model", description = "The domain model: evaluation, example scenarios, deployers"),
        (name = "health", description = "Health and this document"),
    )
)]
pub struct ApiDoc;
