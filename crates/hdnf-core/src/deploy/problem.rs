//! `mincover`'s covering problem: the candidates and their backhaul links
//! ([`CandidateGraph`], which needs no routes), and which demand point each candidate covers
//! ([`CoverProblem`]), each radius found once per pair of height classes.

use crate::channel::{Channel, db_to_lin};
use crate::scenario::Scenario;

/// The covering problem of one scenario: which demand point each candidate covers, and which
/// candidates link.
pub struct CoverProblem {
    /// Candidate positions, m.
    pub cands: Vec<[f64; 3]>,
    /// Demand points, m.
    pub points: Vec<[f64; 3]>,
    /// Per candidate, the demand points it covers (with the point's margin).
    pub covers: Vec<Vec<u32>>,
    /// Per demand point, whether the depot covers it.
    pub depot_covers: Vec<bool>,
    /// Per candidate, the candidates it has a backhaul link with.
    pub links: Vec<Vec<u32>>,
    /// Per candidate, whether it has a backhaul link with the depot.
    pub depot_link: Vec<bool>,
    /// Per demand point, the candidates that cover it.
    pub covered_by: Vec<Vec<u32>>,
}

/// The candidate positions of a cover and their backhaul links: what a cover needs before it
/// knows its demand, so that a plan builds it beside Stage One ([`super::Deployer::prepare`]).
#[derive(Debug, Clone)]
pub struct CandidateGraph {
    /// Candidate positions, m.
    pub cands: Vec<[f64; 3]>,
    /// Per candidate, the candidates it has a backhaul link with, in increasing order.
    pub links: Vec<Vec<u32>>,
    /// Per candidate, whether it has a backhaul link with the depot.
    pub depot_link: Vec<bool>,
}

impl CandidateGraph {
    /// The links of `cands` (orthogonal channels: a link needs the backhaul threshold over the
    /// noise).
    pub fn new(s: &Scenario, ch: &Channel, cands: Vec<[f64; 3]>) -> Self {
        let g_bh = db_to_lin(s.radio.backhaul_sinr_db) * ch.noise_w;
        let r_link = link_radius_m(s, ch);
        // The radius of every pair of heights, once; each candidate's partners on every worker.
        let cand_z = Classes::of(cands.iter().map(|q| (q[2].to_bits(), 0)));
        let link_z = Classes::of(cands.iter().map(|q| (q[2].to_bits(), g_bh.to_bits())));
        let link_r = Radii::new(ch, &cand_z, &link_z);
        let n = cands.len();
        let mut links = vec![Vec::new(); n];
        // Candidates sorted by x, so each one's partners within the link radius are a window.
        let mut by_x: Vec<u32> = (0..n as u32).collect();
        by_x.sort_by(|&a, &b| cands[a as usize][0].total_cmp(&cands[b as usize][0]));
        let partners: Vec<Vec<u32>> = crate::par::map_range(n, |ia| {
            let a = by_x[ia] as usize;
            let qa = cands[a];
            let mut out = Vec::new();
            for &b in &by_x[ia + 1..] {
                let qb = cands[b as usize];
                if qb[0] - qa[0] > r_link {
                    break;
                }
                let d2 = (qa[0] - qb[0]).powi(2) + (qa[1] - qb[1]).powi(2);
                if d2 <= r_link * r_link && link_r.reaches(a, b as usize, qa, qb, d2, g_bh) {
                    out.push(b);
                }
            }
            out
        });
        for (&a, list) in by_x.iter().zip(&partners) {
            for &b in list {
                links[a as usize].push(b);
                links[b as usize].push(a);
            }
        }
        for l in &mut links {
            l.sort_unstable();
        }
        let depot_link = cands
            .iter()
            .map(|&q| ch.rx_power_w(q, s.depot_m) >= g_bh)
            .collect();
        CandidateGraph {
            cands,
            links,
            depot_link,
        }
    }
}

impl CoverProblem {
    /// Builds the problem for `points` over `cands`, each point needing `Γ_ctrl` plus its margin
    /// in `margins_db` (none where the slice is short). Orthogonal channels: a point's SINR is
    /// the strongest source's power over the noise.
    pub fn new(
        s: &Scenario,
        ch: &Channel,
        cands: Vec<[f64; 3]>,
        points: Vec<[f64; 3]>,
        margins_db: &[f64],
    ) -> Self {
        Self::over(s, ch, CandidateGraph::new(s, ch, cands), points, margins_db)
    }

