//! A scenario from a GeoJSON FeatureCollection drawn in a GIS: the disaster area (a Polygon),
//! the depot (a Point with `kind: "depot"`), the tasks (Points with `payload_kg`, and
//! optionally `id` and `window_s`) and the no-fly zones (Polygons with `kind: "no_fly"`, and
//! optionally `id`, `floor_m` and `ceiling_m`). What [`crate::plan_geojson`] writes reads back
//! the same way.
//!
//! The local frame's origin is the collection's `geo_origin` member when it has one (the export
//! writes it, RFC 7946 §6.1 foreign member); otherwise the area's south-west corner, at height 0.
//! The area (`area_m`) is the bounding box of the area polygon in that frame. The drawn area
//! (`area_polygon_m`) is a Polygon with `kind: "area_polygon"`, or else the area polygon itself
//! when it is not that box.

use geojson::{FeatureCollection, GeoJson, GeometryValue, JsonObject};
use hdnf_core::scenario::{GeoOrigin, Scenario, Task};

use crate::Georef;

/// Why a FeatureCollection is not a scenario; `path` names the member, as
/// `features[3].properties.payload_kg`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{path}: {message}")]
pub struct ImportError {
    /// Where.
    pub path: String,
    /// What.
    pub message: String,
}

fn err(path: impl Into<String>, message: impl Into<String>) -> ImportError {
    ImportError {
        path: path.into(),
        message: message.into(),
    }
}

/// `[lon, lat, height]` of a position, checked: two or three finite numbers, longitude and
/// latitude in range (a missing height is `None`).
fn position(path: &str, p: &[f64]) -> Result<([f64; 2], Option<f64>), ImportError> {
    if !(2..=3).contains(&p.len()) || p.iter().any(|x| !x.is_finite()) {
        return Err(err(
            path,
            "a position is [longitude, latitude] or [longitude, latitude, height] in finite numbers",
        ));
    }
    if !(-180.0..=180.0).contains(&p[0]) || !(-90.0..=90.0).contains(&p[1]) {
        return Err(err(
            path,
            format!(
                "[{}, {}] is not a longitude and a latitude in degrees",
                p[0], p[1]
            ),
        ));
    }
    Ok(([p[0], p[1]], p.get(2).copied()))
}

/// Positions `[lon, lat]` with their heights, if given.
type Ring = Vec<([f64; 2], Option<f64>)>;

/// The exterior ring of the Polygon of feature `i`, checked.
fn exterior(fc: &FeatureCollection, i: usize) -> Result<Ring, ImportError> {
    match &fc.features[i].geometry.as_ref().map(|g| &g.value) {
        Some(GeometryValue::Polygon { coordinates })
            if coordinates.first().is_some_and(|r| r.len() >= 4) =>
        {
            coordinates[0]
                .iter()
                .enumerate()
                .map(|(k, p)| {
                    position(
                        &format!("features[{i}].geometry.coordinates[0][{k}]"),
                        p.as_slice(),
                    )
                })
                .collect()
        }
        _ => Err(err(
            format!("features[{i}].geometry"),
            "the polygon needs an exterior ring of at least four positions",
        )),
    }
}

fn kind(p: &Option<JsonObject>) -> Option<&str> {
    p.as_ref()?.get("kind")?.as_str()
}

