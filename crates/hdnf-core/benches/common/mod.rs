//! Shared set-up of the hdnf-core benches: the generated scenarios, the shared conformance
//! vectors, and the A* legs of a plan's final routes (exactly as `plan::route_and_fly` builds
//! them).

#![allow(dead_code)]

use std::path::PathBuf;

use hdnf_core::deploy::{self, Deployer};
use hdnf_core::generator::{GenSpec, generate};
use hdnf_core::plan::{self, PlanOptions, PlanResult};
use hdnf_core::scenario::Scenario;

/// The paper's largest configuration: 5000 m, 35 stations, 30 tasks.
pub fn scenario_5000(seed: u64) -> Scenario {
    generate(&GenSpec {
        area_m: 5000.0,
        tasks: 30,
        max_bs: 35,
        seed,
    })
}

/// The smallest (and the CLI's `--example`): 3000 m, 15 stations, 30 tasks.
pub fn scenario_3000(seed: u64) -> Scenario {
    generate(&GenSpec {
        area_m: 3000.0,
        tasks: 30,
        max_bs: 15,
        seed,
    })
}

/// The default deployer.
pub fn default_deployer() -> Box<dyn Deployer> {
    deploy::builtin(deploy::DEFAULT_DEPLOYER).expect("default deployer is built in")
}

/// One whole plan with the default options and an observer that never cancels.
pub fn run_plan(s: &Scenario, d: &dyn Deployer) -> PlanResult {
    plan::plan(s, d, &PlanOptions::default(), &mut |_| true).expect("plan succeeds")
}

/// A pool of one worker: the plan's parallel loops run one after another in it, as in WASM (the
/// single-thread time beside the default pool's, in the same run).
pub fn one_thread() -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a pool of one thread")
}

/// The shared folder: `$HDNF_SHARED`, else `<CARGO_MANIFEST_DIR>/../../../shared`.
pub fn shared() -> PathBuf {
    std::env::var_os("HDNF_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared"))
}

/// One UAV's route as A* sees it: its stops (depot, tasks, depot) and its move weight.
#[derive(Debug, Clone)]
pub struct UavLegs {
    /// `[x, y]` stops, m.
    pub stops: Vec<[f64; 2]>,
    /// `ω_e·η·W_u`.
    pub move_weight: f64,
}

/// The legs `route_and_fly` plans for the routes a result kept.
pub fn final_legs(s: &Scenario, r: &PlanResult) -> Vec<UavLegs> {
    let depot = [s.depot_m[0], s.depot_m[1]];
    r.uavs
        .iter()
        .filter(|u| !u.tasks.is_empty())
        .map(|u| {
            let idx: Vec<usize> = u
                .tasks
                .iter()
                .map(|id| s.tasks.iter().position(|t| t.id == *id).expect("task id"))
                .collect();
            // Same sum, same order, as `route_and_fly`.
            let payload: f64 = idx.iter().map(|&i| s.tasks[i].payload_kg).sum();
            let mut stops = vec![depot];
            stops.extend(idx.iter().map(|&i| s.tasks[i].pos_m));
            stops.push(depot);
            UavLegs {
                stops,
                move_weight: s.weights.omega_e * s.fleet.energy_j_per_m_kg * payload,
            }
        })
        .collect()
}

/// Median of a sample (sorted copy; mean of the two middle values for an even count).
pub fn median(xs: &[f64]) -> f64 {
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}
