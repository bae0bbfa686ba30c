//! The training loop of Algorithm 2 for the five learned deployers, with checkpoints and resume.
//!
//! One episode: a scenario is drawn from the SPEC §7 generator (the area size and `max_bs` drawn
//! from the paper's five configurations, 30 tasks, a training seed ≥ 10 000 so that the
//! evaluation seeds are never seen), the agents act for `T_step` steps with Gaussian exploration
//! noise, and after every environment step the learner takes one update from the replay buffer.

use std::path::Path;

use candle_core::{Device, Tensor};
use hdnf_core::env::{Env, EnvConfig};
use hdnf_core::generator::{GenSpec, generate};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::net::{Actor, ActorSpec, Adam, Critic, CriticSpec, Params, soft_update, tensor3};
use crate::per::{PerConfig, PrioritizedReplay};
use crate::td3::{self, Td3Config};

/// What went wrong.
#[derive(Debug, thiserror::Error)]
pub enum TrainError {
    /// A tensor operation failed.
    #[error("tensor: {0}")]
    Tensor(#[from] candle_core::Error),
    /// Reading or writing a checkpoint failed.
    #[error("{0}")]
    Io(#[from] std::io::Error),
    /// A checkpoint does not match this run.
    #[error("checkpoint: {0}")]
    Checkpoint(String),
    /// A validation plan failed.
    #[error("validation: {0}")]
    Validation(String),
    /// The deployer name is not a learned one.
    #[error("unknown learned deployer {0:?} (one of: {list})", list = LEARNED.join(", "))]
    UnknownDeployer(String),
}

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
            configs: vec![
                (3000.0, 15),
                (3500.0, 20),
                (4000.0, 25),
                (4500.0, 30),
                (5000.0, 35),
            ],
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

    fn critic_spec(&self) -> CriticSpec {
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
    3 + 4 + 3 * env.k_neighbours + 1 + 3
}

/// One episode's line of the CSV log.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EpisodeLog {
    /// 1-based.
    pub episode: usize,
    /// Scenario.
    pub area_m: f64,
    /// Scenario.
    pub max_bs: usize,
    /// Σ over the steps of `R_vol + R_net + R_topo`.
    pub reward: f64,
    /// Σ R_vol.
    pub r_vol: f64,
    /// Σ R_net.
    pub r_net: f64,
    /// Σ R_topo.
    pub r_topo: f64,
    /// At the last step.
    pub c_term: f64,
    /// At the last step.
    pub c_vert: f64,
    /// At the last step.
    pub c_corr: f64,
    /// At the last step.
    pub c_conn: f64,
    /// Stations whose gate is open at the last step.
    pub deployed: usize,
    /// Learner updates so far.
    pub updates: u64,
    /// Wall time since the start of training (over resumes), s.
    pub wall_s: f64,
    /// The noise-free validation return after this episode, when one was run (every
    /// `validate_every` episodes).
    pub val_reward: Option<f64>,
    /// The validation scenarios' task success rate, when [`Select::PlanSuccess`] validated.
    pub val_success: Option<f64>,
    /// Their mean outage slots per plan, likewise.
    pub val_outage_slots: Option<f64>,
}

/// The CSV header of [`EpisodeLog`].
pub const CSV_HEADER: &str = "episode,area_m,max_bs,reward,r_vol,r_net,r_topo,c_term,c_vert,c_corr,c_conn,deployed,updates,wall_s,val_reward,val_success,val_outage_slots";

impl EpisodeLog {
    /// One CSV line (no newline).
    pub fn csv(&self) -> String {
        format!(
            "{},{},{},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{},{},{:.3},{},{},{}",
            self.episode,
            self.area_m,
            self.max_bs,
            self.reward,
            self.r_vol,
            self.r_net,
            self.r_topo,
            self.c_term,
            self.c_vert,
            self.c_corr,
            self.c_conn,
            self.deployed,
            self.updates,
            self.wall_s,
            self.val_reward
                .map(|v| format!("{v:.6}"))
                .unwrap_or_default(),
            self.val_success
                .map(|v| format!("{v:.6}"))
                .unwrap_or_default(),
            self.val_outage_slots
                .map(|v| format!("{v:.1}"))
                .unwrap_or_default()
        )
    }

