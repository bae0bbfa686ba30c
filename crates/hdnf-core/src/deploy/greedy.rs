//! `greedy3d`: the non-learned optimiser and the default deployer.
//!
//! 1. **Connected greedy growth.** Candidates are a horizontal lattice over the area plus the
//!    points above every task, each at several altitudes in `ecsn.alt_m`. The deployment grows
//!    from the depot one station at a time, and only with candidates that have a backhaul link
//!    (SPEC §4) to a node already placed, so every station reaches the command centre: with
//!    end-to-end C2 (SPEC §11) a station that does not relays no command. Each step takes the
//!    candidate with the largest weighted coverage gain over the demand (the multi-layer samples
//!    and Stage One's route legs, see [`DemandSet`]) plus an attraction towards demand not yet
//!    covered, so that relays head for uncovered tasks when no single station can reach them.
//! 2. **Local refinement.** Coordinate moves of each station (x, y, then altitude) with a
//!    shrinking step, accepted when the weighted coverage rises and every station still reaches
//!    the depot.
//! 3. Pruning (Algorithm 3) follows in the pipeline.

use super::demand::DemandSet;
use super::{DeployContext, DeployError, Deployer, SnapshotFn};
use crate::backhaul;
use crate::channel::{Channel, db_to_lin};
use crate::scenario::{Interference, Scenario};

/// Candidates tried per step under co-channel interference before the growth stops.
const CO_CHANNEL_TRIES: usize = 25;

/// The greedy optimiser's settings.
#[derive(Debug, Clone)]
pub struct Greedy3d {
    /// Candidate lattice: `side × side` horizontal positions.
    pub side: usize,
    /// Number of candidate altitudes, evenly spread over `ecsn.alt_m`.
    pub altitudes: usize,
    /// Weight of the attraction towards uncovered demand.
    pub attraction: f64,
    /// Length scale of the attraction, m.
    pub attraction_m: f64,
    /// Refinement passes (the step halves after each).
    pub refine_passes: usize,
}

impl Default for Greedy3d {
    fn default() -> Self {
        Greedy3d {
            side: 24,
            altitudes: 5,
            attraction: 1.0,
            attraction_m: 1000.0,
            refine_passes: 3,
        }
    }
}

/// Per-point state of the served demand: strongest and total received power from the C2
/// sources placed so far (the depot included).
struct Served {
    pmax: Vec<f64>,
    ptot: Vec<f64>,
}

struct Ctx<'a> {
    s: &'a Scenario,
    ch: &'a Channel,
    d: &'a DemandSet,
    gamma_ctrl: f64,
    cull_r2: f64,
}

impl Ctx<'_> {
    /// `(point, power W)` for every demand point a station at `q` could matter for.
    fn powers(&self, q: [f64; 3]) -> Vec<(u32, f64)> {
        let mut v = Vec::new();
        for (i, p) in self.d.points.iter().enumerate() {
            let (dx, dy) = (p[0] - q[0], p[1] - q[1]);
            if dx * dx + dy * dy <= self.cull_r2 {
                v.push((i as u32, self.ch.rx_power_w(q, *p)));
            }
        }
        v
    }

    fn sinr(&self, pmax: f64, ptot: f64) -> f64 {
        match self.ch.interference {
            Interference::Orthogonal => pmax / self.ch.noise_w,
            Interference::CoChannel => pmax / (self.ch.noise_w + (ptot - pmax).max(0.0)),
        }
    }

    /// Weighted coverage of one point, plus a small capacity term that breaks ties.
    fn value(&self, i: usize, pmax: f64, ptot: f64) -> f64 {
        let sinr = self.sinr(pmax, ptot);
        let covered = if sinr >= self.gamma_ctrl { 1.0 } else { 0.0 };
        let cap = crate::coverage::capacity(sinr, self.s.radio.c_max_bps_per_hz);
        self.d.weights[i] * (covered + 0.05 * cap)
    }

    /// Gain of adding a station with these powers.
    fn gain(&self, served: &Served, list: &[(u32, f64)]) -> f64 {
        let mut g = 0.0;
        for &(i, p) in list {
            let i = i as usize;
            let (m, t) = (served.pmax[i], served.ptot[i]);
            g += self.value(i, m.max(p), t + p) - self.value(i, m, t);
        }
        g
    }
}

