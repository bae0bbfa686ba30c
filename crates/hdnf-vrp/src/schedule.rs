//! The timed schedule of one route, for callers that report plans.

use crate::Instance;
use crate::problem::{Problem, Route, leq};

/// One stop of a [`RouteSchedule`].
#[derive(Clone, Debug, PartialEq)]
pub struct StopSchedule {
    /// Index into `Instance::customers`.
    pub customer: usize,
    /// Arrival time (s from mission start).
    pub arrival_s: f64,
    /// Wait (hover) before service: `max(0, ready_s - arrival_s)` (s).
    pub wait_s: f64,
    /// Service start: `max(arrival_s, ready_s)` (s).
    pub start_s: f64,
    /// Departure: `start_s + service_s` (s).
    pub departure_s: f64,
    /// Load on board when leaving this stop (demand units; kg for HDNF).
    pub load_after: f64,
    /// `start_s <= due_s`.
    pub on_time: bool,
}

/// The schedule of a route that leaves the depot at t = 0: see [`route_schedule`].
#[derive(Clone, Debug, PartialEq)]
pub struct RouteSchedule {
    pub stops: Vec<StopSchedule>,
    /// Arrival back at the depot (s).
    pub return_s: f64,
    /// Route length, depot to depot (coordinate units; m for HDNF).
    pub distance: f64,
    /// Ẽ of the route under the instance's energy model (J); 0 without one.
    pub energy_j: f64,
    /// Total demand of the route, carried out of the depot (demand units; kg for HDNF).
    pub load: f64,
    /// Total wait over the stops (s).
    pub wait_s: f64,
    /// This route's share of the objective (see [`crate::Solution::objective`]).
    pub objective: f64,
    /// Every index of the route is a valid customer index (invalid ones are left out above).
    pub indices_ok: bool,
    /// `load <= capacity`.
    pub payload_ok: bool,
    /// Every stop is on time.
    pub time_window_ok: bool,
    /// `return_s <= depot_due_s` (always true without a depot due time).
    pub return_ok: bool,
    /// `energy_j <= battery_j` (always true without an energy limit).
    pub energy_ok: bool,
    /// All of the flags above.
    pub feasible: bool,
}

/// The schedule of `route` (indices into `inst.customers`, in visiting order): per stop the
/// arrival, wait, service start and departure times, and for the route the return time, length,
/// energy Ẽ (straight legs), load and feasibility flags. Uses the same arithmetic as [`crate::solve`],
/// with the same 1e-9 relative tolerance on every bound. Never panics; indices out of range are
/// skipped and clear `indices_ok`.
pub fn route_schedule(inst: &Instance, route: &[usize]) -> RouteSchedule {
    route_schedule_with_extra(inst, route, &[])
}

/// [`route_schedule`] with leg `k` (depot → first stop is leg 0, the last stop → depot the
/// last; legs of the route without its invalid indices) flown `extra_m[k]` m longer than its
/// straight line, 0 beyond the slice: a detour delays every stop after it and takes energy
/// at the load then on board.
///
/// ```
/// use hdnf_vrp::{Customer, Instance, Objective, route_schedule, route_schedule_with_extra};
/// let c = |id, x: f64| Customer { id, pos: [x, 0.0], demand: 1.0, ready_s: 0.0, due_s: 100.0, service_s: 0.0 };
/// let inst = Instance {
///     depot_pos: [0.0, 0.0], depot_due_s: None, customers: vec![c(1, 10.0), c(2, 20.0)],
///     vehicles: 1, capacity: 10.0, speed: 1.0, energy: None, objective: Objective::Distance,
/// };
/// let plain = route_schedule(&inst, &[0, 1]);
/// assert_eq!(plain.stops[1].arrival_s, 20.0);
/// // The first leg 5 m longer (both stops 5 s later), and the way back 90 m: 95 m more in all.
/// let bent = route_schedule_with_extra(&inst, &[0, 1], &[5.0, 0.0, 90.0]);
/// assert_eq!((bent.stops[0].arrival_s, bent.stops[1].arrival_s), (15.0, 25.0));
/// assert_eq!(bent.distance, plain.distance + 95.0);
/// assert!(bent.feasible);
/// // 85 m more on the second leg: the second stop is late.
/// assert!(!route_schedule_with_extra(&inst, &[0, 1], &[0.0, 85.0]).feasible);
/// ```
pub fn route_schedule_with_extra(
    inst: &Instance,
    route: &[usize],
    extra_m: &[f64],
) -> RouteSchedule {
    let valid: Vec<usize> = route
        .iter()
        .copied()
        .filter(|&c| c < inst.customers.len())
        .collect();
    let pb = Problem::new(inst, &valid, false);
    let mut r = Route {
        nodes: (1..=valid.len()).collect(),
        ..Route::default()
    };
    r.update_with_extra(&pb, extra_m);
    let mut stops = Vec::with_capacity(valid.len());
    for (k, &customer) in valid.iter().enumerate() {
        let pos = k + 1;
        let node = pos;
        let start_s = r.start[pos];
        stops.push(StopSchedule {
            customer,
            arrival_s: r.arrival[pos],
            wait_s: (start_s - r.arrival[pos]).max(0.0),
            start_s,
            departure_s: start_s + pb.service[node],
            load_after: r.load - r.delivered[pos],
            on_time: leq(start_s, pb.due[node]),
        });
    }
    let indices_ok = valid.len() == route.len();
    RouteSchedule {
        stops,
        return_s: r.start[valid.len() + 1],
        distance: r.distance,
        energy_j: r.energy_j,
        load: r.load,
        wait_s: r.wait_s,
        objective: r.cost,
        indices_ok,
        payload_ok: r.payload_ok,
        time_window_ok: r.time_ok,
        return_ok: r.return_ok,
        energy_ok: r.energy_ok,
        feasible: indices_ok && r.feasible(),
    }
}