    /// [`CoverProblem::new`] over the candidates and links of `graph`.
    pub fn over(
        s: &Scenario,
        ch: &Channel,
        graph: CandidateGraph,
        points: Vec<[f64; 3]>,
        margins_db: &[f64],
    ) -> Self {
        let CandidateGraph {
            cands,
            links,
            depot_link,
        } = graph;
        let need_w: Vec<f64> = (0..points.len())
            .map(|i| {
                let m = margins_db.get(i).copied().unwrap_or(0.0);
                db_to_lin(s.radio.ctrl_sinr_db + m) * ch.noise_w
            })
            .collect();
        let r_cov = crate::channel::cover_radius_m(s, ch);
        // The radius of every pair of heights and power, once: `covers[k]` then tests distances
        // only. Each candidate's points on every worker.
        let cand_z = Classes::of(cands.iter().map(|q| (q[2].to_bits(), 0)));
        let point_z = Classes::of(
            points
                .iter()
                .zip(&need_w)
                .map(|(p, w)| (p[2].to_bits(), w.to_bits())),
        );
        let cover_r = Radii::new(ch, &cand_z, &point_z);
        // Points by x, so that each candidate's points within the cover radius are a window.
        let mut pts_x: Vec<u32> = (0..points.len() as u32).collect();
        pts_x.sort_by(|&a, &b| points[a as usize][0].total_cmp(&points[b as usize][0]));
        let xs: Vec<f64> = pts_x.iter().map(|&i| points[i as usize][0]).collect();
        let covers: Vec<Vec<u32>> = crate::par::map_range(cands.len(), |k| {
            let q = cands[k];
            let lo = xs.partition_point(|&x| x < q[0] - r_cov);
            let mut list: Vec<u32> = pts_x[lo..]
                .iter()
                .zip(&xs[lo..])
                .take_while(|&(_, &x)| x <= q[0] + r_cov)
                .map(|(&i, _)| i)
                .filter(|&i| {
                    let p = points[i as usize];
                    let d2 = (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
                    d2 <= r_cov * r_cov
                        && cover_r.reaches(k, i as usize, q, p, d2, need_w[i as usize])
                })
                .collect();
            list.sort_unstable();
            list
        });
        let depot_covers = points
            .iter()
            .zip(&need_w)
            .map(|(&p, &w)| ch.rx_power_w(s.depot_m, p) >= w)
            .collect();
        let mut covered_by = vec![Vec::new(); points.len()];
        for (k, list) in covers.iter().enumerate() {
            for &i in list {
                covered_by[i as usize].push(k as u32);
            }
        }
        CoverProblem {
            covered_by,
            cands,
            points,
            covers,
            depot_covers,
            links,
            depot_link,
        }
    }

    /// Per demand point, whether the depot or some candidate can cover it at all.
    pub fn coverable(&self) -> Vec<bool> {
        let mut c = self.depot_covers.clone();
        for list in &self.covers {
            for &i in list {
                c[i as usize] = true;
            }
        }
        c
    }

    /// The candidates of `set` that are joined to the depot through candidates of `set`, in
    /// `set`'s order.
    pub fn joined_part(&self, set: &[usize]) -> Vec<usize> {
        let seen = self.reach(set);
        set.iter()
            .zip(seen)
            .filter(|(_, s)| *s)
            .map(|(&k, _)| k)
            .collect()
    }

    /// Per member of `set`, whether it is joined to the depot through members of `set`.
    fn reach(&self, set: &[usize]) -> Vec<bool> {
        let mut seen: Vec<bool> = set.iter().map(|&k| self.depot_link[k]).collect();
        let mut stack: Vec<usize> = (0..set.len()).filter(|&i| seen[i]).collect();
        while let Some(i) = stack.pop() {
            let links = &self.links[set[i]];
            for j in 0..set.len() {
                if !seen[j] && links.binary_search(&(set[j] as u32)).is_ok() {
                    seen[j] = true;
                    stack.push(j);
                }
            }
        }
        seen
    }

    /// True when every candidate of `set` is joined to the depot through candidates of `set`.
    pub fn joined(&self, set: &[usize]) -> bool {
        self.reach(set).into_iter().all(|s| s)
    }

    /// Per demand point, how many sources of `set` (and the depot) cover it.
    pub fn counts(&self, set: &[usize]) -> Vec<u32> {
        let mut c: Vec<u32> = self.depot_covers.iter().map(|&d| d as u32).collect();
        for &k in set {
            for &i in &self.covers[k] {
                c[i as usize] += 1;
            }
        }
        c
    }
}

/// The distinct keys of a list (by their bits), and each item's index into them.
struct Classes {
    keys: Vec<(u64, u64)>,
    of: Vec<u32>,
}

impl Classes {
    fn of(items: impl Iterator<Item = (u64, u64)>) -> Self {
        let items: Vec<(u64, u64)> = items.collect();
        let mut keys = items.clone();
        keys.sort_unstable();
        keys.dedup();
        let of = items
            .iter()
            .map(|k| keys.binary_search(k).unwrap_or(0) as u32)
            .collect();
        Classes { keys, of }
    }
}

/// Whether a source reaches a point with a power: the received power falls with the horizontal
/// distance at a fixed height difference (when [`Channel::power_falls_with_distance`]), so the
/// answer is a radius per pair of heights and power ([`Channel::horizontal_reach_m`]), found
/// once for each pair of a source's height class and a target's (height, power) class.
/// Distances within a millimetre of a radius are evaluated exactly, so the answers are those of
/// [`Channel::rx_power_w`].
struct Radii<'a> {
    ch: &'a Channel,
    monotone: bool,
    /// Per source, per target: their classes.
    from: &'a [u32],
    to: &'a [u32],
    /// `radius_m[from class · targets' classes + to class]`.
    radius_m: Vec<f64>,
    to_classes: usize,
}

