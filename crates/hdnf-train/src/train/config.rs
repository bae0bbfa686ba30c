//! What a run trains: the five learned deployers, the run's settings and how the exported
//! actor is chosen.

use super::*;

/// The learned deployers.
pub const LEARNED: &[&str] = &[
    "hdnf",
    "hdnf_no_per",
    "hdnf_no_backbone",
    "maddpg",
    "matd3_2d",
];

/// The update rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Rule {
    /// Twin critics with the minimum target, target smoothing, delayed actor updates.
    Matd3,
    /// One critic, no smoothing, no delay.
    Maddpg,
}

/// How one learned deployer differs from `hdnf`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Variant {
    /// Its name.
    pub name: &'static str,
    /// Its update rule.
    pub rule: Rule,
    /// Prioritised replay (false: uniform, α = 0).
    pub per: bool,
    /// One backbone shared by the agents (false: one encoder per agent slot).
    pub shared_backbone: bool,
    /// Ground-only demand, one altitude, 2D motion.
    pub planar: bool,
}

impl std::str::FromStr for Variant {
    type Err = TrainError;

    fn from_str(name: &str) -> Result<Variant, TrainError> {
        Variant::by_name(name)
    }
}

impl Variant {
    /// The variant called `name`.
    pub fn by_name(name: &str) -> Result<Variant, TrainError> {
        let base = Variant {
            name: "hdnf",
            rule: Rule::Matd3,
            per: true,
            shared_backbone: true,
            planar: false,
        };
        Ok(match name {
            "hdnf" => base,
            "hdnf_no_per" => Variant {
                name: "hdnf_no_per",
                per: false,
                ..base
            },
            "hdnf_no_backbone" => Variant {
                name: "hdnf_no_backbone",
                shared_backbone: false,
                ..base
            },
            "maddpg" => Variant {
                name: "maddpg",
                rule: Rule::Maddpg,
                ..base
            },
            "matd3_2d" => Variant {
                name: "matd3_2d",
                planar: true,
                ..base
            },
            other => return Err(TrainError::UnknownDeployer(other.to_string())),
        })
    }
}

/// Everything a training run depends on.
#[derive(Debug, Clone)]
pub struct TrainConfig {
    /// The deployer.
    pub variant: Variant,
    /// Episodes.
    pub episodes: usize,
    /// The seed of the initialisation, the exploration and the sampling.
    pub seed: u64,
    /// The environment.
    pub env: EnvConfig,
    /// `(area side m, max_bs)` pairs an episode draws from.
    pub configs: Vec<(f64, usize)>,
    /// Tasks per scenario.
    pub tasks: usize,
    /// Agent slots (the most agents the policy serves).
    pub slots: usize,
    /// α_θ (Table I: 1e-4).
    pub actor_lr: f64,
    /// α_φ (Table I: 5e-4).
    pub critic_lr: f64,
    /// |B| (Table I: 128).
    pub batch: usize,
    /// |D| (Table I: 10⁶).
    pub buffer: usize,
    /// σ of the exploration noise at the first episode (Table I: 0.2).
    pub sigma: f64,
    /// σ after [`TrainConfig::sigma_decay_episodes`]: it falls linearly from `sigma` to this
    /// and stays there. Table I gives one σ, and the shipped runs keep it (`sigma_final =
    /// sigma`); `hdnf train --sigma-final` tries a schedule (docs/LEARNED.md has one such
    /// run). The schedule depends on the episode index only, so a resumed run follows it
    /// exactly.
    pub sigma_final: f64,
    /// Episodes over which σ falls to `sigma_final`.
    pub sigma_decay_episodes: usize,
    /// The TD3 settings (γ, τ, d, smoothing).
    pub td3: Td3Config,
    /// Rewards are multiplied by this before they are learned from (the episode log keeps
    /// them unscaled).
    pub reward_scale: f64,
    /// Updates start once the buffer holds this many transitions.
    pub warmup: usize,
    /// Episodes between validations (the exported actor is the best validated one).
    pub validate_every: usize,
    /// Validation scenarios per configuration (seeds 50 000 + k + 100 j, never trained on nor
    /// evaluated on).
    pub validation_scenarios: usize,
    /// What ranks the validated actors.
    pub select: Select,
    /// Backbone width.
    pub hidden: usize,
    /// Critic width.
    pub critic_hidden: usize,
    /// Huber loss (δ = 1, on the scaled rewards) for the critics instead of the squared error:
    /// the collision term's TD errors of thousands otherwise dominate every batch.
    pub huber: bool,
    /// |δ| is capped at this before it becomes a replay priority (`PerConfig::priority_cap`;
    /// ∞: none). 1, the Huber loss's threshold: a larger error gives no larger gradient, and
    /// without the cap the collision term's errors took over the sampling (docs/LEARNED.md).
    pub priority_cap: f64,
    /// Whether the target bootstraps through the end of an episode. An episode ends only at
    /// T_step, a time limit the observation does not show, so the state at its end has the
    /// same value as any other (Pardo et al. 2018, "Time limits in reinforcement learning");
    /// storing it as terminal (`false`) gives the same state two different targets.
    pub bootstrap_time_limit: bool,
    /// The actor's learning rate from episode `actor_lr_decay_episodes` on: it falls linearly
    /// from `actor_lr` at the first episode (equal to `actor_lr`: constant, as Table I gives
    /// it). The shipped runs
    /// let it fall to 1e-5: at a constant 1e-4 the `hdnf` reward curve kept collapsing (its
    /// 20-episode mean fell to −306 at episode 360), and at 3e-5 it collapsed for good
    /// (docs/LEARNED.md).
    pub actor_lr_final: f64,
    /// The episode (1-based) at which the actor's learning rate reaches `actor_lr_final`.
    pub actor_lr_decay_episodes: usize,
    /// Episodes over which PER's β is annealed to 1 (`T_step` updates per episode), then stays.
    pub per_beta_episodes: usize,
    /// Weight of the mean squared `v_cmd` in the actor's loss (keeps the actor out of `tanh`'s
    /// saturation where the critic extrapolates; 0 turns it off).
    pub action_reg: f64,
    /// Critic updates before the actor's first update (0: from the first, as Algorithm 2).
    /// Starting from a good deployment, an actor that follows an unfitted critic moves the
    /// stations away from it.
    pub actor_warmup_updates: u64,
}

