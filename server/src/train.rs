//! `hdnf train`: a thin shell over `hdnf-train` (its figures are `hdnf-lab`'s).

use std::path::PathBuf;

use hdnf_core::env::{Guide, RewardKind, Start};
use hdnf_train::train::{self as tr, RunPaths, Select, TrainConfig, Variant};

use crate::cli::CliError;

/// `hdnf train`'s arguments.
#[derive(Debug, Clone, clap::Args)]
pub struct TrainArgs {
    /// One of hdnf, hdnf_no_per, hdnf_no_backbone, maddpg, matd3_2d.
    #[arg(long)]
    deployer: Variant,
    /// Episodes to train to (over resumes).
    #[arg(long, default_value_t = 300)]
    episodes: usize,
    /// Seed of the initialisation, the exploration, the sampling and the training scenarios.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The exported policy; the CSV log and the checkpoint directory go beside it
    /// (`NAME.csv`, `NAME.ckpt/`).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Continue from the checkpoint beside `--out`, if there is one.
    #[arg(long)]
    resume: bool,
    /// Episodes between checkpoints.
    #[arg(long, default_value_t = 25)]
    checkpoint_every: usize,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Settings that depart from the shipped runs, for experiments.
    #[command(flatten)]
    knobs: TrainKnobs,
}

/// `hdnf train`'s settings that depart from the shipped runs, for experiments.
#[derive(Debug, Clone, clap::Args)]
pub struct TrainKnobs {
    /// Multiplies the rewards the learner sees (the log keeps them unscaled).
    #[arg(long, default_value_t = 0.1)]
    pub reward_scale: f64,
    /// Use the mean of R_topo over the agents instead of eq. 26's sum.
    #[arg(long)]
    pub topo_mean: bool,
    /// Let the exploration σ fall linearly from Table I's 0.2 to this (default: stay at 0.2).
    #[arg(long)]
    pub sigma_final: Option<f64>,
    /// Episodes over which σ falls to --sigma-final.
    #[arg(long, default_value_t = 300)]
    pub sigma_decay_episodes: usize,
    /// Cap |δ| at this before it becomes a replay priority (default 1, the Huber loss's
    /// threshold; `inf` for none).
    #[arg(long)]
    pub priority_cap: Option<f64>,
    /// The weight of the actor's penalty on the mean squared v_cmd (default 0.5).
    #[arg(long)]
    pub action_reg: Option<f64>,
    /// Critic updates before the actor's first update (default 0).
    #[arg(long)]
    pub actor_warmup_updates: Option<u64>,
    /// Let the actor's learning rate fall linearly from Table I's 1e-4 to this by episode
    /// --actor-lr-decay-episodes (default 1e-5; 1e-4 keeps Table I's constant rate).
    #[arg(long)]
    pub actor_lr_final: Option<f64>,
    /// The episode at which the actor's learning rate reaches --actor-lr-final, and stays
    /// (default 400).
    #[arg(long)]
    pub actor_lr_decay_episodes: Option<usize>,
    /// Where v_guide points: `voronoi` (the outage centroid of the agent's own cells; the
    /// default) or `centroid` (that of the whole grid).
    #[arg(long)]
    pub guide: Option<Guide>,
    /// Store the end of an episode as a terminal state (by default the target bootstraps
    /// through it: the episode ends at a time limit the observation does not show).
    #[arg(long)]
    pub terminal_at_time_limit: bool,
    /// The coverage terms of the reward and the observation count every open station (the
    /// paper's link-level terms); by default only those the backhaul joins to the depot
    /// (end-to-end C2, SPEC §11).
    #[arg(long)]
    pub link_level_reward: bool,
    /// Start each episode on a lattice of this pitch (m) over the depot, the `max_bs` points
    /// nearest to it (default 500).
    #[arg(long)]
    pub start_pitch_m: Option<f64>,
    /// Start each episode on a lattice over the whole area instead (ignores --start-pitch-m).
    #[arg(long)]
    pub start_area_lattice: bool,
    /// What an episode starts from: `lattice` (the lattice of --start-pitch-m, the default) or
    /// `greedy3d` (its deployment, which the policy then improves on).
    #[arg(long)]
    pub start: Option<Start>,
    /// What the reward pays for: `paper` (eq. 26, the default) or `plan` (task columns and
    /// Stage One's legs with end-to-end C2, less a cost per open station).
    #[arg(long)]
    pub reward: Option<RewardKind>,
    /// Δt of one decision step, s (default 4: 80 m per axis and step at 20 m/s).
    #[arg(long)]
    pub dt_s: Option<f64>,
    /// δ_th: a station is deployed when its gate exceeds this (default 0.5).
    #[arg(long)]
    pub gate_threshold: Option<f64>,
    /// δ_safe of R_topo's collision term, m (default 100; Table I: 250).
    #[arg(long)]
    pub delta_safe_m: Option<f64>,
    /// What ranks the validated actors: `success` (the task success of the whole plan on the
    /// validation scenarios; the default) or `return` (the noise-free episode return).
    #[arg(long)]
    pub select: Option<Select>,
    /// Validation scenarios per configuration (1 to 20; default 2).
    #[arg(long)]
    pub validation_scenarios: Option<usize>,
    /// Keep the backhaul joined: a step may not cut a station that the backhaul joined to the
    /// depot off it (hdnf_core::env::EnvConfig::tether; off by default).
    #[arg(long)]
    pub tether: bool,
    /// End each observation with the agent's backhaul state: joined to the depot, hops, the
    /// offset to the depot and to the nearest joined node in fixed units, and the area's side
    /// (hdnf_core::env::EnvConfig::backhaul_obs; off by default: the paper's observation).
    #[arg(long)]
    pub backhaul_obs: bool,
    /// T_step: decision steps per episode (1 to 1000; default 25).
    #[arg(long)]
    pub t_steps: Option<usize>,
    /// With `--reward plan`: the cost of opening all `max_bs` stations, per step (0 to 1000;
    /// default 2, against 10 for all task columns and 10 for all of Stage One's legs).
    #[arg(long)]
    pub station_cost: Option<f64>,
}

