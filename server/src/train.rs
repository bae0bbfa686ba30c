//! `hdnf train` and `hdnf train-figures`: thin shells over `hdnf-train` and `hdnf-plot`.

use std::path::{Path, PathBuf};

use anyhow::Context;
use hdnf_train::train::{self as tr, RunPaths, TrainConfig, Variant};

use crate::cli::CliError;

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
    pub guide: Option<String>,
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
    /// δ_safe of R_topo's collision term, m (default 100; Table I: 250).
    #[arg(long)]
    pub delta_safe_m: Option<f64>,
    /// What ranks the validated actors: `success` (the task success of the whole plan on the
    /// validation scenarios; the default) or `return` (the noise-free episode return).
    #[arg(long)]
    pub select: Option<String>,
    /// Validation scenarios per configuration (1 to 20; default 2).
    #[arg(long)]
    pub validation_scenarios: Option<usize>,
}

/// Trains one learned deployer, with a progress bar, and prints where it wrote.
#[allow(clippy::too_many_arguments)]
pub fn train(deployer: &str, episodes: usize, seed: u64, out: Option<PathBuf>, resume: bool, checkpoint_every: usize, quiet: bool, knobs: &TrainKnobs) -> Result<(), CliError> {
    let TrainKnobs { reward_scale, topo_mean, sigma_final, sigma_decay_episodes, priority_cap, actor_lr_final, actor_lr_decay_episodes, ref guide, terminal_at_time_limit, link_level_reward, start_pitch_m, start_area_lattice, delta_safe_m, ref select, validation_scenarios } = *knobs;
    let variant = Variant::by_name(deployer).map_err(|e| CliError::Input(format!("--deployer: {e}")))?;
    if !(1..=100_000).contains(&episodes) {
        return Err(CliError::Input(format!("--episodes: {episodes} is outside [1, 100000]")));
    }
    let out = out.unwrap_or_else(|| PathBuf::from(format!("models/{deployer}.onnx")));
    if out.extension().and_then(|e| e.to_str()) != Some("onnx") {
        return Err(CliError::Input(format!("--out: {} must end in .onnx", out.display())));
    }
    let paths = RunPaths::beside(&out);
    keep_heap();
    if !(reward_scale.is_finite() && reward_scale > 0.0) {
        return Err(CliError::Input(format!("--reward-scale: {reward_scale} must be positive")));
    }
    if let Some(x) = sigma_final
        && !(x.is_finite() && (0.0..=1.0).contains(&x))
    {
        return Err(CliError::Input(format!("--sigma-final: {x} is outside [0, 1]")));
    }
    if let Some(x) = priority_cap
        && (x.is_nan() || x <= 0.0)
    {
        return Err(CliError::Input(format!("--priority-cap: {x} must be positive")));
    }
    if let Some(x) = actor_lr_final
        && !(x.is_finite() && (0.0..=1.0).contains(&x))
    {
        return Err(CliError::Input(format!("--actor-lr-final: {x} is outside [0, 1]")));
    }
    // Every knob left out keeps `TrainConfig::new`'s value (what the shipped runs used).
    let mut cfg = TrainConfig::new(variant, episodes, seed);
    match guide.as_deref() {
        None => {}
        Some("voronoi") => cfg.env.guide = hdnf_core::env::Guide::Voronoi,
        Some("centroid") => cfg.env.guide = hdnf_core::env::Guide::Centroid,
        Some(g) => return Err(CliError::Input(format!("--guide: {g:?} is neither \"voronoi\" nor \"centroid\""))),
    }
    if link_level_reward {
        cfg.env.end_to_end = false;
    }
    match select.as_deref() {
        None => {}
        Some("return") => cfg.select = tr::Select::Return,
        Some("success") => cfg.select = tr::Select::PlanSuccess,
        Some(x) => return Err(CliError::Input(format!("--select: {x:?} is neither \"return\" nor \"success\""))),
    }
    if let Some(n) = validation_scenarios {
        if !(1..=20).contains(&n) {
            return Err(CliError::Input(format!("--validation-scenarios: {n} is outside [1, 20]")));
        }
        cfg.validation_scenarios = n;
    }
    if let Some(p) = start_pitch_m
        && !(p.is_finite() && (10.0..=10_000.0).contains(&p))
    {
        return Err(CliError::Input(format!("--start-pitch-m: {p} is outside [10, 10000]")));
    }
    if start_pitch_m.is_some() {
        cfg.env.start_pitch_m = start_pitch_m;
    }
    if start_area_lattice {
        cfg.env.start_pitch_m = None;
    }
    if let Some(d) = delta_safe_m
        && !(d.is_finite() && (1.0..=10_000.0).contains(&d))
    {
        return Err(CliError::Input(format!("--delta-safe-m: {d} is outside [1, 10000]")));
    }
    if let Some(d) = delta_safe_m {
        cfg.env.delta_safe_m = d;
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
            return Err(CliError::Input(format!("--actor-lr-decay-episodes: {n} is outside [1, 100000]")));
        }
        cfg.actor_lr_decay_episodes = n;
    }
    cfg.reward_scale = reward_scale;
    cfg.env.topo_mean = topo_mean;
    cfg.sigma_final = sigma_final.unwrap_or(cfg.sigma);
    cfg.sigma_decay_episodes = sigma_decay_episodes;
    let bar = if quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(episodes as u64) };
    bar.set_style(
        indicatif::ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} episodes, {elapsed} (eta {eta}) {msg}")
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
        bar.set_message(format!("reward {:.1} (mean of last {w}: {mean:.1}), C_conn {:.2}, {} open", e.reward, e.c_conn, e.deployed));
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

