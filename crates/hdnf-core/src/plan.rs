//! The whole pipeline (paper Algorithm "Hierarchical HDNF"): Stage One, deployment, pruning,
//! communication-aware A* for every UAV, mission simulation and metrics. The result schema is
//! documented in `docs/PLAN_SCHEMA.md`.

use crate::channel::Channel;
use crate::clock::Clock;
use crate::coverage::{self, Evaluation};
use crate::deploy::{self, DeployContext, DeployError, Deployer};
use crate::generator::{GenSpec, generate};
use crate::route::RoutePlanner;
use crate::scenario::{EnergyModel, Scenario};
use crate::sim::{self, Outcome, PlannedUav};

mod result;
mod summary;
#[cfg(test)]
mod tests;

pub use result::*;
pub use summary::summary;

/// Version of the result schema.
pub const SCHEMA_VERSION: u32 = 1;

/// Local-search budget of Stage One in a plan (ruin-and-recreate iterations).
pub const STAGE_ONE_ITERATIONS: usize = 4000;

/// Options of one plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanOptions {
    /// The paper's strict Stage One: the plan fails if any task cannot be assigned.
    pub strict: bool,
    /// Local search after the sequential insertion.
    pub local_search: bool,
    /// Share of the battery Stage One keeps in reserve for the 3D overhead of the flown path
    /// (climbs, descents, lattice detours), in [0, 0.9].
    pub energy_reserve: f64,
    /// Most Stage One re-plans when the flown path fails tasks on energy or time.
    pub max_replans: usize,
    /// The pruning rule after deployment (SPEC §9).
    pub prune: deploy::PruneRule,
}

/// The default [`PlanOptions::energy_reserve`].
pub const DEFAULT_ENERGY_RESERVE: f64 = 0.1;

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            strict: false,
            local_search: true,
            energy_reserve: DEFAULT_ENERGY_RESERVE,
            max_replans: MAX_REPLANS,
            prune: deploy::PruneRule::default(),
        }
    }
}

/// The most [`PlanOptions::max_replans`] a plan may ask for.
pub const MAX_REPLANS_LIMIT: usize = 8;

/// The largest [`PlanOptions::energy_reserve`].
pub const MAX_ENERGY_RESERVE: f64 = 0.9;

impl PlanOptions {
    /// Checks the limits of the options: every offending field, by its name (`max_replans`,
    /// `energy_reserve`), the CLI naming its flag and the service its JSON pointer.
    ///
    /// ```
    /// use hdnf_core::plan::PlanOptions;
    /// assert!(PlanOptions::default().validate().is_ok());
    /// let e = PlanOptions { max_replans: 9, ..Default::default() }.validate().unwrap_err();
    /// assert_eq!(e[0].path, "max_replans");
    /// assert_eq!(e[0].message, "9 is outside [0, 8]");
    /// ```
    pub fn validate(&self) -> Result<(), Vec<crate::scenario::FieldError>> {
        use crate::scenario::FieldError;
        let mut errors = Vec::new();
        if !(self.energy_reserve.is_finite()
            && (0.0..=MAX_ENERGY_RESERVE).contains(&self.energy_reserve))
        {
            errors.push(FieldError {
                path: "energy_reserve".into(),
                message: format!(
                    "{} is outside [0, {MAX_ENERGY_RESERVE}]",
                    self.energy_reserve
                ),
            });
        }
        if self.max_replans > MAX_REPLANS_LIMIT {
            errors.push(FieldError {
                path: "max_replans".into(),
                message: format!("{} is outside [0, {MAX_REPLANS_LIMIT}]", self.max_replans),
            });
        }
        if errors.is_empty() {
            Ok(())
        } else {
            Err(errors)
        }
    }
}

/// Why a plan failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// Strict Stage One: a task fits no UAV.
    #[error("task {task_id} cannot be assigned ({reason})")]
    Infeasible {
        /// The task's id.
        task_id: u64,
        /// `payload`, `time_window` or `energy`.
        reason: String,
    },
    /// Stage One refused the instance.
    #[error("stage one: {0}")]
    StageOne(String),
    /// The deployer failed or was cancelled.
    #[error(transparent)]
    Deploy(#[from] DeployError),
    /// Cancelled by the observer.
    #[error("cancelled")]
    Cancelled,
}

