//! The plan as QGroundControl missions (the `.plan` JSON format of QGroundControl's developer
//! guide: `fileType: "Plan"`, `version` 1, a `mission` of version 2 whose `items` are
//! `SimpleItem`s with a MAV_CMD number, a frame and seven params).
//!
//! One mission per vehicle:
//! - a delivery UAV: `NAV_TAKEOFF` (22) to the top of its first climb over the depot, then a
//!   `NAV_WAYPOINT` (16) at every node of its flown trajectory, at the flown altitude, with a
//!   `NAV_DELAY` (93) where it waits (for a window, or to serve), then `NAV_LAND` (21) at the
//!   depot;
//! - a station UAV: `NAV_TAKEOFF` to its hover altitude, a waypoint at its hover point,
//!   `NAV_LOITER_TIME` (19) there until the last delivery UAV is back, then
//!   `NAV_RETURN_TO_LAUNCH` (20). With no-fly zones, it flies out along a lattice path round
//!   them ([`hdnf_core::route::clear_path`]), loiters, flies the same path back and lands
//!   (`NAV_LAND`) where it took off.
//!
//! The no-fly zones that span every flown altitude are the plan's exclusion geofence polygons
//! ([`fenced_zones`]).
//!
//! Positions use frame 3 (`MAV_FRAME_GLOBAL_RELATIVE_ALT`): latitude and longitude on WGS 84,
//! altitude in metres above the launch point, the depot. `plannedHomePosition` is the depot, its
//! altitude the height above the ellipsoid (`geo_origin.alt_m` plus the depot's z).

use hdnf_core::plan::PlanResult;
use hdnf_core::scenario::Scenario;
use serde_json::{Value, json};

use crate::{GeoError, Georef};

/// MAV_CMD numbers used here.
pub mod cmd {
    /// MAV_CMD_NAV_WAYPOINT.
    pub const WAYPOINT: u32 = 16;
    /// MAV_CMD_NAV_LOITER_TIME.
    pub const LOITER_TIME: u32 = 19;
    /// MAV_CMD_NAV_RETURN_TO_LAUNCH.
    pub const RETURN_TO_LAUNCH: u32 = 20;
    /// MAV_CMD_NAV_LAND.
    pub const LAND: u32 = 21;
    /// MAV_CMD_NAV_TAKEOFF.
    pub const TAKEOFF: u32 = 22;
    /// MAV_CMD_NAV_DELAY.
    pub const DELAY: u32 = 93;
}

/// MAV_FRAME_MISSION: an item without a position.
const FRAME_MISSION: u32 = 2;
/// MAV_FRAME_GLOBAL_RELATIVE_ALT.
const FRAME_RELATIVE_ALT: u32 = 3;

struct Items {
    g: Georef,
    home_z: f64,
    items: Vec<Value>,
}

impl Items {
    fn push(&mut self, command: u32, frame: u32, params: [Value; 7]) {
        let altitude = params[6].clone();
        self.items.push(json!({
            "AMSLAltAboveTerrain": null,
            "Altitude": altitude,
            "AltitudeMode": 1,
            "autoContinue": true,
            "command": command,
            "doJumpId": self.items.len() + 1,
            "frame": frame,
            "params": params,
            "type": "SimpleItem",
        }));
    }

    /// An item at the local point `p`: params 5–7 are latitude, longitude, relative altitude.
    fn at(&mut self, command: u32, p: [f64; 3], first: [Value; 4]) {
        let [lon, lat, _] = self.g.to_wgs84([p[0], p[1], 0.0]);
        let [a, b, c, d] = first;
        self.push(
            command,
            FRAME_RELATIVE_ALT,
            [
                a,
                b,
                c,
                d,
                json!(lat),
                json!(lon),
                json!(p[2] - self.home_z),
            ],
        );
    }

    fn plan(self, s: &Scenario) -> Value {
        let [lon, lat, h] = self.g.to_wgs84(s.depot_m);
        let polygons: Vec<Value> = fenced_zones(s)
            .into_iter()
            .map(|ring| {
                let pts: Vec<Value> = ring
                    .iter()
                    .map(|p| {
                        let [lon, lat, _] = self.g.to_wgs84([p[0], p[1], 0.0]);
                        json!([lat, lon])
                    })
                    .collect();
                json!({"inclusion": false, "polygon": pts, "version": 1})
            })
            .collect();
        json!({
            "fileType": "Plan",
            "version": 1,
            "groundStation": "QGroundControl",
            "geoFence": {"circles": [], "polygons": polygons, "version": 2},
            "rallyPoints": {"points": [], "version": 2},
            "mission": {
                "version": 2,
                "firmwareType": 12,
                "vehicleType": 2,
                "globalPlanAltitudeMode": 1,
                "cruiseSpeed": s.fleet.speed_mps,
                "hoverSpeed": s.fleet.speed_mps,
                "plannedHomePosition": [lat, lon, h],
                "items": self.items,
            },
        })
    }
}

