//! ECSN deployment (SPEC §9): the [`Deployer`] trait, the built-in deployers and the pruning of
//! the paper's Algorithm 3.
//!
//! Learned deployers (ONNX policies) live outside this crate and plug in through the same trait.

mod bound;
mod demand;
mod detour;
mod flights;
mod greedy;
mod grid;
mod mincover;
mod problem;
mod prune;
mod swap;

pub use bound::{StationBound, reach_m, routes_lower_bound, station_lower_bound};
pub use demand::{Demand, DemandSet, RouteLeg, route_legs};
pub use greedy::Greedy3d;
pub use grid::{
    DEPOT_LATTICE_PITCH_M, DepotLattice, Grid, depot_lattice_positions, grid_positions,
};
pub use mincover::{
    CandidateGraph, CoverProblem, DEFAULT_DETOUR, DEFAULT_RESTARTS, DEFAULT_ROUTE_BUDGET,
    FlownDemand, MinCover, flown_demand, link_radius_m, solve_cover,
};
pub use prune::{PruneRule, Pruned, leg_samples, prune};

use crate::channel::Channel;
use crate::scenario::Scenario;

/// The default deployer: the non-learned minimum-station optimiser, always available.
pub const DEFAULT_DEPLOYER: &str = "mincover";

/// The deployers this crate provides.
pub const BUILTIN: &[&str] = &[
    "mincover",
    "mincover_detour",
    "greedy3d",
    "grid",
    "depot_lattice",
];

/// What a deployer sees.
pub struct DeployContext<'a> {
    /// The scenario.
    pub scenario: &'a Scenario,
    /// Its channel.
    pub channel: &'a Channel,
    /// Stage One's routes: task indices (into `scenario.tasks`) in visit order, one per UAV.
    pub routes: &'a [Vec<usize>],
    /// The share of the battery Stage One kept in reserve when it built `routes`
    /// ([`crate::plan::PlanOptions::energy_reserve`]; [`crate::plan::DEFAULT_ENERGY_RESERVE`]
    /// by default): a deployer that lengthens the legs (`mincover_detour`) keeps it too.
    pub energy_reserve: f64,
}

/// Why a deployer failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DeployError {
    /// The deployer could not run (a model failed to load, an inference error, ...).
    #[error("deployer {deployer} failed: {message}")]
    Failed {
        /// The deployer's name.
        deployer: String,
        /// What happened.
        message: String,
    },
    /// The run was cancelled through the context's observer.
    #[error("cancelled")]
    Cancelled,
}

/// A progress callback: each intermediate deployment, so a client can animate the placement.
/// Returning `false` asks the deployer to stop (cancellation).
pub type SnapshotFn<'a> = dyn FnMut(&[[f64; 3]]) -> bool + 'a;

/// What a deployer computed from the scenario alone ([`Deployer::prepare`]), for its
/// [`Deployer::deploy_prepared`].
pub type Prepared = Option<Box<dyn std::any::Any + Send>>;

/// Places UAV base stations.
pub trait Deployer: Send + Sync {
    /// The name by which it is selected.
    fn name(&self) -> &str;
    /// One line for a planner who picks a deployer: what it optimises and what it costs (the
    /// CLI's `hdnf deployers`, the API's `/api/v1/deployers`, the page's deployer note).
    fn summary(&self) -> &str {
        ""
    }
    /// True when the deployer's contract is to deploy every station (then pruning is skipped).
    fn uses_all_stations(&self) -> bool {
        false
    }
    /// Returns at most `scenario.ecsn.max_bs` positions `[x, y, h]`.
    fn deploy(
        &self,
        ctx: &DeployContext<'_>,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<Vec<[f64; 3]>, DeployError>;
    /// The part of the deployment that needs only the scenario and its channel, not Stage
    /// One's routes: a plan runs it beside Stage One. Nothing by default.
    fn prepare(&self, _s: &Scenario, _ch: &Channel) -> Prepared {
        None
    }
    /// [`Deployer::deploy`], given what [`Deployer::prepare`] returned for the same scenario:
    /// the same deployment.
    fn deploy_prepared(
        &self,
        ctx: &DeployContext<'_>,
        _prepared: Prepared,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<Vec<[f64; 3]>, DeployError> {
        self.deploy(ctx, snapshot)
    }
    /// [`Deployer::deploy_prepared`], with the A*'s legs that the deployer flew on its
    /// deployment, where it flew some (`mincover_detour` flies the legs it leaves out of the
    /// demand): the plan need not fly them again. None by default.
    fn deploy_flown(
        &self,
        ctx: &DeployContext<'_>,
        prepared: Prepared,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<Deployed, DeployError> {
        Ok(Deployed {
            bs: self.deploy_prepared(ctx, prepared, snapshot)?,
            flown: None,
        })
    }
}

/// A deployment ([`Deployer::deploy_flown`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Deployed {
    /// The stations, as [`Deployer::deploy`] gives them.
    pub bs: Vec<[f64; 3]>,
    /// The legs the deployer flew on them, if any.
    pub flown: Option<FlownLegs>,
}

/// The A*'s legs of Stage One's routes on one set of C2 sources, as
/// [`crate::route::RoutePlanner::plan_leg`] plans them there from scratch: `legs[k]` is the
/// leg `k` of [`route_legs`] (the context's routes), `None` where it was not flown.
#[derive(Debug, Clone, PartialEq)]
pub struct FlownLegs {
    /// The C2 sources they were flown on ([`crate::backhaul::c2_sources_of`]).
    pub sources: Vec<[f64; 3]>,
    /// Per leg of the routes, its flight.
    pub legs: Vec<Option<crate::route::Leg>>,
}

/// A built-in deployer by name.
pub fn builtin(name: &str) -> Option<Box<dyn Deployer>> {
    match name {
        "greedy3d" => Some(Box::new(Greedy3d::default())),
        "mincover" => Some(Box::new(MinCover::default())),
        "mincover_detour" => Some(Box::new(MinCover::legs_as_needed())),
        "grid" => Some(Box::new(Grid)),
        "depot_lattice" => Some(Box::new(DepotLattice)),
        _ => None,
    }
}

/// Clamps a position into the area and the altitude range.
pub fn clamp(s: &Scenario, q: [f64; 3]) -> [f64; 3] {
    [
        q[0].clamp(0.0, s.area_m[0]),
        q[1].clamp(0.0, s.area_m[1]),
        q[2].clamp(s.ecsn.alt_m[0], s.ecsn.alt_m[1]),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtin_names() {
        for n in BUILTIN {
            assert_eq!(
                builtin(n).map(|d| d.name().to_string()).as_deref(),
                Some(*n)
            );
            let d = builtin(n).unwrap();
            assert!(d.summary().len() > 20, "{n}: {:?}", d.summary());
        }
        assert!(builtin("nope").is_none());
    }
}