/// The embedded default scenario: 3000 m, 30 tasks, 15 stations, seed 0 (SPEC §7).
pub fn example_scenario() -> Scenario {
    generate(&GenSpec {
        area_m: 3000.0,
        tasks: 30,
        max_bs: 15,
        seed: 0,
    })
}

/// The Stage One instance of a scenario.
/// `energy_reserve` is the share of the battery kept back (see [`PlanOptions`]).
pub fn stage_one_instance(s: &Scenario, energy_reserve: f64) -> hdnf_vrp::Instance {
    let f = &s.fleet;
    hdnf_vrp::Instance {
        depot_pos: [s.depot_m[0], s.depot_m[1]],
        depot_due_s: None,
        customers: s
            .tasks
            .iter()
            .map(|t| hdnf_vrp::Customer {
                id: t.id as u32,
                pos: t.pos_m,
                demand: t.payload_kg,
                ready_s: t.window_s[0],
                due_s: t.window_s[1],
                service_s: f.service_s,
            })
            .collect(),
        vehicles: f.uavs,
        capacity: f.max_payload_kg,
        speed: f.speed_mps,
        energy: Some(hdnf_vrp::EnergyLimit {
            eta_j_per_m_kg: f.energy_j_per_m_kg,
            battery_j: f.battery_kj * 1000.0 * (1.0 - energy_reserve.clamp(0.0, 0.9)),
            model: match f.energy_model {
                EnergyModel::CarriedPayload => hdnf_vrp::EnergyModel::CarriedPayload,
                EnergyModel::PaperLinear => hdnf_vrp::EnergyModel::PaperLinear,
            },
        }),
        objective: hdnf_vrp::Objective::Hdnf {
            omega_e: s.weights.omega_e,
            omega_wait: s.weights.omega_wait,
        },
    }
}

/// The default [`PlanOptions::max_replans`] (see [`plan`]).
pub const MAX_REPLANS: usize = 2;

struct StageOne {
    routes: Vec<Vec<usize>>,
    unassigned: Vec<UnassignedOut>,
}

fn stage_one(
    s: &Scenario,
    opts: &PlanOptions,
    energy_reserve: f64,
    stop: &dyn Fn() -> bool,
) -> Result<StageOne, PlanError> {
    let mut inst = stage_one_instance(s, energy_reserve);
    // Tasks that no path outside the no-fly zones reaches are left out, unassigned (SPEC §2);
    // `keep` maps the instance's customers back to task indices.
    let reach = crate::route::reachable_tasks(s);
    let keep: Vec<usize> = match &reach {
        Some(r) => (0..s.tasks.len()).filter(|&i| r[i]).collect(),
        None => (0..s.tasks.len()).collect(),
    };
    let closed_off: Vec<UnassignedOut> = match &reach {
        Some(r) => (0..s.tasks.len())
            .filter(|&i| !r[i])
            .map(|i| UnassignedOut {
                id: s.tasks[i].id,
                reason: crate::airspace::NO_FLY_REASON.to_string(),
            })
            .collect(),
        None => Vec::new(),
    };
    if let Some(first) = closed_off.first()
        && opts.strict
    {
        return Err(PlanError::Infeasible {
            task_id: first.id,
            reason: first.reason.clone(),
        });
    }
    if keep.is_empty() {
        return Ok(StageOne {
            routes: vec![Vec::new(); s.fleet.uavs],
            unassigned: closed_off,
        });
    }
    if keep.len() < s.tasks.len() {
        inst.customers = keep.iter().map(|&i| inst.customers[i].clone()).collect();
    }
    let vopts = hdnf_vrp::Options {
        strict: opts.strict,
        local_search: opts.local_search,
        seed: s.seed,
        iterations: STAGE_ONE_ITERATIONS,
    };
    let sol = match hdnf_vrp::solve_until(&inst, &vopts, stop) {
        Ok(sol) => sol,
        Err(hdnf_vrp::SolveError::Stopped) => return Err(PlanError::Cancelled),
        Err(hdnf_vrp::SolveError::Infeasible { customer, reason }) => {
            return Err(PlanError::Infeasible {
                task_id: s
                    .tasks
                    .get(keep.get(customer).copied().unwrap_or(customer))
                    .map(|t| t.id)
                    .unwrap_or(customer as u64),
                reason: reason.as_str().to_string(),
            });
        }
        Err(e) => return Err(PlanError::StageOne(e.to_string())),
    };
    let mut unassigned: Vec<UnassignedOut> = sol
        .unassigned
        .iter()
        .map(|u| UnassignedOut {
            id: s.tasks[keep[u.customer]].id,
            reason: u.reason.as_str().to_string(),
        })
        .collect();
    unassigned.extend(closed_off);
    let routes = sol
        .routes
        .into_iter()
        .map(|r| r.into_iter().map(|c| keep[c]).collect())
        .collect();
    Ok(StageOne { routes, unassigned })
}

