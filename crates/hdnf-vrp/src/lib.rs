//! Stage One of HDNF: task assignment and ordering for a fixed fleet, as a vehicle routing
//! problem with time windows (VRPTW), capacities and an optional energy limit.
//!
//! * [`solve`] runs the paper's Algorithm 1 (sequential cheapest insertion in order of urgency)
//!   and, optionally, a ruin-and-recreate local search on the same objective.
//! * [`route_schedule`] gives the timed schedule and feasibility of one route.
//! * [`solomon::parse`] reads Solomon VRPTW files, so that quality can be measured against the
//!   published best known solutions.
//!
//! Units: times in seconds from mission start, positions and distances in the instance's
//! coordinate units (metres for HDNF), speed in coordinate units per second, demand and capacity
//! in one unit (kg for HDNF), energy in joules. The library does no IO.

mod construct;
mod problem;
mod schedule;
mod search;
pub mod solomon;

pub use schedule::{RouteSchedule, StopSchedule, route_schedule, route_schedule_with_extra};

/// A task (HDNF) or customer (Solomon).
#[derive(Clone, Debug, PartialEq)]
pub struct Customer {
    /// The caller's id (Solomon: the `CUST NO.` column). Not used by the solver.
    pub id: u32,
    /// Ground position (coordinate units; m for HDNF).
    pub pos: [f64; 2],
    /// Payload to deliver (demand units; kg for HDNF), `>= 0`.
    pub demand: f64,
    /// Earliest service start (s), `>= 0`.
    pub ready_s: f64,
    /// Latest service start (s), `>= ready_s`; may be `+inf`.
    pub due_s: f64,
    /// Service duration (s), `>= 0`.
    pub service_s: f64,
}

/// How a route's energy Ẽ is computed from straight legs (SPEC §6).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnergyModel {
    /// `Ẽ = η·Σ_legs len(leg)·(load on board during the leg)`: the vehicle leaves with the whole
    /// route's demand and drops each customer's demand there, so the last leg home is empty.
    CarriedPayload,
    /// The paper's eq. 15 literally: `Ẽ = η·L_route·Σ demand`.
    PaperLinear,
}

impl EnergyModel {
    /// The SPEC's name: `"carried_payload"` or `"paper_linear"`.
    pub fn as_str(self) -> &'static str {
        match self {
            EnergyModel::CarriedPayload => "carried_payload",
            EnergyModel::PaperLinear => "paper_linear",
        }
    }
}

/// The per-route energy limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyLimit {
    /// η (J per metre per kg), `>= 0`.
    pub eta_j_per_m_kg: f64,
    /// Battery energy per vehicle (J), `>= 0`; may be `+inf`.
    pub battery_j: f64,
    pub model: EnergyModel,
}

/// What the solver minimises.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Objective {
    /// Solomon: total Euclidean distance (unrounded).
    Distance,
    /// HDNF Algorithm 1: cost of an insertion = omega_e * ΔẼ (J) + omega_wait * ΔW (s).
    ///
    /// In Algorithm 1, ΔW = `max(0, ready_s - arrival_s)` of the inserted customer, as in the
    /// paper. The solution's objective is `omega_e·Σ_routes Ẽ + omega_wait·Σ_customers wait`,
    /// and the local search minimises it exactly (its insertions also count the waits that an
    /// insertion removes downstream). Without an energy limit, Ẽ = 0.
    Hdnf {
        /// Weight of energy (per J), `>= 0`.
        omega_e: f64,
        /// Weight of waiting (per s), `>= 0`.
        omega_wait: f64,
    },
}

