//! # hdnf-policy: learned ECSN deployers served from ONNX
//!
//! A [`Policy`] is an ONNX model, loaded and made runnable once (tract's `into_runnable()`), then
//! called once per decision step. A [`LearnedDeployer`] runs the deployment episode of
//! `hdnf_core::env` with it: `T_step` steps of observe, act and move, then the stations whose gate
//! is above the threshold are returned, and `hdnf_core::plan` prunes them (Algorithm 3).
//!
//! ## The model contract (version 1)
//!
//! Any framework can produce a policy that loads here, if the model has:
//! - input `obs`: float32 `[N, D]`, one row per agent (a symbolic `N`), in the layout of
//!   `hdnf_core::env::Env::observations` (`D = 3 + 4 + 3k + 1 + 3`, 23 for `k = 4`;
//!   `hdnf_core::env::EnvConfig::observation_len`);
//! - input `grid`: float32 `[1, 3, G, G]`, `hdnf_core::env::Env::grid` (terminal, corridor,
//!   vertical outage density, average-pooled to `G × G`);
//! - output `action` (the first output): float32 `[N, 4]`, `v_cmd ∈ [−1, 1]³` then the gate in
//!   `[0, 1]` (values outside are clipped);
//! - opset 13 or any other that tract reads;
//! - optional metadata (`metadata_props`), each a decimal or `true`/`false`:
//!   `hdnf.grid_side` (G, default 10), `hdnf.k_neighbours` (default 4), `hdnf.t_steps` (default
//!   25), `hdnf.dt_s` (default 4), `hdnf.planar` (default false), and `hdnf.slots`, the most
//!   agents the model serves (default: no limit). Missing keys take the defaults of
//!   `hdnf_core::env::EnvConfig`; `hdnf.guide`, `centroid` (the default) or `voronoi`
//!   (`hdnf_core::env::Guide`); `hdnf.end_to_end` (default false: the observation's coverage
//!   counts every open station; true: only those the backhaul joins to the depot); and
//!   `hdnf.start_pitch_m` (default empty: the episode starts on a lattice over the area; a
//!   pitch in m: on a lattice of that pitch over the depot); `hdnf.start`, `lattice` (the
//!   default: that lattice) or `greedy3d` (the episode starts from `greedy3d`'s deployment,
//!   `hdnf_core::env::Start`); `hdnf.tether` (default false; true: a step may not cut a
//!   station joined to the depot off it, `hdnf_core::env::EnvConfig::tether`);
//!   `hdnf.backhaul_obs` (default false; true: each row of `obs` ends with the agent's backhaul
//!   state, `hdnf_core::env::BACKHAUL_OBS_LEN` more numbers, `EnvConfig::backhaul_obs`).
//!
//! A policy file's untrained twin, the actor with its initial weights, is `NAME.init.onnx`
//! beside it; the shipped ones are the deployers `NAME@init` (see [`registry`]).
//!
//! The models the repository ships (`models/*.onnx`) are embedded in the binary: see
//! [`shipped`].

use std::sync::Arc;

pub mod kernels;
pub mod registry;

use hdnf_core::deploy::{DeployContext, DeployError, Deployer, SnapshotFn};
use hdnf_core::env::{Env, EnvConfig, Guide};
use tract_onnx::prelude::*;

/// Why a model could not be used.
#[derive(Debug, thiserror::Error)]
pub enum PolicyError {
    /// tract could not read, type or optimise the model.
    #[error("model {name}: {message}")]
    Load {
        /// The policy's name.
        name: String,
        /// tract's message.
        message: String,
    },
    /// The model breaks the contract.
    #[error("model {name}: {message}")]
    Contract {
        /// The policy's name.
        name: String,
        /// What is wrong.
        message: String,
    },
    /// Inference failed.
    #[error("model {name}: inference failed: {message}")]
    Run {
        /// The policy's name.
        name: String,
        /// tract's message.
        message: String,
    },
}

/// The settings a model carries in its metadata.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyMeta {
    /// The environment to run it in.
    pub env: EnvConfig,
    /// The most agents it serves.
    pub slots: Option<usize>,
    /// Every `hdnf.*` entry, verbatim.
    pub raw: Vec<(String, String)>,
}