/// Straight-line Stage One energy of a route, J (what Stage One checked against the battery).
fn straight_energy_j(s: &Scenario, route: &[usize]) -> f64 {
    hdnf_vrp::route_schedule(&stage_one_instance(s, 0.0), route).energy_j
}

struct Flown {
    uavs: Vec<UavOut>,
    astar_ms: f64,
    simulate_ms: f64,
}

/// A* for every UAV on the deployment `bs`, then the mission simulation.
/// `known[k]`, where it is `Some`, is leg `k` of `routes` as `planner` would plan it.
fn route_and_fly(
    s: &Scenario,
    ch: &Channel,
    planner: &mut RoutePlanner,
    routes: &[Vec<usize>],
    known: &[Option<crate::route::Leg>],
    clock: &Clock,
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<Flown, PlanError> {
    let t0 = clock.ms();
    // Every leg on whichever worker is free: a worker's planner memoises `S` for the legs it
    // runs, and a leg's path does not depend on what its planner ran before (the re-planner's
    // tests hold it to the path planned from scratch).
    let mut legs: Vec<(usize, [f64; 2], [f64; 2], f64)> = Vec::new();
    for (u, r) in routes.iter().enumerate() {
        let (stops, w) = route_stops(s, r);
        legs.extend(stops.windows(2).map(|pair| (u, pair[0], pair[1], w)));
    }
    // The longest legs first, so that no long one is left for the end.
    let known = |k: usize| known.get(k).and_then(Option::as_ref);
    let mut order: Vec<usize> = (0..legs.len()).filter(|&k| known(k).is_none()).collect();
    let length = |k: usize| {
        let (_, a, b, _) = legs[k];
        (a[0] - b[0]).hypot(a[1] - b[1])
    };
    order.sort_by(|&a, &b| length(b).total_cmp(&length(a)).then(a.cmp(&b)));
    let by_length = crate::par::map_with(planner, RoutePlanner::clone, &order, |planner, &k| {
        let (_, from, to, w) = legs[k];
        (!stop()).then(|| planner.plan_leg(from, to, w))
    });
    let mut flown: Vec<Option<crate::route::Leg>> =
        (0..legs.len()).map(|k| known(k).cloned()).collect();
    for (&k, leg) in order.iter().zip(by_length) {
        flown[k] = leg;
    }
    let mut planned: Vec<PlannedUav> = routes
        .iter()
        .map(|r| PlannedUav {
            tasks: r.clone(),
            legs: Vec::new(),
        })
        .collect();
    let mut feasible = vec![true; routes.len()];
    for (&(u, ..), leg) in legs.iter().zip(flown) {
        let leg: crate::route::Leg = leg.ok_or(PlanError::Cancelled)?;
        feasible[u] &= leg.feasible;
        planned[u].legs.push(leg.points_m);
    }
    let astar_ms = clock.ms() - t0;
    let t0 = clock.ms();
    let sources = planner.sources();
    let uavs = crate::par::map_range(planned.len(), |u| {
        fly_uav(s, ch, sources, u, &planned[u], feasible[u])
    });
    Ok(Flown {
        uavs,
        astar_ms,
        simulate_ms: clock.ms() - t0,
    })
}

/// The waypoints of a route (depot, its tasks, depot; none for an empty route) and the A* move
/// weight `ω_e·η·W_u` of its UAV.
pub fn route_stops(s: &Scenario, route: &[usize]) -> (Vec<[f64; 2]>, f64) {
    if route.is_empty() {
        return (Vec::new(), 0.0);
    }
    let payload: f64 = route.iter().map(|&i| s.tasks[i].payload_kg).sum();
    let w = s.weights.omega_e * s.fleet.energy_j_per_m_kg * payload;
    let depot_xy = [s.depot_m[0], s.depot_m[1]];
    let mut stops = vec![depot_xy];
    stops.extend(route.iter().map(|&i| s.tasks[i].pos_m));
    stops.push(depot_xy);
    (stops, w)
}

/// Simulates one UAV's planned legs and reports it.
pub(crate) fn fly_uav(
    s: &Scenario,
    ch: &Channel,
    sources: &[[f64; 3]],
    u: usize,
    p: &PlannedUav,
    c2_feasible: bool,
) -> UavOut {
    let ids = |r: &[usize]| r.iter().map(|&i| s.tasks[i].id).collect::<Vec<u64>>();
    let f = sim::fly(s, ch, sources, p);
    let by = |pred: fn(&Outcome) -> bool| {
        f.deliveries
            .iter()
            .filter(|d| pred(&d.outcome))
            .map(|d| d.id)
            .collect::<Vec<_>>()
    };
    UavOut {
        id: u,
        tasks: ids(&p.tasks),
        trajectory: f.trajectory.clone(),
        energy_kj: f.energy_j / 1000.0,
        distance_m: f.length_m,
        outage_slots: f.outage_slots,
        outage_intervals_s: outage_intervals_s(&f.slot_sinr_db, s.radio.ctrl_sinr_db),
        no_fly_slots: f.no_fly_slots,
        completed: by(|o| *o == Outcome::Completed),
        failed: by(|o| *o != Outcome::Completed),
        deliveries: f.deliveries.clone(),
        c2_feasible,
        payload_kg: p.tasks.iter().map(|&i| s.tasks[i].payload_kg).sum(),
    }
}

/// Runs of consecutive slots with `S < Γ_ctrl`, as `[first, last]` slot times, s.
fn outage_intervals_s(slot_sinr_db: &[f64], gamma_db: f64) -> Vec<[f64; 2]> {
    let mut out: Vec<[f64; 2]> = Vec::new();
    for (k, &db) in slot_sinr_db.iter().enumerate() {
        if db < gamma_db {
            match out.last_mut() {
                Some(last) if last[1] + 1.0 == k as f64 => last[1] = k as f64,
                _ => out.push([k as f64, k as f64]),
            }
        }
    }
    out
}

/// The metrics of SPEC §11 from the flown UAVs and the link-level evaluation.
pub(crate) fn metrics(s: &Scenario, uavs: &[UavOut], bs_count: usize, ev: &Evaluation) -> Metrics {
    let completed = completed(uavs);
    let energy_kj: f64 = uavs.iter().map(|u| u.energy_kj).sum();
    let arrivals: Vec<f64> = uavs
        .iter()
        .flat_map(|u| u.deliveries.iter())
        .filter(|d| d.outcome == Outcome::Completed)
        .map(|d| d.arrival_s)
        .collect();
    Metrics {
        outage_slots: uavs.iter().map(|u| u.outage_slots).sum(),
        no_fly_slots: uavs.iter().map(|u| u.no_fly_slots).sum(),
        bs_count,
        success_rate: completed as f64 / s.tasks.len().max(1) as f64,
        completed,
        mean_delivery_s: (!arrivals.is_empty())
            .then(|| arrivals.iter().sum::<f64>() / arrivals.len() as f64),
        energy_per_success_kj: (completed > 0).then(|| energy_kj / completed as f64),
        energy_kj,
        c_term: ev.c_term,
        c_vert: ev.c_vert,
        c_corr: ev.c_corr,
        c_syn: ev.c_syn,
        lambda2: ev.lambda2,
        c_conn: ev.c_conn,
    }
}

/// The backhaul links `[i, j]`, `i < j`, of an adjacency matrix (node 0 is the depot).
pub(crate) fn links(adjacency: &[Vec<bool>]) -> Vec<[usize; 2]> {
    let mut links = Vec::new();
    for (i, row) in adjacency.iter().enumerate() {
        for (j, &linked) in row.iter().enumerate().skip(i + 1) {
            if linked {
                links.push([i, j]);
            }
        }
    }
    links
}

fn completed(uavs: &[UavOut]) -> usize {
    uavs.iter().map(|u| u.completed.len()).sum()
}

/// The routes a result flew, as task indices into `s.tasks` in visit order, one per UAV (the
/// result names tasks by id; an id not in `s` is skipped).
pub fn task_indices(s: &Scenario, r: &PlanResult) -> Vec<Vec<usize>> {
    r.uavs
        .iter()
        .map(|u| {
            u.tasks
                .iter()
                .filter_map(|id| s.tasks.iter().position(|t| t.id == *id))
                .collect()
        })
        .collect()
}

/// Stage One's routes as [`plan`] first computes them (task indices in visit order, one per
/// UAV), for a deployer run outside the pipeline (the learned deployers' training).
pub fn stage_one_routes(s: &Scenario, opts: &PlanOptions) -> Result<Vec<Vec<usize>>, PlanError> {
    Ok(stage_one(s, opts, opts.energy_reserve.clamp(0.0, 0.9), &|| false)?.routes)
}

/// Runs the whole pipeline on a validated scenario.
///
/// Stage One checks energy on straight legs, against the battery less
/// `opts.energy_reserve`; the flown 3D path is longer (climbs, descents, the lattice). When the
/// simulation then finds tasks failed for energy or lateness, Stage One runs again, at most
/// `opts.max_replans` times, with the reserve raised to the overhead it measured, on the same
/// deployment; the attempt with the most completed tasks (then the fewest outage slots) is kept.
pub fn plan(
    s: &Scenario,
    deployer: &dyn Deployer,
    opts: &PlanOptions,
    observer: &mut dyn FnMut(PlanEvent) -> bool,
) -> Result<PlanResult, PlanError> {
    plan_until(s, deployer, opts, observer, &|| false)
}

/// [`plan`], asking `stop` inside the stages that emit no event for long: between Stage One's
/// local-search iterations and before every A* leg (the observer is asked at every event, and
/// the deployers emit one per step). When either says stop, the plan ends with
/// [`PlanError::Cancelled`]; until then the result is [`plan`]'s.
pub fn plan_until(
    s: &Scenario,
    deployer: &dyn Deployer,
    opts: &PlanOptions,
    observer: &mut dyn FnMut(PlanEvent) -> bool,
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<PlanResult, PlanError> {
    let clock = Clock::new();
    let mut timings = Timings::default();
    let ch = Channel::new(s);
    let ids = |r: &[usize]| r.iter().map(|&i| s.tasks[i].id).collect::<Vec<u64>>();

    // Stage One, and beside it the part of the deployment that needs no routes
    // (`Deployer::prepare`).
    let t0 = clock.ms();
    let mut reserve = opts.energy_reserve.clamp(0.0, 0.9);
    let (one, prepared) = crate::par::join(
        || stage_one(s, opts, reserve, stop),
        || deployer.prepare(s, &ch),
    );
    let one = one?;
    timings.stage_one = clock.ms() - t0;
    if !observer(PlanEvent::StageOne {
        routes: one.routes.iter().map(|r| ids(r)).collect(),
        unassigned: one.unassigned.clone(),
    }) {
        return Err(PlanError::Cancelled);
    }

    // Deployment.
    let t0 = clock.ms();
    let ctx = DeployContext {
        scenario: s,
        channel: &ch,
        routes: &one.routes,
        energy_reserve: reserve,
    };
    let mut step = 0;
    let mut cancelled = false;
    let deployed = deployer.deploy_flown(&ctx, prepared, &mut |bs: &[[f64; 3]]| {
        let go = observer(PlanEvent::DeploySnapshot {
            step,
            bs: bs.to_vec(),
        });
        step += 1;
        cancelled |= !go;
        go
    });
    if cancelled {
        return Err(PlanError::Cancelled);
    }
    let deploy::Deployed {
        bs: mut initial,
        flown: deployer_flown,
    } = deployed?;
    initial.truncate(s.ecsn.max_bs);
    let airspace = crate::airspace::Airspace::of(s);
    for q in initial.iter_mut() {
        *q = airspace.admit(s, deploy::clamp(s, *q));
    }
    timings.deploy = clock.ms() - t0;
    if !observer(PlanEvent::Deployed {
        bs: initial.clone(),
    }) {
        return Err(PlanError::Cancelled);
    }

    // Pruning (SPEC §9: the rule `opts.prune`, on Stage One's legs).
    let t0 = clock.ms();
    let smp = coverage::samples(s);
    let legs = deploy::leg_samples(s, &one.routes);
    let pruned = if deployer.uses_all_stations() {
        deploy::Pruned {
            kept: initial.clone(),
            removed: Vec::new(),
        }
    } else {
        deploy::prune(s, &ch, &smp, &initial, opts.prune, &legs)
    };
    timings.prune = clock.ms() - t0;
    if !observer(PlanEvent::Pruned {
        bs: pruned.kept.clone(),
        removed: pruned.removed.clone(),
    }) {
        return Err(PlanError::Cancelled);
    }
    let bs = pruned.kept.clone();

    // The final deployment's C2 field, once: the A*, the simulation and the metrics read it.
    let field = crate::c2::C2Field::new(s, &bs);
    // A* and the simulation, with bounded re-plans of Stage One.
    let mut planner =
        RoutePlanner::with_sources(s, field.channel().clone(), field.sources().to_vec());
    // The legs the deployer flew on these very sources are the A*'s legs here.
    let known = deployer_flown
        .filter(|f| f.sources == field.sources())
        .map(|f| f.legs)
        .unwrap_or_default();
    let flown = route_and_fly(
        s,
        field.channel(),
        &mut planner,
        &one.routes,
        &known,
        &clock,
        stop,
    )?;
    let mut best = (one, flown);
    timings.astar += best.1.astar_ms;
    timings.simulate += best.1.simulate_ms;
    for _ in 0..opts.max_replans.min(MAX_REPLANS_LIMIT) {
        let flown = &best.1;
        let short = flown
            .uavs
            .iter()
            .flat_map(|u| &u.deliveries)
            .any(|d| matches!(d.outcome, Outcome::FailedEnergy | Outcome::FailedLate));
        if !short {
            break;
        }
        // The worst measured ratio of flown to straight-line energy sets the new reserve.
        let ratio = best
            .0
            .routes
            .iter()
            .zip(&flown.uavs)
            .filter(|(r, _)| !r.is_empty())
            .map(|(r, u)| u.energy_kj * 1000.0 / straight_energy_j(s, r).max(1.0))
            .fold(1.0f64, f64::max);
        let next = (1.0 - 1.0 / (ratio * 1.02)).max(reserve + 0.03).min(0.9);
        if next <= reserve {
            break;
        }
        reserve = next;
        let t0 = clock.ms();
        let again = stage_one(s, opts, reserve, stop)?;
        timings.stage_one += clock.ms() - t0;
        let flown = route_and_fly(
            s,
            field.channel(),
            &mut planner,
            &again.routes,
            &[],
            &clock,
            stop,
        )?;
        timings.astar += flown.astar_ms;
        timings.simulate += flown.simulate_ms;
        let key = |f: &Flown| {
            (
                completed(&f.uavs),
                usize::MAX - f.uavs.iter().map(|u| u.outage_slots).sum::<usize>(),
            )
        };
        if key(&flown) > key(&best.1) {
            best = (again, flown);
        }
    }
    let (one, flown) = best;
    for u in &flown.uavs {
        if !observer(PlanEvent::Trajectory {
            uav: Box::new(u.clone()),
        }) {
            return Err(PlanError::Cancelled);
        }
    }
    let uavs = flown.uavs;
    let unassigned = one.unassigned;

    let t0 = clock.ms();
    let ev: Evaluation = field.evaluation(s);
    let bh = field.backhaul();
    timings.evaluate = clock.ms() - t0;
    let metrics = metrics(s, &uavs, bs.len(), &ev);
    if !observer(PlanEvent::Metrics {
        metrics: Box::new(metrics.clone()),
    }) {
        return Err(PlanError::Cancelled);
    }
    let links = links(&bh.adjacency);
    timings.total = clock.ms();
    Ok(PlanResult {
        schema_version: SCHEMA_VERSION,
        deployment: DeploymentOut {
            bs,
            initial_bs: initial,
            pruned_bs: pruned.removed,
            reaches_depot: bh.reaches_depot.iter().skip(1).copied().collect(),
            links,
        },
        uavs,
        unassigned,
        metrics,
        models: Models {
            interference: s.radio.interference.as_str().to_string(),
            energy_model: s.fleet.energy_model.as_str().to_string(),
            deployer: deployer.name().to_string(),
            c2_end_to_end: s.radio.c2_end_to_end,
            strict: opts.strict,
            local_search: opts.local_search,
            energy_reserve: reserve,
            prune: opts.prune.as_str().to_string(),
        },
        timings_ms: timings,
    })
}