/// A routing problem for a fixed fleet of identical vehicles that start at the depot at t = 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Instance {
    /// Depot position (coordinate units).
    pub depot_pos: [f64; 2],
    /// Solomon: routes must be back at the depot by this time (s). HDNF: `None`.
    pub depot_due_s: Option<f64>,
    /// Routes and unassigned lists report indices into this vector.
    pub customers: Vec<Customer>,
    /// Fixed fleet size: an upper bound on the routes used, `1..=MAX_VEHICLES`.
    pub vehicles: usize,
    /// Maximum total demand per route (demand units; kg for HDNF); may be `+inf`.
    pub capacity: f64,
    /// Travel speed (coordinate units per second; 1.0 for Solomon), `> 0`.
    pub speed: f64,
    /// HDNF only: energy limit per route.
    pub energy: Option<EnergyLimit>,
    pub objective: Objective,
}

/// Solver options.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Options {
    /// Paper behaviour: fail with [`SolveError::Infeasible`] as soon as Algorithm 1 meets a
    /// customer it cannot insert. Otherwise such customers are returned as unassigned.
    pub strict: bool,
    /// Run the ruin-and-recreate local search after Algorithm 1.
    pub local_search: bool,
    /// Seed of the local search's random generator (ChaCha8).
    pub seed: u64,
    /// Local-search budget in ruin-and-recreate iterations (deterministic; not wall time).
    pub iterations: usize,
}

impl Options {
    /// The default local-search budget. On C101, C201, R101, R201, RC101 and RC201 it gives a
    /// mean gap of 0.3–0.9 % to the best known distances (seeds 0–9) in about 0.15–0.25 s per
    /// instance on one core of a 2-core AMD EPYC (release build); see `docs/STAGE_ONE.md`.
    pub const DEFAULT_ITERATIONS: usize = 10_000;
}

impl Default for Options {
    fn default() -> Self {
        Options {
            strict: false,
            local_search: true,
            seed: 0,
            iterations: Options::DEFAULT_ITERATIONS,
        }
    }
}

/// Why a customer could not be served.
///
/// Classification rule: if the customer's demand alone exceeds the capacity, the reason is
/// [`Reason::Payload`]. Otherwise every candidate insertion (every vehicle, every position) is
/// checked in the order payload, time window (including the return to the depot), energy, and
/// the first failed check is recorded; the reason is the most frequent one, ties going to the
/// earlier in that order. Without local search the candidates are those of the moment Algorithm 1
/// handles the customer; with local search, those of the returned routes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Reason {
    Payload,
    TimeWindow,
    Energy,
}

impl Reason {
    /// `"payload"`, `"time_window"` or `"energy"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Reason::Payload => "payload",
            Reason::TimeWindow => "time_window",
            Reason::Energy => "energy",
        }
    }
}

impl std::fmt::Display for Reason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A customer left out of the plan (non-strict mode).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Unassigned {
    /// Index into `Instance::customers`.
    pub customer: usize,
    pub reason: Reason,
}

/// A plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// One route per vehicle (`len == vehicles`), each a list of indices into
    /// `Instance::customers` in visiting order; unused vehicles have empty routes.
    pub routes: Vec<Vec<usize>>,
    /// Customers not served, by increasing index.
    pub unassigned: Vec<Unassigned>,
    /// Total route length (coordinate units; m for HDNF).
    pub distance: f64,
    /// Objective value: the distance for [`Objective::Distance`]; for [`Objective::Hdnf`],
    /// `omega_e·Σ Ẽ (J) + omega_wait·Σ wait (s)`.
    pub objective: f64,
}

/// Why [`solve`] returned no plan.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// Strict mode: Algorithm 1 found no feasible insertion for this customer.
    #[error("customer {customer} cannot be inserted anywhere ({reason})")]
    Infeasible { customer: usize, reason: Reason },
    /// The instance has a NaN, infinite or negative value where none is allowed, no vehicle, or
    /// more customers or vehicles than [`MAX_CUSTOMERS`] and [`MAX_VEHICLES`].
    #[error("invalid instance: {0}")]
    InvalidInstance(String),
    /// [`solve_until`]'s stop probe answered true.
    #[error("stopped")]
    Stopped,
}

