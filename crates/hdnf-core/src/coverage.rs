//! The multi-layer C2 service model (SPEC §5, paper eqs. 19–24) and `hdnf evaluate`.
//!
//! ```
//! use hdnf_core::{coverage, scenario::Scenario};
//! let s = Scenario::from_json(r#"{"area_m": [3000, 3000], "depot_m": [200, 100, 0],
//!   "tasks": [{"id": 0, "pos_m": [250, 120], "payload_kg": 1, "window_s": [0, 2000]}]}"#).unwrap();
//! // With no station, the depot alone serves; a task 54 m away is covered on the ground.
//! let e = coverage::evaluate(&s, &[]);
//! assert_eq!(e.c_term, 1.0);
//! assert_eq!(e.sinr_db.vertical.len(), 16);
//! ```

use crate::backhaul;
use crate::channel::{Channel, lin_to_db};
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};

/// The three sampling sets, in SPEC order (task by task, in input order).
#[derive(Debug, Clone, PartialEq)]
pub struct Samples {
    /// `(x_t, y_t, 0)` per task.
    pub terminal: Vec<[f64; 3]>,
    /// `(x_t, y_t, mΔh)`, m = 0..=M_v, per task.
    pub vertical: Vec<[f64; 3]>,
    /// Depot→task at the cruise altitude, ι = 0..=I_t, per task.
    pub corridor: Vec<[f64; 3]>,
}

/// Builds the sampling sets of a scenario.
pub fn samples(s: &Scenario) -> Samples {
    let (mv, it) = (s.sampling.mv, s.sampling.corridor_density);
    let mut out = Samples {
        terminal: Vec::with_capacity(s.tasks.len()),
        vertical: Vec::with_capacity(s.tasks.len() * (mv + 1)),
        corridor: Vec::with_capacity(s.tasks.len() * (it + 1)),
    };
    let [xc, yc, _] = s.depot_m;
    for t in &s.tasks {
        let [x, y] = t.pos_m;
        out.terminal.push([x, y, 0.0]);
        for m in 0..=mv {
            out.vertical.push([x, y, m as f64 * s.sampling.dh_m]);
        }
        for i in 0..=it {
            let f = i as f64 / it as f64;
            out.corridor
                .push([xc + f * (x - xc), yc + f * (y - yc), s.fleet.cruise_alt_m]);
        }
    }
    out
}

/// SINR per sample, dB, in sample order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct SinrDb {
    /// Terminal layer.
    pub terminal: Vec<f64>,
    /// Vertical layer.
    pub vertical: Vec<f64>,
    /// Corridor layer.
    pub corridor: Vec<f64>,
}

/// The output of `hdnf evaluate` (SPEC §12).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Evaluation {
    /// Terminal coverage ratio.
    pub c_term: f64,
    /// Vertical coverage ratio.
    pub c_vert: f64,
    /// Corridor coverage ratio.
    pub c_corr: f64,
    /// Mean normalised capacity, terminal.
    pub cap_term: f64,
    /// Mean normalised capacity, vertical.
    pub cap_vert: f64,
    /// Mean normalised capacity, corridor.
    pub cap_corr: f64,
    /// `ω_t·cap_term + ω_v·cap_vert + ω_c·cap_corr`.
    pub c_syn: f64,
    /// Algebraic connectivity of the backhaul.
    pub lambda2: f64,
    /// `min(1, max(λ2, 0)/λ_req)`.
    pub c_conn: f64,
    /// SINR per sample.
    pub sinr_db: SinrDb,
}

/// Per-layer coverage ratio and mean capacity.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LayerStats {
    /// Fraction of samples with `S ≥ Γ_ctrl`.
    pub coverage: f64,
    /// Mean `min(1, log2(1+S)/C_max)`.
    pub capacity: f64,
}