    /// Reads a log that [`run`] wrote ([`CSV_HEADER`], then one [`EpisodeLog::csv`] line per
    /// episode), by the header's names. Logs written before the last columns existed read too
    /// (those columns are empty). The error names the line.
    pub fn read_log(text: &str) -> Result<Vec<EpisodeLog>, String> {
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
        let want: Vec<&str> = CSV_HEADER.split(',').collect();
        // Every column the writer writes, in its order; the optional ones may be missing at the end.
        let optional = ["val_success", "val_outage_slots"];
        if header.len() > want.len()
            || header != want[..header.len()]
            || want[header.len()..].iter().any(|c| !optional.contains(c))
        {
            return Err("not an hdnf training log (its header is not the writer's)".into());
        }
        let mut out = Vec::new();
        for (i, line) in lines.enumerate() {
            let f: Vec<&str> = line.split(',').collect();
            let bad = |col: &str| format!("line {}: bad {col}", i + 2);
            let at = |col: &str| {
                f.get(want.iter().position(|c| *c == col).unwrap_or(usize::MAX))
                    .copied()
                    .unwrap_or("")
            };
            let num = |col: &str| at(col).parse::<f64>().map_err(|_| bad(col));
            let int = |col: &str| at(col).parse::<u64>().map_err(|_| bad(col));
            let opt = |col: &str| match at(col) {
                "" => Ok(None),
                v => v.parse::<f64>().map(Some).map_err(|_| bad(col)),
            };
            out.push(EpisodeLog {
                episode: int("episode")? as usize,
                area_m: num("area_m")?,
                max_bs: int("max_bs")? as usize,
                reward: num("reward")?,
                r_vol: num("r_vol")?,
                r_net: num("r_net")?,
                r_topo: num("r_topo")?,
                c_term: num("c_term")?,
                c_vert: num("c_vert")?,
                c_corr: num("c_corr")?,
                c_conn: num("c_conn")?,
                deployed: int("deployed")? as usize,
                updates: int("updates")?,
                wall_s: num("wall_s")?,
                val_reward: opt("val_reward")?,
                val_success: opt("val_success")?,
                val_outage_slots: opt("val_outage_slots")?,
            });
        }
        Ok(out)
    }
}

/// A transition, padded to the agent slots: `[obs A·D | act A·4 | mask A | grid | r | done |
/// obs' A·D | grid']`.
type Transition = Box<[f32]>;

/// The learner's state: networks, targets, optimisers, replay, RNG and counters.
pub struct Trainer {
    /// The run's settings.
    pub cfg: TrainConfig,
    /// The online actor.
    pub actor: Actor,
    actor_t: Actor,
    critics: Vec<(Critic, Critic, Adam)>,
    actor_opt: Adam,
    replay: PrioritizedReplay<Transition>,
    rng: ChaCha8Rng,
    /// Episodes done.
    pub episode: usize,
    /// Learner updates done.
    pub updates: u64,
    /// Wall time of earlier sessions (for resume), s.
    pub wall_before_s: f64,
    /// The actor with the best validation score so far (what is exported).
    pub best: Actor,
    /// Its validation score (−∞ before the first validation): the return, or under
    /// [`Select::PlanSuccess`] the success rate less 10⁻⁴ per outage slot.
    pub best_val: f64,
    /// The episode after which it was validated (0 before the first validation).
    pub best_episode: usize,
    dev: Device,
}

impl Trainer {
    /// A fresh learner.
    pub fn new(cfg: TrainConfig) -> Result<Trainer, TrainError> {
        let dev = Device::Cpu;
        let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
        let actor = Actor::new(cfg.actor_spec(), &mut rng, &dev)?;
        let actor_t = actor.with_params(actor.params.deep_clone()?)?;
        let n_critics = if cfg.variant.rule == Rule::Matd3 {
            2
        } else {
            1
        };
        let mut critics = Vec::new();
        for _ in 0..n_critics {
            let c = Critic::new(cfg.critic_spec(), &mut rng, &dev)?;
            let ct = c.with_params(c.params.deep_clone()?)?;
            let opt = Adam::new(&c.params, cfg.critic_lr)?;
            critics.push((c, ct, opt));
        }
        let actor_opt = Adam::new(&actor.params, cfg.actor_lr)?;
        let replay = PrioritizedReplay::new(per_config(&cfg));
        let best = actor.with_params(actor.params.deep_clone()?)?;
        Ok(Trainer {
            actor,
            actor_t,
            critics,
            actor_opt,
            replay,
            rng,
            episode: 0,
            updates: 0,
            wall_before_s: 0.0,
            best,
            best_val: f64::NEG_INFINITY,
            best_episode: 0,
            dev,
            cfg,
        })
    }

    fn layout(&self) -> Layout {
        Layout::new(
            self.cfg.slots,
            obs_dim(&self.cfg.env),
            3 * self.cfg.env.grid_side * self.cfg.env.grid_side,
        )
    }

    /// The actor's actions for one environment state (no noise), `[N][4]`.
    pub fn act(&self, obs: &[Vec<f64>], grid: &[f64]) -> Result<Vec<[f64; 4]>, TrainError> {
        policy_actions(&self.actor, obs, grid, &self.dev)
    }

    /// Validates the current actor, without noise, on `validation_scenarios` scenarios per
    /// configuration (seeds 50 000 + k + 100 j, never trained on nor evaluated on); it becomes
    /// the exported actor when its score (by [`TrainConfig::select`]) beats the best so far.
    pub fn validate(&mut self) -> Result<Validation, TrainError> {
        let (mut total, mut success, mut outage, mut runs) = (0.0, 0.0, 0.0, 0usize);
        for j in 0..self.cfg.validation_scenarios.max(1) {
            for (k, &(area_m, max_bs)) in self.cfg.configs.iter().enumerate() {
                let seed = 50_000 + k as u64 + 100 * j as u64;
                let s = generate(&GenSpec {
                    area_m,
                    tasks: self.cfg.tasks,
                    max_bs: max_bs.min(self.cfg.slots),
                    seed,
                });
                let mut env = Env::new(&s, self.cfg.env.clone());
                loop {
                    let a = self.act(&env.observations(), env.grid())?;
                    let step = env.step(&a);
                    total += step.reward;
                    if step.done {
                        break;
                    }
                }
                runs += 1;
                if self.cfg.select == Select::PlanSuccess {
                    let fixed = Fixed(env.deployment());
                    let r = hdnf_core::plan::plan(
                        &s,
                        &fixed,
                        &hdnf_core::plan::PlanOptions::default(),
                        &mut |_| true,
                    )
                    .map_err(|e| TrainError::Validation(format!("seed {seed}: {e}")))?;
                    success += r.metrics.success_rate;
                    outage += r.metrics.outage_slots as f64;
                }
            }
        }
        let n = runs.max(1) as f64;
        let v = Validation {
            ret: total / n,
            success: (self.cfg.select == Select::PlanSuccess).then_some(success / n),
            outage_slots: (self.cfg.select == Select::PlanSuccess).then_some(outage / n),
        };
        let score = v.score();
        if score > self.best_val {
            self.best_val = score;
            self.best_episode = self.episode;
            for ((_, b), (_, a)) in self.best.params.vars.iter().zip(&self.actor.params.vars) {
                b.set(a.as_tensor())?;
            }
        }
        Ok(v)
    }

