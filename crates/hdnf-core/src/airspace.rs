//! The drawn disaster area and the no-fly zones of SPEC §2, in the local frame.
//!
//! A no-fly zone is a prism: a simple polygon from `floor_m` to `ceiling_m`. The drawn area is a
//! simple polygon in the ground plane. The planar geometry (point in polygon, distance to a
//! polygon, segment intersection) is the `geo` crate's.
//!
//! How the rules of SPEC §2 reach each stage, each in one place:
//! - the scenario's validation refuses a task or the depot in a zone, a task outside the area,
//!   and invalid polygons ([`outline_problem`]);
//! - the A* never enters a closed node ([`crate::route::closed_nodes`]): a node closer to a zone
//!   than half the longest lattice move, so that no move between two open nodes touches a zone;
//! - Stage One leaves a task that no path of open nodes reaches unassigned, with the reason
//!   [`NO_FLY_REASON`] ([`crate::route::reachable_tasks`]);
//! - every deployer's stations are moved into the area and out of the zones
//!   ([`Airspace::admit`]);
//! - the simulation counts a slot inside a zone as a violation ([`Airspace::zone_at`]).
//!
//! ```
//! use hdnf_core::airspace::Airspace;
//! let a = Airspace::new(
//!     None,
//!     vec![("fire".into(), vec![[100.0, 100.0], [200.0, 100.0], [200.0, 200.0], [100.0, 200.0]], 0.0, 150.0)],
//! );
//! assert_eq!(a.zone_at([150.0, 150.0, 100.0]), Some(0));
//! assert_eq!(a.zone_at([150.0, 150.0, 160.0]), None); // above the ceiling
//! assert!((a.zone_clearance_m([150.0, 250.0, 100.0]) - 50.0).abs() < 1e-9);
//! ```

use geo::{Coord, Distance, Euclidean, Intersects, LineString, Point, Polygon};

use crate::scenario::Scenario;

/// The reason Stage One gives a task that every path reaches only through a no-fly zone.
pub const NO_FLY_REASON: &str = "no_fly";

/// How far a vertex given in degrees may fall outside the area's rectangle, m: a round trip
/// through WGS 84 costs well under a millimetre, and the outline is clamped into the rectangle.
pub const DEG_TOLERANCE_M: f64 = 0.01;

/// One closed airspace.
#[derive(Debug, Clone)]
pub struct Zone {
    /// Its id.
    pub id: String,
    /// Its outline, m.
    pub polygon: Polygon<f64>,
    /// Bottom and top, m.
    pub floor_m: f64,
    /// See `floor_m`.
    pub ceiling_m: f64,
    /// The outline's bounding box.
    pub bbox: Option<geo::Rect<f64>>,
}

/// The drawn area and the zones of one scenario.
#[derive(Debug, Clone, Default)]
pub struct Airspace {
    area: Option<Polygon<f64>>,
    zones: Vec<Zone>,
}

/// The polygon of a ring `[[x, y], ...]` (closed or not).
pub fn ring_polygon(ring: &[[f64; 2]]) -> Polygon<f64> {
    let coords: Vec<Coord<f64>> = ring.iter().map(|p| Coord { x: p[0], y: p[1] }).collect();
    Polygon::new(LineString::new(coords), Vec::new())
}

