//! No-fly zones and the drawn area through the whole pipeline (SPEC §2): plans that fly round
//! the zones with no violation, stations outside them and inside the area, a task behind a
//! closed corridor left unassigned with its reason, and the fields' errors.

use hdnf_core::airspace::{Airspace, NO_FLY_REASON};
use hdnf_core::deploy;
use hdnf_core::plan::{PlanOptions, example_scenario, plan};
use hdnf_core::scenario::{NoFlyZone, Scenario};

fn zone(id: &str, ring: Vec<[f64; 2]>, floor_m: f64, ceiling_m: f64) -> NoFlyZone {
    NoFlyZone {
        id: id.to_string(),
        polygon_m: Some(ring),
        polygon_deg: None,
        floor_m,
        ceiling_m,
    }
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<[f64; 2]> {
    vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
}

/// Every point of every flown trajectory, every metre, lies outside every zone.
fn assert_clear(s: &Scenario, r: &hdnf_core::plan::PlanResult) {
    let air = Airspace::of(s);
    for u in &r.uavs {
        assert_eq!(u.no_fly_slots, 0, "UAV {} has slots in a zone", u.id);
        for w in u.trajectory.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len =
                ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt();
            let n = (len.ceil() as usize).max(1);
            for i in 0..=n {
                let f = i as f64 / n as f64;
                let p = [
                    a[0] + f * (b[0] - a[0]),
                    a[1] + f * (b[1] - a[1]),
                    a[2] + f * (b[2] - a[2]),
                ];
                assert_eq!(
                    air.zone_at(p),
                    None,
                    "UAV {} flies through a zone at {p:?}",
                    u.id
                );
            }
        }
    }
    assert_eq!(r.metrics.no_fly_slots, 0);
    for q in r.deployment.bs.iter().chain(&r.deployment.initial_bs) {
        assert!(
            air.station_allowed(*q),
            "station at {q:?} is in a zone or outside the area"
        );
    }
}

/// The example scenario with three zones that lie across its routes, and a drawn area, with
/// the tasks inside a zone or outside the area taken out.
fn zoned() -> Scenario {
    let mut s = example_scenario();
    s.no_fly = vec![
        zone("fire", rect(900.0, 600.0, 1500.0, 1400.0), 0.0, 2000.0),
        zone(
            "helipad",
            vec![[2000.0, 2000.0], [2600.0, 2100.0], [2200.0, 2700.0]],
            0.0,
            120.0,
        ),
        zone("crane", rect(400.0, 1800.0, 700.0, 2600.0), 40.0, 2000.0),
    ];
    s.area_polygon_m = Some(vec![
        [0.0, 0.0],
        [3000.0, 0.0],
        [3000.0, 2400.0],
        [1500.0, 3000.0],
        [0.0, 2400.0],
    ]);
    let air = Airspace::of(&s);
    s.tasks
        .retain(|t| air.zone_under(t.pos_m).is_none() && air.in_area(t.pos_m));
    s.validate().expect("valid");
    s
}

#[test]
fn plans_with_zones_have_no_violation_and_no_station_in_a_zone() {
    let s = zoned();
    assert!(s.tasks.len() >= 20, "{} tasks left", s.tasks.len());
    for name in ["mincover", "greedy3d", "grid"] {
        let d = deploy::builtin(name).expect("builtin");
        let r = plan(&s, d.as_ref(), &PlanOptions::default(), &mut |_| true).expect("plan");
        assert_clear(&s, &r);
        let flown: usize = r.uavs.iter().map(|u| u.tasks.len()).sum();
        assert_eq!(flown + r.unassigned.len(), s.tasks.len());
        // Every task here is reachable round the zones, or over the helipad's 120 m.
        assert!(
            r.unassigned.iter().all(|u| u.reason != NO_FLY_REASON),
            "{name}: {:?}",
            r.unassigned
        );
        // (The uniform grid serves few tasks with or without zones: 0.07 on this scenario.)
        if name != "grid" {
            assert_eq!(r.metrics.success_rate, 1.0, "{name}");
        }
    }
}

