//! The air-to-air and air-to-ground channel (SPEC §3, paper eqs. 1–8).
//!
//! ```
//! use hdnf_core::{channel::Channel, scenario::Radio};
//! let ch = Channel::from_radio(&Radio::default(), 23.0);
//! // Straight above at 100 m: almost surely LoS.
//! let pl = ch.path_loss_db([0.0, 0.0, 100.0], [0.0, 0.0, 0.0]);
//! assert!((pl - (hdnf_core::channel::fspl_db(100.0, 2.4e9) + 1.0)).abs() < 0.01);
//! ```

use crate::scenario::{Interference, Radio, Scenario};

/// Speed of light, m/s.
pub const C0_MPS: f64 = 3e8;

/// Free-space path loss (eq. 3), dB, for a distance in metres and a carrier in Hz.
///
/// ```
/// let l = hdnf_core::channel::fspl_db(1000.0, 2.4e9);
/// assert!((l - 100.05).abs() < 0.01);
/// ```
pub fn fspl_db(d_m: f64, f_hz: f64) -> f64 {
    20.0 * libm::log10(d_m)
        + 20.0 * libm::log10(f_hz)
        + 20.0 * libm::log10(4.0 * std::f64::consts::PI / C0_MPS)
}

/// Converts dB to a linear ratio.
pub fn db_to_lin(db: f64) -> f64 {
    libm::pow(10.0, db / 10.0)
}

/// Converts a linear ratio to dB.
pub fn lin_to_db(x: f64) -> f64 {
    10.0 * libm::log10(x)
}

/// Converts dBm to watts.
pub fn dbm_to_w(dbm: f64) -> f64 {
    libm::pow(10.0, (dbm - 30.0) / 10.0)
}

/// The channel of one scenario, with its constants folded.
#[derive(Debug, Clone)]
pub struct Channel {
    /// Sigmoid α.
    pub alpha: f64,
    /// Sigmoid β.
    pub beta: f64,
    /// LoS excess loss, dB.
    pub eta_los_db: f64,
    /// NLoS excess loss, dB.
    pub eta_nlos_db: f64,
    /// `20log10 f + 20log10(4π/c0)`, dB.
    pub fspl_const_db: f64,
    /// Transmit power of every source, W.
    pub tx_w: f64,
    /// Noise power N0·B, W.
    pub noise_w: f64,
    /// Interference model.
    pub interference: Interference,
    /// `tx_w · 10^(−fspl_const_db/10)`, W·m²: the received power at 1 m before excess loss.
    rx_1m_w: f64,
    /// `rx_1m_w · 10^(−min(η_LoS, η_NLoS)/10) · (1 + 1e-9)`: an upper bound on `d² ·` the
    /// received power.
    rx_bound_1m_w: f64,
}

impl Channel {
    /// The channel of a scenario.
    pub fn new(s: &Scenario) -> Channel {
        Channel::from_radio(&s.radio, s.ecsn.tx_power_dbm)
    }

    /// The channel of a radio configuration and a transmit power (dBm).
    pub fn from_radio(r: &Radio, tx_power_dbm: f64) -> Channel {
        let f_hz = r.carrier_ghz * 1e9;
        Channel {
            alpha: r.env_alpha,
            beta: r.env_beta,
            eta_los_db: r.eta_los_db,
            eta_nlos_db: r.eta_nlos_db,
            fspl_const_db: 20.0 * libm::log10(f_hz)
                + 20.0 * libm::log10(4.0 * std::f64::consts::PI / C0_MPS),
            tx_w: dbm_to_w(tx_power_dbm),
            noise_w: dbm_to_w(r.noise_dbm_per_hz) * r.bandwidth_mhz * 1e6,
            interference: r.interference,
            rx_1m_w: 0.0,
            rx_bound_1m_w: 0.0,
        }
        .folded()
    }

    /// Fills in the derived constants.
    fn folded(mut self) -> Channel {
        self.rx_1m_w = self.tx_w * db_to_lin(-self.fspl_const_db);
        let min_excess_db = self.eta_los_db.min(self.eta_nlos_db);
        self.rx_bound_1m_w = self.rx_1m_w
            * libm::exp(-min_excess_db * (std::f64::consts::LN_10 / 10.0))
            * (1.0 + 1e-9);
        self
    }