impl TrainConfig {
    /// The exploration σ of episode `ep` (0-based): linear from `sigma` to `sigma_final` over
    /// `sigma_decay_episodes`, then constant.
    ///
    /// ```
    /// use hdnf_train::train::{TrainConfig, Variant};
    /// let mut c = TrainConfig::new(Variant::by_name("hdnf").unwrap(), 400, 0);
    /// assert_eq!(c.sigma_at(399), 0.2); // Table I's constant σ by default
    /// c.sigma_final = 0.05;
    /// assert_eq!(c.sigma_at(0), 0.2);
    /// assert!((c.sigma_at(150) - 0.125).abs() < 1e-12);
    /// assert_eq!(c.sigma_at(300), 0.05);
    /// assert_eq!(c.sigma_at(399), 0.05);
    /// ```
    pub fn sigma_at(&self, ep: usize) -> f64 {
        if self.sigma_decay_episodes == 0 || ep >= self.sigma_decay_episodes {
            return self.sigma_final;
        }
        let f = ep as f64 / self.sigma_decay_episodes as f64;
        self.sigma + (self.sigma_final - self.sigma) * f
    }

    /// The actor's learning rate during episode `ep` (0-based): linear from `actor_lr` at the
    /// first episode to `actor_lr_final` at episode `actor_lr_decay_episodes` (1-based), then
    /// constant. It depends on the episode index only, not on the run's length, so a run
    /// resumed to more episodes continues the schedule exactly.
    ///
    /// ```
    /// use hdnf_train::train::{TrainConfig, Variant};
    /// let mut c = TrainConfig::new(Variant::by_name("hdnf").expect("a learner"), 400, 0);
    /// assert_eq!(c.actor_lr_at(0), 1e-4); // Table I's rate at the first episode
    /// assert!((c.actor_lr_at(399) - 1e-5).abs() < 1e-15); // a tenth of it at the 400th
    /// assert_eq!(c.actor_lr_at(599), c.actor_lr_at(399)); // and after
    /// c.actor_lr_decay_episodes = 5;
    /// assert!((c.actor_lr_at(2) - 5.5e-5).abs() < 1e-15);
    /// assert!((c.actor_lr_at(4) - 1e-5).abs() < 1e-15);
    /// c.actor_lr_final = 1e-4;
    /// assert_eq!(c.actor_lr_at(4), 1e-4); // constant, as Table I gives it
    /// ```
    pub fn actor_lr_at(&self, ep: usize) -> f64 {
        if self.actor_lr_decay_episodes <= 1 {
            return self.actor_lr_final;
        }
        let last = self.actor_lr_decay_episodes - 1;
        let f = (ep.min(last)) as f64 / last as f64;
        self.actor_lr + (self.actor_lr_final - self.actor_lr) * f
    }