#[test]
fn a_task_behind_a_closed_corridor_is_unassigned_with_its_reason() {
    let mut s = example_scenario();
    // A wall from the west edge to the east edge, above the lattice's top, north of the depot:
    // every task north of it is cut off; those south of it are not.
    s.no_fly = vec![zone("wall", rect(0.0, 1490.0, 3000.0, 1510.0), 0.0, 2000.0)];
    let air = Airspace::of(&s);
    s.tasks.retain(|t| air.zone_under(t.pos_m).is_none());
    s.validate().expect("valid");
    let north: Vec<u64> = s
        .tasks
        .iter()
        .filter(|t| t.pos_m[1] > 1510.0)
        .map(|t| t.id)
        .collect();
    assert!(!north.is_empty());
    let d = deploy::builtin("mincover").expect("builtin");
    let r = plan(&s, d.as_ref(), &PlanOptions::default(), &mut |_| true).expect("plan");
    assert_clear(&s, &r);
    for id in &north {
        let u = r.unassigned.iter().find(|u| u.id == *id);
        assert_eq!(
            u.map(|u| u.reason.as_str()),
            Some(NO_FLY_REASON),
            "task {id}"
        );
        assert!(r.uavs.iter().all(|u| !u.tasks.contains(id)));
    }
    assert!(
        r.metrics.completed > 0,
        "the tasks south of the wall are flown"
    );
    // Strict Stage One refuses the plan, naming a task and the reason.
    let strict = PlanOptions {
        strict: true,
        ..PlanOptions::default()
    };
    let e = plan(&s, d.as_ref(), &strict, &mut |_| true).expect_err("strict");
    assert!(e.to_string().contains(NO_FLY_REASON), "{e}");

    // The same wall with a ceiling under the lattice's top is flown over.
    s.no_fly[0].ceiling_m = 120.0;
    let r = plan(&s, d.as_ref(), &PlanOptions::default(), &mut |_| true).expect("plan");
    assert_clear(&s, &r);
    assert!(
        r.unassigned.iter().all(|u| u.reason != NO_FLY_REASON),
        "{:?}",
        r.unassigned
    );
    let crossed = r.uavs.iter().any(|u| {
        u.trajectory
            .windows(2)
            .any(|w| (w[0][1] - 1500.0) * (w[1][1] - 1500.0) <= 0.0 && w[0][2] > 120.0)
    });
    assert!(crossed, "some UAV crosses the wall above its ceiling");
}