/// Why a ring is not a simple polygon of positive area (`None` when it is one): two edges that
/// are not neighbours must not meet, and two neighbours meet only at their shared vertex
/// (`geo`'s segment intersection). `geo`'s own `Validation` would do, but it links its whole
/// DE-9IM machinery, which more than doubles the page's WASM.
pub fn outline_problem(ring: &[[f64; 2]]) -> Option<String> {
    use geo::line_intersection::{LineIntersection, line_intersection};
    use geo::{Area, Line};
    let mut pts: Vec<[f64; 2]> = ring.to_vec();
    if pts.len() >= 2 && pts.first() == pts.last() {
        pts.pop();
    }
    let n = pts.len();
    if n < 3 {
        return Some("a polygon needs at least three vertices".to_string());
    }
    let edge = |i: usize| {
        let (a, b) = (pts[i], pts[(i + 1) % n]);
        Line::new(Coord { x: a[0], y: a[1] }, Coord { x: b[0], y: b[1] })
    };
    for i in 0..n {
        if pts[i] == pts[(i + 1) % n] {
            return Some(format!("vertices {i} and {} coincide", (i + 1) % n));
        }
    }
    for i in 0..n {
        for j in (i + 1)..n {
            let neighbours = j == i + 1 || (i == 0 && j == n - 1);
            match line_intersection(edge(i), edge(j)) {
                None => {}
                Some(LineIntersection::SinglePoint { .. }) if neighbours => {}
                Some(_) => {
                    return Some(format!(
                        "not a simple polygon: edges {i} and {j} cross or overlap"
                    ));
                }
            }
        }
    }
    if ring_polygon(&pts).unsigned_area() <= 0.0 {
        return Some("the polygon has no area".to_string());
    }
    None
}

impl Airspace {
    /// An airspace from an area outline and zones `(id, outline, floor_m, ceiling_m)`, m.
    pub fn new(area: Option<Vec<[f64; 2]>>, zones: Vec<(String, Vec<[f64; 2]>, f64, f64)>) -> Self {
        Airspace {
            area: area.map(|r| ring_polygon(&r)),
            zones: zones
                .into_iter()
                .map(|(id, ring, floor_m, ceiling_m)| {
                    let polygon = ring_polygon(&ring);
                    Zone {
                        id,
                        bbox: geo::BoundingRect::bounding_rect(&polygon),
                        polygon,
                        floor_m,
                        ceiling_m,
                    }
                })
                .collect(),
        }
    }

    /// The airspace of a scenario (outlines in degrees through its `geo_origin`).
    pub fn of(s: &Scenario) -> Self {
        Airspace::new(
            s.area_outline_m(),
            s.no_fly
                .iter()
                .filter_map(|z| Some((z.id.clone(), z.outline_m(s)?, z.floor_m, z.ceiling_m)))
                .collect(),
        )
    }

    /// The zones.
    pub fn zones(&self) -> &[Zone] {
        &self.zones
    }

    /// True when there is neither a drawn area nor a zone.
    pub fn is_empty(&self) -> bool {
        self.area.is_none() && self.zones.is_empty()
    }

    /// True when `xy` lies in the drawn area (its boundary included), or there is none.
    pub fn in_area(&self, xy: [f64; 2]) -> bool {
        self.area
            .as_ref()
            .is_none_or(|a| a.intersects(&Point::new(xy[0], xy[1])))
    }

    /// The first zone whose ground outline holds `xy` (boundary included), at any height.
    pub fn zone_under(&self, xy: [f64; 2]) -> Option<usize> {
        let q = Point::new(xy[0], xy[1]);
        self.zones.iter().position(|z| z.polygon.intersects(&q))
    }

    /// The first zone that holds the point `p` (m; boundary included).
    pub fn zone_at(&self, p: [f64; 3]) -> Option<usize> {
        let q = Point::new(p[0], p[1]);
        self.zones
            .iter()
            .position(|z| p[2] >= z.floor_m && p[2] <= z.ceiling_m && z.polygon.intersects(&q))
    }

    /// The first point of the segment `a → b` (sampled every metre, both ends included) that
    /// lies in a zone; `None` when the segment keeps out of every zone at that resolution.
    pub fn segment_entry(&self, a: [f64; 3], b: [f64; 3]) -> Option<[f64; 3]> {
        if self.zones.is_empty() {
            return None;
        }
        let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt();
        let n = (len.ceil() as usize).max(1);
        (0..=n)
            .map(|i| {
                let f = i as f64 / n as f64;
                [
                    a[0] + f * (b[0] - a[0]),
                    a[1] + f * (b[1] - a[1]),
                    a[2] + f * (b[2] - a[2]),
                ]
            })
            .find(|&p| self.zone_at(p).is_some())
    }