/// A loaded, runnable ONNX policy.
pub struct Policy {
    name: String,
    meta: PolicyMeta,
    obs_dim: usize,
    plan: Arc<TypedRunnableModel>,
}

impl std::fmt::Debug for Policy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Policy")
            .field("name", &self.name)
            .field("meta", &self.meta)
            .finish()
    }
}

impl Policy {
    /// Reads, types, optimises and makes runnable an ONNX model (once), with the kernels of
    /// [`kernels::in_force`] ([`kernels::Kernels::Portable`] unless another was selected).
    pub fn from_bytes(name: &str, bytes: &[u8]) -> Result<Policy, PolicyError> {
        let load = |e: TractError| PolicyError::Load {
            name: name.to_string(),
            message: format!("{e:#}"),
        };
        kernels::in_force();
        kernels::check().map_err(|e| PolicyError::Load {
            name: name.to_string(),
            message: e.to_string(),
        })?;
        let contract = |m: String| PolicyError::Contract {
            name: name.to_string(),
            message: m,
        };
        let model = tract_onnx::onnx()
            .model_for_read(&mut &bytes[..])
            .map_err(load)?;
        let mut raw = Vec::new();
        for (k, v) in &model.properties {
            if let Some(key) = k.strip_prefix("onnx.metadata_props.hdnf.") {
                let value = v
                    .to_plain_array_view::<String>()
                    .ok()
                    .and_then(|a| a.iter().next().cloned())
                    .unwrap_or_default();
                raw.push((key.to_string(), value));
            }
        }
        raw.sort();
        let get = |k: &str| {
            raw.iter()
                .find(|(key, _)| key == k)
                .map(|(_, v)| v.as_str())
        };
        let num = |k: &str, default: f64| -> Result<f64, PolicyError> {
            match get(k) {
                None => Ok(default),
                Some(v) => v
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite() && *x >= 0.0)
                    .ok_or_else(|| contract(format!("metadata hdnf.{k} = {v:?} is not a number"))),
            }
        };
        let d = EnvConfig::default();
        let env = EnvConfig {
            grid_side: num("grid_side", d.grid_side as f64)? as usize,
            k_neighbours: num("k_neighbours", d.k_neighbours as f64)? as usize,
            t_steps: num("t_steps", d.t_steps as f64)? as usize,
            dt_s: num("dt_s", d.dt_s)?,
            gate_threshold: num("gate_threshold", d.gate_threshold)?.min(1.0),
            planar: matches!(get("planar"), Some("true") | Some("1")),
            end_to_end: matches!(get("end_to_end"), Some("true") | Some("1")),
            tether: matches!(get("tether"), Some("true") | Some("1")),
            backhaul_obs: matches!(get("backhaul_obs"), Some("true") | Some("1")),
            start_pitch_m: match get("start_pitch_m") {
                None | Some("") => None,
                Some(_) => Some(num("start_pitch_m", 0.0)?).filter(|p| *p > 0.0),
            },
            start: match get("start") {
                None | Some("") => hdnf_core::env::Start::Lattice,
                Some(v) => v
                    .parse::<hdnf_core::env::Start>()
                    .map_err(|e| contract(format!("metadata hdnf.start: {e}")))?,
            },
            guide: match get("guide") {
                None => Guide::Centroid,
                Some(v) => v
                    .parse::<Guide>()
                    .map_err(|e| contract(format!("metadata hdnf.guide: {e}")))?,
            },
            ..d
        };
        if env.grid_side == 0 || env.t_steps == 0 || env.t_steps > 1000 || env.grid_side > 200 {
            return Err(contract(
                "grid_side and t_steps must be in 1..=200 and 1..=1000".into(),
            ));
        }
        let slots = match get("slots") {
            None => None,
            Some(_) => Some(num("slots", 0.0)? as usize),
        };
        let obs_dim = env.observation_len();
        let g = env.grid_side;
        let n = model.sym("N");
        let typed = model
            .with_input_names(["obs", "grid"])
            .and_then(|m| m.with_input_fact(0, f32::fact(&[n.to_dim(), obs_dim.to_dim()]).into()))
            .and_then(|m| m.with_input_fact(1, f32::fact([1, 3, g, g]).into()))
            .and_then(|m| m.into_optimized())
            .map_err(|e| {
                contract(format!(
                    "inputs must be obs [N, {obs_dim}] and grid [1, 3, {g}, {g}]: {e:#}"
                ))
            })?;
        let plan = typed.into_runnable().map_err(load)?;
        let policy = Policy {
            name: name.to_string(),
            meta: PolicyMeta { env, slots, raw },
            obs_dim,
            plan,
        };
        // The output contract, checked once on a neutral input.
        let probe = policy.actions(&[vec![0.0; obs_dim]], &vec![0.0; 3 * g * g])?;
        if probe.len() != 1 {
            return Err(contract("output action must be [N, 4]".into()));
        }
        Ok(policy)
    }

    /// Its name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Its metadata.
    pub fn meta(&self) -> &PolicyMeta {
        &self.meta
    }

    /// The actions `[N][4]` for `N` observations and the grid; `v_cmd` clipped to `[−1, 1]`
    /// and the gate to `[0, 1]`.
    pub fn actions(&self, obs: &[Vec<f64>], grid: &[f64]) -> Result<Vec<[f64; 4]>, PolicyError> {
        let run = |m: String| PolicyError::Run {
            name: self.name.clone(),
            message: m,
        };
        let n = obs.len();
        if n == 0 {
            return Ok(Vec::new());
        }
        let g = self.meta.env.grid_side;
        if grid.len() != 3 * g * g || obs.iter().any(|o| o.len() != self.obs_dim) {
            return Err(run(format!(
                "expected obs [N, {}] and a grid of {}",
                self.obs_dim,
                3 * g * g
            )));
        }
        let flat: Vec<f32> = obs
            .iter()
            .flat_map(|o| o.iter().map(|&x| x as f32))
            .collect();
        let o = tract_ndarray::Array2::from_shape_vec((n, self.obs_dim), flat)
            .map_err(|e| run(e.to_string()))?;
        let gr = tract_ndarray::Array4::from_shape_vec(
            (1, 3, g, g),
            grid.iter().map(|&x| x as f32).collect(),
        )
        .map_err(|e| run(e.to_string()))?;
        let out = self
            .plan
            .run(tvec!(Tensor::from(o).into(), Tensor::from(gr).into()))
            .map_err(|e| run(format!("{e:#}")))?;
        let a = out[0]
            .to_plain_array_view::<f32>()
            .map_err(|e| run(format!("{e:#}")))?;
        if a.shape() != [n, 4] {
            return Err(run(format!(
                "action has shape {:?}, not [{n}, 4]",
                a.shape()
            )));
        }
        let c = |x: f32, lo: f64| {
            if x.is_finite() {
                (x as f64).clamp(lo, 1.0)
            } else {
                0.0
            }
        };
        Ok((0..n)
            .map(|i| {
                [
                    c(a[[i, 0]], -1.0),
                    c(a[[i, 1]], -1.0),
                    c(a[[i, 2]], -1.0),
                    c(a[[i, 3]], 0.0),
                ]
            })
            .collect())
    }
}