#[test]
fn bad_zones_and_areas_name_their_field() {
    let base = example_scenario();
    let errors = |s: &Scenario| -> Vec<String> {
        s.validate()
            .err()
            .map(|e| e.errors.iter().map(|f| f.path.clone()).collect())
            .unwrap_or_default()
    };
    let t0 = base.tasks[0].pos_m;
    let mut s = base.clone();
    s.no_fly = vec![zone(
        "on-task",
        rect(t0[0] - 5.0, t0[1] - 5.0, t0[0] + 5.0, t0[1] + 5.0),
        0.0,
        500.0,
    )];
    assert_eq!(errors(&s), vec!["tasks[0].pos_m"]);
    let mut s = base.clone();
    s.no_fly = vec![zone(
        "bowtie",
        vec![[0.0, 0.0], [10.0, 10.0], [10.0, 0.0], [0.0, 10.0]],
        0.0,
        500.0,
    )];
    assert_eq!(errors(&s), vec!["no_fly[0].polygon_m"]);
    let mut s = base.clone();
    s.no_fly = vec![zone("low", rect(10.0, 10.0, 20.0, 20.0), 300.0, 200.0)];
    assert_eq!(errors(&s), vec!["no_fly[0].ceiling_m"]);
    let mut s = base.clone();
    s.no_fly = vec![zone("depot", rect(150.0, 50.0, 250.0, 150.0), 0.0, 500.0)];
    assert_eq!(errors(&s), vec!["depot_m"]);
    let mut s = base.clone();
    s.no_fly = vec![
        zone("a", rect(10.0, 10.0, 20.0, 20.0), 0.0, 500.0),
        zone("a", rect(30.0, 10.0, 40.0, 20.0), 0.0, 500.0),
    ];
    assert_eq!(errors(&s), vec!["no_fly[1].id"]);
    let mut s = base.clone();
    s.no_fly = vec![NoFlyZone {
        polygon_m: None,
        polygon_deg: Some(vec![[0.0, 0.0], [0.0, 0.01], [0.01, 0.0]]),
        ..zone("deg", vec![], 0.0, 500.0)
    }];
    assert_eq!(errors(&s), vec!["no_fly[0].polygon_deg"]);
    let mut s = base.clone();
    s.area_polygon_m = Some(vec![[0.0, 0.0], [1500.0, 0.0], [0.0, 1500.0]]);
    let outside: Vec<String> = s
        .tasks
        .iter()
        .enumerate()
        .filter(|(_, t)| t.pos_m[0] + t.pos_m[1] > 1500.0)
        .map(|(i, _)| format!("tasks[{i}].pos_m"))
        .collect();
    assert!(!outside.is_empty());
    assert_eq!(errors(&s), outside);
    let mut s = base.clone();
    s.area_polygon_m = Some(vec![[0.0, 0.0], [4000.0, 0.0], [0.0, 1500.0]]);
    assert_eq!(errors(&s), vec!["area_polygon_m[1][0]"]);
    // A deployment given by hand may not put a station in a zone.
    let mut s = base.clone();
    s.no_fly = vec![zone("z", rect(1000.0, 1000.0, 1200.0, 1200.0), 0.0, 500.0)];
    s.tasks.retain(|t| {
        !(1000.0..=1200.0).contains(&t.pos_m[0]) || !(1000.0..=1200.0).contains(&t.pos_m[1])
    });
    let d = hdnf_core::scenario::Deployment {
        bs: vec![[500.0, 500.0, 100.0], [1100.0, 1100.0, 100.0]],
    };
    let e = d.validate(&s).expect_err("in a zone");
    assert_eq!(
        e.errors.iter().map(|f| f.path.as_str()).collect::<Vec<_>>(),
        vec!["bs[1]"]
    );
}

#[test]
fn a_scenario_in_degrees_plans_like_the_same_one_in_metres() {
    let mut m = zoned();
    m.geo_origin = Some(hdnf_core::scenario::GeoOrigin {
        lat_deg: -33.9,
        lon_deg: 18.4,
        alt_m: 10.0,
    });
    let g = hdnf_core::georef::Georef::of_scenario(&m).expect("origin");
    let deg = |ring: &[[f64; 2]]| -> Vec<[f64; 2]> {
        ring.iter()
            .map(|p| {
                let [lon, lat, _] = g.to_wgs84([p[0], p[1], 0.0]);
                [lat, lon]
            })
            .collect()
    };
    let mut d = m.clone();
    d.area_polygon_deg = d.area_polygon_m.take().map(|r| deg(&r));
    for z in &mut d.no_fly {
        z.polygon_deg = z.polygon_m.take().map(|r| deg(&r));
    }
    d.validate().expect("valid");
    let back = d.area_outline_m().expect("area");
    for (a, b) in back.iter().zip(m.area_polygon_m.as_ref().expect("area")) {
        assert!(
            (a[0] - b[0]).abs() < 0.01 && (a[1] - b[1]).abs() < 0.01,
            "{a:?} vs {b:?}"
        );
    }
    let dep = deploy::builtin("greedy3d").expect("builtin");
    let rm = plan(&m, dep.as_ref(), &PlanOptions::default(), &mut |_| true).expect("plan");
    let rd = plan(&d, dep.as_ref(), &PlanOptions::default(), &mut |_| true).expect("plan");
    assert_clear(&d, &rd);
    assert_eq!(rm.deployment.bs.len(), rd.deployment.bs.len());
    assert_eq!(rm.metrics.completed, rd.metrics.completed);
}