/// The candidate positions of the built-in optimisers: a `side × side` horizontal lattice over
/// the area plus the point above every task, each at `altitudes` altitudes evenly spread over
/// `ecsn.alt_m`; only those where a station may hover (in the drawn area, in no no-fly zone:
/// [`crate::airspace::Airspace::station_allowed`]).
pub(super) fn candidates(s: &Scenario, side: usize, altitudes: usize) -> Vec<[f64; 3]> {
    let [w, h] = s.area_m;
    let [lo, hi] = s.ecsn.alt_m;
    let alts: Vec<f64> = if altitudes <= 1 || hi <= lo {
        vec![0.5 * (lo + hi)]
    } else {
        (0..altitudes)
            .map(|i| lo + (hi - lo) * i as f64 / (altitudes - 1) as f64)
            .collect()
    };
    let side = side.max(1);
    let mut xy = Vec::new();
    for iy in 0..side {
        for ix in 0..side {
            xy.push([
                (ix as f64 + 0.5) * w / side as f64,
                (iy as f64 + 0.5) * h / side as f64,
            ]);
        }
    }
    xy.extend(s.tasks.iter().map(|t| t.pos_m));
    let airspace = crate::airspace::Airspace::of(s);
    xy.iter()
        .flat_map(|p| alts.iter().map(move |&z| [p[0], p[1], z]))
        .filter(|&q| airspace.station_allowed(q))
        .collect()
}

impl Deployer for Greedy3d {
    fn name(&self) -> &str {
        "greedy3d"
    }

    fn summary(&self) -> &str {
        "a relay tree grown from the depot by weighted coverage of the demand, in 3D; it places \
         nearly every station (the default before mincover)"
    }