/// Most customers [`solve`] accepts: it keeps an `n × n` distance matrix (O(n²) memory).
pub const MAX_CUSTOMERS: usize = 5_000;
/// Most vehicles [`solve`] accepts ([`Solution::routes`] has one entry per vehicle).
pub const MAX_VEHICLES: usize = 100_000;

fn validate(inst: &Instance) -> Result<(), SolveError> {
    let bad = |what: String| Err(SolveError::InvalidInstance(what));
    let finite_pos = |p: [f64; 2]| p[0].is_finite() && p[1].is_finite();
    if !finite_pos(inst.depot_pos) {
        return bad(format!(
            "depot_pos must be finite, got {:?}",
            inst.depot_pos
        ));
    }
    if let Some(d) = inst.depot_due_s
        && (d.is_nan() || d < 0.0)
    {
        return bad(format!("depot_due_s must be >= 0, got {d}"));
    }
    if inst.vehicles == 0 || inst.vehicles > MAX_VEHICLES {
        return bad(format!(
            "vehicles must be between 1 and {MAX_VEHICLES}, got {}",
            inst.vehicles
        ));
    }
    if inst.customers.len() > MAX_CUSTOMERS {
        return bad(format!(
            "at most {MAX_CUSTOMERS} customers, got {}",
            inst.customers.len()
        ));
    }
    if inst.capacity.is_nan() || inst.capacity < 0.0 {
        return bad(format!("capacity must be >= 0, got {}", inst.capacity));
    }
    if !(inst.speed.is_finite() && inst.speed > 0.0) {
        return bad(format!("speed must be finite and > 0, got {}", inst.speed));
    }
    if let Some(e) = inst.energy {
        if !(e.eta_j_per_m_kg.is_finite() && e.eta_j_per_m_kg >= 0.0) {
            return bad(format!(
                "energy.eta_j_per_m_kg must be finite and >= 0, got {}",
                e.eta_j_per_m_kg
            ));
        }
        if e.battery_j.is_nan() || e.battery_j < 0.0 {
            return bad(format!(
                "energy.battery_j must be >= 0, got {}",
                e.battery_j
            ));
        }
    }
    if let Objective::Hdnf {
        omega_e,
        omega_wait,
    } = inst.objective
    {
        for (name, w) in [("omega_e", omega_e), ("omega_wait", omega_wait)] {
            if !(w.is_finite() && w >= 0.0) {
                return bad(format!("objective.{name} must be finite and >= 0, got {w}"));
            }
        }
    }
    for (i, c) in inst.customers.iter().enumerate() {
        if !finite_pos(c.pos) {
            return bad(format!(
                "customers[{i}].pos must be finite, got {:?}",
                c.pos
            ));
        }
        let checks = [
            ("demand", c.demand, c.demand.is_finite() && c.demand >= 0.0),
            (
                "ready_s",
                c.ready_s,
                c.ready_s.is_finite() && c.ready_s >= 0.0,
            ),
            ("due_s", c.due_s, !c.due_s.is_nan() && c.due_s >= c.ready_s),
            (
                "service_s",
                c.service_s,
                c.service_s.is_finite() && c.service_s >= 0.0,
            ),
        ];
        for (name, v, ok) in checks {
            if !ok {
                let rule = match name {
                    "due_s" => "must be >= ready_s",
                    _ => "must be finite and >= 0",
                };
                return bad(format!("customers[{i}].{name} {rule}, got {v}"));
            }
        }
    }
    Ok(())
}

