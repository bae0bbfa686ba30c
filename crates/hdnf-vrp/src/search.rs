//! Local search: ruin and recreate in the style of SISR (Christiaens & Vanden Berghe, 2020,
//! "Slack Induction by String Removals") inside simulated annealing.
//!
//! * Ruin: pick a random seed customer; walk its neighbours by distance and, in each not yet
//!   ruined route met on the way, remove a string (consecutive customers) or a split string
//!   (a string with a preserved block inside) that contains the neighbour.
//! * Recreate: reinsert the removed and all still unassigned customers, one by one, in a random,
//!   demand-, far- or close-first order, each at its cheapest feasible position, skipping each
//!   position with a small probability ("blinks").
//! * Accept: fewer unassigned customers always wins, more always loses; otherwise simulated
//!   annealing on the objective with an exponentially falling temperature.
//!
//! Everything is driven by a ChaCha8 generator seeded from `Options::seed`, and by a fixed
//! iteration budget, so a run is reproducible.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::construct::insert;
use crate::problem::{DEPOT, Problem, Route};

const NONE: usize = usize::MAX;
/// Length of each customer's neighbour list (the nearest customers, itself first).
const NEIGHBOURS: usize = 100;
/// Average number of customers removed per ruin (SISR: c̄).
const AVG_REMOVED: f64 = 10.0;
/// Longest string removed from one route (SISR: L^max).
const MAX_STRING: f64 = 10.0;
/// Probability of a split string instead of a plain string.
const SPLIT_RATE: f64 = 0.5;
/// Probability of stopping the growth of the preserved block of a split string.
const SPLIT_DEPTH: f64 = 0.01;
/// Probability of skipping an insertion position.
const BLINK_RATE: f64 = 0.01;
/// Start and final temperature, relative to the initial objective per customer.
const T0_REL: f64 = 0.5;
const TF_REL: f64 = 0.005;

struct State {
    routes: Vec<Route>,
    /// Route of every node, `NONE` when unassigned (and for the depot).
    route_of: Vec<usize>,
    unassigned: Vec<usize>,
}

impl State {
    fn cost(&self) -> f64 {
        self.routes.iter().map(|r| r.cost).sum()
    }

    /// Lexicographic key: (unassigned customers, objective).
    fn better_than(&self, cost: f64, other_unassigned: usize, other_cost: f64) -> bool {
        self.unassigned.len() < other_unassigned
            || (self.unassigned.len() == other_unassigned && cost < other_cost)
    }
}

fn copy_route(dst: &mut Route, src: &Route) {
    dst.nodes.clone_from(&src.nodes);
    dst.arrival.clone_from(&src.arrival);
    dst.start.clone_from(&src.start);
    dst.latest.clone_from(&src.latest);
    dst.cumdist.clone_from(&src.cumdist);
    dst.delivered.clone_from(&src.delivered);
    dst.wait_after.clone_from(&src.wait_after);
    dst.load = src.load;
    dst.distance = src.distance;
    dst.energy_j = src.energy_j;
    dst.wait_s = src.wait_s;
    dst.cost = src.cost;
    dst.payload_ok = src.payload_ok;
    dst.time_ok = src.time_ok;
    dst.return_ok = src.return_ok;
    dst.energy_ok = src.energy_ok;
}

/// Copy-on-write journal of the routes one iteration touched.
struct Journal {
    touched: Vec<bool>,
    saved: Vec<(usize, Route)>,
    spares: Vec<Route>,
    unassigned: Vec<usize>,
}

impl Journal {
    fn begin(&mut self, st: &State) {
        self.unassigned.clone_from(&st.unassigned);
    }

    fn save(&mut self, st: &State, r: usize) {
        if !self.touched[r] {
            self.touched[r] = true;
            let mut copy = self.spares.pop().unwrap_or_default();
            copy_route(&mut copy, &st.routes[r]);
            self.saved.push((r, copy));
        }
    }

    fn commit(&mut self) {
        for (r, route) in self.saved.drain(..) {
            self.touched[r] = false;
            self.spares.push(route);
        }
    }

    fn rollback(&mut self, st: &mut State) {
        for (r, mut route) in self.saved.drain(..) {
            self.touched[r] = false;
            std::mem::swap(&mut st.routes[r], &mut route);
            for &c in &st.routes[r].nodes {
                st.route_of[c] = r;
            }
            self.spares.push(route);
        }
        std::mem::swap(&mut st.unassigned, &mut self.unassigned);
        for &c in &st.unassigned {
            st.route_of[c] = NONE;
        }
    }
}

