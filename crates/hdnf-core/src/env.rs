//! The multi-agent deployment environment of the paper's §IV-B2, shared by training and
//! inference: the outage-density grid (eq. 27), the observations `o_i`, the clipped kinematics
//! (eq. 30) and the reward `R_vol + R_net + R_topo` with Table I's weights.
//!
//! The choices the paper leaves open are the fields of [`EnvConfig`], each documented there.
//!
//! ```
//! use hdnf_core::env::{Env, EnvConfig};
//! let s = hdnf_core::generator::generate(&hdnf_core::generator::GenSpec { area_m: 3000.0, tasks: 10, max_bs: 6, seed: 0 });
//! let mut env = Env::new(&s, EnvConfig::default());
//! let obs = env.observations();
//! assert_eq!(obs.len(), 6);
//! let step = env.step(&vec![[0.0, 0.0, 0.0, 1.0]; 6]);
//! assert!(step.reward.is_finite());
//! ```

use crate::backhaul;
use crate::channel::{Channel, lin_to_db};
use crate::coverage;
use crate::scenario::Scenario;

mod observation;

/// What the paper leaves open, and the Table I weights of the reward.
#[derive(Debug, Clone, PartialEq)]
pub struct EnvConfig {
    /// Δt of eq. 30: the physical time of one decision step, s. With `fleet.speed_mps` = 20 m/s a
    /// station moves at most 80 m per axis and step (2 km over an episode). With Δt = 10 s one
    /// step spanned the whole altitude range, and the trained policies jumped between its ends.
    pub dt_s: f64,
    /// T_step: decision steps per episode.
    pub t_steps: usize,
    /// k: the nearest neighbours in `n_topo`.
    pub k_neighbours: usize,
    /// Side of the downsampled outage grid the network sees (the K×K grid of eq. 27 is
    /// average-pooled to this many cells per side: 10, so 300–500 m cells over 3000–5000 m).
    pub grid_side: usize,
    /// The `matd3_2d` baseline: stations fly at one altitude (the cruise altitude clamped into
    /// `ecsn.alt_m`, as the `grid` baseline), `v_cmd`'s vertical part is ignored, and the
    /// demand is the ground's only: the grid keeps its terminal channel, `h_metric` reports
    /// `[C_term, 0, 0, C_conn]`, and `R_vol = (γ_t + γ_v + γ_c)·C_term`.
    pub planar: bool,
    /// δ_th: a station is deployed when its gate exceeds this.
    pub gate_threshold: f64,
    /// λ_conn of R_net.
    pub lambda_conn: f64,
    /// λ_cap of R_net.
    pub lambda_cap: f64,
    /// C̄_req of R_net ("mission dependent" in Table I).
    pub c_req: f64,
    /// η_coll of R_topo.
    pub eta_coll: f64,
    /// δ_safe of R_topo, m.
    pub delta_safe_m: f64,
    /// w_h of R_topo.
    pub w_h: f64,
    /// 𝔳: the nearest neighbours of the collision term.
    pub v_nearest: usize,
    /// R_topo divided by N_BS (the mean over agents instead of eq. 26's sum).
    pub topo_mean: bool,
    /// Where `v_guide` points.
    pub guide: Guide,
    /// The coverage terms (`h_metric`, the outage grid, `R_vol` and `c_syn` of `R_net`) count
    /// only the open stations that the backhaul joins to the depot, as the mission simulation
    /// does under `radio.c2_end_to_end` (SPEC §11); `C_conn` stays that of every open station.
    /// Off: every open station counts (the paper's link-level terms).
    pub end_to_end: bool,
    /// Where an episode starts: `None`, a lattice over the whole area
    /// ([`crate::deploy::grid_positions`]); `Some(pitch)`, a lattice of that pitch (m) over the
    /// depot, its `max_bs` points nearest to the depot
    /// ([`crate::deploy::depot_lattice_positions`]), one connected cluster when the pitch is
    /// below the backhaul's reach.
    pub start_pitch_m: Option<f64>,
    /// What an episode starts from: the lattice above, or the output of the plan's default
    /// deployer ([`Start::Greedy3d`]), which the policy then improves on.
    pub start: Start,
    /// What the reward pays for.
    pub reward: RewardKind,
    /// Keep the backhaul joined (a safety layer over the actions, not in the paper): a step may
    /// not cut an open station that the backhaul joined to the depot before it off the depot.
    /// A gate that would close a relay stays as it was; then each cut-off station's move is
    /// halved, up to three times, and then undone; if that is not enough, the whole step's
    /// motion is undone ([`TETHER_HALVINGS`]). Stations that were not joined move freely.
    /// The actions the learner stores are its own; what the projection changes is part of the
    /// environment's transition, at training as at deployment.
    pub tether: bool,
    /// [`RewardKind::Plan`]'s cost of opening all `max_bs` stations (default [`PLAN_W_BS`]).
    pub plan_station_cost: f64,
    /// Each observation ends with the agent's backhaul state, [`BACKHAUL_OBS_LEN`] numbers
    /// (not in the paper): whether its station is open and joined to the depot, its hops to the
    /// depot over [`BACKHAUL_HOPS_SCALE`] (1 when not joined), the offset to the depot in
    /// [`OBS_SCALE_M`] (2), the distance to the nearest joined node (the depot or an open
    /// station joined to it) in [`OBS_SCALE_M`], and the area's side in [`OBS_SCALE_M`]. The
    /// paper's offsets are divided by the area, so they read the same link length differently
    /// at every size; these are in fixed units. Off: the paper's layout.
    pub backhaul_obs: bool,
}