    /// Runs one episode (acting, storing, learning) and returns its log line.
    pub fn run_episode(&mut self, started: std::time::Instant) -> Result<EpisodeLog, TrainError> {
        let ep = self.episode;
        let (area_m, max_bs) = self.cfg.configs[self.rng.random_range(0..self.cfg.configs.len())];
        let max_bs = max_bs.min(self.cfg.slots);
        let s = generate(&GenSpec {
            area_m,
            tasks: self.cfg.tasks,
            max_bs,
            seed: 10_000 + self.cfg.seed * 100_000 + ep as u64,
        });
        let mut env = Env::new(&s, self.cfg.env.clone());
        let lay = self.layout();
        let (mut r_sum, mut vol, mut net, mut topo) = (0.0, 0.0, 0.0, 0.0);
        let mut obs = env.observations();
        let mut grid = env.grid().to_vec();
        self.actor_opt.lr = self.cfg.actor_lr_at(ep);
        loop {
            let mut act = self.act(&obs, &grid)?;
            let sigma = self.cfg.sigma_at(ep);
            for a in act.iter_mut() {
                for (k, x) in a.iter_mut().enumerate() {
                    let noisy = *x + sigma * gaussian(&mut self.rng);
                    *x = if k < 3 {
                        noisy.clamp(-1.0, 1.0)
                    } else {
                        noisy.clamp(0.0, 1.0)
                    };
                }
            }
            let step = env.step(&act);
            let obs2 = env.observations();
            let grid2 = env.grid().to_vec();
            r_sum += step.reward;
            vol += step.terms.vol;
            net += step.terms.net;
            topo += step.terms.topo;
            let terminal = step.done && !self.cfg.bootstrap_time_limit;
            self.replay.push(lay.pack(
                &obs,
                &act,
                &grid,
                step.reward * self.cfg.reward_scale,
                terminal,
                &obs2,
                &grid2,
            ));
            if self.replay.len() >= self.cfg.warmup.max(self.cfg.batch) {
                self.update()?;
            }
            obs = obs2;
            grid = grid2;
            if step.done {
                break;
            }
        }
        self.episode += 1;
        let [c_term, c_vert, c_corr, c_conn] = env.metrics();
        Ok(EpisodeLog {
            episode: self.episode,
            area_m,
            max_bs,
            reward: r_sum,
            r_vol: vol,
            r_net: net,
            r_topo: topo,
            c_term,
            c_vert,
            c_corr,
            c_conn,
            deployed: env.deployment().len(),
            updates: self.updates,
            wall_s: self.wall_before_s + started.elapsed().as_secs_f64(),
            val_reward: None,
            val_success: None,
            val_outage_slots: None,
        })
    }