/// Trains one learned deployer, with a progress bar, and prints where it wrote.
pub fn train(args: &TrainArgs) -> Result<(), CliError> {
    let TrainArgs {
        ref deployer,
        episodes,
        seed,
        ref out,
        resume,
        checkpoint_every,
        quiet,
        ref knobs,
    } = *args;
    let TrainKnobs {
        reward_scale,
        topo_mean,
        sigma_final,
        sigma_decay_episodes,
        priority_cap,
        action_reg,
        actor_warmup_updates,
        actor_lr_final,
        actor_lr_decay_episodes,
        guide,
        terminal_at_time_limit,
        link_level_reward,
        start_pitch_m,
        start_area_lattice,
        start,
        reward,
        dt_s,
        gate_threshold,
        delta_safe_m,
        select,
        validation_scenarios,
        tether,
        backhaul_obs,
        t_steps,
        station_cost,
    } = *knobs;
    let variant = *deployer;
    let deployer = variant.name;
    if !(1..=100_000).contains(&episodes) {
        return Err(CliError::Input(format!(
            "--episodes: {episodes} is outside [1, 100000]"
        )));
    }
    let out = out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("models/{deployer}.onnx")));
    if out.extension().and_then(|e| e.to_str()) != Some("onnx") {
        return Err(CliError::Input(format!(
            "--out: {} must end in .onnx",
            out.display()
        )));
    }
    let paths = RunPaths::beside(&out);
    keep_heap();
    if !(reward_scale.is_finite() && reward_scale > 0.0) {
        return Err(CliError::Input(format!(
            "--reward-scale: {reward_scale} must be positive"
        )));
    }
    if let Some(x) = sigma_final
        && !(x.is_finite() && (0.0..=1.0).contains(&x))
    {
        return Err(CliError::Input(format!(
            "--sigma-final: {x} is outside [0, 1]"
        )));
    }
    if let Some(x) = priority_cap
        && (x.is_nan() || x <= 0.0)
    {
        return Err(CliError::Input(format!(
            "--priority-cap: {x} must be positive"
        )));
    }
    if let Some(x) = actor_lr_final
        && !(x.is_finite() && (0.0..=1.0).contains(&x))
    {
        return Err(CliError::Input(format!(
            "--actor-lr-final: {x} is outside [0, 1]"
        )));
    }
    // Every knob left out keeps `TrainConfig::new`'s value (what the shipped runs used).
    let mut cfg = TrainConfig::new(variant, episodes, seed);
    if let Some(g) = guide {
        cfg.env.guide = g;
    }
    if link_level_reward {
        cfg.env.end_to_end = false;
    }
    if let Some(x) = select {
        cfg.select = x;
    }
    if let Some(n) = validation_scenarios {
        if !(1..=20).contains(&n) {
            return Err(CliError::Input(format!(
                "--validation-scenarios: {n} is outside [1, 20]"
            )));
        }
        cfg.validation_scenarios = n;
    }
    if let Some(p) = start_pitch_m
        && !(p.is_finite() && (10.0..=10_000.0).contains(&p))
    {
        return Err(CliError::Input(format!(
            "--start-pitch-m: {p} is outside [10, 10000]"
        )));
    }
    if start_pitch_m.is_some() {
        cfg.env.start_pitch_m = start_pitch_m;
    }
    if let Some(a) = action_reg {
        if !(a.is_finite() && a >= 0.0) {
            return Err(CliError::Input(format!(
                "--action-reg must be ≥ 0, not {a}"
            )));
        }
        cfg.action_reg = a;
    }
    if let Some(u) = actor_warmup_updates {
        cfg.actor_warmup_updates = u;
    }
    if let Some(d) = dt_s {
        if !(d > 0.0 && d <= 60.0) {
            return Err(CliError::Input(format!(
                "--dt-s must be in (0, 60], not {d}"
            )));
        }
        cfg.env.dt_s = d;
    }
    if let Some(g) = gate_threshold {
        if !(0.0..1.0).contains(&g) {
            return Err(CliError::Input(format!(
                "--gate-threshold must be in [0, 1), not {g}"
            )));
        }
        cfg.env.gate_threshold = g;
    }
    if let Some(r) = reward {
        cfg.env.reward = r;
    }
    if let Some(st) = start {
        cfg.env.start = st;
    }
    if start_area_lattice {
        cfg.env.start_pitch_m = None;
    }
    if let Some(d) = delta_safe_m
        && !(d.is_finite() && (1.0..=10_000.0).contains(&d))
    {
        return Err(CliError::Input(format!(
            "--delta-safe-m: {d} is outside [1, 10000]"
        )));
    }
    if let Some(d) = delta_safe_m {
        cfg.env.delta_safe_m = d;
    }
    cfg.env.tether = tether;
    cfg.env.backhaul_obs = backhaul_obs;
    if let Some(c) = station_cost {
        if !(c.is_finite() && (0.0..=1000.0).contains(&c)) {
            return Err(CliError::Input(format!(
                "--station-cost: {c} is outside [0, 1000]"
            )));
        }
        if cfg.env.reward != RewardKind::Plan {
            return Err(CliError::Input(
                "--station-cost: only the plan reward (--reward plan) has a station cost".into(),
            ));
        }
        cfg.env.plan_station_cost = c;
    }
    if let Some(t) = t_steps {
        if !(1..=1000).contains(&t) {
            return Err(CliError::Input(format!(
                "--t-steps: {t} is outside [1, 1000]"
            )));
        }
        cfg.env.t_steps = t;
    }
    cfg.bootstrap_time_limit = !terminal_at_time_limit;
    if let Some(x) = priority_cap {
        cfg.priority_cap = x;
    }
    if let Some(x) = actor_lr_final {
        cfg.actor_lr_final = x;
    }
    if let Some(n) = actor_lr_decay_episodes {
        if !(1..=100_000).contains(&n) {
            return Err(CliError::Input(format!(
                "--actor-lr-decay-episodes: {n} is outside [1, 100000]"
            )));
        }
        cfg.actor_lr_decay_episodes = n;
    }
    cfg.reward_scale = reward_scale;
    cfg.env.topo_mean = topo_mean;
    cfg.sigma_final = sigma_final.unwrap_or(cfg.sigma);
    cfg.sigma_decay_episodes = sigma_decay_episodes;
    let bar = if quiet {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(episodes as u64)
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{prefix} [{bar:30}] {pos}/{len} episodes, {elapsed} (eta {eta}) {msg}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar.set_prefix(deployer.to_string());
    let mut avg = Vec::new();
    let summary = tr::run(cfg, &paths, resume, checkpoint_every, &mut |e| {
        avg.push(e.reward);
        let w = avg.len().min(20);
        let mean = avg[avg.len() - w..].iter().sum::<f64>() / w as f64;
        bar.set_position(e.episode as u64);
        bar.set_message(format!(
            "reward {:.1} (mean of last {w}: {mean:.1}), C_conn {:.2}, {} open",
            e.reward, e.c_conn, e.deployed
        ));
    })
    .map_err(|e| CliError::Other(anyhow::anyhow!(e)))?;
    bar.finish_and_clear();
    println!(
        "{deployer}: {} episodes, {} updates, {:.1} s; mean reward of the last tenth {:.2}; exported the best validated actor (score {:.4}, episode {}); wrote {}, {} and {}/",
        summary.episodes,
        summary.updates,
        summary.wall_s,
        summary.final_reward,
        summary.best_val,
        summary.best_episode,
        paths.onnx.display(),
        paths.log.display(),
        paths.checkpoint.display()
    );
    Ok(())
}

/// Training allocates and frees batch-sized tensors thousands of times; glibc's default is to
/// hand such blocks back to the kernel and fault them in again, which cost a quarter of the
/// training time here. Keep them in the heap instead.
#[allow(unsafe_code)]
fn keep_heap() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only changes allocator tunables; it is called before the training
    // threads start.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, i32::MAX);
        libc::mallopt(libc::M_TOP_PAD, 512 << 20);
    }
}
