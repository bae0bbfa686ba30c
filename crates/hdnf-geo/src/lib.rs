//! Plans on the Earth (SPEC §2's `geo_origin`): the local ENU frame of a scenario in WGS 84, a
//! plan as an RFC 7946 GeoJSON FeatureCollection for GIS tools, and as QGroundControl missions
//! ([`qgc`]) for the crews who fly it.
//!
//! The geodesy is `map_3d`'s (WGS 84 ellipsoid, ENU ↔ ECEF ↔ geodetic); the GeoJSON types are
//! the `geojson` crate's. Positions are `[longitude, latitude, height]` in degrees and metres
//! above the ellipsoid, `alt_m + z` (RFC 7946 §3.1.1).
//!
//! ```
//! use hdnf_core::scenario::GeoOrigin;
//! use hdnf_geo::Georef;
//! let g = Georef::new(GeoOrigin { lat_deg: 60.0, lon_deg: 10.0, alt_m: 50.0 });
//! let [lon, lat, h] = g.to_wgs84([1000.0, 0.0, 100.0]);
//! assert!(lon > 10.0 && (lat - 60.0).abs() < 1e-3 && (h - 150.0).abs() < 0.2);
//! let back = g.to_local(lon, lat, h);
//! assert!((back[0] - 1000.0).abs() < 1e-6 && back[1].abs() < 1e-6);
//! ```

pub mod import;
pub mod qgc;

pub use import::{ImportError, scenario_from_geojson};
pub use qgc::qgc_plans;

use geojson::{Feature, FeatureCollection, Geometry, JsonObject};
pub use hdnf_core::georef::Georef;
use hdnf_core::plan::PlanResult;
#[cfg(test)]
use hdnf_core::scenario::GeoOrigin;
use hdnf_core::scenario::Scenario;
use serde_json::json;

/// Why a plan cannot be placed on the Earth.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeoError {
    /// The scenario has no `geo_origin`.
    #[error(
        "geo_origin: the scenario has no geo_origin, so its positions are metres only (SPEC §2)"
    )]
    NoOrigin,
}

/// The local frame of a scenario, if it has a `geo_origin`.
pub fn georef(s: &Scenario) -> Result<Georef, GeoError> {
    Georef::of_scenario(s).ok_or(GeoError::NoOrigin)
}

fn feature(geometry: Geometry, props: serde_json::Value) -> Feature {
    let properties: Option<JsonObject> = match props {
        serde_json::Value::Object(m) => Some(m),
        _ => None,
    };
    Feature {
        bbox: None,
        geometry: Some(geometry),
        id: None,
        properties,
        foreign_members: None,
    }
}