    /// One learner update: the critics on the (smoothed, minimum) target, then, every `d`-th
    /// update, the actor and the soft update of every target.
    pub fn update(&mut self) -> Result<(), TrainError> {
        let lay = self.layout();
        let b = self.cfg.batch;
        let picks = self.replay.sample(b, self.updates, &mut self.rng);
        let items: Vec<&[f32]> = picks
            .iter()
            .filter_map(|p| self.replay.get(p.index).map(|t| &t[..]))
            .collect();
        let batch = lay.unpack(&items, &self.dev)?;
        let w = Tensor::from_vec(
            picks.iter().map(|p| p.weight as f32).collect::<Vec<_>>(),
            (b, 1),
            &self.dev,
        )?;

        // Targets, off the graph.
        let mu_next = self.actor_t.forward(&batch.obs2, &batch.grid2)?.detach();
        let next_act = if self.cfg.variant.rule == Rule::Matd3 {
            let mut v = mu_next.flatten_all()?.to_vec1::<f32>()?;
            for (k, x) in v.iter_mut().enumerate() {
                let eps = self.cfg.td3.target_noise * gaussian(&mut self.rng);
                *x = if k % 4 < 3 {
                    td3::smoothed_action(*x as f64, eps, &self.cfg.td3) as f32
                } else {
                    (*x as f64 + eps.clamp(-self.cfg.td3.noise_clip, self.cfg.td3.noise_clip))
                        .clamp(0.0, 1.0) as f32
                };
            }
            Tensor::from_vec(v, mu_next.shape(), &self.dev)?
        } else {
            mu_next
        };
        let q_next: Vec<Vec<f32>> = self
            .critics
            .iter()
            .map(|(_, ct, _)| {
                ct.forward(&batch.obs2, &next_act, &batch.mask, &batch.grid2)
                    .and_then(|q| q.flatten_all()?.to_vec1::<f32>())
            })
            .collect::<Result<_, _>>()?;
        let y: Vec<f32> = (0..b)
            .map(|i| {
                let (r, done) = (batch.r[i] as f64, batch.done[i]);
                let yi = if q_next.len() == 2 {
                    td3::td3_target(
                        r,
                        done,
                        self.cfg.td3.gamma,
                        q_next[0][i] as f64,
                        q_next[1][i] as f64,
                    )
                } else {
                    td3::ddpg_target(r, done, self.cfg.td3.gamma, q_next[0][i] as f64)
                };
                yi as f32
            })
            .collect();
        let y = Tensor::from_vec(y, (b, 1), &self.dev)?;

        // Critics: Σ_k mean(w · (Q_k − y)²), one backward pass.
        let mut loss: Option<Tensor> = None;
        let mut td: Vec<f64> = Vec::new();
        for (k, (c, _, _)) in self.critics.iter().enumerate() {
            let q = c.forward(&batch.obs, &batch.act, &batch.mask, &batch.grid)?;
            let err = q.sub(&y)?;
            if k == 0 {
                td = err
                    .flatten_all()?
                    .to_vec1::<f32>()?
                    .into_iter()
                    .map(f64::from)
                    .collect();
            }
            let per = if self.cfg.huber {
                // 0.5·q² + (|e| − q), q = min(|e|, 1)
                let a = err.abs()?;
                let q = a.clamp(0.0, 1.0)?;
                q.sqr()?.affine(0.5, 0.0)?.add(&a.sub(&q)?)?
            } else {
                err.sqr()?
            };
            let l = per.mul(&w)?.mean_all()?;
            loss = Some(match loss {
                None => l,
                Some(acc) => acc.add(&l)?,
            });
        }
        if let Some(loss) = loss {
            let grads = loss.backward()?;
            for (c, _, opt) in self.critics.iter_mut() {
                opt.apply(&c.params, &grads)?;
            }
        }
        let indices: Vec<usize> = picks.iter().map(|p| p.index).collect();
        self.replay.update_priorities(&indices, &td);
        self.updates += 1;

        if td3::policy_update_due(self.updates, self.cfg.td3.policy_delay) {
            let a = self.actor.forward(&batch.obs, &batch.grid)?;
            let q = self.critics[0]
                .0
                .forward(&batch.obs, &a, &batch.mask, &batch.grid)?;
            let mut loss = q.mean_all()?.neg()?;
            if self.cfg.action_reg > 0.0 {
                let v2 = a
                    .narrow(2, 0, 3)?
                    .sqr()?
                    .broadcast_mul(&batch.mask)?
                    .sum_all()?;
                let n = batch.mask.sum_all()?.to_vec0::<f32>()?.max(1.0) as f64 * 3.0;
                loss = loss.add(&v2.affine(self.cfg.action_reg / n, 0.0)?)?;
            }
            self.actor_opt.step(&self.actor.params, &loss)?;
            let tau = self.cfg.td3.tau;
            soft_update(&self.actor_t.params, &self.actor.params, tau)?;
            for (c, ct, _) in &self.critics {
                soft_update(&ct.params, &c.params, tau)?;
            }
        }
        Ok(())
    }

    /// Writes a checkpoint into `dir` (weights and optimiser moments as safetensors, the replay
    /// buffer as raw little-endian numbers, the counters and the RNG position as JSON).
    pub fn save_checkpoint(&self, dir: &Path, wall_s: f64) -> Result<(), TrainError> {
        std::fs::create_dir_all(dir)?;
        let mut tensors: Vec<(String, Tensor)> = Vec::new();
        let mut put = |prefix: &str, p: &Params| {
            for (n, v) in &p.vars {
                tensors.push((format!("{prefix}.{n}"), v.as_tensor().clone()));
            }
        };
        put("actor", &self.actor.params);
        put("actor_t", &self.actor_t.params);
        put("actor_best", &self.best.params);
        for (k, (c, ct, _)) in self.critics.iter().enumerate() {
            put(&format!("critic{k}"), &c.params);
            put(&format!("critic{k}_t"), &ct.params);
        }
        let mut put_opt = |prefix: &str, o: &Adam| {
            for (k, (m, v)) in o.m.iter().zip(&o.v).enumerate() {
                tensors.push((format!("{prefix}.m.{k}"), m.clone()));
                tensors.push((format!("{prefix}.v.{k}"), v.clone()));
            }
        };
        put_opt("adam_actor", &self.actor_opt);
        for (k, (_, _, o)) in self.critics.iter().enumerate() {
            put_opt(&format!("adam_critic{k}"), o);
        }
        let map: std::collections::HashMap<String, Tensor> = tensors.into_iter().collect();
        candle_core::safetensors::save(&map, dir.join("weights.safetensors"))?;

        let (items, leaves, next, max_priority) = self.replay.parts();
        let mut bytes =
            Vec::with_capacity(items.iter().map(|t| t.len() * 4).sum::<usize>() + leaves.len() * 8);
        for t in items {
            for x in t.iter() {
                bytes.extend_from_slice(&x.to_le_bytes());
            }
        }
        for l in &leaves {
            bytes.extend_from_slice(&l.to_le_bytes());
        }
        std::fs::write(dir.join("replay.bin"), bytes)?;
        let state = serde_json::json!({
            "variant": self.cfg.variant.name,
            "seed": self.cfg.seed,
            "episode": self.episode,
            "updates": self.updates,
            "wall_s": wall_s,
            "best_val": if self.best_val.is_finite() { serde_json::json!(self.best_val) } else { serde_json::Value::Null },
            "best_episode": self.best_episode,
            "select": self.cfg.select,
            "validation_scenarios": self.cfg.validation_scenarios,
            "rng_word_pos": self.rng.get_word_pos().to_string(),
            "replay_len": items.len(),
            "transition_len": self.layout().len(),
            "replay_next": next,
            "replay_max_priority": max_priority,
            "adam_t": std::iter::once(self.actor_opt.t).chain(self.critics.iter().map(|c| c.2.t)).collect::<Vec<_>>(),
        });
        std::fs::write(
            dir.join("state.json"),
            serde_json::to_vec_pretty(&state).unwrap_or_default(),
        )?;
        Ok(())
    }

