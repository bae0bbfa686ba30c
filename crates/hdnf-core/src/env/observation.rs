//! The agents' observations (`o_i` of the paper's §IV-B, and [`EnvConfig::backhaul_obs`]'s
//! backhaul state) and the guide targets they point to.

use super::*;

impl Env {
    /// Every agent's observation, in a fixed layout: `q_i` (3, normalised), `h_metric` (4),
    /// `n_topo` (3k: the k nearest neighbours' offsets normalised by the area and the altitude
    /// range, zero-padded), `l_i` (1: 1 above the middle altitude), `v_guide` (3: the unit
    /// vector towards the [`Guide`] target, z towards the middle altitude; zero at the target).
    pub fn observations(&self) -> Vec<Observation> {
        let [w, hgt] = self.s.area_m;
        let [lo, hi] = self.s.ecsn.alt_m;
        let span = (hi - lo).max(1.0);
        let mid = 0.5 * (lo + hi);
        let targets = self.guide_targets();
        (0..self.q.len())
            .map(|i| {
                let target = targets[i];
                let qi = self.q[i];
                let mut o = vec![qi[0] / w, qi[1] / hgt, (qi[2] - lo) / span];
                o.extend_from_slice(&self.h_metric());
                let mut others: Vec<(f64, usize)> = (0..self.q.len())
                    .filter(|&j| j != i)
                    .map(|j| (dist2(qi, self.q[j]), j))
                    .collect();
                others.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
                for slot in 0..self.cfg.k_neighbours {
                    match others.get(slot) {
                        Some(&(_, j)) => {
                            let qj = self.q[j];
                            o.extend_from_slice(&[
                                (qj[0] - qi[0]) / w,
                                (qj[1] - qi[1]) / hgt,
                                (qj[2] - qi[2]) / span,
                            ]);
                        }
                        None => o.extend_from_slice(&[0.0; 3]),
                    }
                }
                o.push(if qi[2] > mid { 1.0 } else { 0.0 });
                let g = [
                    (target[0] - qi[0]) / w,
                    (target[1] - qi[1]) / hgt,
                    (mid - qi[2]) / span,
                ];
                let norm = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
                if norm > 1e-12 {
                    o.extend_from_slice(&[g[0] / norm, g[1] / norm, g[2] / norm]);
                } else {
                    o.extend_from_slice(&[0.0; 3]);
                }
                if let Some(b) = self.backhaul_obs.get(i) {
                    o.extend_from_slice(b);
                }
                o
            })
            .collect()
    }

    /// Length of one observation ([`EnvConfig::observation_len`]).
    pub fn observation_len(&self) -> usize {
        self.cfg.observation_len()
    }

    /// Each agent's horizontal `v_guide` target ([`Guide`]). With [`Guide::Voronoi`], an
    /// agent whose cells have no outage gets its own position; with [`Guide::Centroid`] and no
    /// outage anywhere, every agent gets the area's centre.
    pub(super) fn guide_targets(&self) -> Vec<[f64; 2]> {
        let g = self.cfg.grid_side.max(1);
        let [w, h] = self.s.area_m;
        let cell = |r: usize, col: usize| {
            (
                (col as f64 + 0.5) * w / g as f64,
                (r as f64 + 0.5) * h / g as f64,
            )
        };
        let n = self.q.len();
        if self.cfg.guide == Guide::Centroid {
            let (mut sx, mut sy, mut sw) = (0.0, 0.0, 0.0);
            for c in 0..3 {
                for r in 0..g {
                    for col in 0..g {
                        let v = self.grid[(c * g + r) * g + col];
                        sx += v * (col as f64 + 0.5) * w / g as f64;
                        sy += v * (r as f64 + 0.5) * h / g as f64;
                        sw += v;
                    }
                }
            }
            let t = if sw > 0.0 {
                [sx / sw, sy / sw]
            } else {
                [0.5 * w, 0.5 * h]
            };
            return vec![t; n];
        }
        // Per agent: Σ v·x, Σ v·y and Σ v over its cells (the nearest agent's; ties to the
        // lowest index), v summed over the three channels.
        let mut acc = vec![[0.0f64; 3]; n];
        for r in 0..g {
            for col in 0..g {
                let v: f64 = (0..3).map(|c| self.grid[(c * g + r) * g + col]).sum();
                if v <= 0.0 || n == 0 {
                    continue;
                }
                let (x, y) = cell(r, col);
                let d2 = |q: &[f64; 3]| (q[0] - x).powi(2) + (q[1] - y).powi(2);
                let mut owner = 0;
                for j in 1..n {
                    if d2(&self.q[j]) < d2(&self.q[owner]) {
                        owner = j;
                    }
                }
                acc[owner][0] += v * x;
                acc[owner][1] += v * y;
                acc[owner][2] += v;
            }
        }
        acc.iter()
            .zip(&self.q)
            .map(|(a, q)| {
                if a[2] > 0.0 {
                    [a[0] / a[2], a[1] / a[2]]
                } else {
                    [q[0], q[1]]
                }
            })
            .collect()
    }

    /// [`EnvConfig::backhaul_obs`]'s numbers for every agent, from the backhaul of the open
    /// stations (SPEC §4: hops by breadth-first search from the depot).
    pub(super) fn backhaul_state(&self) -> Vec<[f64; BACKHAUL_OBS_LEN]> {
        let open: Vec<usize> = (0..self.q.len())
            .filter(|&i| self.gate[i] > self.cfg.gate_threshold)
            .collect();
        let bs: Vec<[f64; 3]> = open.iter().map(|&i| self.q[i]).collect();
        let nodes = backhaul::nodes(&self.s, &bs);
        let adj = backhaul::adjacency(&self.ch, &nodes, self.s.radio.backhaul_sinr_db);
        let mut hops = vec![usize::MAX; nodes.len()];
        hops[0] = 0;
        let mut queue = std::collections::VecDeque::from([0usize]);
        while let Some(a) = queue.pop_front() {
            for b in 0..nodes.len() {
                if adj[a][b] && hops[b] == usize::MAX {
                    hops[b] = hops[a] + 1;
                    queue.push_back(b);
                }
            }
        }
        // Agent index -> graph node (1 + its place among the open ones).
        let mut node_of = vec![None; self.q.len()];
        for (k, &i) in open.iter().enumerate() {
            node_of[i] = Some(k + 1);
        }
        let joined: Vec<usize> = (0..nodes.len())
            .filter(|&k| hops[k] != usize::MAX)
            .collect();
        let depot = self.s.depot_m;
        let side = self.s.area_m[0].max(self.s.area_m[1]);
        (0..self.q.len())
            .map(|i| {
                let qi = self.q[i];
                let me = node_of[i];
                let h = me.map(|k| hops[k]).filter(|&h| h != usize::MAX);
                let nearest = joined
                    .iter()
                    .filter(|&&k| Some(k) != me)
                    .map(|&k| dist2(qi, nodes[k]).sqrt())
                    .fold(f64::INFINITY, f64::min);
                [
                    if h.is_some() { 1.0 } else { 0.0 },
                    h.map_or(1.0, |h| (h as f64 / BACKHAUL_HOPS_SCALE).min(1.0)),
                    (depot[0] - qi[0]) / OBS_SCALE_M,
                    (depot[1] - qi[1]) / OBS_SCALE_M,
                    if nearest.is_finite() {
                        nearest / OBS_SCALE_M
                    } else {
                        1.0
                    },
                    side / OBS_SCALE_M,
                ]
            })
            .collect()
    }
}
