//! The OpenAPI 3.1 document, generated from the handlers' annotations.

use hdnf_core::scenario::bounds::{Bound, closed};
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
/// `operation_ref`, which no client reads), the range of every number that the validator
/// bounds on its own ([`hdnf_core::scenario::bounds`] and the plan options' limits), and the
/// deployers' names.
pub fn document() -> serde_json::Value {
    let mut doc = serde_json::to_value(ApiDoc::openapi()).unwrap_or_default();
    let schemas = doc.pointer_mut("/components/schemas");
    if let Some(schemas) = schemas.and_then(|s| s.as_object_mut()) {
        for b in hdnf_core::scenario::bounds::ALL.iter().chain(OPTION_BOUNDS) {
            let property = schemas
                .get_mut(b.schema)
                .and_then(|s| s.pointer_mut(&format!("/properties/{}", b.field)));
            if let Some(p) = property {
                state_bound(p, b);
            }
        }
        // Every name a job may give: the listed deployers and the learned ones untrained.
        let names: Vec<serde_json::Value> = hdnf_policy::registry::names()
            .into_iter()
            .map(|(n, _)| n)
            .chain(hdnf_policy::registry::untrained_names())
            .filter(|n| crate::jobs::deployer(n).is_some())
            .map(serde_json::Value::from)
            .collect();
        // An SSE event's `data` is a JobEvent as JSON (JSON Schema's content annotations).
        if let Some(p) = schemas
            .get_mut("SseEvent")
            .and_then(|s| s.pointer_mut("/properties/data"))
            .and_then(|p| p.as_object_mut())
        {
            p.insert("contentMediaType".into(), "application/json".into());
            p.insert(
                "contentSchema".into(),
                serde_json::json!({"$ref": "#/components/schemas/JobEvent"}),
            );
        }
        if let Some(p) = schemas.get_mut("PlanRequestOptions").and_then(|s| {
            s.pointer_mut("/properties/deployer")
                .and_then(|p| p.as_object_mut())
        }) {
            p.insert("enum".into(), names.into());
        }
    }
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

/// The plan options' limits, from `hdnf_core::plan` (the checks are `PlanOptions::validate`).
const OPTION_BOUNDS: &[Bound] = &[
    closed(
        "PlanRequestOptions",
        "energy_reserve",
        0.0,
        hdnf_core::plan::MAX_ENERGY_RESERVE,
    ),
    closed(
        "PlanRequestOptions",
        "max_replans",
        0.0,
        hdnf_core::plan::MAX_REPLANS_LIMIT as f64,
    ),
];

/// Writes `b` into the schema of its property (into `items` for an array): `minimum` or
/// `exclusiveMinimum`, and `maximum`, as integers for an integer property.
fn state_bound(property: &mut serde_json::Value, b: &Bound) {
    let is = |p: &serde_json::Value, t: &str| {
        p.get("type")
            .is_some_and(|ty| ty == t || ty.as_array().is_some_and(|a| a.iter().any(|x| x == t)))
    };
    let target = if is(property, "array") {
        match property.get_mut("items") {
            Some(items) => items,
            None => return,
        }
    } else {
        property
    };
    let integer = is(target, "integer");
    let number = |x: f64| -> serde_json::Value {
        if integer {
            serde_json::Value::from(x as i64)
        } else {
            serde_json::Value::from(x)
        }
    };
    let Some(o) = target.as_object_mut() else {
        return;
    };
    o.remove("minimum");
    o.remove("exclusiveMinimum");
    let key = if b.min_exclusive {
        "exclusiveMinimum"
    } else {
        "minimum"
    };
    o.insert(key.into(), number(b.min));
    o.insert("maximum".into(), number(b.max));
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every bound lands on a property of the document, with its interval.
    #[test]
    fn the_document_states_every_bound() {
        let doc = document();
        for b in hdnf_core::scenario::bounds::ALL.iter().chain(OPTION_BOUNDS) {
            let p = doc
                .pointer(&format!(
                    "/components/schemas/{}/properties/{}",
                    b.schema, b.field
                ))
                .unwrap_or_else(|| panic!("{}.{} is not in the document", b.schema, b.field));
            let p = p.get("items").unwrap_or(p);
            let key = if b.min_exclusive {
                "exclusiveMinimum"
            } else {
                "minimum"
            };
            assert_eq!(
                p[key].as_f64(),
                Some(b.min),
                "{}.{}: {p}",
                b.schema,
                b.field
            );
            assert_eq!(
                p["maximum"].as_f64(),
                Some(b.max),
                "{}.{}: {p}",
                b.schema,
                b.field
            );
        }
        let deployers =
            &doc["components"]["schemas"]["PlanRequestOptions"]["properties"]["deployer"]["enum"];
        assert!(
            deployers
                .as_array()
                .is_some_and(|d| d.iter().any(|n| n == "greedy3d")),
            "{deployers}"
        );
    }
}
