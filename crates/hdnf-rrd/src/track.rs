//! Pure helpers over a flown trajectory `[x, y, z, t]` (m, s): the 1 s slot positions (the
//! simulation's own, `hdnf_core::sim::slot_positions`), the path with its collinear and repeated
//! points removed, and the runs of outage slots.

/// The position at every 1 s slot, as the simulation samples it.
pub(crate) use hdnf_core::sim::slot_positions;

/// The trajectory's corners: repeated points (waits, service) and interior points of straight
/// runs removed, each kept point with the time it is first reached, s. The flown polyline is the
/// same.
pub(crate) fn corners(traj: &[[f64; 4]]) -> Vec<[f64; 4]> {
    let mut out: Vec<[f64; 4]> = Vec::with_capacity(traj.len());
    for &p in traj {
        if let Some(last) = out.last()
            && last[0] == p[0]
            && last[1] == p[1]
            && last[2] == p[2]
        {
            continue;
        }
        if out.len() >= 2 {
            let (a, b) = (out[out.len() - 2], out[out.len() - 1]);
            if collinear_forward(a, b, p) {
                out.pop();
            }
        }
        out.push(p);
    }
    out
}

/// Whether `b` lies on the straight segment from `a` to `c`, strictly between them.
fn collinear_forward(a: [f64; 4], b: [f64; 4], c: [f64; 4]) -> bool {
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - b[0], c[1] - b[1], c[2] - b[2]];
    let cross = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    let norm = |w: [f64; 3]| (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
    dot > 0.0 && norm(cross) <= 1e-9 * norm(u) * norm(v)
}

/// A run of consecutive outage slots.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct OutageRun {
    /// First slot, s.
    pub start_s: usize,
    /// Number of slots.
    pub slots: usize,
    /// Lowest SINR in the run, dB.
    pub min_db: f64,
}

/// The runs of slots with `S < gamma_db` (as the simulation counts them; NaN counts too).
pub(crate) fn outage_runs(sinr_db: &[f64], gamma_db: f64) -> Vec<OutageRun> {
    let mut runs: Vec<OutageRun> = Vec::new();
    let mut open = false;
    for (k, &db) in sinr_db.iter().enumerate() {
        let out = db.is_nan() || db < gamma_db;
        match (out, open, runs.last_mut()) {
            (true, true, Some(r)) => {
                r.slots += 1;
                r.min_db = r.min_db.min(db);
            }
            (true, _, _) => runs.push(OutageRun {
                start_s: k,
                slots: 1,
                min_db: db,
            }),
            (false, _, _) => {}
        }
        open = out;
    }
    runs
}

/// Whether slot `k` lies strictly inside a stationary stretch (its position equals both
/// neighbours'), so that logging it adds nothing to a latest-at view or to a line plot.
pub(crate) fn interior_of_stay(pos: &[[f64; 3]], k: usize) -> bool {
    k > 0 && k + 1 < pos.len() && pos[k - 1] == pos[k] && pos[k + 1] == pos[k]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slots_interpolate_and_hold_during_waits() {
        let traj = [
            [0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 10.0, 0.5],
            [20.0, 0.0, 10.0, 1.5],
            [20.0, 0.0, 10.0, 3.2],
        ];
        let p = slot_positions(&traj);
        assert_eq!(p.len(), 4);
        assert_eq!(p[0], [0.0, 0.0, 0.0]);
        assert_eq!(p[1], [10.0, 0.0, 10.0]);
        assert_eq!(p[2], [20.0, 0.0, 10.0]);
        assert_eq!(p[3], [20.0, 0.0, 10.0]);
        assert!(interior_of_stay(&[[1.0; 3], [1.0; 3], [1.0; 3]], 1));
        assert!(!interior_of_stay(&p, 3));
        assert!(slot_positions(&[[1.0, 2.0, 0.0, 0.0]]).is_empty());
    }

    #[test]
    fn corners_drop_repeats_and_straight_runs() {
        let traj = [
            [0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 10.0, 1.0],
            [10.0, 0.0, 10.0, 2.0],
            [20.0, 0.0, 10.0, 3.0],
            [20.0, 0.0, 10.0, 9.0],
            [20.0, 10.0, 10.0, 10.0],
            [20.0, 0.0, 10.0, 11.0],
        ];
        let c = corners(&traj);
        assert_eq!(
            c,
            vec![
                [0.0, 0.0, 0.0, 0.0],
                [0.0, 0.0, 10.0, 1.0],
                [20.0, 0.0, 10.0, 3.0],
                [20.0, 10.0, 10.0, 10.0],
                [20.0, 0.0, 10.0, 11.0]
            ]
        );
    }

    #[test]
    fn runs_of_outage() {
        let r = outage_runs(
            &[20.0, 10.0, 9.0, 15.0, f64::NEG_INFINITY, 16.0, 13.0],
            14.0,
        );
        assert_eq!(r.len(), 3);
        assert_eq!((r[0].start_s, r[0].slots, r[0].min_db), (1, 2, 9.0));
        assert_eq!((r[1].start_s, r[1].slots), (4, 1));
        assert_eq!((r[2].start_s, r[2].slots, r[2].min_db), (6, 1, 13.0));
    }
}