/// [`EnvConfig::backhaul_obs`]: the numbers it adds to each observation.
pub const BACKHAUL_OBS_LEN: usize = 6;
/// [`EnvConfig::backhaul_obs`]'s hop count is divided by this, and capped at 1.
pub const BACKHAUL_HOPS_SCALE: f64 = 16.0;
/// [`EnvConfig::backhaul_obs`]'s unit of length, m (the largest area of the paper's
/// configurations).
pub const OBS_SCALE_M: f64 = 5000.0;

impl EnvConfig {
    /// The length of one observation ([`Env::observations`]): `3 + 4 + 3k + 1 + 3`, 23 for
    /// `k = 4`, and [`BACKHAUL_OBS_LEN`] more with [`EnvConfig::backhaul_obs`].
    pub fn observation_len(&self) -> usize {
        3 + 4
            + 3 * self.k_neighbours
            + 1
            + 3
            + if self.backhaul_obs {
                BACKHAUL_OBS_LEN
            } else {
                0
            }
    }
}

/// [`EnvConfig::tether`]: how many times a cut-off station's move is halved before it is
/// undone.
pub const TETHER_HALVINGS: usize = 3;

/// What the reward pays for ([`EnvConfig::reward`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RewardKind {
    /// Eq. 26: `R_vol + R_net + R_topo` with Table I's weights.
    Paper,
    /// What a plan needs, per step: [`PLAN_W_TASK`] × the share of tasks whose whole column
    /// (the ground and every vertical sample) has end-to-end C2, plus [`PLAN_W_LEG`] × the share
    /// of Stage One's leg samples ([`crate::deploy::leg_samples`]) with it, less [`EnvConfig::plan_station_cost`] ×
    /// the open stations over `max_bs`, less eq. 26's collision term (no altitude term). In a
    /// [`Reward`], `vol` holds the coverage, `net` the station cost and `topo` the collisions.
    /// Without routes (an episode made by [`Env::new`]) the legs count as covered. The planar
    /// baseline's demand is the ground's: a task counts when its ground sample is covered, and
    /// the legs always count.
    Plan,
}

crate::names::named_enum!(RewardKind { Paper => "paper", Plan => "plan" });

/// [`RewardKind::Plan`]'s weight of the share of task columns covered.
pub const PLAN_W_TASK: f64 = 10.0;
/// [`RewardKind::Plan`]'s weight of the share of leg samples covered.
pub const PLAN_W_LEG: f64 = 10.0;
/// [`RewardKind::Plan`]'s default cost of opening all `max_bs` stations
/// ([`EnvConfig::plan_station_cost`]).
pub const PLAN_W_BS: f64 = 2.0;

/// What an episode starts from ([`EnvConfig::start`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// A lattice ([`EnvConfig::start_pitch_m`]), every gate open.
    Lattice,
    /// `greedy3d`'s deployment for the scenario and Stage One's routes, gates open; the agents
    /// it leaves unused start closed on the lattice over the depot. In the planar baseline every
    /// station starts at its one altitude.
    Greedy3d,
}

