//! A lower bound on the stations a demand needs: no deployment with fewer stations, anywhere in
//! the area and the altitude range, gives every demand point `S ≥ Γ_ctrl` from a station joined
//! to the depot.
//!
//! Three bounds, each valid alone; the bound is the largest. Every one uses only necessary
//! conditions: a point is covered only if some station is within `R(z)` of it horizontally,
//! where `R(z)` is the longest horizontal reach of a station at any altitude of `ecsn.alt_m` to a
//! point at altitude `z` (the noise alone, so it holds under co-channel interference too); and
//! two nodes link only if they are within [`link_radius_m`] horizontally. Points the depot
//! covers itself need no station.
//! - **Chain.** A station covering the point `p` is at least `|p − depot| − R` from the depot,
//!   and a chain of `k` stations reaches at most `k·L` from it: `k ≥ ⌈(|p − depot| − R) / L⌉`.
//! - **Packing.** Points farther apart than `R(p) + R(q)` need two stations: a greedy
//!   independent set of such points.
//! - **Fractional packing** (the dual of the covering LP). Every station lies within `δ/√2` of a
//!   node of a `δ`-lattice over the area, so it covers at most the points within `R + δ/√2` of
//!   that node. Weights `y_p ≥ 0` with `Σ y_p ≤ 1` over every such inflated disc bound any
//!   deployment: `n ≥ Σ_stations Σ_{p covered} y_p ≥ Σ_p y_p`. The weights come from dual
//!   ascent: each point, fewest discs first, takes the least slack of the discs that hold it.
//!
//! ```
//! use hdnf_core::channel::Channel;
//! use hdnf_core::deploy::station_lower_bound;
//! use hdnf_core::plan::example_scenario;
//! let s = example_scenario();
//! let ch = Channel::new(&s);
//! // Two points 2.5 km apart, both far from the depot: no one station covers both.
//! let b = station_lower_bound(&s, &ch, &[[1500.0, 2800.0, 0.0], [2900.0, 700.0, 0.0]]);
//! assert!(b.value >= 2);
//! ```

use super::mincover::link_radius_m;
use crate::channel::{Channel, db_to_lin};
use crate::scenario::Scenario;

/// Pitch of the lattice of the fractional bound, m.
const LATTICE_M: f64 = 50.0;

/// A lower bound on the stations of a demand, and its parts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationBound {
    /// The chain bound (relay hops to the farthest point).
    pub chain: usize,
    /// The packing bound (points no one station can share).
    pub packing: usize,
    /// The fractional packing bound, before rounding up.
    pub fractional: f64,
    /// The bound: the largest of the three, the fractional one rounded up.
    pub value: usize,
}

/// The longest horizontal distance at which a station at some altitude of `ecsn.alt_m` gives a
/// point at altitude `z_m` a received power of at least `Γ_ctrl` over the noise, m. An upper
/// bound: the altitudes are scanned every metre and the result padded.
pub fn reach_m(s: &Scenario, ch: &Channel, z_m: f64) -> f64 {
    let max_loss_db = ch.max_loss_db(s.radio.ctrl_sinr_db);
    let [lo, hi] = s.ecsn.alt_m;
    let mut best = 0.0f64;
    let mut h = lo;
    loop {
        best = best.max(ch.horizontal_reach_m(h - z_m, max_loss_db));
        if h >= hi {
            break;
        }
        h = (h + 1.0).min(hi);
    }
    best * 1.01 + 1.0
}