    /// Restores a checkpoint written by [`Trainer::save_checkpoint`] for the same deployer and
    /// seed.
    pub fn load_checkpoint(&mut self, dir: &Path) -> Result<(), TrainError> {
        let bad = |m: String| TrainError::Checkpoint(m);
        let state: serde_json::Value =
            serde_json::from_slice(&std::fs::read(dir.join("state.json"))?)
                .map_err(|e| bad(e.to_string()))?;
        if state["variant"] != self.cfg.variant.name || state["seed"] != self.cfg.seed {
            return Err(bad(format!(
                "it is for {} with seed {}, not {} with seed {}",
                state["variant"], state["seed"], self.cfg.variant.name, self.cfg.seed
            )));
        }
        // Its best score compares only with scores of the same ranking (checkpoints from before
        // the ranking was recorded ranked by the return on one scenario per configuration).
        let select: Select =
            serde_json::from_value(state["select"].clone()).unwrap_or(Select::Return);
        let scenarios = state["validation_scenarios"].as_u64().unwrap_or(1) as usize;
        if (select, scenarios.max(1)) != (self.cfg.select, self.cfg.validation_scenarios.max(1)) {
            return Err(bad(format!(
                "it ranks actors by {select:?} on {scenarios} validation scenario(s) per configuration, this run by {:?} on {} (pass the same --select and --validation-scenarios)",
                self.cfg.select, self.cfg.validation_scenarios
            )));
        }
        let map = candle_core::safetensors::load(dir.join("weights.safetensors"), &self.dev)?;
        let restore = |prefix: &str, p: &Params| -> Result<(), TrainError> {
            for (n, v) in &p.vars {
                let t = map
                    .get(&format!("{prefix}.{n}"))
                    .ok_or_else(|| bad(format!("missing {prefix}.{n}")))?;
                v.set(t)?;
            }
            Ok(())
        };
        restore("actor", &self.actor.params)?;
        restore("actor_t", &self.actor_t.params)?;
        restore("actor_best", &self.best.params)?;
        for (k, (c, ct, _)) in self.critics.iter().enumerate() {
            restore(&format!("critic{k}"), &c.params)?;
            restore(&format!("critic{k}_t"), &ct.params)?;
        }
        let adam_t: Vec<u64> =
            serde_json::from_value(state["adam_t"].clone()).map_err(|e| bad(e.to_string()))?;
        let restore_opt = |prefix: &str, o: &mut Adam, t: u64| -> Result<(), TrainError> {
            for k in 0..o.m.len() {
                o.m[k] = map
                    .get(&format!("{prefix}.m.{k}"))
                    .cloned()
                    .ok_or_else(|| bad(format!("missing {prefix}.m.{k}")))?;
                o.v[k] = map
                    .get(&format!("{prefix}.v.{k}"))
                    .cloned()
                    .ok_or_else(|| bad(format!("missing {prefix}.v.{k}")))?;
            }
            o.t = t;
            Ok(())
        };
        restore_opt(
            "adam_actor",
            &mut self.actor_opt,
            adam_t.first().copied().unwrap_or(0),
        )?;
        for (k, (_, _, o)) in self.critics.iter_mut().enumerate() {
            restore_opt(
                &format!("adam_critic{k}"),
                o,
                adam_t.get(k + 1).copied().unwrap_or(0),
            )?;
        }
        let len = state["replay_len"].as_u64().unwrap_or(0) as usize;
        let tl = self.layout().len();
        if state["transition_len"].as_u64() != Some(tl as u64) {
            return Err(bad("the transition layout differs".into()));
        }
        let bytes = std::fs::read(dir.join("replay.bin"))?;
        if bytes.len() != len * tl * 4 + len * 8 {
            return Err(bad("replay.bin has the wrong size".into()));
        }
        let (fb, lb) = bytes.split_at(len * tl * 4);
        let floats: Vec<f32> = fb
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect();
        let items: Vec<Transition> = floats
            .chunks_exact(tl)
            .map(|c| c.to_vec().into_boxed_slice())
            .collect();
        let leaves: Vec<f64> = lb
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]))
            .collect();
        let next = state["replay_next"].as_u64().unwrap_or(0) as usize;
        let maxp = state["replay_max_priority"].as_f64().unwrap_or(1.0);
        self.replay =
            PrioritizedReplay::from_parts(per_config(&self.cfg), items, &leaves, next, maxp);
        let pos: u128 = state["rng_word_pos"]
            .as_str()
            .and_then(|s| s.parse().ok())
            .ok_or_else(|| bad("rng_word_pos".into()))?;
        self.rng.set_word_pos(pos);
        self.episode = state["episode"].as_u64().unwrap_or(0) as usize;
        self.updates = state["updates"].as_u64().unwrap_or(0);
        self.wall_before_s = state["wall_s"].as_f64().unwrap_or(0.0);
        self.best_val = state["best_val"].as_f64().unwrap_or(f64::NEG_INFINITY);
        self.best_episode = state["best_episode"].as_u64().unwrap_or(0) as usize;
        Ok(())
    }
}