    fn deploy(
        &self,
        ctx: &DeployContext<'_>,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<Vec<[f64; 3]>, DeployError> {
        let (s, ch) = (ctx.scenario, ctx.channel);
        let demand = DemandSet::build(s, ctx.routes);
        let cull_r = match ch.interference {
            Interference::Orthogonal => crate::channel::cover_radius_m(s, ch),
            Interference::CoChannel => f64::INFINITY,
        };
        let c = Ctx {
            s,
            ch,
            d: &demand,
            gamma_ctrl: db_to_lin(s.radio.ctrl_sinr_db),
            cull_r2: cull_r * cull_r,
        };
        let gamma_bh = db_to_lin(s.radio.backhaul_sinr_db);
        let mut served = Served {
            pmax: vec![0.0; demand.len()],
            ptot: vec![0.0; demand.len()],
        };
        for (i, p) in demand.points.iter().enumerate() {
            let w = ch.rx_power_w(s.depot_m, *p);
            served.pmax[i] = w;
            served.ptot[i] = w;
        }
        let cands = candidates(s, self.side, self.altitudes);
        let lists: Vec<Vec<(u32, f64)>> = cands.iter().map(|&q| c.powers(q)).collect();
        let link = |a: [f64; 3], b: [f64; 3]| ch.rx_power_w(a, b) / ch.noise_w >= gamma_bh;
        let mut linkable: Vec<bool> = cands.iter().map(|&q| link(q, s.depot_m)).collect();
        let mut used = vec![false; cands.len()];
        let mut chosen: Vec<[f64; 3]> = Vec::new();
        let mut chosen_lists: Vec<Vec<(u32, f64)>> = Vec::new();
        let task_points: Vec<usize> = (0..demand.len())
            .filter(|&i| demand.task[i].is_some())
            .collect();
        while chosen.len() < s.ecsn.max_bs {
            // Uncovered task demand, summed per task, for the attraction term.
            let mut pull = vec![0.0f64; s.tasks.len()];
            for &i in &task_points {
                if let Some(t) = demand.task[i]
                    && c.sinr(served.pmax[i], served.ptot[i]) < c.gamma_ctrl
                {
                    pull[t] += demand.weights[i];
                }
            }
            let uncovered: Vec<([f64; 2], f64)> = pull
                .iter()
                .enumerate()
                .filter(|(_, w)| **w > 0.0)
                .map(|(t, &w)| (s.tasks[t].pos_m, w))
                .collect();
            let mut scored: Vec<(f64, usize)> = Vec::new();
            for k in 0..cands.len() {
                if !linkable[k] || used[k] {
                    continue;
                }
                let mut score = c.gain(&served, &lists[k]);
                if self.attraction > 0.0 {
                    let q = cands[k];
                    let mut phi = 0.0;
                    for &(p, w) in &uncovered {
                        let d = ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt();
                        phi += w * libm::exp(-d / self.attraction_m);
                    }
                    score += self.attraction * phi;
                }
                if score > 1e-12 {
                    scored.push((score, k));
                }
            }
            scored.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
            // Under co-channel interference a new station can break links that exist: take the
            // best candidate that keeps every node joined to the depot (a few tries at most).
            let tries = if ch.interference == Interference::CoChannel {
                CO_CHANNEL_TRIES
            } else {
                1
            };
            let mut pick = None;
            for &(_, k) in scored.iter().take(tries) {
                if ch.interference == Interference::CoChannel {
                    let mut trial = chosen.clone();
                    trial.push(cands[k]);
                    if !all_reach_depot(s, ch, &trial) {
                        used[k] = true;
                        continue;
                    }
                }
                pick = Some(k);
                break;
            }
            let Some(k) = pick else { break };
            used[k] = true;
            let q = cands[k];
            for &(i, p) in &lists[k] {
                let i = i as usize;
                served.pmax[i] = served.pmax[i].max(p);
                served.ptot[i] += p;
            }
            chosen.push(q);
            chosen_lists.push(lists[k].clone());
            for (j, &cq) in cands.iter().enumerate() {
                if !linkable[j] && link(cq, q) {
                    linkable[j] = true;
                }
            }
            if !snapshot(&chosen) {
                return Err(DeployError::Cancelled);
            }
        }
        self.refine(&c, &mut chosen, snapshot)?;
        let trimmed = self.trim(&c, chosen);
        if !snapshot(&trimmed) {
            return Err(DeployError::Cancelled);
        }
        Ok(trimmed)
    }
}

/// True when every station has a backhaul path to the depot.
fn all_reach_depot(s: &Scenario, ch: &Channel, bs: &[[f64; 3]]) -> bool {
    let adj = backhaul::adjacency(ch, &backhaul::nodes(s, bs), s.radio.backhaul_sinr_db);
    backhaul::reaches_node0(&adj).iter().all(|&r| r)
}