crate::names::named_enum!(Start { Lattice => "lattice", Greedy3d => "greedy3d" });

/// Where an agent's `v_guide` points, horizontally (its vertical part points to the middle
/// altitude).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Guide {
    /// To the outage-weighted centroid of the whole grid, the same point for every agent.
    Centroid,
    /// To the outage-weighted centroid of the grid cells nearer to this agent than to any
    /// other (its Voronoi cell, as in Lloyd's algorithm for coverage control); nowhere when its
    /// cells have no outage.
    Voronoi,
}

crate::names::named_enum!(Guide { Centroid => "centroid", Voronoi => "voronoi" });

impl Default for EnvConfig {
    fn default() -> Self {
        EnvConfig {
            dt_s: 4.0,
            t_steps: 25,
            k_neighbours: 4,
            grid_side: 10,
            planar: false,
            gate_threshold: 0.5,
            lambda_conn: 5.0,
            lambda_cap: 1.0,
            c_req: 0.5,
            eta_coll: 50.0,
            delta_safe_m: 250.0,
            w_h: 0.5,
            v_nearest: 2,
            topo_mean: false,
            guide: Guide::Centroid,
            end_to_end: false,
            start_pitch_m: None,
            start: Start::Lattice,
            reward: RewardKind::Paper,
            tether: false,
            plan_station_cost: PLAN_W_BS,
            backhaul_obs: false,
        }
    }
}

/// The reward of one step and its terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reward {
    /// `γ_t C_term + γ_v C_vert + γ_c C_corr`.
    pub vol: f64,
    /// `λ_conn C_conn + λ_cap (c_syn − C̄_req)`.
    pub net: f64,
    /// `−Σ_i [Σ_{j∈N_i} η_coll exp(−‖q_i−q_j‖²/δ²) + w_h h_i/h_max]`, over all agents.
    pub topo: f64,
}

/// What a step returns.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// `R_vol + R_net + R_topo`.
    pub reward: f64,
    /// Its terms.
    pub terms: Reward,
    /// True after the last step.
    pub done: bool,
}

/// One agent's observation `o_i = {q_i, h_metric, n_topo, l_i, v_guide}`, flattened.
pub type Observation = Vec<f64>;

/// The environment: `max_bs` agents, each a candidate station.
pub struct Env {
    s: Scenario,
    ch: Channel,
    smp: coverage::Samples,
    cfg: EnvConfig,
    /// Positions `[x, y, h]`, m.
    pub q: Vec<[f64; 3]>,
    /// Gates of the last action, in [0, 1].
    pub gate: Vec<f64>,
    t: usize,
    metrics: [f64; 4],
    grid: Vec<f64>,
    /// Stage One's leg samples (empty for an episode without routes).
    legs: Vec<[f64; 3]>,
    /// [`RewardKind::Plan`]'s shares `[tasks, legs]` of the current state.
    plan_cover: [f64; 2],
    /// Per agent, [`EnvConfig::backhaul_obs`]'s numbers (empty when it is off).
    backhaul_obs: Vec<[f64; BACKHAUL_OBS_LEN]>,
}

impl Env {
    /// An episode's start: agents on a lattice ([`EnvConfig::start_pitch_m`]) at mid altitude (the
    /// planar baseline: its one altitude), all gates open.
    /// The configuration's [`EnvConfig::start`] is not read: see [`Env::start`].
    pub fn new(s: &Scenario, cfg: EnvConfig) -> Env {
        let q = lattice_start(s, &cfg);
        let gate = vec![1.0; q.len()];
        Env::with_start(s, cfg, q, gate)
    }