    /// Table I's settings for `variant`, over the paper's five configurations, with the
    /// environment of docs/LEARNED.md: the coverage terms count the stations the backhaul
    /// joins to the depot (end-to-end C2, as the plan is judged), each episode starts on a
    /// 500 m lattice over the depot (connected), δ_safe is 100 m (Table I: 250 m, which at
    /// that pitch outweighs every other term), and `v_guide` points into each agent's own
    /// Voronoi cell. The actor's learning rate falls from 1e-4 to 1e-5, and the exported actor
    /// is the one whose plans complete the most validation tasks (two scenarios per
    /// configuration).
    pub fn new(variant: Variant, episodes: usize, seed: u64) -> TrainConfig {
        TrainConfig {
            variant,
            episodes,
            seed,
            env: EnvConfig {
                planar: variant.planar,
                end_to_end: true,
                start_pitch_m: Some(hdnf_core::deploy::DEPOT_LATTICE_PITCH_M),
                delta_safe_m: 100.0,
                guide: hdnf_core::env::Guide::Voronoi,
                ..EnvConfig::default()
            },
            configs: hdnf_core::generator::PAPER_CONFIGS.to_vec(),
            tasks: 30,
            slots: 35,
            actor_lr: 1e-4,
            critic_lr: 5e-4,
            batch: 128,
            buffer: 1_000_000,
            sigma: 0.2,
            sigma_final: 0.2,
            sigma_decay_episodes: 300,
            td3: if variant.rule == Rule::Maddpg {
                Td3Config {
                    policy_delay: 1,
                    ..Td3Config::default()
                }
            } else {
                Td3Config::default()
            },
            reward_scale: 0.1,
            warmup: 256,
            validate_every: 10,
            validation_scenarios: 2,
            select: Select::PlanSuccess,
            hidden: 64,
            critic_hidden: 64,
            huber: true,
            priority_cap: 1.0,
            bootstrap_time_limit: true,
            actor_lr_final: 1e-5,
            actor_lr_decay_episodes: 400,
            per_beta_episodes: 400,
            action_reg: 0.5,
            actor_warmup_updates: 0,
        }
    }

    /// The actor's sizes.
    pub fn actor_spec(&self) -> ActorSpec {
        let k = self.env.k_neighbours;
        let g = self.env.grid_side;
        ActorSpec {
            obs_dim: obs_dim(&self.env),
            grid_len: 3 * g * g,
            flag_index: 3 + 4 + 3 * k,
            hidden: self.hidden,
            grid_hidden: 32,
            head_hidden: 32,
            per_agent: if self.variant.shared_backbone {
                None
            } else {
                Some(self.slots)
            },
        }
    }

    pub(super) fn critic_spec(&self) -> CriticSpec {
        let g = self.env.grid_side;
        CriticSpec {
            obs_dim: obs_dim(&self.env),
            grid_len: 3 * g * g,
            hidden: self.critic_hidden,
            grid_hidden: 32,
            slots: self.slots,
        }
    }
}

/// What ranks the validated actors (the best one is exported).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Select {
    /// The mean noise-free episode return.
    Return,
    /// The task success rate of the whole pipeline (Stage One, the gate, Algorithm 3's pruning,
    /// A* and the simulation, as `hdnf plan` runs it) on the validation scenarios, less 10⁻⁴
    /// per outage slot ([`Validation::score`]). The return rewards coverage, which is not the same as delivering:
    /// two actors of equal validation return completed 47 % and 35 % of the held-out tasks
    /// (docs/LEARNED.md).
    PlanSuccess,
}

impl Select {
    /// Both, in declaration order.
    pub const ALL: &'static [Select] = &[Select::Return, Select::PlanSuccess];

    /// Its name, as `--select` and the metadata write it.
    pub fn as_str(self) -> &'static str {
        match self {
            Select::Return => "return",
            Select::PlanSuccess => "success",
        }
    }
}

impl std::str::FromStr for Select {
    type Err = hdnf_core::names::UnknownName;

    fn from_str(s: &str) -> Result<Select, Self::Err> {
        hdnf_core::names::parse(s, Select::ALL, Select::as_str)
    }
}

impl std::fmt::Display for Select {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// `D` for an environment configuration.
pub fn obs_dim(env: &EnvConfig) -> usize {
    env.observation_len()
}