impl Greedy3d {
    fn refine(
        &self,
        c: &Ctx<'_>,
        q: &mut [[f64; 3]],
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<(), DeployError> {
        let s = c.s;
        let n_pts = c.d.len();
        if q.is_empty() || self.refine_passes == 0 {
            return Ok(());
        }
        let depot: Vec<f64> =
            c.d.points
                .iter()
                .map(|p| c.ch.rx_power_w(s.depot_m, *p))
                .collect();
        let mut pw: Vec<Vec<f64>> = q.iter().map(|&b| dense(&c.powers(b), n_pts)).collect();
        let total = |pw: &[Vec<f64>]| -> f64 {
            let mut f = 0.0;
            for i in 0..n_pts {
                let (mut m, mut t) = (depot[i], depot[i]);
                for col in pw {
                    m = m.max(col[i]);
                    t += col[i];
                }
                f += c.value(i, m, t);
            }
            f
        };
        let mut best = total(&pw);
        let mut step_xy = s.area_m[0].max(s.area_m[1]) / self.side.max(1) as f64;
        let mut step_z = (s.ecsn.alt_m[1] - s.ecsn.alt_m[0]) / 4.0;
        for _ in 0..self.refine_passes {
            for j in 0..q.len() {
                let moves = [
                    [step_xy, 0.0, 0.0],
                    [-step_xy, 0.0, 0.0],
                    [0.0, step_xy, 0.0],
                    [0.0, -step_xy, 0.0],
                    [0.0, 0.0, step_z],
                    [0.0, 0.0, -step_z],
                ];
                for m in moves {
                    let old = q[j];
                    let new = super::clamp(s, [old[0] + m[0], old[1] + m[1], old[2] + m[2]]);
                    if new == old {
                        continue;
                    }
                    q[j] = new;
                    if !all_reach_depot(s, c.ch, q) {
                        q[j] = old;
                        continue;
                    }
                    let old_col = std::mem::replace(&mut pw[j], dense(&c.powers(new), n_pts));
                    let f = total(&pw);
                    if f > best + 1e-12 {
                        best = f;
                    } else {
                        q[j] = old;
                        pw[j] = old_col;
                    }
                }
            }
            if !snapshot(q) {
                return Err(DeployError::Cancelled);
            }
            step_xy *= 0.5;
            step_z *= 0.5;
        }
        Ok(())
    }
}

impl Greedy3d {
    /// Drops stations whose removal uncovers no demand point and keeps every other station
    /// joined to the depot: the greedy fills `max_bs` while capacity still rises, and this
    /// returns the stations that coverage does not need (the paper's deployment cost ω_d).
    fn trim(&self, c: &Ctx<'_>, q: Vec<[f64; 3]>) -> Vec<[f64; 3]> {
        let s = c.s;
        let n_pts = c.d.len();
        let depot: Vec<f64> =
            c.d.points
                .iter()
                .map(|p| c.ch.rx_power_w(s.depot_m, *p))
                .collect();
        let pw: Vec<Vec<f64>> = q.iter().map(|&b| dense(&c.powers(b), n_pts)).collect();
        let covered = |alive: &[bool]| -> f64 {
            let mut f = 0.0;
            for i in 0..n_pts {
                let (mut m, mut t) = (depot[i], depot[i]);
                for (j, col) in pw.iter().enumerate() {
                    if alive[j] {
                        m = m.max(col[i]);
                        t += col[i];
                    }
                }
                if c.sinr(m, t) >= c.gamma_ctrl {
                    f += c.d.weights[i];
                }
            }
            f
        };
        let mut alive = vec![true; q.len()];
        let full = covered(&alive);
        // Least useful first: the coverage lost without each station.
        let mut order: Vec<(f64, usize)> = (0..q.len())
            .map(|j| {
                alive[j] = false;
                let f = covered(&alive);
                alive[j] = true;
                (full - f, j)
            })
            .collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0).then(b.1.cmp(&a.1)));
        for (_, j) in order {
            alive[j] = false;
            let rest: Vec<[f64; 3]> = q
                .iter()
                .zip(&alive)
                .filter(|(_, a)| **a)
                .map(|(p, _)| *p)
                .collect();
            if covered(&alive) < full - 1e-12 || !all_reach_depot(s, c.ch, &rest) {
                alive[j] = true;
            }
        }
        q.into_iter()
            .zip(alive)
            .filter(|(_, a)| *a)
            .map(|(p, _)| p)
            .collect()
    }
}

fn dense(list: &[(u32, f64)], n: usize) -> Vec<f64> {
    let mut v = vec![0.0; n];
    for &(i, p) in list {
        v[i as usize] = p;
    }
    v
}