    /// An episode's start as [`EnvConfig::start`] says: for [`Start::Greedy3d`], `greedy3d`
    /// deploys for `ctx` (its scenario and Stage One's routes) first.
    ///
    /// ```
    /// use hdnf_core::env::{Env, EnvConfig, Start};
    /// let s = hdnf_core::generator::generate(&hdnf_core::generator::GenSpec { area_m: 3000.0, tasks: 10, max_bs: 8, seed: 0 });
    /// let ch = hdnf_core::channel::Channel::new(&s);
    /// let routes = hdnf_core::plan::stage_one_routes(&s, &Default::default()).unwrap();
    /// let ctx = hdnf_core::deploy::DeployContext { scenario: &s, channel: &ch, routes: &routes, energy_reserve: hdnf_core::plan::DEFAULT_ENERGY_RESERVE };
    /// let env = Env::start(&ctx, EnvConfig { start: Start::Greedy3d, ..EnvConfig::default() }).unwrap();
    /// assert_eq!(env.q.len(), 8);
    /// assert!(!env.deployment().is_empty());
    /// ```
    pub fn start(
        ctx: &crate::deploy::DeployContext<'_>,
        cfg: EnvConfig,
    ) -> Result<Env, crate::deploy::DeployError> {
        use crate::deploy::Deployer;
        let s = ctx.scenario;
        if cfg.start == Start::Lattice {
            let mut env = Env::new(s, cfg);
            env.set_routes(ctx.routes);
            return Ok(env);
        }
        let n = s.ecsn.max_bs;
        let mut q = crate::deploy::Greedy3d::default().deploy(ctx, &mut |_| true)?;
        q.truncate(n);
        if cfg.planar {
            let h = planar_alt_m(s);
            q.iter_mut().for_each(|p| p[2] = h);
        }
        let mut gate = vec![1.0; q.len()];
        let spare = lattice_start(
            s,
            &EnvConfig {
                start_pitch_m: Some(crate::deploy::DEPOT_LATTICE_PITCH_M),
                ..cfg.clone()
            },
        );
        let pad = n - q.len();
        q.extend(spare.into_iter().take(pad));
        gate.resize(n, 0.0);
        let mut env = Env::with_start(s, cfg, q, gate);
        env.set_routes(ctx.routes);
        Ok(env)
    }

    /// Stage One's routes, whose legs [`RewardKind::Plan`] pays for.
    pub fn set_routes(&mut self, routes: &[Vec<usize>]) {
        self.legs = crate::deploy::leg_samples(&self.s, routes);
        self.refresh();
    }

    /// An episode from given positions and gates (one per agent, `max_bs` of each).
    pub fn with_start(s: &Scenario, cfg: EnvConfig, q: Vec<[f64; 3]>, gate: Vec<f64>) -> Env {
        let mut env = Env {
            ch: Channel::new(s),
            smp: coverage::samples(s),
            s: s.clone(),
            gate,
            q,
            cfg,
            t: 0,
            metrics: [0.0; 4],
            grid: Vec::new(),
            legs: Vec::new(),
            plan_cover: [0.0; 2],
            backhaul_obs: Vec::new(),
        };
        env.refresh();
        env
    }

    /// The configuration.
    pub fn config(&self) -> &EnvConfig {
        &self.cfg
    }

    /// The stations whose gate is open.
    pub fn deployment(&self) -> Vec<[f64; 3]> {
        self.q
            .iter()
            .zip(&self.gate)
            .filter(|(_, g)| **g > self.cfg.gate_threshold)
            .map(|(q, _)| *q)
            .collect()
    }

    /// The downsampled outage grid, `3 × G × G` (terminal, corridor, vertical), row-major.
    pub fn grid(&self) -> &[f64] {
        &self.grid
    }

    /// `[C_term, C_vert, C_corr, C_conn]` of the open stations (`[C_term, 0, 0, C_conn]` when
    /// planar).
    pub fn h_metric(&self) -> [f64; 4] {
        let m = self.metrics;
        if self.cfg.planar {
            [m[0], 0.0, 0.0, m[3]]
        } else {
            m
        }
    }

    /// `[C_term, C_vert, C_corr, C_conn]` of the open stations, whatever the demand.
    pub fn metrics(&self) -> [f64; 4] {
        self.metrics
    }

    /// The open stations that count as C2 sources in the coverage terms (every open one, or with
    /// [`EnvConfig::end_to_end`] those the backhaul joins to the depot).
    pub fn c2_stations(&self) -> Vec<[f64; 3]> {
        self.c2_split(self.deployment()).0
    }