struct Search<'a> {
    pb: &'a Problem,
    rng: ChaCha8Rng,
    /// For every customer node, the `NEIGHBOURS` nearest customer nodes by increasing distance
    /// (itself first).
    neighbours: Vec<Vec<usize>>,
    avg_removed: f64,
    journal: Journal,
    removed: Vec<usize>,
    ruined: Vec<usize>,
}

/// Improves `routes` (and tries to place `unassigned`) for `iterations` ruin-and-recreate steps.
/// Never makes a route infeasible, never adds routes, never leaves more customers unassigned.
pub(crate) fn improve(
    pb: &Problem,
    routes: Vec<Route>,
    unassigned: Vec<usize>,
    iterations: usize,
    seed: u64,
    stop: &dyn Fn() -> bool,
) -> Option<(Vec<Route>, Vec<usize>)> {
    let n = pb.nn - 1;
    if n == 0 || routes.is_empty() || iterations == 0 {
        return Some((routes, unassigned));
    }
    let mut route_of = vec![NONE; pb.nn];
    for (r, route) in routes.iter().enumerate() {
        for &c in &route.nodes {
            route_of[c] = r;
        }
    }
    let mut cur = State {
        routes,
        route_of,
        unassigned,
    };
    let neighbours = (1..pb.nn)
        .map(|c| {
            let mut v: Vec<usize> = (1..pb.nn).collect();
            let by_distance =
                |a: &usize, b: &usize| pb.d(c, *a).total_cmp(&pb.d(c, *b)).then(a.cmp(b));
            if v.len() > NEIGHBOURS {
                v.select_nth_unstable_by(NEIGHBOURS - 1, by_distance);
                v.truncate(NEIGHBOURS);
            }
            v.sort_by(by_distance);
            v
        })
        .collect();
    let nr = cur.routes.len();
    let mut s = Search {
        pb,
        rng: ChaCha8Rng::seed_from_u64(seed),
        neighbours,
        avg_removed: AVG_REMOVED.min((0.3 * n as f64).max(1.0)),
        journal: Journal {
            touched: vec![false; nr],
            saved: Vec::new(),
            spares: Vec::new(),
            unassigned: Vec::new(),
        },
        removed: Vec::new(),
        ruined: Vec::new(),
    };

    let mut cur_cost = cur.cost();
    let mut best_routes = cur.routes.clone();
    let mut best_unassigned = cur.unassigned.clone();
    let mut best_cost = cur_cost;
    let scale = if cur_cost.is_finite() && cur_cost > 0.0 {
        cur_cost / n as f64
    } else {
        0.0
    };
    let t0 = T0_REL * scale;
    let tf = TF_REL * scale;

    for it in 0..iterations {
        if it % STOP_EVERY == 0 && stop() {
            return None;
        }
        let temp = t0 * (tf / t0).powf(it as f64 / iterations as f64);
        s.journal.begin(&cur);
        let cur_unassigned = cur.unassigned.len();
        s.ruin(&mut cur);
        s.recreate(&mut cur);
        let cost = cur.cost();
        let accept = if cur.unassigned.len() != cur_unassigned {
            cur.unassigned.len() < cur_unassigned
        } else if temp > 0.0 {
            let u: f64 = s.rng.random();
            cost < cur_cost - temp * u.ln()
        } else {
            cost <= cur_cost
        };
        if accept {
            s.journal.commit();
            cur_cost = cost;
            if cur.better_than(cost, best_unassigned.len(), best_cost) {
                best_cost = cost;
                best_unassigned.clone_from(&cur.unassigned);
                for (dst, src) in best_routes.iter_mut().zip(&cur.routes) {
                    copy_route(dst, src);
                }
            }
        } else {
            s.journal.rollback(&mut cur);
        }
    }
    Some((best_routes, best_unassigned))
}

/// The local search asks its stop probe every this many iterations (each takes microseconds
/// to about a millisecond at 200 customers).
const STOP_EVERY: usize = 32;