/// The share of `values` at or above `threshold` (the coverage ratio of SPEC §5 for SINRs in
/// dB against `Γ_ctrl`); NaN for none.
///
/// ```
/// assert_eq!(hdnf_core::coverage::share_at_least([10.0, 14.0, 20.0, 13.9], 14.0), 0.5);
/// assert!(hdnf_core::coverage::share_at_least([], 14.0).is_nan());
/// ```
pub fn share_at_least(values: impl IntoIterator<Item = f64>, threshold: f64) -> f64 {
    let (n, at_least) = values.into_iter().fold((0usize, 0usize), |(n, k), x| {
        (n + 1, k + usize::from(x >= threshold))
    });
    if n == 0 {
        f64::NAN
    } else {
        at_least as f64 / n as f64
    }
}

/// Coverage ratio and mean capacity of a list of SINR values (dB).
pub fn layer_stats(sinr_db: &[f64], ctrl_db: f64, c_max: f64) -> LayerStats {
    if sinr_db.is_empty() {
        return LayerStats::default();
    }
    let n = sinr_db.len() as f64;
    let cap: f64 = sinr_db
        .iter()
        .map(|&db| capacity(libm::pow(10.0, db / 10.0), c_max))
        .sum();
    LayerStats {
        coverage: share_at_least(sinr_db.iter().copied(), ctrl_db),
        capacity: cap / n,
    }
}

/// `C̃ = min(1, log2(1 + S)/C_max)` for a linear SINR.
pub fn capacity(sinr_lin: f64, c_max: f64) -> f64 {
    (libm::log2(1.0 + sinr_lin) / c_max).min(1.0)
}

/// The SINR (dB) at each point, over the depot and every station.
pub fn sinr_db_at(ch: &Channel, sources: &[[f64; 3]], points: &[[f64; 3]]) -> Vec<f64> {
    points
        .iter()
        .map(|&x| lin_to_db(ch.best_sinr(sources, x)))
        .collect()
}

/// The link-level metrics of a deployment (every station counted, as in the paper).
pub fn evaluate(s: &Scenario, bs: &[[f64; 3]]) -> Evaluation {
    crate::c2::C2Field::new(s, bs).evaluation(s)
}

/// Assembles an [`Evaluation`] from per-sample SINR and the backhaul numbers.
pub fn from_sinr(s: &Scenario, sinr_db: SinrDb, lambda2: f64, c_conn: f64) -> Evaluation {
    let (g, cm) = (s.radio.ctrl_sinr_db, s.radio.c_max_bps_per_hz);
    let t = layer_stats(&sinr_db.terminal, g, cm);
    let v = layer_stats(&sinr_db.vertical, g, cm);
    let c = layer_stats(&sinr_db.corridor, g, cm);
    let [wt, wv, wc] = s.weights.phase;
    Evaluation {
        c_term: t.coverage,
        c_vert: v.coverage,
        c_corr: c.coverage,
        cap_term: t.capacity,
        cap_vert: v.capacity,
        cap_corr: c.capacity,
        c_syn: wt * t.capacity + wv * v.capacity + wc * c.capacity,
        lambda2,
        c_conn,
        sinr_db,
    }
}

/// `c_syn` alone (no backhaul analysis), for the pruning loop.
pub fn c_syn(s: &Scenario, ch: &Channel, smp: &Samples, bs: &[[f64; 3]]) -> f64 {
    let sources = backhaul::nodes(s, bs);
    let cm = s.radio.c_max_bps_per_hz;
    let mean_cap = |pts: &[[f64; 3]]| -> f64 {
        if pts.is_empty() {
            return 0.0;
        }
        pts.iter()
            .map(|&x| capacity(ch.best_sinr(&sources, x), cm))
            .sum::<f64>()
            / pts.len() as f64
    };
    let [wt, wv, wc] = s.weights.phase;
    wt * mean_cap(&smp.terminal) + wv * mean_cap(&smp.vertical) + wc * mean_cap(&smp.corridor)
}

