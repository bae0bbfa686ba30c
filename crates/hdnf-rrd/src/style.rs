//! Colours and sizes of the recording (sizes in UI points, so they read the same at any zoom).

/// An sRGB colour.
pub(crate) type Rgb = [u8; 3];

pub(crate) const AREA: Rgb = [200, 200, 200];
pub(crate) const DEPOT: Rgb = [255, 255, 255];
pub(crate) const TASK: Rgb = [255, 200, 0];
/// A station that the backhaul joins to the depot.
pub(crate) const STATION: Rgb = [0, 180, 255];
/// A station with no backhaul path to the depot.
pub(crate) const STATION_CUT: Rgb = [140, 140, 140];
pub(crate) const BACKHAUL: Rgb = [0, 120, 220];
pub(crate) const PRUNED: Rgb = [110, 110, 110];
pub(crate) const DELIVERED: Rgb = [44, 200, 44];
pub(crate) const FAILED: Rgb = [255, 0, 255];
pub(crate) const UNASSIGNED: Rgb = [90, 90, 90];
pub(crate) const THRESHOLD: Rgb = [230, 60, 60];
/// Ground cells with `S < Γ_ctrl`.
pub(crate) const OUTAGE: Rgb = [150, 20, 20];

pub(crate) const R_DEPOT: f32 = 8.0;
pub(crate) const R_TASK: f32 = 5.0;
pub(crate) const R_DELIVERY: f32 = 7.0;
pub(crate) const R_STATION: f32 = 7.0;
pub(crate) const R_UAV: f32 = 6.0;
pub(crate) const R_LINE: f32 = 1.0;
pub(crate) const R_PATH: f32 = 0.75;
pub(crate) const R_TRAIL: f32 = 1.75;

/// The span above Γ_ctrl that the coverage colour map spreads over, dB.
pub(crate) const COVERAGE_SPAN_DB: f64 = 30.0;

/// One colour per delivery UAV (cycled), none of them the outage or failure colour.
pub(crate) fn uav(i: usize) -> Rgb {
    const P: [Rgb; 10] = [
        [31, 119, 180],
        [255, 127, 14],
        [148, 103, 189],
        [23, 190, 207],
        [188, 189, 34],
        [140, 86, 75],
        [227, 119, 194],
        [127, 127, 127],
        [174, 199, 232],
        [255, 187, 120],
    ];
    P[i % P.len()]
}

/// `c` at 55 % brightness (a UAV's whole path, under its brighter trail).
pub(crate) fn dim(c: Rgb) -> Rgb {
    c.map(|v| (v as f64 * 0.55).round() as u8)
}

/// The coverage colour of a ground SINR `db` against the threshold `gamma_db`: [`OUTAGE`] below
/// it (or when not finite), else a dark-blue → green → yellow ramp over
/// `[Γ, Γ + COVERAGE_SPAN_DB]`.
pub(crate) fn coverage(db: f64, gamma_db: f64) -> Rgb {
    if db.is_nan() || db < gamma_db {
        return OUTAGE;
    }
    const STOPS: [Rgb; 5] = [
        [68, 1, 84],
        [59, 82, 139],
        [33, 145, 140],
        [94, 201, 98],
        [253, 231, 37],
    ];
    let f = ((db - gamma_db) / COVERAGE_SPAN_DB).clamp(0.0, 1.0) * (STOPS.len() - 1) as f64;
    let i = (f.floor() as usize).min(STOPS.len() - 2);
    let u = f - i as f64;
    let mix = |a: u8, b: u8| {
        (a as f64 + u * (b as f64 - a as f64))
            .round()
            .clamp(0.0, 255.0) as u8
    };
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    [mix(a[0], b[0]), mix(a[1], b[1]), mix(a[2], b[2])]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coverage_ramp() {
        assert_eq!(coverage(13.9, 14.0), OUTAGE);
        assert_eq!(coverage(f64::NAN, 14.0), OUTAGE);
        assert_eq!(coverage(f64::NEG_INFINITY, 14.0), OUTAGE);
        assert_eq!(coverage(14.0, 14.0), [68, 1, 84]);
        assert_eq!(coverage(100.0, 14.0), [253, 231, 37]);
        assert_ne!(coverage(29.0, 14.0), OUTAGE);
    }
}