    /// Whether the mean received power never rises with the horizontal distance at a fixed
    /// height difference: true when the LoS probability grows with the elevation angle
    /// (`α > 0`, `β ≥ 0`) and NLoS loses at least as much as LoS (the free-space term always
    /// grows). Route planning bounds `S` over a column from this.
    pub fn power_falls_with_distance(&self) -> bool {
        self.alpha > 0.0 && self.beta >= 0.0 && self.eta_nlos_db >= self.eta_los_db
    }

    /// LoS probability of an elevation angle in degrees (eq. 2).
    pub fn p_los(&self, theta_deg: f64) -> f64 {
        1.0 / (1.0 + self.alpha * libm::exp(-self.beta * (theta_deg - self.alpha)))
    }

    /// Mean path loss (eq. 4) for a 3D distance (clamped to ≥ 1 m) and a height difference, dB.
    pub fn path_loss_db_dist(&self, d_m: f64, dz_m: f64) -> f64 {
        let d = d_m.max(1.0);
        let theta_deg = libm::asin((dz_m.abs() / d).min(1.0)).to_degrees();
        let p = self.p_los(theta_deg);
        20.0 * libm::log10(d)
            + self.fspl_const_db
            + p * self.eta_los_db
            + (1.0 - p) * self.eta_nlos_db
    }

    /// Mean path loss between two points, dB.
    pub fn path_loss_db(&self, a: [f64; 3], b: [f64; 3]) -> f64 {
        let (dx, dy, dz) = (a[0] - b[0], a[1] - b[1], a[2] - b[2]);
        self.path_loss_db_dist((dx * dx + dy * dy + dz * dz).sqrt(), dz)
    }

    /// Mean received power from a source at `a` at the point `b`, W (eq. 5):
    /// `tx · 10^(−PL/10)`. With `PL = 20·log10 d + C + η(θ)` (eq. 4) that is
    /// `tx·10^(−C/10) / d² · 10^(−η(θ)/10)`, which this computes with one `exp` instead of a
    /// `log10` and a `powf` (the browser's WASM has no fast `powf`); `path_loss_db` is the
    /// same model in dB.
    #[inline]
    pub fn rx_power_w(&self, a: [f64; 3], b: [f64; 3]) -> f64 {
        let (dx, dy, dz) = (a[0] - b[0], a[1] - b[1], a[2] - b[2]);
        let d = (dx * dx + dy * dy + dz * dz).sqrt().max(1.0);
        let theta_deg = libm::asin((dz.abs() / d).min(1.0)).to_degrees();
        let p = self.p_los(theta_deg);
        let excess_db = p * self.eta_los_db + (1.0 - p) * self.eta_nlos_db;
        self.rx_1m_w / (d * d) * libm::exp(-excess_db * (std::f64::consts::LN_10 / 10.0))
    }

    /// The largest received power at `x` over `sources`, W (0 with none).
    ///
    /// The excess loss is at least `min(η_LoS, η_NLoS)`, so a source's power is at most
    /// `rx_1m_w / d² · 10^(−min η/10)`. A source whose bound (raised by a relative 1e-9, far
    /// above rounding) does not exceed the best so far cannot change the maximum, and its
    /// elevation angle and LoS probability are not computed. The result is the same maximum,
    /// bit for bit.
    pub fn best_rx_power_w(&self, sources: impl IntoIterator<Item = [f64; 3]>, x: [f64; 3]) -> f64 {
        let mut best = 0.0f64;
        for q in sources {
            let (dx, dy, dz) = (q[0] - x[0], q[1] - x[1], q[2] - x[2]);
            let d2 = (dx * dx + dy * dy + dz * dz).max(1.0);
            if self.rx_bound_1m_w / d2 <= best {
                continue;
            }
            best = best.max(self.rx_power_w(q, x));
        }
        best
    }

    /// [`Self::best_sinr`], skipping (with orthogonal interference) the sources farther than
    /// `cover_r_m` horizontally from `x`. With [`cover_radius_m`] as the radius this changes no
    /// value at or above `Γ_ctrl`, since a farther source cannot reach it; only how far below
    /// it an uncovered point reads. With co-channel interference every source counts.
    pub fn sinr_within(&self, sources: &[[f64; 3]], x: [f64; 3], cover_r_m: f64) -> f64 {
        match self.interference {
            Interference::Orthogonal => {
                let r2 = cover_r_m * cover_r_m;
                let near = sources
                    .iter()
                    .copied()
                    .filter(|q| (q[0] - x[0]).powi(2) + (q[1] - x[1]).powi(2) <= r2);
                self.best_rx_power_w(near, x) / self.noise_w
            }
            Interference::CoChannel => self.best_sinr(sources, x),
        }
    }

