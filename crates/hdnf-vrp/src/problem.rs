//! Internal, preprocessed form of an [`Instance`] and the per-route cache that makes every
//! insertion check O(1).
//!
//! Nodes are numbered `0` (the depot) and `1..=n` (customer `k` of the chosen subset is node
//! `k + 1`). All per-node data live in flat vectors; distances and travel times in flat
//! `(n + 1)²` matrices.

use crate::{EnergyLimit, EnergyModel, Instance, Objective, Reason};

/// The depot's node number.
pub(crate) const DEPOT: usize = 0;

/// `a <= b` up to a relative tolerance of 1e-9, so that the O(1) checks (which subtract) and the
/// forward simulation (which adds) agree on routes that meet a bound exactly.
#[inline]
pub(crate) fn leq(a: f64, b: f64) -> bool {
    a <= b + 1e-9 * b.abs().max(1.0)
}

#[inline]
fn euclid(a: &[f64; 2], b: &[f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

pub(crate) struct Problem {
    /// Number of nodes, depot included.
    pub nn: usize,
    /// For node `k >= 1`, the index of its customer in `Instance::customers`.
    pub customer_of: Vec<usize>,
    pos: Vec<[f64; 2]>,
    /// `nn × nn` distances, or `None` to compute them on the fly (for one-off route schedules).
    dist: Option<Vec<f64>>,
    speed: f64,
    pub ready: Vec<f64>,
    pub due: Vec<f64>,
    pub service: Vec<f64>,
    pub demand: Vec<f64>,
    pub capacity: f64,
    pub energy: Option<EnergyLimit>,
    pub objective: Objective,
}

impl Problem {
    /// Builds the problem over the customers `subset` (indices into `inst.customers`, which the
    /// caller guarantees to be in range). With `matrix`, distances are precomputed (O(n²)
    /// memory); otherwise computed when asked for.
    pub fn new(inst: &Instance, subset: &[usize], matrix: bool) -> Problem {
        let nn = subset.len() + 1;
        let mut pos = Vec::with_capacity(nn);
        let mut ready = Vec::with_capacity(nn);
        let mut due = Vec::with_capacity(nn);
        let mut service = Vec::with_capacity(nn);
        let mut demand = Vec::with_capacity(nn);
        pos.push(inst.depot_pos);
        ready.push(0.0);
        due.push(inst.depot_due_s.unwrap_or(f64::INFINITY));
        service.push(0.0);
        demand.push(0.0);
        for &k in subset {
            let c = &inst.customers[k];
            pos.push(c.pos);
            ready.push(c.ready_s);
            due.push(c.due_s);
            service.push(c.service_s);
            demand.push(c.demand);
        }
        let dist = matrix.then(|| {
            let mut dist = Vec::with_capacity(nn * nn);
            for a in &pos {
                dist.extend(pos.iter().map(|b| euclid(a, b)));
            }
            dist
        });
        Problem {
            nn,
            customer_of: subset.to_vec(),
            pos,
            dist,
            speed: inst.speed,
            ready,
            due,
            service,
            demand,
            capacity: inst.capacity,
            energy: inst.energy,
            objective: inst.objective,
        }
    }

    /// Distance between nodes (coordinate units).
    #[inline]
    pub fn d(&self, a: usize, b: usize) -> f64 {
        match &self.dist {
            Some(m) => m[a * self.nn + b],
            None => euclid(&self.pos[a], &self.pos[b]),
        }
    }

    /// Travel time between nodes (s).
    #[inline]
    pub fn t(&self, a: usize, b: usize) -> f64 {
        self.d(a, b) / self.speed
    }

    /// Every distance and travel time is finite (checks the matrix; true without one).
    pub fn all_finite(&self) -> bool {
        self.dist
            .iter()
            .flatten()
            .all(|&d| d.is_finite() && (d / self.speed).is_finite())
    }

    /// Energy (J) of a route with total `distance`, total `load` and `carried` = Σ len·load.
    #[inline]
    fn energy_of(&self, distance: f64, load: f64, carried: f64) -> f64 {
        match self.energy {
            None => 0.0,
            Some(e) => match e.model {
                EnergyModel::CarriedPayload => e.eta_j_per_m_kg * carried,
                EnergyModel::PaperLinear => e.eta_j_per_m_kg * distance * load,
            },
        }
    }

    /// The objective value of one route.
    #[inline]
    fn route_cost(&self, distance: f64, energy_j: f64, wait_s: f64) -> f64 {
        match self.objective {
            Objective::Distance => distance,
            Objective::Hdnf {
                omega_e,
                omega_wait,
            } => omega_e * energy_j + omega_wait * wait_s,
        }
    }
}

/// One route with its cached schedule. Positions `0` and `len + 1` are the depot.
#[derive(Clone, Debug, Default)]
pub(crate) struct Route {
    /// Customer nodes in visiting order (no depot).
    pub nodes: Vec<usize>,
    /// Arrival time (s) per position.
    pub arrival: Vec<f64>,
    /// Service start time (s) per position: `max(arrival, ready)`; at the depot, the arrival.
    pub start: Vec<f64>,
    /// Latest service start (s) per position that keeps the rest of the route feasible.
    pub latest: Vec<f64>,
    /// Distance from the depot to each position along the route.
    pub cumdist: Vec<f64>,
    /// Demand delivered up to and including each position.
    pub delivered: Vec<f64>,
    /// The waits (s) at each position and after it, summed (what an insertion before the
    /// position can remove downstream).
    pub wait_after: Vec<f64>,
    pub load: f64,
    pub distance: f64,
    pub energy_j: f64,
    pub wait_s: f64,
    pub cost: f64,
    pub payload_ok: bool,
    pub time_ok: bool,
    pub return_ok: bool,
    pub energy_ok: bool,
}

/// Outcome of checking one insertion.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Check {
    Ok,
    Fail(Reason),
}

impl Route {
    pub fn new(pb: &Problem) -> Route {
        let mut r = Route::default();
        r.update(pb);
        r
    }

    #[inline]
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    #[inline]
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Node at route position `pos` (0 and `len + 1` are the depot).
    #[inline]
    pub fn node_at(&self, pos: usize) -> usize {
        if pos == 0 || pos > self.nodes.len() {
            DEPOT
        } else {
            self.nodes[pos - 1]
        }
    }

    pub fn feasible(&self) -> bool {
        self.payload_ok && self.time_ok && self.return_ok && self.energy_ok
    }

    /// Recomputes the whole cache by forward and backward simulation: O(len).
    pub fn update(&mut self, pb: &Problem) {
        self.update_with_extra(pb, &[]);
    }

    /// [`Self::update`] with leg `k` of the route (depot → first stop is leg 0) flown
    /// `extra_m[k]` longer than its straight line (0 beyond the slice): its travel time and
    /// the energy it takes grow with it.
    pub fn update_with_extra(&mut self, pb: &Problem, extra_m: &[f64]) {
        let extra = |k: usize| extra_m.get(k).copied().unwrap_or(0.0);
        let m = self.nodes.len();
        let np = m + 2;
        self.arrival.clear();
        self.start.clear();
        self.cumdist.clear();
        self.delivered.clear();
        self.arrival.push(0.0);
        self.start.push(0.0);
        self.cumdist.push(0.0);
        self.delivered.push(0.0);
        let mut time_ok = true;
        let mut wait = 0.0;
        let mut prev = DEPOT;
        for i in 1..np {
            let node = self.node_at(i);
            let arr =
                self.start[i - 1] + pb.service[prev] + pb.t(prev, node) + extra(i - 1) / pb.speed;
            let s = if node == DEPOT {
                arr
            } else {
                if pb.ready[node] > arr {
                    wait += pb.ready[node] - arr;
                }
                arr.max(pb.ready[node])
            };
            if node != DEPOT && !leq(s, pb.due[node]) {
                time_ok = false;
            }
            self.arrival.push(arr);
            self.start.push(s);
            self.cumdist
                .push(self.cumdist[i - 1] + pb.d(prev, node) + extra(i - 1));
            self.delivered.push(self.delivered[i - 1] + pb.demand[node]);
            prev = node;
        }
        self.distance = self.cumdist[np - 1];
        self.load = self.delivered[np - 1];
        self.latest.clear();
        self.latest.resize(np, 0.0);
        self.latest[np - 1] = pb.due[DEPOT];
        for i in (0..np - 1).rev() {
            let node = self.node_at(i);
            let next = self.node_at(i + 1);
            let due = if i == 0 { f64::INFINITY } else { pb.due[node] };
            self.latest[i] = due.min(
                self.latest[i + 1] - pb.service[node] - pb.t(node, next) - extra(i) / pb.speed,
            );
        }
        self.wait_after.clear();
        self.wait_after.resize(np, 0.0);
        for i in (1..np - 1).rev() {
            let node = self.nodes[i - 1];
            let w = (pb.ready[node] - self.arrival[i]).max(0.0);
            self.wait_after[i] = self.wait_after[i + 1] + w;
        }
        let mut carried = 0.0;
        for i in 0..np - 1 {
            let leg = self.cumdist[i + 1] - self.cumdist[i];
            carried += leg * (self.load - self.delivered[i]);
        }
        self.energy_j = pb.energy_of(self.distance, self.load, carried);
        self.wait_s = wait;
        self.cost = pb.route_cost(self.distance, self.energy_j, self.wait_s);
        self.payload_ok = leq(self.load, pb.capacity);
        self.time_ok = time_ok;
        self.return_ok = leq(self.start[np - 1], pb.due[DEPOT]);
        self.energy_ok = match pb.energy {
            None => true,
            Some(e) => leq(self.energy_j, e.battery_j),
        };
    }

    /// Arrival time (s) at customer `c` if inserted between positions `p` and `p + 1`.
    #[inline]
    fn arrival_if_inserted(&self, pb: &Problem, p: usize, c: usize) -> f64 {
        let prev = self.node_at(p);
        self.start[p] + pb.service[prev] + pb.t(prev, c)
    }

    /// Energy increase (J) if `c` is inserted between positions `p` and `p + 1`.
    #[inline]
    fn delta_energy(&self, pb: &Problem, p: usize, c: usize) -> f64 {
        let Some(e) = pb.energy else { return 0.0 };
        let prev = self.node_at(p);
        let next = self.node_at(p + 1);
        let dd = pb.d(prev, c) + pb.d(c, next) - pb.d(prev, next);
        let w = pb.demand[c];
        match e.model {
            EnergyModel::CarriedPayload => {
                // Every leg before `prev` carries `w` more; the leg prev→next is replaced by
                // prev→c (with `w` more) and c→next (same load as before).
                let on_board = self.load - self.delivered[p];
                e.eta_j_per_m_kg * (w * (self.cumdist[p] + pb.d(prev, c)) + on_board * dd)
            }
            EnergyModel::PaperLinear => {
                e.eta_j_per_m_kg * (self.distance + dd) * (self.load + w) - self.energy_j
            }
        }
    }

    /// A floor on the route's energy (J) with `c` inserted anywhere: `c`'s load rides at least
    /// the straight way from the depot (carried payload), or the route gets no shorter (paper
    /// linear). [`Self::best_insertion`] lowers it by a relative 1e-6, far above rounding.
    fn energy_floor_j(&self, pb: &Problem, c: usize) -> f64 {
        let Some(e) = pb.energy else { return 0.0 };
        let w = pb.demand[c];
        match e.model {
            EnergyModel::CarriedPayload => self.energy_j + e.eta_j_per_m_kg * w * pb.d(DEPOT, c),
            EnergyModel::PaperLinear => e.eta_j_per_m_kg * self.distance * (self.load + w),
        }
    }

    /// Feasibility of inserting `c` between positions `p` and `p + 1`: O(1). Reports the first
    /// failed check in the order payload, time window, energy.
    pub fn check(&self, pb: &Problem, p: usize, c: usize) -> Check {
        match self.try_insert(pb, p, c) {
            Ok(_) => Check::Ok,
            Err(reason) => Check::Fail(reason),
        }
    }

    /// [`Self::check`], and for a feasible insertion `c`'s arrival (s) and the energy increase
    /// (J, [`Self::delta_energy`]; 0 without an energy limit), which the cost reads too.
    #[inline]
    fn try_insert(&self, pb: &Problem, p: usize, c: usize) -> Result<(f64, f64), Reason> {
        if !leq(self.load + pb.demand[c], pb.capacity) {
            return Err(Reason::Payload);
        }
        let arr = self.arrival_if_inserted(pb, p, c);
        if !leq(arr, pb.due[c]) {
            return Err(Reason::TimeWindow);
        }
        let start_c = arr.max(pb.ready[c]);
        let next = self.node_at(p + 1);
        let arr_next = start_c + pb.service[c] + pb.t(c, next);
        let start_next = if next == DEPOT {
            arr_next
        } else {
            arr_next.max(pb.ready[next])
        };
        if !leq(start_next, self.latest[p + 1]) {
            return Err(Reason::TimeWindow);
        }
        let mut de = 0.0;
        if let Some(e) = pb.energy {
            de = self.delta_energy(pb, p, c);
            if !leq(self.energy_j + de, e.battery_j) {
                return Err(Reason::Energy);
            }
        }
        Ok((arr, de))
    }

    /// Algorithm 1's marginal cost of inserting `c` between `p` and `p + 1` (feasibility not
    /// checked). `Distance`: Δdistance. `Hdnf`: `ω_e·ΔẼ + ω_wait·ΔW`, where ΔW is the wait of
    /// `c` itself; with `exact_wait`, also the change of the waits downstream, so that the
    /// value is the exact change of the route's objective.
    pub fn insertion_cost(&self, pb: &Problem, p: usize, c: usize, exact_wait: bool) -> f64 {
        match pb.objective {
            Objective::Distance => {
                let prev = self.node_at(p);
                let next = self.node_at(p + 1);
                pb.d(prev, c) + pb.d(c, next) - pb.d(prev, next)
            }
            Objective::Hdnf {
                omega_e,
                omega_wait,
            } => {
                let de = if omega_e != 0.0 {
                    self.delta_energy(pb, p, c)
                } else {
                    0.0
                };
                let mut dw = 0.0;
                if omega_wait != 0.0 {
                    let arr = self.arrival_if_inserted(pb, p, c);
                    dw = (pb.ready[c] - arr).max(0.0);
                    if exact_wait {
                        dw += self.downstream_wait_change(pb, p, c, arr.max(pb.ready[c]));
                    }
                }
                omega_e * de + omega_wait * dw
            }
        }
    }

    /// The local search's scan of this route for customer `c`: every position in order, each
    /// skipped when `blink()` says so (asked at every position, so that the caller's random
    /// stream does not depend on the costs), and otherwise taken when its exact insertion cost
    /// ([`Self::insertion_cost`] with `exact_wait`) is below `best` and the insertion is
    /// feasible ([`Self::check`]). Lowers `best` and returns the last position taken: what the
    /// loop of those two calls gives.
    ///
    /// A route whose energy floor ([`Self::energy_floor_j`]) is over the battery is not scanned.
    /// The waits an insertion removes downstream are at most the delay it adds at the next
    /// customer (each customer's wait absorbs part of the delay, and passes on the rest), and
    /// at most the waits there are, so a position whose cost without them exceeds `best` by
    /// more than rounding is dropped before they are counted.
    pub fn best_insertion(
        &self,
        pb: &Problem,
        c: usize,
        best: &mut f64,
        mut blink: impl FnMut() -> bool,
    ) -> Option<usize> {
        if let Some(e) = pb.energy
            && !leq(self.energy_floor_j(pb, c) * (1.0 - 1e-6), e.battery_j)
        {
            // No position fits the battery.
            for _ in 0..=self.len() {
                blink();
            }
            return None;
        }
        let Objective::Hdnf {
            omega_e,
            omega_wait,
        } = pb.objective
        else {
            let mut choice = None;
            for p in 0..=self.len() {
                if blink() {
                    continue;
                }
                let cost = self.insertion_cost(pb, p, c, true);
                if cost < *best && matches!(self.check(pb, p, c), Check::Ok) {
                    *best = cost;
                    choice = Some(p);
                }
            }
            return choice;
        };
        let m = self.len();
        let mut choice = None;
        for p in 0..=m {
            if blink() {
                continue;
            }
            // Both tests are pure, so the feasibility first (the cheaper, and the one that
            // fails most on full batteries) gives the same choice.
            let Ok((arr, de)) = self.try_insert(pb, p, c) else {
                continue;
            };
            let de = if omega_e != 0.0 { de } else { 0.0 };
            let mut dw = 0.0;
            if omega_wait != 0.0 {
                dw = (pb.ready[c] - arr).max(0.0);
                let start_c = arr.max(pb.ready[c]);
                if p < m {
                    // The delay at the next customer, and the waits there and after it, bound
                    // the waits removed.
                    let next = self.nodes[p];
                    let delay = (start_c + pb.service[c] + pb.t(c, next) - self.arrival[p + 1])
                        .max(0.0)
                        .min(self.wait_after[p + 1]);
                    let floor = omega_e * de + omega_wait * (dw - delay);
                    let slack = 1e-9 * (floor.abs() + omega_wait * (dw + delay) + best.abs());
                    if floor > *best + slack {
                        continue;
                    }
                }
                dw += self.downstream_wait_change(pb, p, c, start_c);
            }
            let cost = omega_e * de + omega_wait * dw;
            if cost < *best {
                *best = cost;
                choice = Some(p);
            }
        }
        choice
    }

    /// Change of the total wait (s) of the customers after position `p` when `c` is inserted
    /// there and served from `start_c`.
    fn downstream_wait_change(&self, pb: &Problem, p: usize, c: usize, start_c: f64) -> f64 {
        let m = self.nodes.len();
        let mut delta = 0.0;
        let mut prev = c;
        let mut prev_start = start_c;
        for j in p + 1..=m {
            let node = self.nodes[j - 1];
            let arr = prev_start + pb.service[prev] + pb.t(prev, node);
            let old_wait = (pb.ready[node] - self.arrival[j]).max(0.0);
            let new_wait = (pb.ready[node] - arr).max(0.0);
            delta += new_wait - old_wait;
            let s = arr.max(pb.ready[node]);
            if s <= self.start[j] {
                break;
            }
            prev = node;
            prev_start = s;
        }
        delta
    }
}