/// A deployer that runs a [`Policy`] through the deployment episode.
#[derive(Debug, Clone)]
pub struct LearnedDeployer {
    policy: Arc<Policy>,
}

impl LearnedDeployer {
    /// Wraps a loaded policy.
    pub fn new(policy: Arc<Policy>) -> LearnedDeployer {
        LearnedDeployer { policy }
    }

    /// The policy.
    pub fn policy(&self) -> &Policy {
        &self.policy
    }
}

/// The positions of the stations whose gate is open after the episode, with every step's
/// deployment passed to `snapshot`.
pub fn run_episode(
    policy: &Policy,
    ctx: &DeployContext<'_>,
    snapshot: &mut SnapshotFn<'_>,
) -> Result<Vec<[f64; 3]>, DeployError> {
    let s = ctx.scenario;
    let fail = |e: PolicyError| DeployError::Failed {
        deployer: policy.name.clone(),
        message: e.to_string(),
    };
    let mut s = s.clone();
    if let Some(slots) = policy.meta.slots {
        s.ecsn.max_bs = s.ecsn.max_bs.min(slots);
    }
    if s.ecsn.max_bs == 0 {
        return Ok(Vec::new());
    }
    let ctx = DeployContext {
        scenario: &s,
        channel: ctx.channel,
        routes: ctx.routes,
        energy_reserve: ctx.energy_reserve,
    };
    let mut env = Env::start(&ctx, policy.meta.env.clone())?;
    for _ in 0..policy.meta.env.t_steps {
        let a = policy
            .actions(&env.observations(), env.grid())
            .map_err(fail)?;
        let step = env.step(&a);
        if !snapshot(&env.deployment()) {
            return Err(DeployError::Cancelled);
        }
        if step.done {
            break;
        }
    }
    Ok(env.deployment())
}

