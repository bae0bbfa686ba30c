//! The C2 demand a deployer serves: the multi-layer samples of SPEC §5 plus the legs of Stage
//! One's routes, each with a weight.

use crate::coverage;
use crate::scenario::Scenario;

/// What a demand point stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Demand {
    /// The ground at a task.
    Terminal,
    /// The vertical column above a task.
    Vertical,
    /// The nominal depot→task corridor at cruise altitude.
    Corridor,
    /// A leg of a Stage One route at the lowest flight layer.
    Route,
}

/// Weighted demand points.
#[derive(Debug, Clone, Default)]
pub struct DemandSet {
    /// Positions, m.
    pub points: Vec<[f64; 3]>,
    /// Weights: each layer's weights sum to its coverage-reward weight γ.
    pub weights: Vec<f64>,
    /// What each point stands for.
    pub kind: Vec<Option<Demand>>,
    /// The task each terminal/vertical point belongs to (index into `scenario.tasks`).
    pub task: Vec<Option<usize>>,
    /// The leg each route point samples (index into [`route_legs`]).
    pub leg: Vec<Option<usize>>,
}

/// One leg of a Stage One route.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RouteLeg {
    /// Where it starts, horizontally, m.
    pub from: [f64; 2],
    /// Where it ends, horizontally, m.
    pub to: [f64; 2],
    /// Its UAV's A* move weight `ω_e·η·W_u` ([`crate::plan`]'s `route_stops`).
    pub move_weight_per_m: f64,
}

/// The legs of Stage One's routes, in order: for each non-empty route, depot → its tasks →
/// depot, as the A* flies them.
pub fn route_legs(s: &Scenario, routes: &[Vec<usize>]) -> Vec<RouteLeg> {
    let mut legs = Vec::new();
    for r in routes {
        let (stops, w) = crate::plan::route_stops(s, r);
        legs.extend(stops.windows(2).map(|p| RouteLeg {
            from: p[0],
            to: p[1],
            move_weight_per_m: w,
        }));
    }
    legs
}

/// Spacing of the route samples, m.
const ROUTE_STEP_M: f64 = 100.0;

impl DemandSet {
    /// The demand of a scenario whose Stage One produced `routes` (task indices per UAV).
    ///
    /// Terminal, vertical and corridor samples are those of SPEC §5, weighted so that each layer
    /// sums to its γ (`weights.coverage_reward`): the weighted coverage is then exactly the
    /// paper's `R_vol`. Route samples follow each route's legs (depot → tasks → depot) every
    /// 100 m, at the lowest layer of horizontal flight, where the A* flies when it can; they share
    /// the corridor weight γ_c.
    pub fn build(s: &Scenario, routes: &[Vec<usize>]) -> DemandSet {
        let smp = coverage::samples(s);
        let [gt, gv, gc] = s.weights.coverage_reward;
        let mut d = DemandSet::default();
        let (mv, it) = (s.sampling.mv + 1, s.sampling.corridor_density + 1);
        let push = |d: &mut DemandSet,
                    pts: &[[f64; 3]],
                    w: f64,
                    k: Demand,
                    task_of: &dyn Fn(usize) -> Option<usize>,
                    leg_of: &dyn Fn(usize) -> Option<usize>| {
            if pts.is_empty() {
                return;
            }
            let w = w / pts.len() as f64;
            for (i, &p) in pts.iter().enumerate() {
                d.points.push(p);
                d.weights.push(w);
                d.kind.push(Some(k));
                d.task.push(task_of(i));
                d.leg.push(leg_of(i));
            }
        };
        let none = |_| None;
        push(&mut d, &smp.terminal, gt, Demand::Terminal, &Some, &none);
        push(
            &mut d,
            &smp.vertical,
            gv,
            Demand::Vertical,
            &|i| Some(i / mv),
            &none,
        );
        push(
            &mut d,
            &smp.corridor,
            gc,
            Demand::Corridor,
            &|i| Some(i / it),
            &none,
        );
        let z = flight_layer_m(s);
        let mut route_pts = Vec::new();
        let mut route_leg = Vec::new();
        for (g, leg) in route_legs(s, routes).into_iter().enumerate() {
            let (a, b) = (leg.from, leg.to);
            let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
            let n = (len / ROUTE_STEP_M).ceil().max(1.0) as usize;
            for i in 1..n {
                let f = i as f64 / n as f64;
                route_pts.push([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), z]);
                route_leg.push(g);
            }
        }
        push(&mut d, &route_pts, gc, Demand::Route, &none, &|i| {
            Some(route_leg[i])
        });
        d
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// True when there is no point.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }
}

/// The altitude of the lowest lattice layer where horizontal flight is allowed, m.
pub fn flight_layer_m(s: &Scenario) -> f64 {
    let dh = s.sampling.dh_m;
    ((s.fleet.min_flight_alt_m / dh).ceil() * dh).min(s.h_max_m())
}