    /// The C2 sources among `bs`, and `bs`'s C_conn when the backhaul had to be analysed to
    /// choose them.
    fn c2_split(&self, bs: Vec<[f64; 3]>) -> (Vec<[f64; 3]>, Option<f64>) {
        if !(self.cfg.end_to_end && self.s.radio.c2_end_to_end) {
            return (bs, None);
        }
        let bh = backhaul::analyse(&self.s, &self.ch, &bs);
        let src = bs
            .into_iter()
            .zip(bh.reaches_depot.into_iter().skip(1))
            .filter(|(_, r)| *r)
            .map(|(q, _)| q)
            .collect();
        (src, Some(bh.c_conn))
    }

    fn refresh(&mut self) {
        let (src, c_conn) = self.c2_split(self.deployment());
        let ev = coverage::evaluate(&self.s, &src);
        // C_conn is every open station's: with end-to-end terms `src` may be fewer.
        let c_conn = c_conn.unwrap_or(ev.c_conn);
        self.metrics = [ev.c_term, ev.c_vert, ev.c_corr, c_conn];
        if self.cfg.reward == RewardKind::Plan {
            self.plan_cover = self.plan_cover_of(&src, &ev.sinr_db);
        }
        self.grid = outage_grid(&self.s, &self.smp, &ev.sinr_db, self.cfg.grid_side);
        if self.cfg.backhaul_obs {
            self.backhaul_obs = self.backhaul_state();
        }
        if self.cfg.planar {
            let g = self.cfg.grid_side.clamp(1, self.s.sampling.grid_k.max(1));
            self.grid[g * g..].iter_mut().for_each(|v| *v = 0.0);
        }
    }

    /// `[tasks, legs]`: the share of task columns (the ground sample and the vertical ones) and
    /// of leg samples at or above Γ_ctrl from the depot and `src`.
    fn plan_cover_of(&self, src: &[[f64; 3]], sinr: &coverage::SinrDb) -> [f64; 2] {
        let g = self.s.radio.ctrl_sinr_db;
        let n_tasks = sinr.terminal.len();
        let per = sinr.vertical.len().checked_div(n_tasks).unwrap_or(0);
        let ok = (0..n_tasks)
            .filter(|&i| {
                sinr.terminal[i] >= g
                    && (self.cfg.planar
                        || sinr.vertical[i * per..(i + 1) * per]
                            .iter()
                            .all(|&v| v >= g))
            })
            .count();
        let tasks = if n_tasks == 0 {
            1.0
        } else {
            ok as f64 / n_tasks as f64
        };
        let legs = if self.legs.is_empty() || self.cfg.planar {
            1.0
        } else {
            let nodes = backhaul::nodes(&self.s, src);
            coverage::share_at_least(coverage::sinr_db_at(&self.ch, &nodes, &self.legs), g)
        };
        [tasks, legs]
    }

    /// Applies `[v_cmd (3), gate]` per agent: eq. 30, `q ← Clip(q + v_max·v_cmd·Δt)`, with
    /// `v_cmd` clipped to [−1, 1]³ and the gate to [0, 1]; then the reward.
    pub fn step(&mut self, actions: &[[f64; 4]]) -> Step {
        let v = self.s.fleet.speed_mps * self.cfg.dt_s;
        let before = self.cfg.tether.then(|| (self.q.clone(), self.gate.clone()));
        for (i, a) in actions.iter().enumerate().take(self.q.len()) {
            let c = |x: f64| {
                if x.is_finite() {
                    x.clamp(-1.0, 1.0)
                } else {
                    0.0
                }
            };
            let q = self.q[i];
            let dz = if self.cfg.planar { 0.0 } else { v * c(a[2]) };
            self.q[i] =
                crate::deploy::clamp(&self.s, [q[0] + v * c(a[0]), q[1] + v * c(a[1]), q[2] + dz]);
            self.gate[i] = if a[3].is_finite() {
                a[3].clamp(0.0, 1.0)
            } else {
                0.0
            };
        }
        if let Some((q, gate)) = before {
            self.keep_joined(&q, &gate);
        }
        self.refresh();
        self.t += 1;
        let terms = self.reward_terms();
        Step {
            reward: terms.vol + terms.net + terms.topo,
            terms,
            done: self.t >= self.cfg.t_steps,
        }
    }