fn per_config(cfg: &TrainConfig) -> PerConfig {
    // On a horizon of its own, not the run's length, so that a run resumed to more episodes
    // anneals as one started at that length.
    let total_updates = (cfg.per_beta_episodes * cfg.env.t_steps) as u64;
    PerConfig {
        capacity: cfg.buffer,
        alpha: if cfg.variant.per { 0.6 } else { 0.0 },
        beta_steps: total_updates.max(1),
        priority_cap: cfg.priority_cap,
        ..PerConfig::default()
    }
}

/// One validation's results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Validation {
    /// The mean noise-free episode return.
    pub ret: f64,
    /// The mean task success rate of the plans (under [`Select::PlanSuccess`]).
    pub success: Option<f64>,
    /// The mean outage slots of the plans (under [`Select::PlanSuccess`]).
    pub outage_slots: Option<f64>,
}

impl Validation {
    /// What ranks it: the return, or the success rate less 10⁻⁴ per outage slot, so that
    /// both of the paper's targets (every task completed, no outage) count: 1 000 outage slots
    /// per plan weigh as much as 10 points of success.
    ///
    /// ```
    /// use hdnf_train::train::Validation;
    /// assert_eq!(Validation { ret: 12.0, success: None, outage_slots: None }.score(), 12.0);
    /// let a = Validation { ret: 1.0, success: Some(0.5), outage_slots: Some(30.0) };
    /// let b = Validation { ret: 9.0, success: Some(0.5), outage_slots: Some(10.0) };
    /// let c = Validation { ret: 0.0, success: Some(0.6), outage_slots: Some(900.0) };
    /// assert!(b.score() > a.score() && c.score() > b.score());
    /// ```
    pub fn score(&self) -> f64 {
        match (self.success, self.outage_slots) {
            (Some(s), o) => s - 1e-4 * o.unwrap_or(0.0),
            (None, _) => self.ret,
        }
    }
}

/// A deployer that returns the stations it holds (the validated actor's deployment, so that
/// the validation plan runs the same pipeline as `hdnf plan`).
struct Fixed(Vec<[f64; 3]>);

impl hdnf_core::deploy::Deployer for Fixed {
    fn name(&self) -> &str {
        "validation"
    }
    fn deploy(
        &self,
        _: &hdnf_core::deploy::DeployContext<'_>,
        _: &mut hdnf_core::deploy::SnapshotFn<'_>,
    ) -> Result<Vec<[f64; 3]>, hdnf_core::deploy::DeployError> {
        Ok(self.0.clone())
    }
}

/// The actor's actions for one state: observations `[N][D]` and the grid, `[N][4]`.
pub fn policy_actions(
    actor: &Actor,
    obs: &[Vec<f64>],
    grid: &[f64],
    dev: &Device,
) -> Result<Vec<[f64; 4]>, TrainError> {
    let n = obs.len();
    if n == 0 {
        return Ok(Vec::new());
    }
    let d = actor.spec.obs_dim;
    let flat: Vec<f32> = obs
        .iter()
        .flat_map(|o| o.iter().map(|&x| x as f32))
        .collect();
    let o = tensor3(&flat, 1, n, d, dev)?;
    let g = Tensor::from_vec(
        grid.iter().map(|&x| x as f32).collect::<Vec<_>>(),
        (1, grid.len()),
        dev,
    )?;
    let a = actor.forward(&o, &g)?.flatten_all()?.to_vec1::<f32>()?;
    Ok(a.chunks_exact(4)
        .map(|c| [c[0] as f64, c[1] as f64, c[2] as f64, c[3] as f64])
        .collect())
}

