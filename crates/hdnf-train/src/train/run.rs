//! A whole run: train, log, checkpoint, export; and the metadata the ONNX file carries.

use super::*;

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

    /// `models/NAME.onnx` → `models/NAME.init.onnx`: the actor before any update.
    pub fn untrained(&self) -> std::path::PathBuf {
        self.onnx.with_extension("init.onnx")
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
    let resuming = resume && paths.checkpoint.join("state.json").exists();
    if !resuming {
        // The untrained twin (the initial weights), for the comparison that shows learning.
        let mut meta = metadata(&t, 0.0);
        meta.insert("untrained".into(), "true".into());
        let model = crate::onnx::export(&t.actor, &meta)?;
        if let Some(dir) = paths.onnx.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir)?;
        }
        std::fs::write(paths.untrained(), crate::onnx::to_bytes(&model))?;
    }
    if resuming {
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
        ("gate_threshold", c.env.gate_threshold.to_string()),
        ("planar", c.env.planar.to_string()),
        ("guide", c.env.guide.to_string()),
        ("start", c.env.start.to_string()),
        ("reward", c.env.reward.to_string()),
        ("plan_station_cost", c.env.plan_station_cost.to_string()),
        ("end_to_end", c.env.end_to_end.to_string()),
        ("tether", c.env.tether.to_string()),
        ("backhaul_obs", c.env.backhaul_obs.to_string()),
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
        ("action_reg", c.action_reg.to_string()),
        ("actor_warmup_updates", c.actor_warmup_updates.to_string()),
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