/// The lower bound on the stations that give every point of `points` end-to-end C2.
pub fn station_lower_bound(s: &Scenario, ch: &Channel, points: &[[f64; 3]]) -> StationBound {
    let gamma_w = db_to_lin(s.radio.ctrl_sinr_db) * ch.noise_w;
    // Points the depot does not cover, each with its reach.
    let mut reach_at: Vec<(f64, f64)> = Vec::new();
    let mut reach = |z: f64| -> f64 {
        if let Some(&(_, r)) = reach_at.iter().find(|(zz, _)| *zz == z) {
            return r;
        }
        let r = reach_m(s, ch, z);
        reach_at.push((z, r));
        r
    };
    let pts: Vec<([f64; 2], f64)> = points
        .iter()
        .filter(|p| ch.rx_power_w(s.depot_m, **p) < gamma_w)
        .map(|p| ([p[0], p[1]], reach(p[2])))
        .collect();
    if pts.is_empty() {
        return StationBound {
            chain: 0,
            packing: 0,
            fractional: 0.0,
            value: 0,
        };
    }
    let depot = [s.depot_m[0], s.depot_m[1]];
    let dist = |a: [f64; 2], b: [f64; 2]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();

    let l = link_radius_m(s, ch);
    let chain = pts
        .iter()
        .map(|&(p, r)| (((dist(p, depot) - r) / l).ceil().max(1.0)) as usize)
        .max()
        .unwrap_or(0);

    // Greedy independent set, farthest from the depot first.
    let mut order: Vec<usize> = (0..pts.len()).collect();
    order.sort_by(|&a, &b| {
        dist(pts[b].0, depot)
            .total_cmp(&dist(pts[a].0, depot))
            .then(a.cmp(&b))
    });
    let mut picked: Vec<usize> = Vec::new();
    for &i in &order {
        let (p, r) = pts[i];
        if picked.iter().all(|&j| dist(p, pts[j].0) > r + pts[j].1) {
            picked.push(i);
        }
    }
    let packing = picked.len();

    // Dual ascent over the inflated discs of a lattice over the area.
    let [w, h] = s.area_m;
    let pad = LATTICE_M * std::f64::consts::FRAC_1_SQRT_2;
    let (nx, ny) = (
        (w / LATTICE_M).ceil() as usize + 1,
        (h / LATTICE_M).ceil() as usize + 1,
    );
    let mut holds: Vec<Vec<u32>> = vec![Vec::new(); pts.len()];
    let mut discs = 0u32;
    for iy in 0..ny {
        for ix in 0..nx {
            let c = [
                (ix as f64 * LATTICE_M).min(w),
                (iy as f64 * LATTICE_M).min(h),
            ];
            let mut any = false;
            for (i, &(p, r)) in pts.iter().enumerate() {
                if dist(c, p) <= r + pad {
                    holds[i].push(discs);
                    any = true;
                }
            }
            if any {
                discs += 1;
            }
        }
    }
    let mut load = vec![0.0f64; discs as usize];
    let mut by_holds: Vec<usize> = (0..pts.len()).collect();
    by_holds.sort_by_key(|&i| (holds[i].len(), i));
    let mut fractional = 0.0;
    for i in by_holds {
        let slack = holds[i]
            .iter()
            .map(|&d| 1.0 - load[d as usize])
            .fold(f64::INFINITY, f64::min);
        if slack.is_finite() && slack > 0.0 {
            fractional += slack;
            for &d in &holds[i] {
                load[d as usize] += slack;
            }
        }
    }
    let frac_bound = (fractional - 1e-9).ceil().max(0.0) as usize;
    StationBound {
        chain,
        packing,
        fractional,
        value: chain.max(packing).max(frac_bound),
    }
}