/// One training log, parsed.
struct Log {
    name: String,
    episode: Vec<f64>,
    reward: Vec<f64>,
    /// `(episode, validation return)`.
    val: Vec<(f64, f64)>,
    /// `(episode, validation task success)`, for runs that ranked by it.
    val_success: Vec<(f64, f64)>,
    wall_s: f64,
}

fn read_log(path: &Path) -> Result<Log, CliError> {
    let text = std::fs::read_to_string(path).map_err(|e| CliError::Input(format!("--logs: cannot read {}: {e}", path.display())))?;
    let mut lines = text.lines();
    // Logs written before the val_success column read as well.
    let header = lines.next();
    if header != Some(tr::CSV_HEADER) && header != tr::CSV_HEADER.strip_suffix(",val_success,val_outage_slots") {
        return Err(CliError::Input(format!("--logs: {} is not an hdnf training log", path.display())));
    }
    let name = path.file_stem().and_then(|s| s.to_str()).unwrap_or("?").to_string();
    let (mut episode, mut reward, mut val, mut val_success, mut wall_s) = (Vec::new(), Vec::new(), Vec::new(), Vec::new(), 0.0);
    for (i, l) in lines.enumerate() {
        let f: Vec<&str> = l.split(',').collect();
        let num = |k: usize| -> Result<f64, CliError> {
            f.get(k).and_then(|v| v.parse::<f64>().ok()).ok_or_else(|| CliError::Input(format!("--logs: {} line {}: bad field {k}", path.display(), i + 2)))
        };
        episode.push(num(0)?);
        reward.push(num(3)?);
        wall_s = num(13)?;
        if let Some(v) = f.get(14).filter(|v| !v.is_empty()) {
            let v = v.parse::<f64>().map_err(|_| CliError::Input(format!("--logs: {} line {}: bad val_reward", path.display(), i + 2)))?;
            val.push((num(0)?, v));
        }
        if let Some(v) = f.get(15).filter(|v| !v.is_empty()) {
            let v = v.parse::<f64>().map_err(|_| CliError::Input(format!("--logs: {} line {}: bad val_success", path.display(), i + 2)))?;
            val_success.push((num(0)?, 100.0 * v));
        }
    }
    Ok(Log { name, episode, reward, val, val_success, wall_s })
}