    /// The reward terms of the current state.
    pub fn reward_terms(&self) -> Reward {
        if self.cfg.reward == RewardKind::Plan {
            let open = self.deployment().len() as f64 / self.q.len().max(1) as f64;
            let [tasks, legs] = self.plan_cover;
            return Reward {
                vol: PLAN_W_TASK * tasks + PLAN_W_LEG * legs,
                net: -self.cfg.plan_station_cost * open,
                topo: -self.collisions(),
            };
        }
        let [gt, gv, gc] = self.s.weights.coverage_reward;
        let [ct, cv, cc, conn] = self.metrics;
        let bs = self.c2_stations();
        let c_syn = coverage::c_syn(&self.s, &self.ch, &self.smp, &bs);
        let h_max = self.s.ecsn.alt_m[1].max(1.0);
        // Eq. 26's sum runs over all N_BS agents, deployed or not: the gate then costs
        // nothing, and which stations to keep is left to coverage, connectivity and pruning.
        let mut topo = 0.0;
        for (i, &qi) in self.q.iter().enumerate() {
            topo -= self.collision_of(i) + self.cfg.w_h * qi[2] / h_max;
        }
        if self.cfg.topo_mean && !self.q.is_empty() {
            topo /= self.q.len() as f64;
        }
        Reward {
            vol: if self.cfg.planar {
                (gt + gv + gc) * ct
            } else {
                gt * ct + gv * cv + gc * cc
            },
            net: self.cfg.lambda_conn * conn + self.cfg.lambda_cap * (c_syn - self.cfg.c_req),
            topo,
        }
    }
}

impl Env {
    /// Per agent: whether its gate is open in `gate` and the backhaul joins it, at `q`, to the
    /// depot.
    fn joined(&self, q: &[[f64; 3]], gate: &[f64]) -> Vec<bool> {
        let open: Vec<usize> = (0..q.len())
            .filter(|&i| gate[i] > self.cfg.gate_threshold)
            .collect();
        let bs: Vec<[f64; 3]> = open.iter().map(|&i| q[i]).collect();
        let adj = backhaul::adjacency(
            &self.ch,
            &backhaul::nodes(&self.s, &bs),
            self.s.radio.backhaul_sinr_db,
        );
        let reach = backhaul::reaches_node0(&adj);
        let mut out = vec![false; q.len()];
        for (k, &i) in open.iter().enumerate() {
            out[i] = reach[k + 1];
        }
        out
    }

    /// [`EnvConfig::tether`]: projects the step just applied (from positions `q0` and gates
    /// `gate0`) so that every station joined before stays joined.
    fn keep_joined(&mut self, q0: &[[f64; 3]], gate0: &[f64]) {
        let was = self.joined(q0, gate0);
        let cut = |now: &[bool]| -> Vec<usize> {
            (0..was.len()).filter(|&i| was[i] && !now[i]).collect()
        };
        // Gates first, at the old positions: a closing gate that cuts a joined station off
        // stays open (every closing gate at once, so one step cannot trade one relay for another).
        if !cut(&self.joined(q0, &self.gate)).is_empty() {
            for i in 0..self.gate.len() {
                if was[i] && self.gate[i] <= self.cfg.gate_threshold {
                    self.gate[i] = gate0[i];
                }
            }
        }
        // Then the motion: the cut-off stations' moves halved, then undone.
        for round in 0..=TETHER_HALVINGS {
            let broken = cut(&self.joined(&self.q, &self.gate));
            if broken.is_empty() {
                return;
            }
            for i in broken {
                if round == TETHER_HALVINGS {
                    self.q[i] = q0[i];
                } else {
                    for (now, was) in self.q[i].iter_mut().zip(q0[i]) {
                        *now = 0.5 * (was + *now);
                    }
                }
            }
        }
        if !cut(&self.joined(&self.q, &self.gate)).is_empty() {
            self.q.copy_from_slice(q0);
        }
    }