    /// `S(x)`: the best SINR (linear) at `x` over `sources` under this channel's interference model.
    /// With no source it is 0.
    pub fn best_sinr(&self, sources: &[[f64; 3]], x: [f64; 3]) -> f64 {
        let mut best = 0.0f64;
        let mut best_i = usize::MAX;
        let mut total = 0.0f64;
        for (i, &q) in sources.iter().enumerate() {
            let p = self.rx_power_w(q, x);
            total += p;
            if p > best {
                best = p;
                best_i = i;
            }
        }
        self.combine(best, best_i, total, sources, x)
    }

    fn combine(
        &self,
        best: f64,
        best_i: usize,
        _total: f64,
        sources: &[[f64; 3]],
        x: [f64; 3],
    ) -> f64 {
        match self.interference {
            Interference::Orthogonal => best / self.noise_w,
            Interference::CoChannel => {
                // Sum the interferers directly rather than `total - best`, to avoid cancellation.
                let interf: f64 = sources
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| *i != best_i)
                    .map(|(_, &q)| self.rx_power_w(q, x))
                    .sum();
                best / (self.noise_w + interf)
            }
        }
    }

    /// The best SINR from precomputed received powers (W), one per source.
    pub fn best_sinr_from_powers(&self, powers: &[f64]) -> f64 {
        let mut best = 0.0f64;
        let mut best_i = usize::MAX;
        for (i, &p) in powers.iter().enumerate() {
            if p > best {
                best = p;
                best_i = i;
            }
        }
        match self.interference {
            Interference::Orthogonal => best / self.noise_w,
            Interference::CoChannel => {
                let interf: f64 = powers
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| *i != best_i)
                    .map(|(_, p)| p)
                    .sum();
                best / (self.noise_w + interf)
            }
        }
    }
}

/// The largest horizontal distance at which a station anywhere in `ecsn.alt_m` can give a point
/// at any height in `[0, h_max]` an SINR of at least Γ_ctrl without interference, m.
pub fn cover_radius_m(s: &Scenario, ch: &Channel) -> f64 {
    let max_loss_db = ch.max_loss_db(s.radio.ctrl_sinr_db);
    let top = s.ecsn.alt_m[1].max(s.fleet.cruise_alt_m);
    let mut best = 0.0f64;
    let mut dz = 0.0;
    while dz <= top {
        best = best.max(ch.horizontal_reach_m(dz, max_loss_db));
        dz += 5.0;
    }
    best * 1.02 + 1.0
}

impl Channel {
    /// The largest path loss at which a source still gives `S ≥ threshold_db` over the noise
    /// alone, dB.
    pub fn max_loss_db(&self, threshold_db: f64) -> f64 {
        10.0 * libm::log10(self.tx_w / (self.noise_w * db_to_lin(threshold_db)))
    }

    /// The horizontal distance at which the mean path loss at a height difference `dz_m`
    /// reaches `max_loss_db`, m (bisection to well under a millimetre; up to 1000 km). The loss
    /// grows with the distance when [`Channel::power_falls_with_distance`], so every point
    /// nearer loses less.
    pub fn horizontal_reach_m(&self, dz_m: f64, max_loss_db: f64) -> f64 {
        let (mut lo, mut hi) = (0.0f64, 1e6f64);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if self.path_loss_db_dist((mid * mid + dz_m * dz_m).sqrt(), dz_m) <= max_loss_db {
                lo = mid
            } else {
                hi = mid
            }
        }
        lo
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The folded received power equals eq. 5 applied to eq. 4's path loss in dB.
    #[test]
    fn rx_power_matches_the_path_loss_in_db() {
        let ch = Channel::from_radio(&Radio::default(), 23.0);
        let mut worst = 0.0f64;
        for i in 0..2000 {
            let f = i as f64;
            let a = [(f * 37.1) % 5000.0, (f * 91.7) % 5000.0, (f * 13.3) % 200.0];
            let b = [(f * 53.9) % 5000.0, (f * 17.3) % 5000.0, (f * 7.7) % 200.0];
            let want = ch.tx_w * 10f64.powf(-ch.path_loss_db(a, b) / 10.0);
            worst = worst.max(((ch.rx_power_w(a, b) - want) / want).abs());
        }
        let same = [10.0, 10.0, 50.0];
        assert!(
            ((ch.rx_power_w(same, same)
                / (ch.tx_w * 10f64.powf(-ch.path_loss_db(same, same) / 10.0)))
                - 1.0)
                .abs()
                < 1e-12
        );
        assert!(worst < 1e-12, "relative difference {worst}");
    }