    /// The distance from `p` to the nearest zone, m (0 inside one; infinite with none).
    pub fn zone_clearance_m(&self, p: [f64; 3]) -> f64 {
        let q = Point::new(p[0], p[1]);
        self.zones
            .iter()
            .map(|z| {
                let d_xy = Euclidean.distance(&q, &z.polygon);
                let d_z = (z.floor_m - p[2]).max(p[2] - z.ceiling_m).max(0.0);
                d_xy.hypot(d_z)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// The horizontal distance from `xy` to each zone's outline, m (0 inside), in zone order;
    /// where the zone's bounding box lies farther than `within_m`, the distance to the box
    /// instead (a lower bound, above `within_m`).
    pub fn zone_distances_xy(&self, xy: [f64; 2], within_m: f64) -> Vec<f64> {
        let q = Point::new(xy[0], xy[1]);
        self.zones
            .iter()
            .map(|z| {
                let d_box = z.bbox.map_or(0.0, |b| {
                    let dx = (b.min().x - xy[0]).max(xy[0] - b.max().x).max(0.0);
                    let dy = (b.min().y - xy[1]).max(xy[1] - b.max().y).max(0.0);
                    dx.hypot(dy)
                });
                if d_box > within_m {
                    d_box
                } else {
                    Euclidean.distance(&q, &z.polygon)
                }
            })
            .collect()
    }

    /// True when a station may hover at `p`: in the drawn area and in no zone.
    pub fn station_allowed(&self, p: [f64; 3]) -> bool {
        self.in_area([p[0], p[1]]) && self.zone_at(p).is_none()
    }

    /// `q` when a station may hover there; otherwise the nearest allowed point of a 10 m grid
    /// over the area at the heights of `ecsn.alt_m` (10 m apart), searched in rings around `q`;
    /// `q` itself when none is allowed.
    pub fn admit(&self, s: &Scenario, q: [f64; 3]) -> [f64; 3] {
        if self.station_allowed(q) {
            return q;
        }
        const STEP_M: f64 = 10.0;
        let [w, h] = s.area_m;
        let [lo, hi] = s.ecsn.alt_m;
        let heights: Vec<f64> = {
            let n = ((hi - lo) / STEP_M).floor().max(0.0) as usize;
            let mut v: Vec<f64> = (0..=n).map(|i| lo + i as f64 * STEP_M).collect();
            v.push(hi);
            v
        };
        let (nx, ny) = ((w / STEP_M).ceil() as i64, (h / STEP_M).ceil() as i64);
        let (cx, cy) = (
            (q[0] / STEP_M).round() as i64,
            (q[1] / STEP_M).round() as i64,
        );
        let mut best: Option<(f64, [f64; 3])> = None;
        for r in 0..=nx.max(ny) {
            // Every point of ring r lies at least (r − 1)·STEP_M from q horizontally.
            if let Some((d, _)) = best
                && d < ((r - 1).max(0) as f64 * STEP_M).powi(2)
            {
                break;
            }
            for iy in (cy - r)..=(cy + r) {
                for ix in (cx - r)..=(cx + r) {
                    if (ix - cx).abs() != r && (iy - cy).abs() != r {
                        continue;
                    }
                    if ix < 0 || iy < 0 || ix > nx || iy > ny {
                        continue;
                    }
                    let (x, y) = ((ix as f64 * STEP_M).min(w), (iy as f64 * STEP_M).min(h));
                    if !self.in_area([x, y]) {
                        continue;
                    }
                    // The zones over this point, once; then only their floors and ceilings.
                    let at = Point::new(x, y);
                    let over: Vec<&Zone> = self
                        .zones
                        .iter()
                        .filter(|z| z.polygon.intersects(&at))
                        .collect();
                    for &z in &heights {
                        let p = [x, y, z];
                        if over
                            .iter()
                            .any(|zone| z >= zone.floor_m && z <= zone.ceiling_m)
                        {
                            continue;
                        }
                        let d = (x - q[0]).powi(2) + (y - q[1]).powi(2) + (z - q[2]).powi(2);
                        if best.is_none_or(|(b, _)| d < b) {
                            best = Some((d, p));
                        }
                    }
                }
            }
        }
        best.map_or(q, |(_, p)| p)
    }
}

/// The scenario with its rectangle cut down to the drawn area's bounding box (with the depot in
/// it), so that the lattice, the heatmap and the A* span that box (SPEC §2's drawn area); `None`
/// without a drawn area, or when the box is the rectangle already (within 1 m).
///
/// The frame's origin moves to the box's south-west corner. With a `geo_origin`, every position
/// in metres is carried through WGS 84 into the new frame, so that each stays where it is on the
/// Earth (the two ENU frames differ by more than a translation); without one, they are
/// translated. Positions and outlines in degrees are kept as they are.
///
/// ```
/// let mut s = hdnf_core::plan::example_scenario();
/// s.tasks.retain(|t| t.pos_m[0] <= 2000.0 && t.pos_m[1] <= 1500.0);
/// s.area_polygon_m = Some(vec![[0.0, 0.0], [2000.0, 0.0], [2000.0, 1500.0], [0.0, 1500.0]]);
/// let c = hdnf_core::airspace::crop_to_area(&s).unwrap();
/// assert_eq!(c.area_m, [2000.0, 1500.0]);
/// assert!(c.validate().is_ok());
/// ```
pub fn crop_to_area(s: &Scenario) -> Option<Scenario> {
    let ring = s.area_outline_m()?;
    let xs = ring.iter().map(|p| p[0]).chain([s.depot_m[0]]);
    let ys = ring.iter().map(|p| p[1]).chain([s.depot_m[1]]);
    let (x0, x1) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    let (y0, y1) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
        (a.min(y), b.max(y))
    });
    let [w, h] = s.area_m;
    if !(x0.is_finite() && y0.is_finite()) || (x0 < 1.0 && y0 < 1.0 && x1 > w - 1.0 && y1 > h - 1.0)
    {
        return None;
    }
    let old = crate::georef::Georef::of_scenario(s);
    // With a frame on the Earth, the new origin is the WGS 84 point of the box's corner; the new
    // ENU frame is turned a little against the old one (the meridians converge), so the box's
    // corner is found again in the new frame and the origin moved there, twice.
    let mut corner = [x0, y0];
    let mut out = s.clone();
    for _ in 0..3 {
        let new = old.map(|g| {
            let [lon, lat, height] = g.to_wgs84([corner[0], corner[1], 0.0]);
            crate::scenario::GeoOrigin {
                lat_deg: lat,
                lon_deg: lon,
                alt_m: height,
            }
        });
        out = s.clone();
        out.geo_origin = new.or(s.geo_origin);
        let to_new = |p: [f64; 2]| -> [f64; 2] {
            match (old, new) {
                (Some(g), Some(o)) => {
                    let [lon, lat, height] = g.to_wgs84([p[0], p[1], 0.0]);
                    let q = crate::georef::Georef::new(o).to_local(lon, lat, height);
                    [q[0], q[1]]
                }
                _ => [p[0] - x0, p[1] - y0],
            }
        };
        let d = to_new([s.depot_m[0], s.depot_m[1]]);
        out.depot_m = [d[0], d[1], s.depot_m[2]];
        for t in &mut out.tasks {
            t.pos_m = to_new(t.pos_m);
        }
        if let Some(r) = &mut out.area_polygon_m {
            for p in r.iter_mut() {
                *p = to_new(*p);
            }
        }
        for z in &mut out.no_fly {
            if let Some(r) = &mut z.polygon_m {
                for p in r.iter_mut() {
                    *p = to_new(*p);
                }
            }
        }
        let (Some(g), Some(o)) = (old, new) else {
            break;
        };
        let drawn = out.area_outline_m().unwrap_or_default();
        let pts = drawn
            .iter()
            .copied()
            .chain([[out.depot_m[0], out.depot_m[1]]]);
        let (mx, my) = pts.fold((f64::INFINITY, f64::INFINITY), |(a, b), p| {
            (a.min(p[0]), b.min(p[1]))
        });
        if mx.abs() < 1e-6 && my.abs() < 1e-6 {
            break;
        }
        // The corner in the new frame, back in the old one.
        let [lon, lat, height] = crate::georef::Georef::new(o).to_wgs84([mx, my, 0.0]);
        let q = g.to_local(lon, lat, height);
        corner = [q[0], q[1]];
    }
    // The box in the new frame; what the rounding left a hair outside it is put on its edge.
    let drawn = out.area_outline_m().unwrap_or_default();
    let pts = drawn
        .iter()
        .copied()
        .chain([[out.depot_m[0], out.depot_m[1]]]);
    let (mx, my) = pts.fold((0.0f64, 0.0f64), |(a, b), p| (a.max(p[0]), b.max(p[1])));
    out.area_m = [mx.max(1.0), my.max(1.0)];
    let [nw, nh] = out.area_m;
    let snap = |x: f64, hi: f64| {
        if x < 0.0 && x > -DEG_TOLERANCE_M {
            0.0
        } else {
            x.min(hi)
        }
    };
    out.depot_m = [
        snap(out.depot_m[0], nw),
        snap(out.depot_m[1], nh),
        out.depot_m[2],
    ];
    for t in &mut out.tasks {
        t.pos_m = [snap(t.pos_m[0], nw), snap(t.pos_m[1], nh)];
    }
    if let Some(r) = &mut out.area_polygon_m {
        for p in r.iter_mut() {
            *p = [snap(p[0], nw), snap(p[1], nh)];
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: f64, y0: f64, side: f64) -> Vec<[f64; 2]> {
        vec![
            [x0, y0],
            [x0 + side, y0],
            [x0 + side, y0 + side],
            [x0, y0 + side],
        ]
    }

    #[test]
    fn outlines_that_cross_themselves_or_have_no_area_are_named() {
        assert_eq!(outline_problem(&square(0.0, 0.0, 10.0)), None);
        let bowtie = [[0.0, 0.0], [10.0, 10.0], [10.0, 0.0], [0.0, 10.0]];
        assert!(outline_problem(&bowtie).is_some());
        let flat = [[0.0, 0.0], [5.0, 0.0], [10.0, 0.0]];
        assert!(outline_problem(&flat).is_some());
        // A spike that doubles back along its own edge, and a vertex on a far edge.
        let spike = [[0.0, 0.0], [10.0, 0.0], [5.0, 0.0], [5.0, 5.0]];
        assert!(outline_problem(&spike).is_some());
        let touch = [
            [0.0, 0.0],
            [10.0, 0.0],
            [10.0, 10.0],
            [5.0, 0.0],
            [0.0, 10.0],
        ];
        assert!(outline_problem(&touch).is_some());
        // A concave, closed ring is fine.
        let concave = [
            [0.0, 0.0],
            [10.0, 0.0],
            [5.0, 3.0],
            [10.0, 10.0],
            [0.0, 10.0],
            [0.0, 0.0],
        ];
        assert_eq!(outline_problem(&concave), None);
    }

    #[test]
    fn a_crop_keeps_every_place_on_the_earth() {
        use crate::georef::Georef;
        use crate::scenario::GeoOrigin;
        for origin in [
            None,
            Some((0.0, 0.0)),
            Some((60.0, 10.0)),
            Some((-33.9, 151.2)),
        ] {
            let mut s = crate::plan::example_scenario();
            s.geo_origin = origin.map(|(lat_deg, lon_deg)| GeoOrigin {
                lat_deg,
                lon_deg,
                alt_m: 30.0,
            });
            // A triangle in the north-east; the depot stays at (200, 100), so the box reaches it.
            let ring = vec![[800.0, 900.0], [2900.0, 1200.0], [1500.0, 2950.0]];
            let air = Airspace::new(Some(ring.clone()), Vec::new());
            s.tasks.retain(|t| air.in_area(t.pos_m));
            s.area_polygon_m = Some(ring);
            s.no_fly = vec![crate::scenario::NoFlyZone {
                id: "z".into(),
                polygon_m: Some(vec![[1400.0, 1300.0], [1500.0, 1300.0], [1500.0, 1400.0]]),
                polygon_deg: None,
                floor_m: 0.0,
                ceiling_m: 500.0,
            }];
            let zones = Airspace::of(&s);
            s.tasks.retain(|t| zones.zone_under(t.pos_m).is_none());
            s.validate().unwrap();
            let c = crop_to_area(&s).unwrap();
            c.validate().unwrap();
            // The box, up to the turn of the frame (meridian convergence: 0.2 m at most here).
            assert!(
                (c.area_m[0] - 2700.0).abs() < 0.5 && (c.area_m[1] - 2850.0).abs() < 0.5,
                "{:?}",
                c.area_m
            );
            let place = |sc: &crate::scenario::Scenario, p: [f64; 2]| match Georef::of_scenario(sc)
            {
                Some(g) => {
                    let [lon, lat, _] = g.to_wgs84([p[0], p[1], 0.0]);
                    Georef::of_scenario(&s)
                        .unwrap()
                        .to_local(lon, lat, s.geo_origin.unwrap().alt_m)
                }
                None => [p[0] + 200.0, p[1] + 100.0, 0.0],
            };
            for (a, b) in c.tasks.iter().zip(&s.tasks) {
                let q = place(&c, a.pos_m);
                assert!(
                    (q[0] - b.pos_m[0]).abs() < 0.01 && (q[1] - b.pos_m[1]).abs() < 0.01,
                    "{origin:?}: {q:?} vs {:?}",
                    b.pos_m
                );
            }
            let z = c.no_fly[0].polygon_m.as_ref().unwrap()[0];
            let q = place(&c, z);
            assert!((q[0] - 1400.0).abs() < 0.01 && (q[1] - 1300.0).abs() < 0.01);
            assert!(
                c.depot_m[0].abs() < 0.01 && c.depot_m[1].abs() < 0.01,
                "{:?}",
                c.depot_m
            );
            assert!(crop_to_area(&c).is_none(), "cropped once");
        }
    }

    #[test]
    fn admit_moves_a_station_out_of_a_zone_and_into_the_area() {
        let mut s = crate::plan::example_scenario();
        s.area_m = [1000.0, 1000.0];
        s.ecsn.alt_m = [30.0, 200.0];
        let a = Airspace::new(
            Some(vec![[0.0, 0.0], [1000.0, 0.0], [0.0, 1000.0]]),
            vec![("z".into(), square(100.0, 100.0, 200.0), 0.0, 2000.0)],
        );
        let p = a.admit(&s, [150.0, 200.0, 100.0]);
        assert!(a.station_allowed(p));
        assert!(
            (p[0] - 90.0).abs() < 1e-9 && (p[1] - 200.0).abs() < 1e-9,
            "{p:?}"
        );
        let p = a.admit(&s, [900.0, 900.0, 100.0]); // outside the triangle
        assert!(
            a.station_allowed(p) && p[0] + p[1] <= 1000.0 + 1e-9,
            "{p:?}"
        );
        assert_eq!(a.admit(&s, [500.0, 400.0, 100.0]), [500.0, 400.0, 100.0]);
    }
}
