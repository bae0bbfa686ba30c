//! The local ENU frame of a scenario on the WGS 84 ellipsoid (SPEC §2's `geo_origin`).
//!
//! The geodesy is `map_3d`'s (WGS 84, ENU ↔ ECEF ↔ geodetic), not hand-written formulas. It lives
//! in the domain crate because a scenario may give its drawn area and no-fly zones in degrees
//! (`area_polygon_deg`, `no_fly[].polygon_deg`), and every stage reads them in metres.
//!
//! ```
//! use hdnf_core::georef::Georef;
//! use hdnf_core::scenario::GeoOrigin;
//! let g = Georef::new(GeoOrigin { lat_deg: 60.0, lon_deg: 10.0, alt_m: 50.0 });
//! let [lon, lat, h] = g.to_wgs84([1000.0, 0.0, 100.0]);
//! assert!(lon > 10.0 && (lat - 60.0).abs() < 1e-3 && (h - 150.0).abs() < 0.2);
//! let back = g.to_local(lon, lat, h);
//! assert!((back[0] - 1000.0).abs() < 1e-6 && back[1].abs() < 1e-6);
//! ```

use crate::scenario::{GeoOrigin, Scenario};

/// The local frame of SPEC §1 at a point of the WGS 84 ellipsoid: x east, y north, z up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Georef {
    origin: GeoOrigin,
}

impl Georef {
    /// The frame at `origin`.
    pub fn new(origin: GeoOrigin) -> Self {
        Georef { origin }
    }

    /// The frame of a scenario, if it has a `geo_origin`.
    pub fn of_scenario(s: &Scenario) -> Option<Self> {
        s.geo_origin.map(Georef::new)
    }

    /// The origin.
    pub fn origin(&self) -> GeoOrigin {
        self.origin
    }

    /// `[lon_deg, lat_deg, height_m]` of the local point `[x, y, z]` (m).
    pub fn to_wgs84(&self, p: [f64; 3]) -> [f64; 3] {
        let o = self.origin;
        let (lat, lon, h) = map_3d::enu2geodetic(
            p[0],
            p[1],
            p[2],
            o.lat_deg.to_radians(),
            o.lon_deg.to_radians(),
            o.alt_m,
            map_3d::Ellipsoid::WGS84,
        );
        [lon.to_degrees(), lat.to_degrees(), h]
    }

    /// The local point `[x, y, z]` (m) of a WGS 84 position.
    pub fn to_local(&self, lon_deg: f64, lat_deg: f64, height_m: f64) -> [f64; 3] {
        let o = self.origin;
        let (e, n, u) = map_3d::geodetic2enu(
            lat_deg.to_radians(),
            lon_deg.to_radians(),
            height_m,
            o.lat_deg.to_radians(),
            o.lon_deg.to_radians(),
            o.alt_m,
            map_3d::Ellipsoid::WGS84,
        );
        [e, n, u]
    }

    /// The local ground point `[x, y]` (m) of `[lat_deg, lon_deg]` (SPEC §2's `pos_deg`
    /// order), on the origin's height.
    pub fn ground_xy(&self, lat_lon_deg: [f64; 2]) -> [f64; 2] {
        let p = self.to_local(lat_lon_deg[1], lat_lon_deg[0], self.origin.alt_m);
        [p[0], p[1]]
    }
}