/// The reward-convergence and training-time figures of the logs in `logs`.
pub fn figures(logs: &Path, out: &Path) -> Result<(), CliError> {
    let mut all = Vec::new();
    for name in tr::LEARNED {
        let p = logs.join(format!("{name}.csv"));
        if p.exists() {
            all.push(read_log(&p)?);
        }
    }
    if all.is_empty() {
        return Err(CliError::Input(format!("--logs: no training log (NAME.csv) in {}", logs.display())));
    }
    let series: Vec<hdnf_plot::Series> = all
        .iter()
        .map(|l| {
            let ma = hdnf_plot::moving_average(&l.reward, 20);
            hdnf_plot::Series {
                name: l.name.clone(),
                points: l.episode.iter().copied().zip(ma).collect(),
                raw: l.episode.iter().copied().zip(l.reward.iter().copied()).collect(),
            }
        })
        .collect();
    hdnf_plot::line_chart(
        &out.join("reward_convergence"),
        &series,
        &hdnf_plot::Labels { title: "Total reward per episode (line: mean of the last 20)", x: "episode", y: "total reward (sum over the episode's steps)" },
    )
    .map_err(|e| CliError::Other(anyhow::anyhow!(e)))?;
    // `hdnf` alone, on its own scale (the others' collapses set the scale of the first).
    if let Some(h) = series.iter().find(|s| s.name == "hdnf") {
        hdnf_plot::line_chart(
            &out.join("reward_convergence_hdnf"),
            std::slice::from_ref(h),
            &hdnf_plot::Labels { title: "hdnf: total reward per episode (line: mean of the last 20)", x: "episode", y: "total reward (sum over the episode's steps)" },
        )
        .map_err(|e| CliError::Other(anyhow::anyhow!(e)))?;
    }
    let val: Vec<hdnf_plot::Series> =
        all.iter().filter(|l| !l.val.is_empty()).map(|l| hdnf_plot::Series { name: l.name.clone(), points: l.val.clone(), raw: vec![] }).collect();
    if !val.is_empty() {
        hdnf_plot::line_chart(
            &out.join("validation_return"),
            &val,
            &hdnf_plot::Labels { title: "Validation return (no exploration noise, fixed scenarios)", x: "episode", y: "mean total reward per scenario" },
        )
        .map_err(|e| CliError::Other(anyhow::anyhow!(e)))?;
    }
    let success: Vec<hdnf_plot::Series> = all
        .iter()
        .filter(|l| !l.val_success.is_empty())
        .map(|l| hdnf_plot::Series { name: l.name.clone(), points: l.val_success.clone(), raw: vec![] })
        .collect();
    if !success.is_empty() {
        hdnf_plot::line_chart(
            &out.join("validation_success"),
            &success,
            &hdnf_plot::Labels { title: "Validation task success of the whole plan (what ranks the actors)", x: "episode", y: "tasks completed (%)" },
        )
        .map_err(|e| CliError::Other(anyhow::anyhow!(e)))?;
    }
    let same = all.iter().map(|l| l.episode.len()).min().unwrap_or(0);
    let bars: Vec<(String, f64)> = all.iter().map(|l| (l.name.clone(), l.wall_s)).collect();
    hdnf_plot::bar_chart(
        &out.join("training_time"),
        &bars,
        &hdnf_plot::Labels { title: &format!("Training wall time to {same} episodes (2-core AMD EPYC; core sharing: docs/LEARNED.md)"), x: "deployer", y: "wall time (s)" },
    )
    .map_err(|e| CliError::Other(anyhow::anyhow!(e)))?;
    let mut csv = String::from("deployer,episodes,wall_s,final_reward_mean_last_tenth\n");
    for l in &all {
        let tail = (l.reward.len() / 10).max(1).min(l.reward.len());
        let m = l.reward[l.reward.len() - tail..].iter().sum::<f64>() / tail.max(1) as f64;
        csv.push_str(&format!("{},{},{:.1},{:.3}\n", l.name, l.episode.len(), l.wall_s, m));
    }
    std::fs::write(out.join("training.csv"), csv).with_context(|| format!("writing {}", out.display()))?;
    println!("wrote {}/reward_convergence, reward_convergence_hdnf, validation_return, validation_success and training_time (.png, .svg) and training.csv", out.display());
    Ok(())
}