    /// Agent `i`'s collision term: `Σ_{j∈N_i} η_coll exp(−‖q_i−q_j‖²/δ_safe²)` over its 𝔳
    /// nearest agents.
    fn collision_of(&self, i: usize) -> f64 {
        let qi = self.q[i];
        let d2 = self.cfg.delta_safe_m * self.cfg.delta_safe_m;
        let mut near: Vec<f64> = self
            .q
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != i)
            .map(|(_, &qj)| dist2(qi, qj))
            .collect();
        near.sort_by(f64::total_cmp);
        near.iter()
            .take(self.cfg.v_nearest)
            .map(|d| self.cfg.eta_coll * libm::exp(-d / d2))
            .sum()
    }

    /// Eq. 26's collision term over all agents.
    fn collisions(&self) -> f64 {
        (0..self.q.len()).map(|i| self.collision_of(i)).sum()
    }
}

/// The lattice start: [`EnvConfig::start_pitch_m`]'s lattice at the middle altitude (the planar
/// baseline: its one altitude).
fn lattice_start(s: &Scenario, cfg: &EnvConfig) -> Vec<[f64; 3]> {
    let n = s.ecsn.max_bs;
    let h = if cfg.planar {
        planar_alt_m(s)
    } else {
        0.5 * (s.ecsn.alt_m[0] + s.ecsn.alt_m[1])
    };
    match cfg.start_pitch_m {
        None => crate::deploy::grid_positions(s.area_m, n, h),
        Some(p) => {
            crate::deploy::depot_lattice_positions(s.area_m, [s.depot_m[0], s.depot_m[1]], n, p, h)
        }
    }
}

/// The one altitude of the planar (`matd3_2d`) baseline: the cruise altitude, clamped into
/// `ecsn.alt_m`.
pub fn planar_alt_m(s: &Scenario) -> f64 {
    s.fleet.cruise_alt_m.clamp(s.ecsn.alt_m[0], s.ecsn.alt_m[1])
}

fn dist2(a: [f64; 3], b: [f64; 3]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)
}

/// Eq. 27 on the K×K grid, average-pooled to `side × side`: per channel (terminal, corridor,
/// vertical — the paper's order), `1 − κ` with κ the covered share of the cell's samples (a
/// cell with no sample has κ = 1, so no outage).
pub fn outage_grid(
    s: &Scenario,
    smp: &coverage::Samples,
    sinr_db: &coverage::SinrDb,
    side: usize,
) -> Vec<f64> {
    let k = s.sampling.grid_k.max(1);
    let side = side.clamp(1, k);
    let gamma = s.radio.ctrl_sinr_db;
    let [w, h] = s.area_m;
    let layers: [(&[[f64; 3]], &[f64]); 3] = [
        (&smp.terminal, &sinr_db.terminal),
        (&smp.corridor, &sinr_db.corridor),
        (&smp.vertical, &sinr_db.vertical),
    ];
    let mut out = vec![0.0; 3 * side * side];
    for (c, (pts, sinr)) in layers.iter().enumerate() {
        let mut count = vec![0u32; k * k];
        let mut covered = vec![0u32; k * k];
        for (p, db) in pts.iter().zip(sinr.iter()) {
            let ix = ((p[0] / w * k as f64).floor().max(0.0) as usize).min(k - 1);
            let iy = ((p[1] / h * k as f64).floor().max(0.0) as usize).min(k - 1);
            count[iy * k + ix] += 1;
            if *db >= gamma {
                covered[iy * k + ix] += 1;
            }
        }
        for iy in 0..k {
            for ix in 0..k {
                let n = count[iy * k + ix];
                let m = if n == 0 {
                    0.0
                } else {
                    1.0 - covered[iy * k + ix] as f64 / n as f64
                };
                let (gy, gx) = (iy * side / k, ix * side / k);
                out[(c * side + gy) * side + gx] += m;
            }
        }
    }
    // Average pooling: each coarse cell averages the K×K cells it holds.
    let mut cells = vec![0u32; side * side];
    for iy in 0..k {
        for ix in 0..k {
            cells[(iy * side / k) * side + ix * side / k] += 1;
        }
    }
    for c in 0..3 {
        for i in 0..side * side {
            out[c * side * side + i] /= cells[i].max(1) as f64;
        }
    }
    out
}

/// The best SINR at a point over the open stations and the depot, dB (for diagnostics).
pub fn sinr_db_at(env: &Env, x: [f64; 3]) -> f64 {
    lin_to_db(
        env.ch
            .best_sinr(&backhaul::nodes(&env.s, &env.deployment()), x),
    )
}

#[cfg(test)]
mod tests;