/// Received powers from every source (depot first, then the stations) at every sample, so that
/// `c_syn` of any subset of stations costs no channel evaluation, and a moved station costs
/// one column ([`PowerTable::set_station`]). [`evaluate`] reads its SINR from one, so the two
/// agree bit for bit.
#[derive(Debug, Clone)]
pub struct PowerTable {
    layer_len: [usize; 3],
    /// The samples: terminal, then vertical, then corridor.
    pts: Vec<[f64; 3]>,
    /// `pw[source][sample]`, W.
    pw: Vec<Vec<f64>>,
}

impl PowerTable {
    /// Tabulates the powers of the depot and `bs` at every sample.
    pub fn new(s: &Scenario, ch: &Channel, smp: &Samples, bs: &[[f64; 3]]) -> PowerTable {
        let pts: Vec<[f64; 3]> = smp
            .terminal
            .iter()
            .chain(&smp.vertical)
            .chain(&smp.corridor)
            .copied()
            .collect();
        // One row per source, on every worker.
        let pw = crate::par::map(&backhaul::nodes(s, bs), |&q| {
            pts.iter().map(|&x| ch.rx_power_w(q, x)).collect()
        });
        PowerTable {
            layer_len: [smp.terminal.len(), smp.vertical.len(), smp.corridor.len()],
            pts,
            pw,
        }
    }

    /// Tabulates station `i` (0-based, the depot not counted) again at `q`.
    pub fn set_station(&mut self, ch: &Channel, i: usize, q: [f64; 3]) {
        if let Some(row) = self.pw.get_mut(i + 1) {
            for (p, &x) in row.iter_mut().zip(&self.pts) {
                *p = ch.rx_power_w(q, x);
            }
        }
    }

    /// The SINR (dB) at every sample over the depot and every station (SPEC §5).
    pub fn sinr_db(&self, ch: &Channel) -> SinrDb {
        let mut powers = Vec::with_capacity(self.pw.len());
        let mut all = (0..self.pts.len()).map(|k| {
            powers.clear();
            powers.extend(self.pw.iter().map(|row| row[k]));
            lin_to_db(ch.best_sinr_from_powers(&powers))
        });
        let [t, v, c] = self.layer_len;
        SinrDb {
            terminal: all.by_ref().take(t).collect(),
            vertical: all.by_ref().take(v).collect(),
            corridor: all.take(c).collect(),
        }
    }

    /// The SINR (linear) at every sample, in sample order, over the depot and the stations
    /// `sources[i]` only: what a delivery UAV has there when only those sources serve it.
    pub fn sinr_lin_from(&self, ch: &Channel, sources: &[bool]) -> Vec<f64> {
        let mut powers = Vec::with_capacity(self.pw.len());
        (0..self.pts.len())
            .map(|k| {
                powers.clear();
                powers.push(self.pw[0][k]);
                for (i, a) in sources.iter().enumerate() {
                    if *a {
                        powers.push(self.pw[i + 1][k]);
                    }
                }
                ch.best_sinr_from_powers(&powers)
            })
            .collect()
    }

    /// `c_syn` with only the stations `alive[i]` (the depot always serves).
    pub fn c_syn(&self, s: &Scenario, ch: &Channel, alive: &[bool]) -> f64 {
        let cm = s.radio.c_max_bps_per_hz;
        let mut powers = Vec::with_capacity(self.pw.len());
        let mut sums = [0.0f64; 3];
        let mut pt = 0;
        for (layer, &len) in self.layer_len.iter().enumerate() {
            for _ in 0..len {
                powers.clear();
                powers.push(self.pw[0][pt]);
                for (i, a) in alive.iter().enumerate() {
                    if *a {
                        powers.push(self.pw[i + 1][pt]);
                    }
                }
                sums[layer] += capacity(ch.best_sinr_from_powers(&powers), cm);
                pt += 1;
            }
        }
        let [wt, wv, wc] = s.weights.phase;
        let mean = |l: usize| {
            if self.layer_len[l] == 0 {
                0.0
            } else {
                sums[l] / self.layer_len[l] as f64
            }
        };
        wt * mean(0) + wv * mean(1) + wc * mean(2)
    }
}