/// A standard normal draw (Box–Muller).
fn gaussian(rng: &mut impl Rng) -> f64 {
    let u1: f64 = rng.random::<f64>().max(1e-300);
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// Where each part of a packed transition sits.
struct Layout {
    a: usize,
    d: usize,
    g: usize,
}

/// A batch as tensors.
struct Batch {
    obs: Tensor,
    act: Tensor,
    mask: Tensor,
    grid: Tensor,
    r: Vec<f32>,
    done: Vec<bool>,
    obs2: Tensor,
    grid2: Tensor,
}

impl Layout {
    fn new(a: usize, d: usize, g: usize) -> Layout {
        Layout { a, d, g }
    }

    fn len(&self) -> usize {
        2 * self.a * self.d + 4 * self.a + self.a + 2 * self.g + 2
    }

    #[allow(clippy::too_many_arguments)]
    fn pack(
        &self,
        obs: &[Vec<f64>],
        act: &[[f64; 4]],
        grid: &[f64],
        r: f64,
        done: bool,
        obs2: &[Vec<f64>],
        grid2: &[f64],
    ) -> Transition {
        let mut t = vec![0f32; self.len()];
        let mut off = 0;
        let put_obs = |t: &mut [f32], off: usize, obs: &[Vec<f64>]| {
            for (i, o) in obs.iter().enumerate().take(self.a) {
                for (k, &x) in o.iter().enumerate().take(self.d) {
                    t[off + i * self.d + k] = x as f32;
                }
            }
        };
        put_obs(&mut t, off, obs);
        off += self.a * self.d;
        for (i, a) in act.iter().enumerate().take(self.a) {
            for k in 0..4 {
                t[off + i * 4 + k] = a[k] as f32;
            }
        }
        off += self.a * 4;
        for i in 0..obs.len().min(self.a) {
            t[off + i] = 1.0;
        }
        off += self.a;
        for (k, &x) in grid.iter().enumerate().take(self.g) {
            t[off + k] = x as f32;
        }
        off += self.g;
        t[off] = r as f32;
        t[off + 1] = if done { 1.0 } else { 0.0 };
        off += 2;
        put_obs(&mut t, off, obs2);
        off += self.a * self.d;
        for (k, &x) in grid2.iter().enumerate().take(self.g) {
            t[off + k] = x as f32;
        }
        t.into_boxed_slice()
    }

    fn unpack(&self, items: &[&[f32]], dev: &Device) -> candle_core::Result<Batch> {
        let b = items.len();
        let (a, d, g) = (self.a, self.d, self.g);
        let mut obs = Vec::with_capacity(b * a * d);
        let mut act = Vec::with_capacity(b * a * 4);
        let mut mask = Vec::with_capacity(b * a);
        let mut grid = Vec::with_capacity(b * g);
        let mut obs2 = Vec::with_capacity(b * a * d);
        let mut grid2 = Vec::with_capacity(b * g);
        let (mut r, mut done) = (Vec::with_capacity(b), Vec::with_capacity(b));
        for t in items {
            let mut off = 0;
            obs.extend_from_slice(&t[off..off + a * d]);
            off += a * d;
            act.extend_from_slice(&t[off..off + a * 4]);
            off += a * 4;
            mask.extend_from_slice(&t[off..off + a]);
            off += a;
            grid.extend_from_slice(&t[off..off + g]);
            off += g;
            r.push(t[off]);
            done.push(t[off + 1] > 0.5);
            off += 2;
            obs2.extend_from_slice(&t[off..off + a * d]);
            off += a * d;
            grid2.extend_from_slice(&t[off..off + g]);
        }
        Ok(Batch {
            obs: Tensor::from_vec(obs, (b, a, d), dev)?,
            act: Tensor::from_vec(act, (b, a, 4), dev)?,
            mask: Tensor::from_vec(mask, (b, a, 1), dev)?,
            grid: Tensor::from_vec(grid, (b, g), dev)?,
            r,
            done,
            obs2: Tensor::from_vec(obs2, (b, a, d), dev)?,
            grid2: Tensor::from_vec(grid2, (b, g), dev)?,
        })
    }
}

/// Where a run writes.
#[derive(Debug, Clone)]
pub struct RunPaths {
    /// The exported policy.
    pub onnx: std::path::PathBuf,
    /// The CSV log, one line per episode.
    pub log: std::path::PathBuf,
    /// The checkpoint directory.
    pub checkpoint: std::path::PathBuf,
}

impl RunPaths {
    /// `models/NAME.onnx` → `models/NAME.csv` and `models/NAME.ckpt/`.
    pub fn beside(onnx: &Path) -> RunPaths {
        RunPaths {
            onnx: onnx.to_path_buf(),
            log: onnx.with_extension("csv"),
            checkpoint: onnx.with_extension("ckpt"),
        }
    }
}

/// What a finished run reports.
#[derive(Debug, Clone)]
pub struct Summary {
    /// Episodes trained (over resumes).
    pub episodes: usize,
    /// Learner updates.
    pub updates: u64,
    /// Training wall time (over resumes), s.
    pub wall_s: f64,
    /// Mean episode reward over the last tenth of the episodes.
    pub final_reward: f64,
    /// The exported actor's validation score.
    pub best_val: f64,
    /// The episode after which it was validated.
    pub best_episode: usize,
}

/// Trains (or, with `resume` and a checkpoint present, continues), logging each episode to
/// `paths.log` and `on_episode`, checkpointing every `checkpoint_every` episodes and at the end,
/// then exports the actor to `paths.onnx`.
pub fn run(
    cfg: TrainConfig,
    paths: &RunPaths,
    resume: bool,
    checkpoint_every: usize,
    on_episode: &mut dyn FnMut(&EpisodeLog),
) -> Result<Summary, TrainError> {
    use std::io::Write;
    let mut t = Trainer::new(cfg)?;
    let mut lines: Vec<String> = Vec::new();
    if resume && paths.checkpoint.join("state.json").exists() {
        t.load_checkpoint(&paths.checkpoint)?;
        // Keep the log lines up to the checkpoint.
        if let Ok(text) = std::fs::read_to_string(&paths.log) {
            // Lines of a log written before the last columns existed get them, empty.
            let width = CSV_HEADER.split(',').count();
            lines = text
                .lines()
                .skip(1)
                .take(t.episode)
                .map(|l| {
                    let have = l.split(',').count();
                    format!("{l}{}", ",".repeat(width.saturating_sub(have)))
                })
                .collect();
        }
        if lines.len() != t.episode {
            return Err(TrainError::Checkpoint(format!(
                "{} holds {} episodes, the checkpoint {}",
                paths.log.display(),
                lines.len(),
                t.episode
            )));
        }
    }
    if let Some(dir) = paths.log.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    let mut log = std::fs::File::create(&paths.log)?;
    writeln!(log, "{CSV_HEADER}")?;
    for l in &lines {
        writeln!(log, "{l}")?;
    }
    let kept = EpisodeLog::read_log(&format!("{CSV_HEADER}\n{}", lines.join("\n")))
        .map_err(|e| TrainError::Checkpoint(format!("{}: {e}", paths.log.display())))?;
    let mut rewards: Vec<f64> = kept.iter().map(|e| e.reward).collect();
    let started = std::time::Instant::now();
    let mut wall_s = t.wall_before_s;
    while t.episode < t.cfg.episodes {
        let mut e = t.run_episode(started)?;
        // On a fixed schedule (not at the end of a run), so that a resumed run validates where
        // the uninterrupted one does.
        if t.cfg.validate_every > 0 && t.episode % t.cfg.validate_every == 0 {
            let v = t.validate()?;
            e.val_reward = Some(v.ret);
            e.val_success = v.success;
            e.val_outage_slots = v.outage_slots;
            e.wall_s = t.wall_before_s + started.elapsed().as_secs_f64();
        }
        writeln!(log, "{}", e.csv())?;
        log.flush()?;
        rewards.push(e.reward);
        wall_s = e.wall_s;
        on_episode(&e);
        if checkpoint_every > 0 && t.episode % checkpoint_every == 0 && t.episode < t.cfg.episodes {
            t.save_checkpoint(&paths.checkpoint, wall_s)?;
        }
    }
    t.save_checkpoint(&paths.checkpoint, wall_s)?;
    // The best validated actor, or the last one if no validation ran.
    let chosen = if t.best_val.is_finite() {
        &t.best
    } else {
        &t.actor
    };
    let model = crate::onnx::export(chosen, &metadata(&t, wall_s))?;
    if let Some(dir) = paths.onnx.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    std::fs::write(&paths.onnx, crate::onnx::to_bytes(&model))?;
    let tail = (rewards.len() / 10).max(1);
    let final_reward =
        rewards.iter().rev().take(tail).sum::<f64>() / tail.min(rewards.len()).max(1) as f64;
    Ok(Summary {
        episodes: t.episode,
        updates: t.updates,
        wall_s,
        final_reward,
        best_val: t.best_val,
        best_episode: t.best_episode,
    })
}

/// The `hdnf.*` metadata of an exported policy.
pub fn metadata(t: &Trainer, wall_s: f64) -> std::collections::BTreeMap<String, String> {
    let c = &t.cfg;
    [
        ("contract", "1".to_string()),
        ("deployer", c.variant.name.to_string()),
        ("episodes", t.episode.to_string()),
        ("seed", c.seed.to_string()),
        ("train_wall_s", format!("{wall_s:.1}")),
        ("selected_by", {
            let by = if c.select == Select::Return {
                "return"
            } else {
                "task success"
            };
            format!(
                "validation {by}, {} scenarios",
                c.validation_scenarios.max(1) * c.configs.len()
            )
        }),
        ("best_validation_score", format!("{:.4}", t.best_val)),
        ("best_validation_episode", t.best_episode.to_string()),
        ("grid_side", c.env.grid_side.to_string()),
        ("k_neighbours", c.env.k_neighbours.to_string()),
        ("t_steps", c.env.t_steps.to_string()),
        ("dt_s", c.env.dt_s.to_string()),
        ("planar", c.env.planar.to_string()),
        ("guide", c.env.guide.to_string()),
        ("end_to_end", c.env.end_to_end.to_string()),
        (
            "start_pitch_m",
            c.env
                .start_pitch_m
                .map(|p| p.to_string())
                .unwrap_or_default(),
        ),
        ("slots", c.slots.to_string()),
        ("priority_cap", c.priority_cap.to_string()),
        ("bootstrap_time_limit", c.bootstrap_time_limit.to_string()),
        (
            "actor_lr",
            if c.actor_lr_final == c.actor_lr {
                c.actor_lr.to_string()
            } else {
                format!(
                    "{} -> {} over {} episodes",
                    c.actor_lr, c.actor_lr_final, c.actor_lr_decay_episodes
                )
            },
        ),
        (
            "sigma",
            if c.sigma_final == c.sigma {
                c.sigma.to_string()
            } else {
                format!(
                    "{} -> {} over {} episodes",
                    c.sigma, c.sigma_final, c.sigma_decay_episodes
                )
            },
        ),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v))
    .collect()
}