/// The outlines (m) of the no-fly zones that a geofence may hold: a QGroundControl fence polygon
/// has no floor or ceiling, so only the zones that span every altitude a UAV flies at (floor at
/// the ground, ceiling at or above the lattice's top) become exclusion fences; the others are
/// kept out of by the routes alone (a fence would forbid flying over or under them).
pub fn fenced_zones(s: &Scenario) -> Vec<Vec<[f64; 2]>> {
    s.no_fly
        .iter()
        .filter(|z| z.floor_m <= 0.0 && z.ceiling_m >= s.h_max_m())
        .filter_map(|z| z.outline_m(s))
        .collect()
}

const NONE4: fn() -> [Value; 4] = || [json!(0), json!(0), json!(0), Value::Null];

/// The missions of a plan, each with its file name: `delivery-K.plan` for every delivery UAV
/// that flies, `station-K.plan` for every deployed station.
pub fn qgc_plans(s: &Scenario, r: &PlanResult) -> Result<Vec<(String, Value)>, GeoError> {
    let g = crate::georef(s)?;
    let home_z = s.depot_m[2];
    let mut out = Vec::new();
    let end_s = r
        .uavs
        .iter()
        .filter_map(|u| u.trajectory.last().map(|p| p[3]))
        .fold(0.0f64, f64::max);
    for u in &r.uavs {
        let t = &u.trajectory;
        if t.len() < 2 {
            continue;
        }
        let same_xy = |a: &[f64; 4], b: &[f64; 4]| a[0] == b[0] && a[1] == b[1];
        // The top of the first climb over the depot, and the top of the last descent.
        let a = t.iter().take_while(|p| same_xy(p, &t[0])).count() - 1;
        let last = t.len() - 1;
        let b = last - t.iter().rev().take_while(|p| same_xy(p, &t[last])).count() + 1;
        let mut it = Items {
            g,
            home_z,
            items: Vec::new(),
        };
        it.at(cmd::TAKEOFF, [t[a][0], t[a][1], t[a][2]], NONE4());
        let mut prev = t[a];
        for &q in &t[(a + 1)..=b.max(a + 1).min(last)] {
            if q[0] == prev[0] && q[1] == prev[1] && q[2] == prev[2] {
                let wait_s = q[3] - prev[3];
                if wait_s > 0.0 {
                    it.push(
                        cmd::DELAY,
                        FRAME_MISSION,
                        [
                            json!(wait_s),
                            json!(-1),
                            json!(-1),
                            json!(-1),
                            json!(0),
                            json!(0),
                            json!(0),
                        ],
                    );
                }
            } else {
                it.at(cmd::WAYPOINT, [q[0], q[1], q[2]], NONE4());
            }
            prev = q;
        }
        it.at(cmd::LAND, [t[last][0], t[last][1], home_z], NONE4());
        out.push((format!("delivery-{}.plan", u.id), it.plan(s)));
    }
    for (k, q) in r.deployment.bs.iter().enumerate() {
        let mut it = Items {
            g,
            home_z,
            items: Vec::new(),
        };
        let loiter = [json!(end_s.ceil()), json!(0), json!(0), Value::Null];
        if let Some(path) = hdnf_core::route::clear_path(s, [s.depot_m[0], s.depot_m[1]], *q)
            && path.len() >= 2
        {
            // With no-fly zones, out and back along a lattice path round them, and a landing
            // where it took off (a return to launch would fly straight).
            let ground = path[0];
            it.at(cmd::TAKEOFF, [ground[0], ground[1], path[1][2]], NONE4());
            for p in &path[1..] {
                it.at(cmd::WAYPOINT, *p, NONE4());
            }
            it.at(cmd::LOITER_TIME, *q, loiter);
            for p in path[1..path.len() - 1].iter().rev() {
                it.at(cmd::WAYPOINT, *p, NONE4());
            }
            it.at(cmd::LAND, [ground[0], ground[1], home_z], NONE4());
            out.push((format!("station-{k}.plan"), it.plan(s)));
            continue;
        }
        it.at(cmd::TAKEOFF, [s.depot_m[0], s.depot_m[1], q[2]], NONE4());
        it.at(cmd::WAYPOINT, *q, NONE4());
        it.at(
            cmd::LOITER_TIME,
            *q,
            [json!(end_s.ceil()), json!(0), json!(0), Value::Null],
        );
        it.push(
            cmd::RETURN_TO_LAUNCH,
            FRAME_MISSION,
            [
                json!(0),
                json!(0),
                json!(0),
                json!(0),
                json!(0),
                json!(0),
                json!(0),
            ],
        );
        out.push((format!("station-{k}.plan"), it.plan(s)));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn with_a_no_fly_zone_every_mission_keeps_out_of_it() {
        use hdnf_core::airspace::Airspace;
        use hdnf_core::plan::{PlanOptions, plan};
        use hdnf_core::scenario::NoFlyZone;
        let (mut s, _) = crate::tests::planned_at(60.0, 10.0);
        // A tall zone next to the depot, across the way to most hover points.
        s.no_fly = vec![NoFlyZone {
            id: "fire".into(),
            polygon_m: Some(vec![
                [400.0, 0.0],
                [700.0, 0.0],
                [700.0, 1800.0],
                [400.0, 1800.0],
            ]),
            polygon_deg: None,
            floor_m: 0.0,
            ceiling_m: 2000.0,
        }];
        s.tasks
            .retain(|t| !(380.0..=720.0).contains(&t.pos_m[0]) || t.pos_m[1] > 1820.0);
        s.validate().unwrap();
        let d = hdnf_core::deploy::builtin(hdnf_core::deploy::DEFAULT_DEPLOYER).unwrap();
        let r = plan(&s, d.as_ref(), &PlanOptions::default(), &mut |_| true).unwrap();
        let g = crate::georef(&s).unwrap();
        let air = Airspace::of(&s);
        let plans = qgc_plans(&s, &r).unwrap();
        let mut detours = 0;
        for (name, p) in &plans {
            let items = p["mission"]["items"].as_array().unwrap();
            let pts: Vec<[f64; 3]> = items
                .iter()
                .filter(|i| i["frame"] == 3)
                .map(|i| {
                    let q = i["params"].as_array().unwrap();
                    let (lat, lon, alt) = (
                        q[4].as_f64().unwrap(),
                        q[5].as_f64().unwrap(),
                        q[6].as_f64().unwrap(),
                    );
                    let [x, y] = g.ground_xy([lat, lon]);
                    [x, y, alt + s.depot_m[2]]
                })
                .collect();
            for w in pts.windows(2) {
                let p = air.segment_entry(w[0], w[1]);
                assert_eq!(p, None, "{name} flies through the zone");
            }
            if name.starts_with("station") {
                assert_eq!(items.last().unwrap()["command"], cmd::LAND, "{name}");
                detours += usize::from(pts.len() > 4);
            }
        }
        assert!(detours > 0, "no station mission goes round the zone");
        // The zone spans every altitude, so it is each plan's exclusion fence.
        for (name, p) in &plans {
            let fence = p["geoFence"]["polygons"].as_array().unwrap();
            assert_eq!(fence.len(), 1, "{name}");
            assert_eq!(fence[0]["inclusion"], false);
            assert_eq!(fence[0]["polygon"].as_array().unwrap().len(), 4);
        }
    }

    #[test]
    fn every_vehicle_gets_a_mission_from_takeoff_to_landing() {
        let (s, r) = crate::tests::planned_at(60.0, 10.0);
        let plans = qgc_plans(&s, &r).unwrap();
        let flying = r.uavs.iter().filter(|u| u.trajectory.len() >= 2).count();
        assert_eq!(plans.len(), flying + r.deployment.bs.len());
        for (name, p) in &plans {
            let items = p["mission"]["items"].as_array().unwrap();
            assert_eq!(items[0]["command"], cmd::TAKEOFF, "{name}");
            let last = items.last().unwrap()["command"].as_u64().unwrap() as u32;
            let want = if name.starts_with("delivery") {
                cmd::LAND
            } else {
                cmd::RETURN_TO_LAUNCH
            };
            assert_eq!(last, want, "{name}");
            for (i, item) in items.iter().enumerate() {
                assert_eq!(item["doJumpId"], i + 1, "{name}");
                assert_eq!(item["params"].as_array().unwrap().len(), 7, "{name}");
            }
        }
        // A delivery UAV that waits at a task has a delay.
        let waits = plans
            .iter()
            .flat_map(|(_, p)| p["mission"]["items"].as_array().unwrap().clone())
            .filter(|i| i["command"] == cmd::DELAY)
            .count();
        assert!(waits > 0);
    }
}