/// Plans routes for `inst`.
///
/// 1. Algorithm 1: customers in order of urgency (earliest `due_s` first, ties by index) are
///    each inserted at the cheapest feasible (vehicle, position); the cost of an insertion is the
///    [`Objective`]'s delta. A customer with no feasible insertion makes a strict run fail with
///    [`SolveError::Infeasible`]; otherwise it is reported in [`Solution::unassigned`] with a
///    [`Reason`].
/// 2. With `opts.local_search`, a ruin-and-recreate search improves the objective for
///    `opts.iterations` steps, keeping every route feasible and trying to serve unassigned
///    customers (fewer unassigned always wins over a lower objective).
///
/// The result is deterministic for given `inst` and `opts`.
///
/// ```
/// use hdnf_vrp::{Customer, Instance, Objective, Options, solve};
/// let c = |id, x: f64, y: f64| Customer {
///     id, pos: [x, y], demand: 1.0, ready_s: 0.0, due_s: 100.0, service_s: 0.0,
/// };
/// let inst = Instance {
///     depot_pos: [0.0, 0.0],
///     depot_due_s: None,
///     customers: vec![c(1, 10.0, 0.0), c(2, 20.0, 0.0), c(3, 0.0, 10.0)],
///     vehicles: 2,
///     capacity: 2.0,
///     speed: 1.0,
///     energy: None,
///     objective: Objective::Distance,
/// };
/// let sol = solve(&inst, &Options::default()).unwrap();
/// assert!(sol.unassigned.is_empty());
/// assert_eq!(sol.routes.len(), 2);
/// // Capacity 2 splits the three customers: 0→1→2→0 (40) and 0→3→0 (20).
/// assert!((sol.distance - 60.0).abs() < 1e-9);
/// ```
pub fn solve(inst: &Instance, opts: &Options) -> Result<Solution, SolveError> {
    solve_until(inst, opts, &|| false)
}

/// [`solve`], asking `stop` between local-search iterations (every few milliseconds): when it
/// answers true the solve ends with [`SolveError::Stopped`]. Until then, the same solution as
/// [`solve`].
pub fn solve_until(
    inst: &Instance,
    opts: &Options,
    stop: &dyn Fn() -> bool,
) -> Result<Solution, SolveError> {
    validate(inst)?;
    let n = inst.customers.len();
    let all: Vec<usize> = (0..n).collect();
    let pb = problem::Problem::new(inst, &all, true);
    if !pb.all_finite() {
        return Err(SolveError::InvalidInstance(
            "coordinates too large: distances or travel times overflow".into(),
        ));
    }
    let built = construct::sequential_insertion(&pb, inst.vehicles, opts.strict).map_err(
        |(node, reason)| SolveError::Infeasible {
            customer: pb.customer_of[node - 1],
            reason,
        },
    )?;
    let (routes, unassigned) = if opts.local_search {
        let pending = built.unassigned.iter().map(|&(c, _)| c).collect();
        let (routes, left) =
            search::improve(&pb, built.routes, pending, opts.iterations, opts.seed, stop)
                .ok_or(SolveError::Stopped)?;
        // Classify what is left against the final routes (and place anything that now fits).
        let mut routes = routes;
        let mut unassigned = Vec::new();
        for c in left {
            let placed = construct::best_insertion(&pb, &routes, inst.vehicles, c)
                .and_then(|(r, p)| construct::insert(&pb, &mut routes[r], p, c));
            if let Err(reason) = placed {
                unassigned.push((c, reason));
            }
        }
        (routes, unassigned)
    } else {
        (built.routes, built.unassigned)
    };
    let mut unassigned: Vec<Unassigned> = unassigned
        .into_iter()
        .map(|(node, reason)| Unassigned {
            customer: pb.customer_of[node - 1],
            reason,
        })
        .collect();
    unassigned.sort_by_key(|u| u.customer);
    let mut out: Vec<Vec<usize>> = routes
        .iter()
        .map(|r| {
            r.nodes
                .iter()
                .map(|&node| pb.customer_of[node - 1])
                .collect()
        })
        .collect();
    out.resize(inst.vehicles, Vec::new());
    Ok(Solution {
        distance: routes.iter().map(|r| r.distance).sum(),
        objective: routes.iter().map(|r| r.cost).sum(),
        routes: out,
        unassigned,
    })
}

#[cfg(test)]
mod tests;