impl<'a> Radii<'a> {
    fn new(ch: &'a Channel, from: &'a Classes, to: &'a Classes) -> Self {
        let monotone = ch.power_falls_with_distance();
        let pairs: Vec<(f64, f64, f64)> = if monotone {
            from.keys
                .iter()
                .flat_map(|&(qz, _)| {
                    to.keys.iter().map(move |&(pz, w)| {
                        (f64::from_bits(qz), f64::from_bits(pz), f64::from_bits(w))
                    })
                })
                .collect()
        } else {
            Vec::new()
        };
        let radius_m = crate::par::map(&pairs, |&(qz, pz, need_w)| {
            let loss_db = 10.0 * libm::log10(ch.tx_w / need_w);
            ch.horizontal_reach_m(qz - pz, loss_db)
        });
        Radii {
            ch,
            monotone,
            from: &from.of,
            to: &to.of,
            radius_m,
            to_classes: to.keys.len(),
        }
    }

    /// Whether source `k` at `q` reaches target `i` at `p` (`d2` apart horizontally, m²) with
    /// `need_w`.
    fn reaches(&self, k: usize, i: usize, q: [f64; 3], p: [f64; 3], d2: f64, need_w: f64) -> bool {
        if !self.monotone {
            return self.ch.rx_power_w(q, p) >= need_w;
        }
        let r = self.radius_m[self.from[k] as usize * self.to_classes + self.to[i] as usize];
        let d = d2.sqrt();
        if d < r - 1e-3 {
            true
        } else if d > r + 1e-3 {
            false
        } else {
            self.ch.rx_power_w(q, p) >= need_w
        }
    }
}

/// The longest horizontal distance over which two stations in `ecsn.alt_m` (or a station and
/// the depot) can have a backhaul link, m, with a small margin: a cull radius.
pub fn link_radius_m(s: &Scenario, ch: &Channel) -> f64 {
    let max_loss_db = ch.max_loss_db(s.radio.backhaul_sinr_db);
    let top = s.ecsn.alt_m[1].max(s.depot_m[2]) - s.ecsn.alt_m[0].min(s.depot_m[2]);
    let mut best = 0.0f64;
    let mut dz = 0.0;
    while dz <= top + 5.0 {
        best = best.max(ch.horizontal_reach_m(dz, max_loss_db));
        dz += 5.0;
    }
    best * 1.02 + 1.0
}