/// A ring of local points as an RFC 7946 exterior ring: closed, counter-clockwise (§3.1.6; east
/// is x and north is y, so the orientation in metres is the orientation on the map).
fn exterior_ring(ring: &[[f64; 2]], ll2: impl Fn(f64, f64) -> Vec<f64>) -> Vec<Vec<f64>> {
    let mut pts: Vec<[f64; 2]> = ring.to_vec();
    if pts.len() >= 2 && pts.first() == pts.last() {
        pts.pop();
    }
    let twice_area: f64 = (0..pts.len())
        .map(|i| {
            let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum();
    if twice_area < 0.0 {
        pts.reverse();
    }
    let mut out: Vec<Vec<f64>> = pts.iter().map(|p| ll2(p[0], p[1])).collect();
    if let Some(first) = out.first().cloned() {
        out.push(first);
    }
    out
}

/// A plan of `s` as a FeatureCollection: the area (a Polygon, counter-clockwise), the drawn
/// area if there is one, the no-fly zones (Polygons with their floor and ceiling), the depot,
/// the stations (deployed and pruned, PointZ), each UAV's flown route (LineStringZ), each
/// stretch it flew in outage (LineStringZ), and the tasks with their outcome. Every feature has
/// a `kind` property: `area`, `area_polygon`, `no_fly`, `depot`, `station`, `route`, `outage`
/// or `task`.
pub fn plan_geojson(s: &Scenario, r: &PlanResult) -> Result<FeatureCollection, GeoError> {
    let g = georef(s)?;
    let ll = |p: [f64; 3]| g.to_wgs84(p).to_vec();
    let ll2 = |x: f64, y: f64| {
        let [lon, lat, _] = g.to_wgs84([x, y, 0.0]);
        vec![lon, lat]
    };
    let mut out = Vec::new();
    let [w, h] = s.area_m;
    // RFC 7946 §3.1.6: an exterior ring is counter-clockwise; east is x and north is y.
    let ring = vec![
        ll2(0.0, 0.0),
        ll2(w, 0.0),
        ll2(w, h),
        ll2(0.0, h),
        ll2(0.0, 0.0),
    ];
    out.push(feature(
        Geometry::new_polygon([ring]),
        json!({"kind": "area", "area_m": s.area_m}),
    ));
    if let Some(drawn) = s.area_outline_m() {
        out.push(feature(
            Geometry::new_polygon([exterior_ring(&drawn, ll2)]),
            json!({"kind": "area_polygon", "polygon_m": drawn}),
        ));
    }
    for z in &s.no_fly {
        if let Some(outline) = z.outline_m(s) {
            out.push(feature(
                Geometry::new_polygon([exterior_ring(&outline, ll2)]),
                json!({"kind": "no_fly", "id": z.id, "floor_m": z.floor_m,
                       "ceiling_m": z.ceiling_m, "polygon_m": outline}),
            ));
        }
    }
    out.push(feature(
        Geometry::new_point(ll(s.depot_m)),
        json!({"kind": "depot", "pos_m": s.depot_m}),
    ));
    let d = &r.deployment;
    for (k, q) in d.bs.iter().enumerate() {
        out.push(feature(
            Geometry::new_point(ll(*q)),
            json!({"kind": "station", "index": k, "deployed": true,
                   "reaches_depot": d.reaches_depot.get(k).copied().unwrap_or(false), "pos_m": q}),
        ));
    }
    for (k, q) in d.pruned_bs.iter().enumerate() {
        out.push(feature(
            Geometry::new_point(ll(*q)),
            json!({"kind": "station", "index": k, "deployed": false, "pruned": true, "pos_m": q}),
        ));
    }
    for u in &r.uavs {
        if u.trajectory.len() >= 2 {
            out.push(feature(
                Geometry::new_line_string(u.trajectory.iter().map(|p| ll([p[0], p[1], p[2]]))),
                json!({"kind": "route", "uav": u.id, "tasks": u.tasks, "distance_m": u.distance_m,
                       "energy_kj": u.energy_kj, "outage_slots": u.outage_slots,
                       "no_fly_slots": u.no_fly_slots}),
            ));
        }
        for iv in &u.outage_intervals_s {
            let (t0, t1) = (iv[0], iv[1]);
            let mut pts: Vec<[f64; 3]> = Vec::new();
            pts.extend(hdnf_core::sim::position_at(&u.trajectory, t0));
            pts.extend(
                u.trajectory
                    .iter()
                    .filter(|p| p[3] > t0 && p[3] < t1)
                    .map(|p| [p[0], p[1], p[2]]),
            );
            pts.extend(hdnf_core::sim::position_at(&u.trajectory, t1));
            if pts.len() >= 2 && pts.first() != pts.last() {
                out.push(feature(
                    Geometry::new_line_string(pts.into_iter().map(ll)),
                    json!({"kind": "outage", "uav": u.id, "from_s": t0, "to_s": t1}),
                ));
            } else if let Some(p) = pts.first() {
                // A single outage slot at one place: a point.
                out.push(feature(
                    Geometry::new_point(ll(*p)),
                    json!({"kind": "outage", "uav": u.id, "from_s": t0, "to_s": t1}),
                ));
            }
        }
    }
    for t in &s.tasks {
        let delivery = r.uavs.iter().find_map(|u| {
            u.deliveries
                .iter()
                .find(|d| d.id == t.id)
                .map(|d| (u.id, d))
        });
        let unassigned = r.unassigned.iter().find(|x| x.id == t.id);
        let (outcome, uav) = match (delivery, unassigned) {
            (Some((u, d)), _) => (
                serde_json::to_value(d.outcome).unwrap_or(serde_json::Value::Null),
                json!(u),
            ),
            (None, Some(x)) => (json!(format!("unassigned: {}", x.reason)), json!(null)),
            (None, None) => (json!("not flown"), json!(null)),
        };
        out.push(feature(
            Geometry::new_point(ll([t.pos_m[0], t.pos_m[1], 0.0])),
            json!({"kind": "task", "id": t.id, "payload_kg": t.payload_kg, "window_s": t.window_s,
                   "outcome": outcome, "uav": uav, "pos_m": t.pos_m}),
        ));
    }
    let mut fc = FeatureCollection::new(out);
    // RFC 7946 §6.1: a foreign member, so that an import recovers the frame exactly.
    let mut members = JsonObject::new();
    members.insert(
        "geo_origin".to_string(),
        serde_json::to_value(g.origin()).unwrap_or(serde_json::Value::Null),
    );
    fc.foreign_members = Some(members);
    Ok(fc)
}

#[cfg(test)]
mod tests {
    use super::*;
    use hdnf_core::deploy::builtin;
    use hdnf_core::plan::{PlanOptions, example_scenario, plan};

    /// The same tasks (id, payload, window) and depot, each place within 1 cm.
    fn assert_same_places(back: &Scenario, s: &Scenario) {
        assert_eq!(back.tasks.len(), s.tasks.len());
        for (a, b) in back.tasks.iter().zip(&s.tasks) {
            assert_eq!(
                (a.id, a.payload_kg, a.window_s),
                (b.id, b.payload_kg, b.window_s)
            );
            for k in 0..2 {
                assert!((a.pos_m[k] - b.pos_m[k]).abs() < 0.01, "task {}", a.id);
            }
        }
        for k in 0..2 {
            assert!((back.depot_m[k] - s.depot_m[k]).abs() < 0.01);
        }
    }

    #[test]
    fn a_local_point_comes_back_within_a_micrometre_at_three_origins() {
        for (lat, lon) in [(0.0, 0.0), (60.0, 10.0), (-33.9, 151.2)] {
            let g = Georef::new(GeoOrigin {
                lat_deg: lat,
                lon_deg: lon,
                alt_m: 12.0,
            });
            for p in [
                [0.0, 0.0, 0.0],
                [5000.0, 5000.0, 200.0],
                [123.4, 4321.0, 30.0],
            ] {
                let [lo, la, h] = g.to_wgs84(p);
                let q = g.to_local(lo, la, h);
                for k in 0..3 {
                    assert!((q[k] - p[k]).abs() < 1e-6, "{lat},{lon}: {p:?} → {q:?}");
                }
            }
            // The origin is the origin, and east is east.
            let [lo, la, h] = g.to_wgs84([0.0, 0.0, 0.0]);
            assert!(
                (lo - lon).abs() < 1e-12 && (la - lat).abs() < 1e-12 && (h - 12.0).abs() < 1e-6
            );
            assert!(g.to_wgs84([100.0, 0.0, 0.0])[0] > lon);
            assert!(g.to_wgs84([0.0, 100.0, 0.0])[1] > lat);
        }
    }

    #[test]
    fn an_exported_plan_imports_back_to_its_scenario_within_a_centimetre() {
        for (lat, lon) in [(0.0, 0.0), (60.0, 10.0), (-33.9, 151.2)] {
            let (s, r) = planned_at(lat, lon);
            let text = serde_json::to_string(&plan_geojson(&s, &r).unwrap()).unwrap();
            let back = scenario_from_geojson(&text).unwrap();
            assert_eq!(back.geo_origin, s.geo_origin);
            assert_eq!(back.tasks.len(), s.tasks.len());
            assert_same_places(&back, &s);
            for k in 0..2 {
                assert!(
                    (back.area_m[k] - s.area_m[k]).abs() < 0.01,
                    "{:?}",
                    back.area_m
                );
            }
        }
    }

    #[test]
    fn zones_and_the_drawn_area_come_back_within_a_centimetre() {
        use hdnf_core::scenario::NoFlyZone;
        for (lat, lon) in [(0.0, 0.0), (60.0, 10.0), (-33.9, 151.2)] {
            let mut s = example_scenario();
            s.geo_origin = Some(GeoOrigin {
                lat_deg: lat,
                lon_deg: lon,
                alt_m: 5.0,
            });
            s.area_polygon_m = Some(vec![
                [0.0, 0.0],
                [3000.0, 0.0],
                [3000.0, 2600.0],
                [0.0, 3000.0],
            ]);
            // Clockwise on purpose: the export turns it counter-clockwise.
            s.no_fly = vec![NoFlyZone {
                id: "fire".into(),
                polygon_m: Some(vec![
                    [900.0, 600.0],
                    [900.0, 1400.0],
                    [1500.0, 1400.0],
                    [1500.0, 600.0],
                ]),
                polygon_deg: None,
                floor_m: 20.0,
                ceiling_m: 300.0,
            }];
            s.tasks.retain(|t| {
                !(880.0..=1520.0).contains(&t.pos_m[0]) || !(580.0..=1420.0).contains(&t.pos_m[1])
            });
            s.tasks
                .retain(|t| t.pos_m[1] <= 3000.0 - 400.0 * t.pos_m[0] / 3000.0);
            s.validate().unwrap();
            let d = builtin(hdnf_core::deploy::DEFAULT_DEPLOYER).unwrap();
            let r = plan(&s, d.as_ref(), &PlanOptions::default(), &mut |_| true).unwrap();
            assert_eq!(r.metrics.no_fly_slots, 0);
            let text = serde_json::to_string(&plan_geojson(&s, &r).unwrap()).unwrap();
            let back = scenario_from_geojson(&text).unwrap();
            let close = |a: &[[f64; 2]], b: &[[f64; 2]]| {
                a.len() == b.len()
                    && a.iter()
                        .zip(b)
                        .all(|(p, q)| (p[0] - q[0]).abs() < 0.01 && (p[1] - q[1]).abs() < 0.01)
            };
            let area = back.area_polygon_m.clone().expect("drawn area");
            assert!(close(&area, s.area_polygon_m.as_ref().unwrap()), "{area:?}");
            assert_eq!(back.no_fly.len(), 1);
            let z = &back.no_fly[0];
            assert_eq!(
                (z.id.as_str(), z.floor_m, z.ceiling_m),
                ("fire", 20.0, 300.0)
            );
            let mut want = s.no_fly[0].polygon_m.clone().unwrap();
            want.reverse(); // counter-clockwise now
            assert!(
                close(z.polygon_m.as_ref().unwrap(), &want),
                "{:?}",
                z.polygon_m
            );
            // The imported scenario plans the same stations.
            let r2 = plan(&back, d.as_ref(), &PlanOptions::default(), &mut |_| true).unwrap();
            assert_eq!(r2.deployment.bs.len(), r.deployment.bs.len());
        }
    }

    #[test]
    fn a_scenario_given_in_wgs84_round_trips_through_its_plans_geojson() {
        for (lat, lon) in [(0.0, 0.0), (60.0, 10.0), (-33.9, 151.2)] {
            // The example scenario, every position and outline in degrees only.
            let mut m = example_scenario();
            m.geo_origin = Some(GeoOrigin {
                lat_deg: lat,
                lon_deg: lon,
                alt_m: 20.0,
            });
            let g = Georef::of_scenario(&m).unwrap();
            let deg = |x: f64, y: f64| {
                let [lo, la, _] = g.to_wgs84([x, y, 0.0]);
                serde_json::json!([la, lo])
            };
            let mut doc = serde_json::to_value(&m).unwrap();
            doc["depot_deg"] = deg(m.depot_m[0], m.depot_m[1]);
            doc.as_object_mut().unwrap().remove("depot_m");
            for (i, t) in m.tasks.iter().enumerate() {
                doc["tasks"][i]["pos_deg"] = deg(t.pos_m[0], t.pos_m[1]);
                doc["tasks"][i].as_object_mut().unwrap().remove("pos_m");
            }
            doc["no_fly"] = serde_json::json!([{"id": "fire", "polygon_deg":
                [deg(2900.0, 2900.0), deg(2990.0, 2900.0), deg(2990.0, 2990.0)]}]);
            let s = Scenario::from_json(&doc.to_string()).unwrap();
            for (a, b) in s.tasks.iter().zip(&m.tasks) {
                assert!(
                    (a.pos_m[0] - b.pos_m[0]).abs() < 0.01
                        && (a.pos_m[1] - b.pos_m[1]).abs() < 0.01
                );
            }
            let d = builtin(hdnf_core::deploy::DEFAULT_DEPLOYER).unwrap();
            let r = plan(&s, d.as_ref(), &PlanOptions::default(), &mut |_| true).unwrap();
            let text = serde_json::to_string(&plan_geojson(&s, &r).unwrap()).unwrap();
            let back = scenario_from_geojson(&text).unwrap();
            assert_same_places(&back, &s);
            // Every station of the export, back in metres, is the plan's.
            let fc: serde_json::Value = serde_json::from_str(&text).unwrap();
            let gb = Georef::of_scenario(&back).unwrap();
            let mut n = 0;
            for f in fc["features"].as_array().unwrap() {
                if f["properties"]["kind"] == "station" && f["properties"]["deployed"] == true {
                    let c = f["geometry"]["coordinates"].as_array().unwrap();
                    let p = gb.to_local(
                        c[0].as_f64().unwrap(),
                        c[1].as_f64().unwrap(),
                        c[2].as_f64().unwrap(),
                    );
                    let q = r.deployment.bs[f["properties"]["index"].as_u64().unwrap() as usize];
                    assert!((0..3).all(|k| (p[k] - q[k]).abs() < 0.01), "{p:?} vs {q:?}");
                    n += 1;
                }
            }
            assert_eq!(n, r.deployment.bs.len());
        }
        // Degrees without an origin, and two positions that disagree, name their field.
        let mut s = example_scenario();
        s.tasks[0].pos_deg = Some([60.0, 10.0]);
        let paths = |s: &Scenario| {
            s.validate()
                .unwrap_err()
                .errors
                .iter()
                .map(|f| f.path.clone())
                .collect::<Vec<_>>()
        };
        assert_eq!(paths(&s), vec!["tasks[0].pos_deg"]);
        s.geo_origin = Some(GeoOrigin {
            lat_deg: 60.0,
            lon_deg: 10.0,
            alt_m: 0.0,
        });
        assert_eq!(paths(&s), vec!["tasks[0].pos_deg"]); // 1 km and more from pos_m
        let mut doc = serde_json::to_value(example_scenario()).unwrap();
        doc["tasks"][3].as_object_mut().unwrap().remove("pos_m");
        let e = Scenario::from_json(&doc.to_string()).unwrap_err();
        assert_eq!(e.errors[0].path, "tasks[3].pos_m");
    }

    #[test]
    fn an_import_names_what_is_missing() {
        let no_payload = r#"{"type": "FeatureCollection", "features": [
            {"type": "Feature", "properties": {"kind": "area"}, "geometry": {"type": "Polygon",
             "coordinates": [[[10, 60], [10.05, 60], [10.05, 60.03], [10, 60.03], [10, 60]]]}},
            {"type": "Feature", "properties": {"kind": "depot"}, "geometry": {"type": "Point", "coordinates": [10.001, 60.001]}},
            {"type": "Feature", "properties": {"kind": "task"}, "geometry": {"type": "Point", "coordinates": [10.02, 60.01]}}]}"#;
        let e = scenario_from_geojson(no_payload).unwrap_err();
        assert_eq!(e.path, "features[2].properties.payload_kg");
        let ok = no_payload.replace(
            r#"{"kind": "task"}"#,
            r#"{"kind": "task", "payload_kg": 1.5}"#,
        );
        let s = scenario_from_geojson(&ok).unwrap();
        // The south-west corner is the origin; 0.05° of longitude at 60° N is about 2.8 km.
        assert!((s.area_m[0] - 2787.0).abs() < 10.0, "{:?}", s.area_m);
        assert_eq!(s.tasks[0].payload_kg, 1.5);
        assert!(scenario_from_geojson(r#"{"type": "Point", "coordinates": [1, 2]}"#).is_err());
        // Bad positions are named, not a crash.
        let short = ok.replace("[10.02, 60.01]", "[10.02]");
        assert!(scenario_from_geojson(&short).is_err());
        let far = ok.replace("[10.001, 60.001]", "[10.001, 95]");
        assert_eq!(
            scenario_from_geojson(&far).unwrap_err().path,
            "features[1].geometry.coordinates"
        );
    }

    #[test]
    fn a_plan_without_origin_is_refused_by_name() {
        let s = example_scenario();
        let r = plan(
            &s,
            builtin("grid").unwrap().as_ref(),
            &PlanOptions::default(),
            &mut |_| true,
        )
        .unwrap();
        let e = plan_geojson(&s, &r).unwrap_err();
        assert!(e.to_string().starts_with("geo_origin"), "{e}");
    }

    /// The example scenario at `(lat, lon)`, planned with the default deployer.
    pub(crate) fn planned_at(lat_deg: f64, lon_deg: f64) -> (Scenario, PlanResult) {
        let mut s = example_scenario();
        s.geo_origin = Some(GeoOrigin {
            lat_deg,
            lon_deg,
            alt_m: 5.0,
        });
        let d = builtin(hdnf_core::deploy::DEFAULT_DEPLOYER).unwrap();
        let r = plan(&s, d.as_ref(), &PlanOptions::default(), &mut |_| true).unwrap();
        (s, r)
    }

    #[test]
    fn the_collection_holds_every_station_route_and_task() {
        let (s, r) = planned_at(37.77, -122.42);
        let fc = plan_geojson(&s, &r).unwrap();
        let kind = |k: &str| {
            fc.features
                .iter()
                .filter(|f| f.properties.as_ref().and_then(|p| p.get("kind")) == Some(&json!(k)))
                .count()
        };
        assert_eq!(kind("area"), 1);
        assert_eq!(kind("depot"), 1);
        assert_eq!(
            kind("station"),
            r.deployment.bs.len() + r.deployment.pruned_bs.len()
        );
        assert_eq!(
            kind("route"),
            r.uavs.iter().filter(|u| u.trajectory.len() >= 2).count()
        );
        assert_eq!(kind("task"), s.tasks.len());
        // Longitude first (RFC 7946): San Francisco is at about −122°, 38°.
        let text = serde_json::to_string(&fc).unwrap();
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let depot = &v["features"][1]["geometry"]["coordinates"];
        assert!((depot[0].as_f64().unwrap() + 122.4).abs() < 0.1, "{depot}");
        assert!((depot[1].as_f64().unwrap() - 37.8).abs() < 0.1, "{depot}");
    }
}