/// The scenario a GeoJSON text describes (validated as any scenario is).
pub fn scenario_from_geojson(text: &str) -> Result<Scenario, ImportError> {
    let gj: GeoJson = text
        .parse()
        .map_err(|e| err("$", format!("not GeoJSON: {e}")))?;
    let fc: FeatureCollection = match gj {
        GeoJson::FeatureCollection(fc) => fc,
        _ => return Err(err("type", "a FeatureCollection is expected")),
    };
    let area_idx = fc
        .features
        .iter()
        .position(|f| {
            matches!(
                f.geometry.as_ref().map(|g| &g.value),
                Some(GeometryValue::Polygon { .. })
            ) && kind(&f.properties).is_none_or(|k| k == "area")
        })
        .ok_or_else(|| err("features", "no area: a Polygon feature is expected"))?;
    let ring = exterior(&fc, area_idx)?;
    let origin = match fc
        .foreign_members
        .as_ref()
        .and_then(|m| m.get("geo_origin"))
    {
        Some(v) => serde_json::from_value::<GeoOrigin>(v.clone())
            .map_err(|e| err("geo_origin", e.to_string()))?,
        None => GeoOrigin {
            lat_deg: ring.iter().map(|(p, _)| p[1]).fold(f64::INFINITY, f64::min),
            lon_deg: ring.iter().map(|(p, _)| p[0]).fold(f64::INFINITY, f64::min),
            alt_m: 0.0,
        },
    };
    let g = Georef::new(origin);
    let local = |(p, h): ([f64; 2], Option<f64>)| g.to_local(p[0], p[1], h.unwrap_or(origin.alt_m));
    let corners: Vec<[f64; 3]> = ring.iter().map(|&p| local(p)).collect();
    let w = corners.iter().map(|p| p[0]).fold(0.0f64, f64::max);
    let h = corners.iter().map(|p| p[1]).fold(0.0f64, f64::max);
    let mut depot = None;
    let mut tasks = Vec::new();
    for (i, f) in fc.features.iter().enumerate() {
        let Some(GeometryValue::Point { coordinates }) = f.geometry.as_ref().map(|g| &g.value)
        else {
            continue;
        };
        let at = local(position(
            &format!("features[{i}].geometry.coordinates"),
            coordinates.as_slice(),
        )?);
        let props = f.properties.clone().unwrap_or_default();
        let path = |k: &str| format!("features[{i}].properties.{k}");
        match kind(&f.properties) {
            Some("depot") => depot = Some([at[0], at[1], 0.0]),
            Some("task") | None => {
                let payload_kg = props
                    .get("payload_kg")
                    .and_then(|v| v.as_f64())
                    .ok_or_else(|| err(path("payload_kg"), "a number is required"))?;
                let id = match props.get("id") {
                    Some(v) => v
                        .as_u64()
                        .ok_or_else(|| err(path("id"), "a whole number"))?,
                    None => tasks.len() as u64,
                };
                let window_s = match props.get("window_s") {
                    Some(v) => serde_json::from_value::<[f64; 2]>(v.clone())
                        .map_err(|e| err(path("window_s"), e.to_string()))?,
                    None => [0.0, hdnf_core::scenario::limits::MAX_TIME_S],
                };
                tasks.push(Task {
                    id,
                    pos_m: [at[0], at[1]],
                    pos_deg: None,
                    payload_kg,
                    window_s,
                });
            }
            _ => {}
        }
    }
    let depot_m = depot.ok_or_else(|| err("features", "no depot: a Point with kind \"depot\""))?;
    let ground = |ring: &[([f64; 2], Option<f64>)]| -> Vec<[f64; 2]> {
        let mut pts: Vec<[f64; 2]> = ring
            .iter()
            .map(|&p| {
                let q = local(p);
                [q[0], q[1]]
            })
            .collect();
        if pts.len() >= 2 && pts.first() == pts.last() {
            pts.pop();
        }
        pts
    };
    let polygons = |k: &str| {
        fc.features
            .iter()
            .enumerate()
            .filter(|(_, f)| {
                kind(&f.properties) == Some(k)
                    && matches!(
                        f.geometry.as_ref().map(|g| &g.value),
                        Some(GeometryValue::Polygon { .. })
                    )
            })
            .map(|(i, _)| i)
            .collect::<Vec<_>>()
    };
    let drawn = match polygons("area_polygon").first() {
        Some(&i) => Some(ground(&exterior(&fc, i)?)),
        None => {
            // The area polygon itself, unless it is its own bounding box.
            let pts = ground(&ring);
            let on_box = |p: &[f64; 2]| {
                (p[0].abs() < 0.01 || (p[0] - w).abs() < 0.01)
                    && (p[1].abs() < 0.01 || (p[1] - h).abs() < 0.01)
            };
            (!(pts.len() == 4 && pts.iter().all(on_box))).then_some(pts)
        }
    };
    let mut no_fly = Vec::new();
    for i in polygons("no_fly") {
        let props = fc.features[i].properties.clone().unwrap_or_default();
        let path = |k: &str| format!("features[{i}].properties.{k}");
        let id = match props.get("id") {
            Some(serde_json::Value::String(s)) => s.clone(),
            Some(serde_json::Value::Number(n)) => n.to_string(),
            Some(_) => return Err(err(path("id"), "a string or a number")),
            None => format!("no_fly-{}", no_fly.len()),
        };
        let num = |k: &str, default: f64| match props.get(k) {
            Some(v) => v
                .as_f64()
                .ok_or_else(|| err(path(k), "a number is required")),
            None => Ok(default),
        };
        no_fly.push(serde_json::json!({
            "id": id,
            "polygon_m": ground(&exterior(&fc, i)?),
            "floor_m": num("floor_m", 0.0)?,
            "ceiling_m": num("ceiling_m", hdnf_core::scenario::limits::MAX_ALT_M)?,
        }));
    }
    let mut doc = serde_json::json!({
        "area_m": [w, h],
        "depot_m": depot_m,
        "tasks": tasks,
        "geo_origin": origin,
    });
    if let Some(drawn) = drawn {
        // Into the box (a vertex on its edge may miss it by a rounding error).
        let drawn: Vec<[f64; 2]> = drawn
            .iter()
            .map(|p| [p[0].clamp(0.0, w), p[1].clamp(0.0, h)])
            .collect();
        doc["area_polygon_m"] = serde_json::json!(drawn);
    }
    if !no_fly.is_empty() {
        doc["no_fly"] = serde_json::Value::Array(no_fly);
    }
    Scenario::from_json(&doc.to_string()).map_err(|e| {
        let first = e.errors.first().map(|f| f.to_string()).unwrap_or_default();
        err("scenario", first)
    })
}
