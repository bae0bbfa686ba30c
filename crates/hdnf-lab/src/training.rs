//! The learned deployers' training figures, from their logs (`models/NAME.csv`, written by
//! `hdnf-train`, read by its [`EpisodeLog::read_log`]).

use std::path::Path;

use hdnf_plot::{Labels, Series};
use hdnf_train::train::{EpisodeLog, LEARNED};

use crate::LabError;
use crate::error::write;

/// One log, as the figures need it.
struct Log {
    name: String,
    episodes: Vec<EpisodeLog>,
    /// User + system CPU seconds of the run, from `NAME.time` beside the log.
    cpu_s: Option<f64>,
}

/// The CPU seconds (user + system) of a `/usr/bin/time -f "NAME cpu %U user %S sys %e wall"`
/// line, as `scripts/train-all.sh` writes `models/NAME.time`.
///
/// ```
/// assert_eq!(hdnf_lab::training::cpu_seconds("hdnf cpu 585.84 user 0.76 sys 619.86 wall"), Some(586.6));
/// assert_eq!(hdnf_lab::training::cpu_seconds("garbage"), None);
/// ```
pub fn cpu_seconds(line: &str) -> Option<f64> {
    let w: Vec<&str> = line.split_whitespace().collect();
    let at = |unit: &str| {
        w.iter()
            .position(|x| *x == unit)
            .filter(|&i| i > 0)
            .and_then(|i| w[i - 1].parse::<f64>().ok())
    };
    let total = at("user")? + at("sys")?;
    Some((total * 100.0).round() / 100.0)
}

impl Log {
    fn read(path: &Path) -> Result<Log, LabError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| LabError::Input(format!("--logs: cannot read {}: {e}", path.display())))?;
        let episodes = EpisodeLog::read_log(&text)
            .map_err(|e| LabError::Input(format!("--logs: {}: {e}", path.display())))?;
        let cpu_s = std::fs::read_to_string(path.with_extension("time"))
            .ok()
            .and_then(|t| cpu_seconds(t.lines().next().unwrap_or("")));
        Ok(Log {
            name: path
                .file_stem()
                .and_then(|s| s.to_str())
                .unwrap_or("?")
                .to_string(),
            episodes,
            cpu_s,
        })
    }

    fn series(&self, f: impl Fn(&EpisodeLog) -> Option<f64>) -> Vec<(f64, f64)> {
        self.episodes
            .iter()
            .filter_map(|e| f(e).map(|v| (e.episode as f64, v)))
            .collect()
    }

    fn wall_s(&self) -> f64 {
        self.episodes.last().map_or(0.0, |e| e.wall_s)
    }
}

/// Writes the reward-convergence, validation and training-time figures (PNG and SVG) and
/// `training.csv` of the logs in `logs` into `out`.
pub fn figures(logs: &Path, out: &Path) -> Result<(), LabError> {
    let mut all = Vec::new();
    for name in LEARNED {
        let p = logs.join(format!("{name}.csv"));
        if p.exists() {
            all.push(Log::read(&p)?);
        }
    }
    if all.is_empty() {
        return Err(LabError::Input(format!(
            "--logs: no training log (NAME.csv) in {}",
            logs.display()
        )));
    }
    let reward_title = "Total reward per episode (line: mean of the last 20)";
    let reward_y = "total reward (sum over the episode's steps)";
    let series: Vec<Series> = all
        .iter()
        .map(|l| {
            let raw = l.series(|e| Some(e.reward));
            let ma = hdnf_plot::moving_average(&raw.iter().map(|p| p.1).collect::<Vec<_>>(), 20);
            Series {
                name: l.name.clone(),
                points: raw.iter().map(|p| p.0).zip(ma).collect(),
                raw,
            }
        })
        .collect();
    hdnf_plot::line_chart(
        &out.join("reward_convergence"),
        &series,
        &Labels {
            title: reward_title,
            x: "episode",
            y: reward_y,
        },
    )?;
    // `hdnf` alone, on its own scale (the others' collapses set the scale of the first).
    if let Some(h) = series.iter().find(|s| s.name == "hdnf") {
        let title = format!(
            "hdnf: {}{}",
            reward_title[..1].to_lowercase(),
            &reward_title[1..]
        );
        hdnf_plot::line_chart(
            &out.join("reward_convergence_hdnf"),
            std::slice::from_ref(h),
            &Labels {
                title: &title,
                x: "episode",
                y: reward_y,
            },
        )?;
    }
    let lines = |f: &dyn Fn(&EpisodeLog) -> Option<f64>| -> Vec<Series> {
        all.iter()
            .map(|l| Series {
                name: l.name.clone(),
                points: l.series(f),
                raw: vec![],
            })
            .filter(|s| !s.points.is_empty())
            .collect()
    };
    let val = lines(&|e| e.val_reward);
    if !val.is_empty() {
        let labels = Labels {
            title: "Validation return (no exploration noise, fixed scenarios)",
            x: "episode",
            y: "mean total reward per scenario",
        };
        hdnf_plot::line_chart(&out.join("validation_return"), &val, &labels)?;
    }
    let success = lines(&|e| e.val_success.map(|v| 100.0 * v));
    if !success.is_empty() {
        let labels = Labels {
            title: "Validation task success of the whole plan (what ranks the actors)",
            x: "episode",
            y: "tasks completed (%)",
        };
        hdnf_plot::line_chart(&out.join("validation_success"), &success, &labels)?;
    }
    let same = all.iter().map(|l| l.episodes.len()).min().unwrap_or(0);
    // CPU seconds where every run has them: runs that shared the cores have wall times that do
    // not compare.
    let cpu = all.iter().all(|l| l.cpu_s.is_some());
    let bars: Vec<(String, f64)> = all
        .iter()
        .map(|l| {
            let v = if cpu { l.cpu_s } else { None };
            (l.name.clone(), v.unwrap_or_else(|| l.wall_s()))
        })
        .collect();
    let (title, y) = if cpu {
        (
            format!("Training CPU time (user + system) to {same} episodes (2-core AMD EPYC)"),
            "CPU time (s)",
        )
    } else {
        (
            format!(
                "Training wall time to {same} episodes (2-core AMD EPYC; core sharing: docs/LEARNED.md)"
            ),
            "wall time (s)",
        )
    };
    hdnf_plot::bar_chart(
        &out.join("training_time"),
        &bars,
        &Labels {
            title: &title,
            x: "deployer",
            y,
        },
    )?;
    let mut csv = String::from("deployer,episodes,wall_s,cpu_s,final_reward_mean_last_tenth\n");
    for l in &all {
        let rewards: Vec<f64> = l.episodes.iter().map(|e| e.reward).collect();
        let tail = (rewards.len() / 10).clamp(1, rewards.len().max(1));
        let m = crate::stats::mean(
            rewards[rewards.len().saturating_sub(tail)..]
                .iter()
                .copied(),
        );
        let cpu_s = l.cpu_s.map(|c| format!("{c:.1}")).unwrap_or_default();
        csv.push_str(&format!(
            "{},{},{:.1},{cpu_s},{:.3}\n",
            l.name,
            rewards.len(),
            l.wall_s(),
            m
        ));
    }
    write(&out.join("training.csv"), &csv)
}