/// [`station_lower_bound`] of the demand a plan flies: the task columns and the legs of
/// `routes` (task indices in visit order, one per UAV), as `mincover` serves them
/// ([`super::flown_demand`]), at `Γ_ctrl` itself.
pub fn routes_lower_bound(s: &Scenario, ch: &Channel, routes: &[Vec<usize>]) -> StationBound {
    station_lower_bound(s, ch, &super::flown_demand(s, routes).points)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generator::{GenSpec, generate};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The fewest stations among `cands` that cover every point end-to-end (every station
    /// joined to the depot), by enumeration; `None` when no subset does.
    fn brute_force(
        s: &Scenario,
        ch: &Channel,
        cands: &[[f64; 3]],
        pts: &[[f64; 3]],
    ) -> Option<usize> {
        let gamma_w = db_to_lin(s.radio.ctrl_sinr_db) * ch.noise_w;
        let n = cands.len();
        let mut best: Option<usize> = None;
        for mask in 0u32..(1 << n) {
            let k = mask.count_ones() as usize;
            if best.is_some_and(|b| k >= b) {
                continue;
            }
            let set: Vec<[f64; 3]> = (0..n)
                .filter(|&i| mask >> i & 1 == 1)
                .map(|i| cands[i])
                .collect();
            let adj = crate::backhaul::adjacency(
                ch,
                &crate::backhaul::nodes(s, &set),
                s.radio.backhaul_sinr_db,
            );
            if !crate::backhaul::reaches_node0(&adj).iter().all(|&r| r) {
                continue;
            }
            let covered = pts.iter().all(|&p| {
                ch.rx_power_w(s.depot_m, p) >= gamma_w
                    || set.iter().any(|&q| ch.rx_power_w(q, p) >= gamma_w)
            });
            if covered {
                best = Some(k);
            }
        }
        best
    }

    #[test]
    fn no_deployment_with_fewer_stations_than_the_bound_covers_the_demand() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let (mut checked, mut tight, mut sum_bound, mut sum_opt) = (0, 0, 0, 0);
        for seed in 0..150u64 {
            let mut s = generate(&GenSpec {
                area_m: 2000.0,
                tasks: 3,
                max_bs: 8,
                seed,
            });
            s.depot_m = [100.0, 100.0, 0.0];
            let ch = Channel::new(&s);
            // Candidates along the diagonal and around it, so that chains to the far side exist.
            let cands: Vec<[f64; 3]> = (0..13)
                .map(|_| {
                    let t: f64 = rng.random_range(0.0..1.0);
                    let off: f64 = rng.random_range(-400.0..400.0);
                    [
                        (100.0 + t * 1800.0 + off).clamp(0.0, 2000.0),
                        (100.0 + t * 1800.0 - off).clamp(0.0, 2000.0),
                        rng.random_range(s.ecsn.alt_m[0]..=s.ecsn.alt_m[1]),
                    ]
                })
                .collect();
            let pts: Vec<[f64; 3]> = s
                .tasks
                .iter()
                .map(|t| [t.pos_m[0], t.pos_m[1], rng.random_range(0.0..100.0)])
                .collect();
            let b = station_lower_bound(&s, &ch, &pts);
            let Some(opt) = brute_force(&s, &ch, &cands, &pts) else {
                continue;
            };
            assert!(
                b.value <= opt,
                "seed {seed}: bound {b:?} but {opt} stations cover the demand"
            );
            checked += 1;
            tight += (b.value == opt) as usize;
            sum_bound += b.value;
            sum_opt += opt;
        }
        // The check is not vacuous: enough instances have a cover, and the bound is not trivial.
        assert!(checked >= 20, "only {checked} instances with a cover");
        eprintln!("checked {checked}, tight {tight}, bounds {sum_bound}, optima {sum_opt}");
        assert!(tight >= 3, "the bound was tight in {tight} of {checked}");
        assert!(
            5 * sum_bound >= 2 * sum_opt,
            "bounds sum to {sum_bound}, optima to {sum_opt}"
        );
    }

    #[test]
    fn points_the_depot_covers_need_no_station() {
        let s = crate::plan::example_scenario();
        let ch = Channel::new(&s);
        let d = s.depot_m;
        let b = station_lower_bound(&s, &ch, &[[d[0] + 10.0, d[1], 30.0]]);
        assert_eq!(b.value, 0);
    }

    #[test]
    fn a_far_point_needs_a_chain_of_relays() {
        let s = crate::plan::example_scenario();
        let ch = Channel::new(&s);
        let b = station_lower_bound(&s, &ch, &[[2950.0, 2950.0, 0.0]]);
        // About 3.9 km from the depot, a reach under 720 m and links under 820 m.
        assert!(b.chain >= 4, "{b:?}");
    }
}
