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
        crate::api::submit, crate::api::list, crate::api::job, crate::api::delete_job, crate::api::result, crate::api::stream::events, crate::api::cancel,
        crate::api::recording, crate::api::plan_geojson, crate::api::missions, crate::api::stream::plan_stream, crate::api::evaluate, crate::api::example, crate::api::from_geojson,
        crate::api::deployers, crate::api::healthz, crate::api::readyz, crate::api::metrics, crate::api::openapi,
    ),
    tags(
        (name = "jobs", description = "Plan jobs"),
        (name = "model", description = "The domain model: evaluation, example scenarios, deployers"),
        (name = "health", description = "Health and this document"),
    )
)]
pub struct ApiDoc;

/// The document as served: utoipa's, with its response links' keys in OpenAPI's spelling
/// (utoipa 5.5 writes a Link's `operationId` and `operationRef` as `operation_id` and
/// `operation_ref`, which no client reads).
pub fn document() -> serde_json::Value {
    let mut doc = serde_json::to_value(ApiDoc::openapi()).unwrap_or_default();
    if let Some(paths) = doc.get_mut("paths").and_then(|p| p.as_object_mut()) {
        for op in paths.values_mut().filter_map(|p| p.as_object_mut()) {
            for o in op.values_mut() {
                let Some(responses) = o.get_mut("responses").and_then(|r| r.as_object_mut()) else {
                    continue;
                };
                for r in responses.values_mut() {
                    let Some(links) = r.get_mut("links").and_then(|l| l.as_object_mut()) else {
                        continue;
                    };
                    for link in links.values_mut().filter_map(|l| l.as_object_mut()) {
                        for (from, to) in [
                            ("operation_id", "operationId"),
                            ("operation_ref", "operationRef"),
                        ] {
                            if let Some(v) = link.remove(from) {
                                link.insert(to.to_string(), v);
                            }
                        }
                    }
                }
            }
        }
    }
    doc
}