    /// Al-Hourani et al. 2014: for a fixed maximum path loss, the ground coverage radius R(h) has
    /// one maximum over altitude, at an elevation angle θ_opt = atan(h/R) that depends only on the
    /// environment. Their Table: 20.34° (suburban), 42.44° (urban), 54.62° (dense urban) and
    /// 75.52° (high-rise urban). We find θ_opt numerically from this module's path loss.
    fn optimal_angle_deg(alpha: f64, beta: f64, eta_los: f64, eta_nlos: f64) -> f64 {
        let radio = Radio {
            env_alpha: alpha,
            env_beta: beta,
            eta_los_db: eta_los,
            eta_nlos_db: eta_nlos,
            ..Radio::default()
        };
        let ch = Channel::from_radio(&radio, 23.0);
        let max_loss_db = 110.0;
        // Radius at altitude h: largest r with PL(r, h) <= max_loss (PL grows with r at fixed h
        // over the range that matters); bisection on r.
        let radius = |h: f64| -> f64 {
            let pl = |r: f64| ch.path_loss_db_dist((r * r + h * h).sqrt(), h);
            if pl(0.0) > max_loss_db {
                return 0.0;
            }
            let (mut lo, mut hi) = (0.0f64, 1e6f64);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if pl(mid) <= max_loss_db {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            lo
        };
        // Golden-section search for the altitude that maximises the radius, between 1 m and the
        // altitude at which even the point straight below is out of reach.
        let h_top = 10f64.powf((max_loss_db - ch.fspl_const_db - eta_los) / 20.0);
        let (mut a, mut b) = (1.0f64, h_top);
        let g = (5f64.sqrt() - 1.0) / 2.0;
        for _ in 0..200 {
            let c = b - g * (b - a);
            let d = a + g * (b - a);
            if radius(c) > radius(d) { b = d } else { a = c }
        }
        let h = 0.5 * (a + b);
        (h / radius(h)).atan().to_degrees()
    }

    #[test]
    fn al_hourani_optimal_elevation_angles() {
        // (environment, α, β, η_LoS, η_NLoS, published θ_opt): Al-Hourani 2014 Table I/II.
        let table = [
            ("suburban", 4.88, 0.43, 0.1, 21.0, 20.34),
            ("urban", 9.61, 0.16, 1.0, 20.0, 42.44),
            ("dense urban", 12.08, 0.11, 1.6, 23.0, 54.62),
            ("high-rise urban", 27.23, 0.08, 2.3, 34.0, 75.52),
        ];
        for (env, alpha, beta, los, nlos, expect) in table {
            let got = optimal_angle_deg(alpha, beta, los, nlos);
            println!("{env}: θ_opt = {got:.3}° (published {expect}°)");
            assert!(
                (got - expect).abs() < 0.1,
                "{env}: θ_opt = {got:.3}°, published {expect}°"
            );
        }
    }

    #[test]
    fn fspl_matches_friis() {
        // 2.4 GHz at 1 km: 100.05 dB.
        assert!((fspl_db(1000.0, 2.4e9) - 100.046).abs() < 1e-3);
    }

    #[test]
    fn sigmoid_limits() {
        let ch = Channel::from_radio(&Radio::default(), 23.0);
        assert!(ch.p_los(90.0) > 0.999);
        assert!(ch.p_los(0.0) < 0.03);
    }

    #[test]
    fn co_channel_is_never_better_than_orthogonal() {
        let mut r = Radio::default();
        let orth = Channel::from_radio(&r, 23.0);
        r.interference = Interference::CoChannel;
        let co = Channel::from_radio(&r, 23.0);
        let src = [[0.0, 0.0, 100.0], [500.0, 0.0, 100.0], [0.0, 700.0, 50.0]];
        for x in [[10.0, 10.0, 0.0], [250.0, 0.0, 100.0], [900.0, 900.0, 30.0]] {
            assert!(co.best_sinr(&src, x) <= orth.best_sinr(&src, x));
        }
        let powers: Vec<f64> = src
            .iter()
            .map(|&q| co.rx_power_w(q, [1.0, 2.0, 3.0]))
            .collect();
        assert!(
            (co.best_sinr_from_powers(&powers) - co.best_sinr(&src, [1.0, 2.0, 3.0])).abs() < 1e-12
        );
    }
}