impl Deployer for LearnedDeployer {
    fn name(&self) -> &str {
        &self.policy.name
    }

    fn summary(&self) -> &str {
        summary(&self.policy.name)
    }

    fn deploy(
        &self,
        ctx: &DeployContext<'_>,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<Vec<[f64; 3]>, DeployError> {
        run_episode(&self.policy, ctx, snapshot)
    }
}

/// The planner's line of a learned deployer ([`Deployer::summary`]), by its name (`NAME@init`
/// for an untrained twin); empty for a policy the repository does not ship.
pub fn summary(name: &str) -> &'static str {
    if name.ends_with(UNTRAINED_SUFFIX) {
        return "the untrained twin of a learned deployer (its initial weights), to compare with";
    }
    match name {
        "hdnf" => {
            "learned: the paper's 3D-CASB-MATD3 (twin critics, prioritised replay, a shared \
             backbone); research: held out it completes fewer tasks than the built-ins \
             (docs/LEARNED.md)"
        }
        "hdnf_no_per" => "learned: hdnf without prioritised replay (an ablation); research",
        "hdnf_no_backbone" => "learned: hdnf with one encoder per agent (an ablation); research",
        "maddpg" => {
            "learned: MADDPG (one critic, no target smoothing, no delayed actor; a baseline); \
             research"
        }
        "matd3_2d" => {
            "learned: MATD3 at one altitude with ground-only demand (the 2D baseline); research"
        }
        _ => "",
    }
}

/// The policies the repository ships (`models/NAME.onnx`), by name, as bytes.
pub const SHIPPED: &[(&str, &[u8])] = &[
    ("hdnf", include_bytes!("../../../models/hdnf.onnx")),
    (
        "hdnf_no_per",
        include_bytes!("../../../models/hdnf_no_per.onnx"),
    ),
    (
        "hdnf_no_backbone",
        include_bytes!("../../../models/hdnf_no_backbone.onnx"),
    ),
    ("maddpg", include_bytes!("../../../models/maddpg.onnx")),
    ("matd3_2d", include_bytes!("../../../models/matd3_2d.onnx")),
];

/// The shipped policies' untrained twins (`models/NAME.init.onnx`): each actor with the initial
/// weights its training run started from, the deployer `NAME@init`.
pub const SHIPPED_UNTRAINED: &[(&str, &[u8])] = &[
    ("hdnf", include_bytes!("../../../models/hdnf.init.onnx")),
    (
        "hdnf_no_per",
        include_bytes!("../../../models/hdnf_no_per.init.onnx"),
    ),
    (
        "hdnf_no_backbone",
        include_bytes!("../../../models/hdnf_no_backbone.init.onnx"),
    ),
    ("maddpg", include_bytes!("../../../models/maddpg.init.onnx")),
    (
        "matd3_2d",
        include_bytes!("../../../models/matd3_2d.init.onnx"),
    ),
];

/// The suffix that names a shipped policy's untrained twin (`hdnf@init`).
pub const UNTRAINED_SUFFIX: &str = "@init";

/// Every shipped policy, loaded (each made runnable once). Call it once, at start-up.
pub fn shipped() -> Result<Vec<Arc<Policy>>, PolicyError> {
    SHIPPED
        .iter()
        .map(|(name, bytes)| Policy::from_bytes(name, bytes).map(Arc::new))
        .collect()
}
