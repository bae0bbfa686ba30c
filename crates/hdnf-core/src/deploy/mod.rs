//! ECSN deployment (SPEC §9): the [`Deployer`] trait, the built-in deployers and the pruning of
//! the paper's Algorithm 3.
//!
//! Learned deployers (ONNX policies) live outside this crate and plug in through the same trait.

mod demand;
mod greedy;
mod grid;

pub use demand::{Demand, DemandSet};
pub use greedy::Greedy3d;
pub use grid::{
    DEPOT_LATTICE_PITCH_M, DepotLattice, Grid, depot_lattice_positions, grid_positions,
};

use crate::backhaul;
use crate::channel::Channel;
use crate::coverage::{self, Samples};
use crate::scenario::Scenario;

/// The default deployer: the non-learned optimiser, always available.
pub const DEFAULT_DEPLOYER: &str = "greedy3d";

/// The deployers this crate provides.
pub const BUILTIN: &[&str] = &["greedy3d", "grid", "depot_lattice"];

/// What a deployer sees.
pub struct DeployContext<'a> {
    /// The scenario.
    pub scenario: &'a Scenario,
    /// Its channel.
    pub channel: &'a Channel,
    /// Stage One's routes: task indices (into `scenario.tasks`) in visit order, one per UAV.
    pub routes: &'a [Vec<usize>],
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

/// Places UAV base stations.
pub trait Deployer: Send + Sync {
    /// The name by which it is selected.
    fn name(&self) -> &str;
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
}

/// A built-in deployer by name.
pub fn builtin(name: &str) -> Option<Box<dyn Deployer>> {
    match name {
        "greedy3d" => Some(Box::new(Greedy3d::default())),
        "grid" => Some(Box::new(Grid)),
        "depot_lattice" => Some(Box::new(DepotLattice)),
        _ => None,
    }
}

/// The outcome of pruning.
#[derive(Debug, Clone, PartialEq)]
pub struct Pruned {
    /// The stations kept, in their original order.
    pub kept: Vec<[f64; 3]>,
    /// The stations dropped, in the order they were dropped.
    pub removed: Vec<[f64; 3]>,
}

/// Algorithm 3: visit the stations in ascending coverage contribution (the drop in `c_syn`
/// without them) and drop one whenever, without it, `C_conn = 1` and
/// `c_syn ≥ c_syn(Q_init) − ε`.
pub fn prune(s: &Scenario, ch: &Channel, smp: &Samples, q_init: &[[f64; 3]]) -> Pruned {
    let n = q_init.len();
    let table = coverage::PowerTable::new(s, ch, smp, q_init);
    let pairs = backhaul::pair_powers(ch, &backhaul::nodes(s, q_init));
    let mut alive = vec![true; n];
    let base = table.c_syn(s, ch, &alive);
    let eps = s.weights.prune_epsilon;
    let mut order: Vec<(f64, usize)> = (0..n)
        .map(|i| {
            alive[i] = false;
            let c = table.c_syn(s, ch, &alive);
            alive[i] = true;
            (base - c, i)
        })
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let mut removed = Vec::new();
    for (_, i) in order {
        alive[i] = false;
        let subset: Vec<usize> = std::iter::once(0)
            .chain((0..n).filter(|&j| alive[j]).map(|j| j + 1))
            .collect();
        let adj = backhaul::adjacency_from_powers(ch, &pairs, &subset, s.radio.backhaul_sinr_db);
        let conn = backhaul::from_adjacency(s, adj).c_conn;
        if conn >= 1.0 && table.c_syn(s, ch, &alive) >= base - eps {
            removed.push(q_init[i]);
        } else {
            alive[i] = true;
        }
    }
    Pruned {
        kept: q_init
            .iter()
            .zip(&alive)
            .filter(|(_, a)| **a)
            .map(|(q, _)| *q)
            .collect(),
        removed,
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
    use crate::generator::{GenSpec, generate};

    #[test]
    fn pruning_keeps_c_conn_and_c_syn() {
        let s = generate(&GenSpec {
            area_m: 3000.0,
            tasks: 10,
            max_bs: 15,
            seed: 3,
        });
        let ch = Channel::new(&s);
        let smp = coverage::samples(&s);
        // A dense cluster around the depot: a complete backhaul graph, many redundant stations.
        let q: Vec<[f64; 3]> = (0..8)
            .map(|i| [200.0 + 60.0 * i as f64, 150.0, 60.0 + 10.0 * i as f64])
            .collect();
        let p = prune(&s, &ch, &smp, &q);
        assert_eq!(p.kept.len() + p.removed.len(), q.len());
        assert!(!p.removed.is_empty(), "redundant stations must be pruned");
        assert!(backhaul::analyse(&s, &ch, &p.kept).c_conn >= 1.0);
        let base = coverage::c_syn(&s, &ch, &smp, &q);
        assert!(coverage::c_syn(&s, &ch, &smp, &p.kept) >= base - s.weights.prune_epsilon);
    }

    #[test]
    fn builtin_names() {
        for n in BUILTIN {
            assert_eq!(
                builtin(n).map(|d| d.name().to_string()).as_deref(),
                Some(*n)
            );
        }
        assert!(builtin("nope").is_none());
    }
}