impl Search<'_> {
    fn ruin(&mut self, st: &mut State) {
        self.removed.clear();
        self.ruined.clear();
        let mut assigned = 0usize;
        let mut used = 0usize;
        for r in &st.routes {
            if !r.is_empty() {
                assigned += r.len();
                used += 1;
            }
        }
        if assigned == 0 {
            return;
        }
        let avg_len = assigned as f64 / used as f64;
        let ls_max = MAX_STRING.min(avg_len);
        let ks_max = 4.0 * self.avg_removed / (1.0 + ls_max) - 1.0;
        let ks = (self.rng.random_range(1.0..ks_max.max(1.0) + 1.0) as usize).max(1);
        // A random assigned customer as seed.
        let mut k = self.rng.random_range(0..assigned);
        let mut seed = DEPOT;
        for r in &st.routes {
            if k < r.len() {
                seed = r.nodes[k];
                break;
            }
            k -= r.len();
        }
        if seed == DEPOT {
            return;
        }
        for i in 0..self.neighbours[seed - 1].len() {
            if self.ruined.len() >= ks {
                break;
            }
            let c = self.neighbours[seed - 1][i];
            let r = st.route_of[c];
            if r == NONE || self.ruined.contains(&r) {
                continue;
            }
            let len = st.routes[r].len();
            let lmax = (len as f64).min(ls_max);
            let l = (self.rng.random_range(1.0..lmax + 1.0) as usize).clamp(1, len);
            let pos = st.routes[r].nodes.iter().position(|&x| x == c).unwrap_or(0);
            self.journal.save(st, r);
            let (from, to, keep) = if l < len && self.rng.random::<f64>() < SPLIT_RATE {
                self.split_string(len, l, pos)
            } else {
                self.string(len, l, pos)
            };
            let route = &mut st.routes[r];
            let mut idx = 0;
            route.nodes.retain(|&x| {
                let i = idx;
                idx += 1;
                let drop = i >= from && i < to && !(i >= keep.0 && i < keep.1);
                if drop {
                    self.removed.push(x);
                }
                !drop
            });
            route.update(self.pb);
            for &x in &self.removed {
                st.route_of[x] = NONE;
            }
            self.ruined.push(r);
        }
    }

    /// A string of `l` positions containing `pos` in a route of `len`: (from, to, no block kept).
    fn string(&mut self, len: usize, l: usize, pos: usize) -> (usize, usize, (usize, usize)) {
        let lo = (pos + 1).saturating_sub(l);
        let hi = pos.min(len - l);
        let from = self.rng.random_range(lo..=hi.max(lo));
        (from, from + l, (0, 0))
    }

    /// A string of `l + m` positions containing `pos`, of which a block of `m` is kept.
    fn split_string(&mut self, len: usize, l: usize, pos: usize) -> (usize, usize, (usize, usize)) {
        let mut m = 1;
        while l + m < len && self.rng.random::<f64>() > SPLIT_DEPTH {
            m += 1;
        }
        let (from, to, _) = self.string(len, l + m, pos);
        let keep_from = from + self.rng.random_range(0..=l);
        (from, to, (keep_from, keep_from + m))
    }

    fn recreate(&mut self, st: &mut State) {
        let pb = self.pb;
        self.removed.append(&mut st.unassigned);
        let mut pool = std::mem::take(&mut self.removed);
        pool.shuffle(&mut self.rng);
        match self.rng.random_range(0..11) {
            0..=3 => {}
            4..=7 => pool.sort_by(|&a, &b| pb.demand[b].total_cmp(&pb.demand[a])),
            8..=9 => pool.sort_by(|&a, &b| pb.d(DEPOT, b).total_cmp(&pb.d(DEPOT, a))),
            _ => pool.sort_by(|&a, &b| pb.d(DEPOT, a).total_cmp(&pb.d(DEPOT, b))),
        }
        let nr = st.routes.len();
        for &c in &pool {
            let mut best = f64::INFINITY;
            let mut choice = None;
            let offset = self.rng.random_range(0..nr);
            let mut empty_tried = false;
            for k in 0..nr {
                let r = (k + offset) % nr;
                let route = &st.routes[r];
                if route.is_empty() {
                    if empty_tried {
                        continue;
                    }
                    empty_tried = true;
                }
                if !crate::problem::leq(route.load + pb.demand[c], pb.capacity) {
                    continue;
                }
                let rng = &mut self.rng;
                if let Some(p) =
                    route.best_insertion(pb, c, &mut best, || rng.random::<f64>() < BLINK_RATE)
                {
                    choice = Some((r, p));
                }
            }
            let placed = match choice {
                Some((r, p)) => {
                    self.journal.save(st, r);
                    let ok = insert(pb, &mut st.routes[r], p, c).is_ok();
                    if ok {
                        st.route_of[c] = r;
                    }
                    ok
                }
                None => false,
            };
            if !placed {
                st.unassigned.push(c);
            }
        }
        pool.clear();
        self.removed = pool;
    }
}
