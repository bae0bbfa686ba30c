//! The learner: networks, targets, optimisers, replay, exploration, and one episode of
//! Algorithm 2 after another.

use super::*;

/// A transition, padded to the agent slots: `[obs A·D | act A·4 | mask A | grid | r | done |
/// obs' A·D | grid']`.
pub(super) type Transition = Box<[f32]>;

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
    /// The validation scenarios' starts, computed at the first validation (they are fixed).
    val_starts: Vec<(Vec<[f64; 3]>, Vec<f64>)>,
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
            val_starts: Vec::new(),
            dev,
            cfg,
        })
    }

    pub(super) fn layout(&self) -> Layout {
        Layout::new(
            self.cfg.slots,
            obs_dim(&self.cfg.env),
            3 * self.cfg.env.grid_side * self.cfg.env.grid_side,
        )
    }

    /// An episode of `s` at the configuration's start ([`hdnf_core::env::EnvConfig::start`]):
    /// from `greedy3d`, Stage One runs first, as `hdnf plan` runs it.
    pub fn start_env(&self, s: &hdnf_core::scenario::Scenario) -> Result<Env, TrainError> {
        if self.cfg.env.start == hdnf_core::env::Start::Lattice {
            return Ok(Env::new(s, self.cfg.env.clone()));
        }
        let fail = |message: String| TrainError::Start {
            seed: s.seed,
            message,
        };
        let routes = hdnf_core::plan::stage_one_routes(s, &Default::default())
            .map_err(|e| fail(e.to_string()))?;
        let ch = hdnf_core::channel::Channel::new(s);
        let ctx = hdnf_core::deploy::DeployContext {
            scenario: s,
            channel: &ch,
            routes: &routes,
            energy_reserve: hdnf_core::plan::DEFAULT_ENERGY_RESERVE,
        };
        Env::start(&ctx, self.cfg.env.clone()).map_err(|e| fail(e.to_string()))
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
                if self.val_starts.len() <= runs {
                    let env = self.start_env(&s)?;
                    self.val_starts.push((env.q.clone(), env.gate.clone()));
                }
                let (q, gate) = self.val_starts[runs].clone();
                let mut env = Env::with_start(&s, self.cfg.env.clone(), q, gate);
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
        let mut env = self.start_env(&s)?;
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

        if self.updates > self.cfg.actor_warmup_updates
            && td3::policy_update_due(self.updates, self.cfg.td3.policy_delay)
        {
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

pub(super) fn per_config(cfg: &TrainConfig) -> PerConfig {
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

/// A standard normal draw (Box–Muller).
pub(super) fn gaussian(rng: &mut impl Rng) -> f64 {
    let u1: f64 = rng.random::<f64>().max(1e-300);
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}
