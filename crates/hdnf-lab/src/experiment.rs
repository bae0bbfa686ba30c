//! `hdnf experiment NAME`: the paper's Section V evaluations, each writing its raw numbers
//! (CSV), its figures (PNG and SVG) and a short Markdown summary into one directory
//! (docs/REPRODUCTION.md lists them with the paper's claims).
//!
//! - `scaling`: outage slots, deployed stations and task success against the area size, for
//!   every scheme, under SPEC §11's end-to-end C2 and the paper's link-level C2.
//! - `distributions`: boxplots over the runs of `scaling` of the success rate, the outage
//!   slots, the mean delivery time and the energy per successful task.
//! - `sinr-phases`: the probability that the C2 SINR meets a threshold of 14 … 24 dB in each
//!   flight phase (terminal, vertical, corridor), `hdnf` against `matd3_2d`, per area.
//! - `heatmaps`: SINR slices at the cruise altitude per scheme at 3000 m and 5000 m, with the
//!   coverage boundary, the backhaul-threshold line and the stretches flown in outage.
//! - `trajectories`: the same plans' 3D routes in an isometric view.
//! - `weights`: the coordinated C2 metric c_syn of the planned deployment over the phase
//!   weights (ω_t, ω_v, ω_c), as a ternary plot.
//! - `topologies`: chain, tree and mesh backhaul graphs with their λ2.
//! - `training`: the training figures of the learned deployers, from `models/*.csv`.
//! - `models`: every experiment whose numbers depend on them under both interference modes
//!   (SPEC §3) and both energy models (SPEC §6).
//! - `all`: every one of them, into `OUT/NAME/`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use hdnf_core::generator::paired_max_bs;
use hdnf_core::plan::PlanOptions;
use hdnf_core::scenario::{EnergyModel, Interference, Scenario};
use hdnf_plot::{BoxPanel, GraphPanel, Labels, Series};

use crate::LabError;
use crate::compare::{self, Row};
use crate::error::write;
use crate::stats::quantile;

mod maps;

/// The experiments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Name {
    /// Outage slots, stations and success rate against the area size (Fig. benchmark_metrics).
    Scaling,
    /// Boxplots of success, outage slots, delivery time and energy per success (Fig. benchmark_boxplot).
    Distributions,
    /// C2 satisfaction probability per phase against the threshold, hdnf against 2D-only (Fig. sinr_stage_probability).
    SinrPhases,
    /// Coverage heatmaps per scheme at 3000 m and 5000 m (Fig. heatmap_panel).
    Heatmaps,
    /// 3D delivery trajectories per scheme, isometric (Fig. isometric_panel).
    Trajectories,
    /// c_syn over the phase weights (ω_t, ω_v, ω_c), a ternary plot (Fig. weight_impact).
    Weights,
    /// Chain, tree and mesh backhaul topologies with their λ2 (Fig. connectivity_illustration).
    Topologies,
    /// The learned deployers' reward and training-time figures, from models/*.csv.
    Training,
    /// The model-dependent experiments under both interference modes and both energy models.
    Models,
    /// Every experiment above, each into OUT/NAME/.
    All,
}

impl Name {
    pub fn dir(self) -> &'static str {
        match self {
            Name::Scaling => "scaling",
            Name::Distributions => "distributions",
            Name::SinrPhases => "sinr-phases",
            Name::Heatmaps => "heatmaps",
            Name::Trajectories => "trajectories",
            Name::Weights => "weights",
            Name::Topologies => "topologies",
            Name::Training => "training",
            Name::Models => "models",
            Name::All => "",
        }
    }
}

/// The schemes every comparison runs, in the paper's order, then the non-learned optimiser.
pub const SCHEMES: [&str; 7] = [
    "hdnf",
    "matd3_2d",
    "maddpg",
    "grid",
    "hdnf_no_per",
    "hdnf_no_backbone",
    "greedy3d",
];

/// The area sides of the paper's five configurations (`generator::PAPER_CONFIGS`).
const AREAS_M: [f64; 5] = hdnf_core::generator::PAPER_CONFIGS_AREAS_M;

/// The models of SPEC §3 (interference) and §6 (delivery energy) every scenario of an
/// experiment uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Models {
    pub interference: Interference,
    pub energy: EnergyModel,
}

impl Models {
    /// SPEC's defaults: orthogonal channels, carried payload.
    pub const DEFAULT: Models = Models {
        interference: Interference::Orthogonal,
        energy: EnergyModel::CarriedPayload,
    };

    /// The four combinations, the default first.
    pub const ALL: [Models; 4] = [
        Models::DEFAULT,
        Models {
            interference: Interference::Orthogonal,
            energy: EnergyModel::PaperLinear,
        },
        Models {
            interference: Interference::CoChannel,
            energy: EnergyModel::CarriedPayload,
        },
        Models {
            interference: Interference::CoChannel,
            energy: EnergyModel::PaperLinear,
        },
    ];

    /// `INTERFERENCE-ENERGY`, the directory of `models`' results.
    pub fn dir(self) -> String {
        format!("{}-{}", self.interference.as_str(), self.energy.as_str())
    }

    fn apply(self, s: &mut Scenario) {
        s.radio.interference = self.interference;
        s.fleet.energy_model = self.energy;
    }

    /// For the summaries: "`orthogonal` interference, `carried_payload` energy".
    fn text(self) -> String {
        format!(
            "`{}` interference, `{}` energy",
            self.interference.as_str(),
            self.energy.as_str()
        )
    }
}

/// What `hdnf experiment` was asked for.
pub struct Request {
    pub name: Name,
    pub seeds: Vec<u64>,
    pub out: PathBuf,
    pub threads: usize,
    pub quiet: bool,
    pub models: Models,
}

/// The runs of `scaling` per model combination, shared with `distributions` and `models` so
/// that `all` plans each of them once.
#[derive(Default)]
struct Cache {
    scaling: Mutex<Vec<(Models, Arc<Vec<(&'static str, Row)>>)>>,
}

/// One experiment under one model combination.
struct Ctx<'a> {
    req: &'a Request,
    models: Models,
    cache: &'a Cache,
    /// Where a finished experiment says what it wrote.
    report: &'a (dyn Fn(&str) + Sync),
}

/// The experiments of `all`, in order.
const EVERY: [Name; 9] = [
    Name::Scaling,
    Name::Distributions,
    Name::SinrPhases,
    Name::Heatmaps,
    Name::Trajectories,
    Name::Weights,
    Name::Topologies,
    Name::Training,
    Name::Models,
];

/// Runs the requested experiment(s); `report` gets one line per experiment written.
pub fn run(req: &Request, report: &(dyn Fn(&str) + Sync)) -> Result<(), LabError> {
    let names: Vec<Name> = if req.name == Name::All {
        EVERY.to_vec()
    } else {
        vec![req.name]
    };
    let cache = Cache::default();
    for name in names {
        let dir = if req.name == Name::All {
            req.out.join(name.dir())
        } else {
            req.out.clone()
        };
        run_one(
            &Ctx {
                req,
                models: req.models,
                cache: &cache,
                report,
            },
            name,
            &dir,
        )?;
    }
    Ok(())
}

fn run_one(ctx: &Ctx<'_>, name: Name, dir: &Path) -> Result<(), LabError> {
    std::fs::create_dir_all(dir)
        .map_err(|e| LabError::Input(format!("--out: cannot create {}: {e}", dir.display())))?;
    let t0 = std::time::Instant::now();
    match name {
        Name::Scaling => scaling(ctx, dir)?,
        Name::Distributions => distributions(ctx, dir)?,
        Name::SinrPhases => sinr_phases(ctx, dir)?,
        Name::Heatmaps => maps::heatmaps(ctx, dir)?,
        Name::Trajectories => maps::trajectories(ctx, dir)?,
        Name::Weights => weights(ctx, dir)?,
        Name::Topologies => topologies(dir)?,
        Name::Training => crate::training::figures(Path::new("models"), dir)?,
        Name::Models => models(ctx, dir)?,
        Name::All => {}
    }
    let sidecar = dir.join("machine.json");
    crate::machine::write(&sidecar).map_err(|source| LabError::Write {
        path: sidecar.clone(),
        source,
    })?;
    (ctx.report)(&format!(
        "{}: {:.1} s, wrote {}",
        name.dir(),
        t0.elapsed().as_secs_f64(),
        dir.display()
    ));
    Ok(())
}

/// The C2 models of SPEC §11 that `scaling` runs: `(name, radio.c2_end_to_end)`.
const C2_MODELS: [(&str, bool); 2] = [("end_to_end", true), ("link_level", false)];

/// The runs of `scaling` under `ctx.models`: every scheme, area and seed, under both C2
/// models (from the cache when an earlier experiment planned them).
fn scaling_rows(ctx: &Ctx<'_>) -> Result<Arc<Vec<(&'static str, Row)>>, LabError> {
    if let Some(rows) = ctx
        .cache
        .scaling
        .lock()
        .ok()
        .and_then(|c| c.iter().find(|e| e.0 == ctx.models).map(|e| e.1.clone()))
    {
        return Ok(rows);
    }
    let req = ctx.req;
    let configs: Vec<(f64, usize)> = AREAS_M.iter().map(|&a| (a, paired_max_bs(a))).collect();
    let total = configs.len() * req.seeds.len() * SCHEMES.len() * C2_MODELS.len();
    let bar = progress(req, "scaling", total);
    let mut all: Vec<(&'static str, Row)> = Vec::new();
    for (model, end_to_end) in C2_MODELS {
        let grid = compare::Grid {
            configs: configs.clone(),
            seeds: req.seeds.clone(),
            tasks: 30,
            deployers: SCHEMES.iter().map(|s| s.to_string()).collect(),
            modes: vec![ctx.models.interference],
            threads: req.threads,
            options: PlanOptions::default(),
            c2_end_to_end: end_to_end,
            energy_model: ctx.models.energy,
        };
        let rows = compare::run(&grid, &compare::by_name, &|| bar.inc(1))?;
        all.extend(rows.into_iter().map(|r| (model, r)));
    }
    bar.finish_and_clear();
    let all = Arc::new(all);
    if let Ok(mut c) = ctx.cache.scaling.lock() {
        c.push((ctx.models, all.clone()));
    }
    Ok(all)
}

fn opt(x: Option<f64>) -> String {
    x.map_or(String::new(), |v| format!("{v:.6}"))
}

fn scaling(ctx: &Ctx<'_>, dir: &Path) -> Result<(), LabError> {
    let req = ctx.req;
    let all = scaling_rows(ctx)?;
    let mut csv = String::from(
        "c2_model,area_m,max_bs,seed,scheme,success_rate,outage_slots,bs_count,c_syn,c_conn,mean_delivery_s,energy_per_success_kj\n",
    );
    for (model, r) in all.iter() {
        let _ = writeln!(
            csv,
            "{model},{},{},{},{},{:.6},{},{},{:.6},{:.6},{},{}",
            r.area_m,
            r.max_bs,
            r.seed,
            r.deployer,
            r.success_rate,
            r.outage_slots,
            r.bs_count,
            r.c_syn,
            r.c_conn,
            opt(r.mean_delivery_s),
            opt(r.energy_per_success_kj)
        );
    }
    write(&dir.join("scaling.csv"), &csv)?;
    let mean = |model: &str, scheme: &str, area: f64, f: &dyn Fn(&Row) -> f64| -> f64 {
        let xs: Vec<f64> = all
            .iter()
            .filter(|(m, r)| *m == model && r.deployer == scheme && r.area_m == area)
            .map(|(_, r)| f(r))
            .collect();
        if xs.is_empty() {
            f64::NAN
        } else {
            xs.iter().sum::<f64>() / xs.len() as f64
        }
    };
    let metrics: [(&str, &str, &dyn Fn(&Row) -> f64); 3] = [
        ("outage_slots", "total outage slots (1 s)", &|r: &Row| {
            r.outage_slots as f64
        }),
        ("bs_count", "deployed UAV-BSs", &|r: &Row| r.bs_count as f64),
        ("success_rate", "task success rate", &|r: &Row| {
            r.success_rate
        }),
    ];
    let mut md = format!(
        "# scaling\n\n`hdnf experiment scaling --seeds {}{}`: 30 tasks, {}, the paper's five \
         configurations (3000 m with 15 stations … 5000 m with 35), every scheme on the same scenario of each seed. \
         Means over {} seeds; every run is in scaling.csv.\n",
        seeds_text(&req.seeds),
        models_flags(ctx.models),
        ctx.models.text(),
        req.seeds.len()
    );
    for (model, _) in C2_MODELS {
        let _ = writeln!(md, "\n## C2 model `{model}`\n");
        for (key, label, f) in &metrics {
            let series: Vec<Series> = SCHEMES
                .iter()
                .map(|s| Series {
                    name: s.to_string(),
                    points: AREAS_M
                        .iter()
                        .map(|&a| (a, mean(model, s, a, *f)))
                        .filter(|p| p.1.is_finite())
                        .collect(),
                    raw: vec![],
                })
                .collect();
            let title = format!(
                "{label} against the area ({model} C2){}",
                models_suffix(ctx.models)
            );
            hdnf_plot::line_chart(
                &dir.join(format!("{key}_{model}")),
                &series,
                &Labels {
                    title: &title,
                    x: "area side (m)",
                    y: label,
                },
            )?;
            let _ = writeln!(md, "![{label}]({key}_{model}.png)\n");
            let _ = writeln!(
                md,
                "| {label} | {} |",
                AREAS_M
                    .iter()
                    .map(|a| format!("{a} m"))
                    .collect::<Vec<_>>()
                    .join(" | ")
            );
            let _ = writeln!(md, "|---|{}", "---:|".repeat(AREAS_M.len()));
            for s in SCHEMES {
                let cells: Vec<String> = AREAS_M
                    .iter()
                    .map(|&a| fmt_metric(key, mean(model, s, a, *f)))
                    .collect();
                let _ = writeln!(md, "| {s} | {} |", cells.join(" | "));
            }
            md.push('\n');
        }
    }
    write(&dir.join("scaling.md"), &md)?;
    Ok(())
}

/// The metrics of `distributions`: CSV column, caption, y axis, and the value of a run (none
/// where it is undefined: no task completed).
const DIST_METRICS: [(&str, &str, &str, fn(&Row) -> Option<f64>); 4] = [
    ("success_rate", "task success rate", "success rate", |r| {
        Some(r.success_rate)
    }),
    (
        "outage_slots",
        "total outage slots",
        "outage slots (1 s each)",
        |r| Some(r.outage_slots as f64),
    ),
    (
        "mean_delivery_s",
        "mean delivery time of the successful tasks",
        "time (s)",
        |r| r.mean_delivery_s,
    ),
    (
        "energy_per_success_kj",
        "energy per successful task",
        "energy (kJ)",
        |r| r.energy_per_success_kj,
    ),
];

fn distributions(ctx: &Ctx<'_>, dir: &Path) -> Result<(), LabError> {
    let req = ctx.req;
    let all = scaling_rows(ctx)?;
    let mut csv = String::from("c2_model,area_m,seed,scheme");
    for (key, ..) in DIST_METRICS {
        let _ = write!(csv, ",{key}");
    }
    csv.push('\n');
    for (model, r) in all.iter() {
        let _ = write!(csv, "{model},{},{},{}", r.area_m, r.seed, r.deployer);
        for (.., f) in DIST_METRICS {
            let _ = write!(csv, ",{}", opt(f(r)));
        }
        csv.push('\n');
    }
    write(&dir.join("distributions.csv"), &csv)?;
    let values =
        |model: &str, scheme: &str, area: Option<f64>, f: fn(&Row) -> Option<f64>| -> Vec<f64> {
            let mut xs: Vec<f64> = all
                .iter()
                .filter(|(m, r)| {
                    *m == model && r.deployer == scheme && area.is_none_or(|a| r.area_m == a)
                })
                .filter_map(|(_, r)| f(r))
                .collect();
            xs.sort_by(f64::total_cmp);
            xs
        };
    let mut md = format!(
        "# distributions\n\n`hdnf experiment distributions --seeds {}{}`: the runs of `scaling` (30 tasks, {}, \
         the five configurations, {} seeds), as boxplots per scheme: the box spans the quartiles, the thick line is \
         the median, the whiskers reach the most extreme runs within 1.5 IQR, and every run is a dot. The mean \
         delivery time and the energy per successful task exist only for runs that completed a task; the tables \
         give how many did. Every run is in distributions.csv.\n",
        seeds_text(&req.seeds),
        models_flags(ctx.models),
        ctx.models.text(),
        req.seeds.len()
    );
    for (model, _) in C2_MODELS {
        let _ = writeln!(md, "\n## C2 model `{model}`\n");
        for (scope, area) in [("all areas", None), ("5000 m", Some(5000.0))] {
            let panels: Vec<BoxPanel> = DIST_METRICS
                .iter()
                .map(|&(_, caption, y, f)| BoxPanel {
                    title: caption.to_string(),
                    y_label: y.to_string(),
                    groups: SCHEMES
                        .iter()
                        .map(|sch| (sch.to_string(), values(model, sch, area, f)))
                        .collect(),
                })
                .collect();
            let file = format!(
                "boxplots_{model}_{}",
                if area.is_some() { "5000m" } else { "all" }
            );
            let runs = if area.is_some() {
                req.seeds.len()
            } else {
                req.seeds.len() * AREAS_M.len()
            };
            let title = format!(
                "{model} C2, {scope}: {runs} runs per scheme ({})",
                ctx.models.text().replace('`', "")
            );
            hdnf_plot::box_panels(&dir.join(&file), &title, &panels, 2)?;
            let _ = writeln!(md, "### {scope}\n\n![{model}, {scope}]({file}.png)\n");
            let _ = writeln!(
                md,
                "| scheme | {} |",
                DIST_METRICS
                    .iter()
                    .map(|m| format!("{}: median [IQR] (runs)", m.0))
                    .collect::<Vec<_>>()
                    .join(" | ")
            );
            let _ = writeln!(md, "|---|{}", "---:|".repeat(DIST_METRICS.len()));
            for sch in SCHEMES {
                let cells: Vec<String> = DIST_METRICS
                    .iter()
                    .map(|&(key, .., f)| {
                        let xs = values(model, sch, area, f);
                        let fmtv = |v: f64| {
                            if key == "success_rate" {
                                format!("{:.1} %", 100.0 * v)
                            } else {
                                format!("{v:.1}")
                            }
                        };
                        if xs.is_empty() {
                            "– (0)".to_string()
                        } else {
                            format!(
                                "{} [{}, {}] ({})",
                                fmtv(quantile(&xs, 0.5)),
                                fmtv(quantile(&xs, 0.25)),
                                fmtv(quantile(&xs, 0.75)),
                                xs.len()
                            )
                        }
                    })
                    .collect();
                let _ = writeln!(md, "| {sch} | {} |", cells.join(" | "));
            }
            md.push('\n');
        }
    }
    write(&dir.join("distributions.md"), &md)?;
    Ok(())
}

/// `models`: the experiments whose numbers depend on the interference or the energy model,
/// under each combination other than the default (whose results are the top-level ones),
/// into `OUT/INTERFERENCE-ENERGY/NAME/`, and a summary across all four.
fn models(ctx: &Ctx<'_>, dir: &Path) -> Result<(), LabError> {
    let req = ctx.req;
    for m in Models::ALL.into_iter().filter(|&m| m != Models::DEFAULT) {
        let sub = Ctx {
            req,
            models: m,
            cache: ctx.cache,
            report: ctx.report,
        };
        // The energy model changes which tasks Stage One can assign, and so the corridors a
        // deployer covers: every experiment runs under every combination.
        let names = [
            Name::Scaling,
            Name::Distributions,
            Name::SinrPhases,
            Name::Heatmaps,
            Name::Trajectories,
            Name::Weights,
        ];
        for n in names {
            run_one(&sub, n, &dir.join(m.dir()).join(n.dir()))?;
        }
    }
    // The summary: means over the areas and seeds per combination, C2 model and scheme.
    let mut rows: Vec<(Models, &'static str, &'static str, [f64; 5])> = Vec::new();
    for m in Models::ALL {
        let all = scaling_rows(&Ctx {
            req,
            models: m,
            cache: ctx.cache,
            report: ctx.report,
        })?;
        for (c2, _) in C2_MODELS {
            for sch in SCHEMES {
                let sel: Vec<&Row> = all
                    .iter()
                    .filter(|(c, r)| *c == c2 && r.deployer == sch)
                    .map(|(_, r)| r)
                    .collect();
                let mean = |f: &dyn Fn(&Row) -> Option<f64>| {
                    let xs: Vec<f64> = sel.iter().filter_map(|r| f(r)).collect();
                    if xs.is_empty() {
                        f64::NAN
                    } else {
                        xs.iter().sum::<f64>() / xs.len() as f64
                    }
                };
                rows.push((
                    m,
                    c2,
                    sch,
                    [
                        mean(&|r| Some(r.success_rate)),
                        mean(&|r| Some(r.outage_slots as f64)),
                        mean(&|r| Some(r.bs_count as f64)),
                        mean(&|r| Some(r.c_syn)),
                        mean(&|r| r.energy_per_success_kj),
                    ],
                ));
            }
        }
    }
    let cols = [
        "success_rate",
        "outage_slots",
        "bs_count",
        "c_syn",
        "energy_per_success_kj",
    ];
    let mut csv = format!(
        "interference,energy_model,c2_model,scheme,{}\n",
        cols.join(",")
    );
    for (m, c2, sch, v) in &rows {
        let _ = writeln!(
            csv,
            "{},{},{c2},{sch},{}",
            m.interference.as_str(),
            m.energy.as_str(),
            v.iter()
                .map(|x| format!("{x:.6}"))
                .collect::<Vec<_>>()
                .join(",")
        );
    }
    write(&dir.join("models.csv"), &csv)?;
    let mut md = format!(
        "# models\n\n`hdnf experiment models --seeds {}`: the experiments whose numbers depend on SPEC §3's interference \
         mode or §6's energy model, under each combination. The default (`orthogonal`, `carried_payload`) is the \
         top level of docs/results/; the others are here:\n\n",
        seeds_text(&req.seeds)
    );
    for m in Models::ALL.into_iter().filter(|&m| m != Models::DEFAULT) {
        let d = m.dir();
        let _ = writeln!(
            md,
            "- {}: [scaling]({d}/scaling/scaling.md), [distributions]({d}/distributions/distributions.md), \
             [sinr-phases]({d}/sinr-phases/sinr_phases.md), [heatmaps]({d}/heatmaps/heatmaps.md), \
             [trajectories]({d}/trajectories/trajectories.md), [weights]({d}/weights/weights.md)",
            m.text()
        );
    }
    md.push_str(
        "\nThe energy model enters the deployments too: it decides which tasks Stage One can assign, and so \
         which corridors a deployer covers. `topologies` and `training` depend on neither model.\n\nMeans over \
         the five configurations and the seeds (models.csv):\n",
    );
    for (c2, _) in C2_MODELS {
        let _ = writeln!(md, "\n## C2 model `{c2}`\n");
        for (k, col) in cols.iter().enumerate() {
            let _ = writeln!(
                md,
                "| {col} | {} |",
                Models::ALL
                    .iter()
                    .map(|m| format!("{} / {}", m.interference.as_str(), m.energy.as_str()))
                    .collect::<Vec<_>>()
                    .join(" | ")
            );
            let _ = writeln!(md, "|---|{}", "---:|".repeat(Models::ALL.len()));
            for sch in SCHEMES {
                let cells: Vec<String> = Models::ALL
                    .iter()
                    .map(|&m| {
                        rows.iter()
                            .find(|r| r.0 == m && r.1 == c2 && r.2 == sch)
                            .map_or(f64::NAN, |r| r.3[k])
                    })
                    .map(|v| {
                        if *col == "success_rate" {
                            format!("{:.1} %", 100.0 * v)
                        } else {
                            format!("{v:.2}")
                        }
                    })
                    .collect();
                let _ = writeln!(md, "| {sch} | {} |", cells.join(" | "));
            }
            md.push('\n');
        }
    }
    write(&dir.join("models.md"), &md)?;
    Ok(())
}

/// A progress bar over `total` plans (hidden with `--quiet`).
fn progress(req: &Request, label: &str, total: usize) -> indicatif::ProgressBar {
    let bar = if req.quiet {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(total as u64)
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(&format!(
            "{label} [{{bar:30}}] {{pos}}/{{len}} plans, {{elapsed}} (eta {{eta}})"
        ))
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar
}

/// Runs `f` on every job on `req.threads` threads, with a progress bar; the results come back
/// in the jobs' order, or the first error.
fn parallel<J: Sync, R: Send>(
    req: &Request,
    label: &str,
    jobs: &[J],
    f: impl Fn(&J) -> Result<R, String> + Sync,
) -> Result<Vec<R>, LabError> {
    let bar = progress(req, label, jobs.len());
    let out = crate::parallel::map(jobs, req.threads, &|| bar.inc(1), f);
    bar.finish_and_clear();
    out.into_iter()
        .collect::<Result<Vec<R>, String>>()
        .map_err(LabError::Plan)
}

/// Plans `s` with the deployer `name`.
fn plan_with(
    s: &hdnf_core::scenario::Scenario,
    name: &str,
) -> Result<hdnf_core::plan::PlanResult, String> {
    let d = compare::by_name(name)?;
    hdnf_core::plan::plan(s, d.as_ref(), &PlanOptions::default(), &mut |_| true)
        .map_err(|e| format!("{name}: {e}"))
}

fn fmt_metric(key: &str, v: f64) -> String {
    match key {
        "success_rate" => format!("{:.1} %", 100.0 * v),
        _ => format!("{v:.1}"),
    }
}

/// For a figure's title: ", co_channel, paper_linear" (nothing for the defaults).
fn models_suffix(models: Models) -> String {
    if models == Models::DEFAULT {
        String::new()
    } else {
        format!(
            ", {}, {}",
            models.interference.as_str(),
            models.energy.as_str()
        )
    }
}

/// The CLI flags that select `models` (none for the defaults).
fn models_flags(models: Models) -> String {
    if models == Models::DEFAULT {
        String::new()
    } else {
        format!(
            " --interference {} --energy-model {}",
            models.interference.as_str(),
            models.energy.as_str()
        )
    }
}

fn seeds_text(seeds: &[u64]) -> String {
    match (seeds.first(), seeds.last()) {
        (Some(a), Some(b)) if seeds.len() > 1 && seeds.windows(2).all(|w| w[1] == w[0] + 1) => {
            format!("{a}..{b}")
        }
        _ => seeds
            .iter()
            .map(|s| s.to_string())
            .collect::<Vec<_>>()
            .join(","),
    }
}

/// The thresholds of `sinr-phases`, dB.
const THRESHOLDS_DB: [f64; 6] = [14.0, 16.0, 18.0, 20.0, 22.0, 24.0];

/// The phases of SPEC §5, in the order of `coverage::SinrDb`.
const PHASES: [&str; 3] = ["terminal", "vertical", "corridor"];

fn sinr_phases(ctx: &Ctx<'_>, dir: &Path) -> Result<(), LabError> {
    use hdnf_core::generator::{GenSpec, generate};
    let req = ctx.req;
    let schemes = ["hdnf", "matd3_2d"];
    let mut jobs = Vec::new();
    for &area in &AREAS_M {
        for &seed in &req.seeds {
            for scheme in schemes {
                jobs.push((area, seed, scheme));
            }
        }
    }
    // Per phase, the fraction of samples at or above each threshold.
    type Probs = [[f64; THRESHOLDS_DB.len()]; 3];
    let probs: Vec<Probs> = parallel(req, "sinr-phases", &jobs, |&(area, seed, scheme)| {
        let mut s = generate(&GenSpec {
            area_m: area,
            tasks: 30,
            max_bs: paired_max_bs(area),
            seed,
        });
        ctx.models.apply(&mut s);
        let r = plan_with(&s, scheme).map_err(|e| format!("{area} m seed {seed}: {e}"))?;
        let ev = hdnf_core::coverage::evaluate(&s, &r.deployment.bs);
        let mut p = [[0.0; THRESHOLDS_DB.len()]; 3];
        for (k, xs) in [
            &ev.sinr_db.terminal,
            &ev.sinr_db.vertical,
            &ev.sinr_db.corridor,
        ]
        .into_iter()
        .enumerate()
        {
            for (t, &g) in THRESHOLDS_DB.iter().enumerate() {
                p[k][t] = if xs.is_empty() {
                    f64::NAN
                } else {
                    xs.iter().filter(|&&x| x >= g).count() as f64 / xs.len() as f64
                };
            }
        }
        Ok(p)
    })?;
    let results: Vec<(f64, u64, &str, Probs)> = jobs
        .iter()
        .zip(probs)
        .map(|(&(a, seed, scheme), p)| (a, seed, scheme, p))
        .collect();

    let mut csv = String::from("area_m,seed,scheme,phase,threshold_db,probability\n");
    for (area, seed, scheme, p) in &results {
        for (k, phase) in PHASES.iter().enumerate() {
            for (t, g) in THRESHOLDS_DB.iter().enumerate() {
                let _ = writeln!(csv, "{area},{seed},{scheme},{phase},{g},{:.6}", p[k][t]);
            }
        }
    }
    write(&dir.join("sinr_phases.csv"), &csv)?;
    let mean = |scheme: &str, area: Option<f64>, k: usize, t: usize| -> f64 {
        let xs: Vec<f64> = results
            .iter()
            .filter(|r| r.2 == scheme && area.is_none_or(|a| r.0 == a))
            .map(|r| r.3[k][t])
            .filter(|x| x.is_finite())
            .collect();
        if xs.is_empty() {
            f64::NAN
        } else {
            xs.iter().sum::<f64>() / xs.len() as f64
        }
    };
    let mut md = format!(
        "# sinr-phases\n\n`hdnf experiment sinr-phases --seeds {}{}`: for each scheme's planned deployment (30 tasks, \
         {}), the share of SPEC §5's samples of each flight phase whose C2 SINR (every station \
         counted, as `hdnf evaluate`) is at least the threshold. Means over {} seeds; every value is in \
         sinr_phases.csv.\n",
        seeds_text(&req.seeds),
        models_flags(ctx.models),
        ctx.models.text(),
        req.seeds.len()
    );
    for (k, phase) in PHASES.iter().enumerate() {
        let mut series = Vec::new();
        for scheme in schemes {
            for area in [3000.0, 5000.0] {
                series.push(Series {
                    name: format!("{scheme}, {area} m"),
                    points: THRESHOLDS_DB
                        .iter()
                        .enumerate()
                        .map(|(t, &g)| (g, mean(scheme, Some(area), k, t)))
                        .filter(|p| p.1.is_finite())
                        .collect(),
                    raw: vec![],
                });
            }
        }
        let title = format!(
            "{phase} phase: P(SINR ≥ threshold){}",
            models_suffix(ctx.models)
        );
        hdnf_plot::line_chart(
            &dir.join(format!("sinr_{phase}")),
            &series,
            &Labels {
                title: &title,
                x: "threshold (dB)",
                y: "C2 satisfaction probability",
            },
        )?;
        let _ = writeln!(md, "\n## {phase}\n\n![{phase}](sinr_{phase}.png)\n");
        let _ = writeln!(
            md,
            "| scheme, area | {} |",
            THRESHOLDS_DB
                .iter()
                .map(|g| format!("{g} dB"))
                .collect::<Vec<_>>()
                .join(" | ")
        );
        let _ = writeln!(md, "|---|{}", "---:|".repeat(THRESHOLDS_DB.len()));
        for scheme in schemes {
            for area in AREAS_M.iter().map(|&a| Some(a)).chain([None]) {
                let cells: Vec<String> = (0..THRESHOLDS_DB.len())
                    .map(|t| format!("{:.3}", mean(scheme, area, k, t)))
                    .collect();
                let name = area.map_or_else(
                    || format!("**{scheme}, all**"),
                    |a| format!("{scheme}, {a} m"),
                );
                let _ = writeln!(md, "| {name} | {} |", cells.join(" | "));
            }
        }
    }
    write(&dir.join("sinr_phases.md"), &md)?;
    Ok(())
}

/// The phase weights of `weights`: the simplex in steps of 0.1 (66 points).
fn weight_grid() -> Vec<[f64; 3]> {
    let mut out = Vec::new();
    for i in 0..=10u32 {
        for j in 0..=(10 - i) {
            let (t, v) = (f64::from(i) / 10.0, f64::from(j) / 10.0);
            out.push([t, v, (1.0 - t - v).max(0.0)]);
        }
    }
    out
}

fn weights(ctx: &Ctx<'_>, dir: &Path) -> Result<(), LabError> {
    use hdnf_core::generator::{GenSpec, generate};
    let req = ctx.req;
    const AREA_M: f64 = 3000.0;
    let grid = weight_grid();
    let jobs: Vec<([f64; 3], u64)> = grid
        .iter()
        .flat_map(|&w| req.seeds.iter().map(move |&seed| (w, seed)))
        .collect();
    let deployer = hdnf_core::deploy::DEFAULT_DEPLOYER;
    let metrics = parallel(req, "weights", &jobs, |&(w, seed)| {
        let mut s = generate(&GenSpec {
            area_m: AREA_M,
            tasks: 30,
            max_bs: paired_max_bs(AREA_M),
            seed,
        });
        s.weights.phase = w;
        ctx.models.apply(&mut s);
        let r = plan_with(&s, deployer).map_err(|e| format!("weights {w:?} seed {seed}: {e}"))?;
        Ok((r.metrics.c_syn, r.metrics.success_rate, r.metrics.bs_count))
    })?;
    let results: Vec<([f64; 3], u64, f64, f64, usize)> = jobs
        .iter()
        .zip(metrics)
        .map(|(&(w, seed), (c, sr, n))| (w, seed, c, sr, n))
        .collect();
    let mut csv = String::from("omega_t,omega_v,omega_c,seed,c_syn,success_rate,bs_count\n");
    for (w, seed, c, sr, n) in &results {
        let _ = writeln!(
            csv,
            "{:.1},{:.1},{:.1},{seed},{c:.6},{sr:.6},{n}",
            w[0], w[1], w[2]
        );
    }
    write(&dir.join("weights.csv"), &csv)?;
    let mean_at = |w: &[f64; 3], f: &dyn Fn(&([f64; 3], u64, f64, f64, usize)) -> f64| -> f64 {
        let xs: Vec<f64> = results
            .iter()
            .filter(|r| r.0.iter().zip(w).all(|(a, b)| (a - b).abs() < 1e-9))
            .map(f)
            .collect();
        if xs.is_empty() {
            f64::NAN
        } else {
            xs.iter().sum::<f64>() / xs.len() as f64
        }
    };
    let points: Vec<(f64, f64, f64, f64)> = grid
        .iter()
        .map(|w| (w[0], w[1], w[2], mean_at(w, &|r| r.2)))
        .filter(|p| p.3.is_finite())
        .collect();
    hdnf_plot::ternary(
        &dir.join("weights"),
        &format!(
            "c_syn of the planned deployment ({deployer}, {AREA_M} m){}",
            models_suffix(ctx.models)
        ),
        [
            "ω_t = 1 (terminal)",
            "ω_v = 1 (vertical)",
            "ω_c = 1 (corridor)",
        ],
        "c_syn",
        &points,
    )?;
    let best = points
        .iter()
        .copied()
        .fold(None::<(f64, f64, f64, f64)>, |b, p| {
            if b.is_none_or(|b| p.3 > b.3) {
                Some(p)
            } else {
                b
            }
        });
    let worst = points
        .iter()
        .copied()
        .fold(None::<(f64, f64, f64, f64)>, |b, p| {
            if b.is_none_or(|b| p.3 < b.3) {
                Some(p)
            } else {
                b
            }
        });
    let default = hdnf_core::scenario::Weights::default().phase;
    let mut md = format!(
        "# weights\n\n`hdnf experiment weights --seeds {}{}`: the default deployer (`{deployer}`) plans the {AREA_M} m \
         configuration (30 tasks, 15 stations, {}) with the phase weights (ω_t, ω_v, ω_c) of eq. 25 on a 0.1 grid of \
         the simplex (66 points), and the plot shows the mean c_syn of its deployment over {} seeds. The weights \
         enter c_syn directly and the pruning of Algorithm 3 (which keeps c_syn within ε). Every run is in \
         weights.csv.\n\n![weights](weights.png)\n\n",
        seeds_text(&req.seeds),
        models_flags(ctx.models),
        ctx.models.text(),
        req.seeds.len()
    );
    for (name, p) in [("highest", best), ("lowest", worst)] {
        if let Some(p) = p {
            let _ = writeln!(
                md,
                "- {name} c_syn: {:.3} at (ω_t, ω_v, ω_c) = ({:.1}, {:.1}, {:.1})",
                p.3, p.0, p.1, p.2
            );
        }
    }
    let _ = writeln!(
        md,
        "- SPEC's default weights ({:.1}, {:.1}, {:.1}): c_syn {:.3}, success rate {:.1} %, {:.1} stations",
        default[0],
        default[1],
        default[2],
        mean_at(&default, &|r| r.2),
        100.0 * mean_at(&default, &|r| r.3),
        mean_at(&default, &|r| r.4 as f64)
    );
    write(&dir.join("weights.md"), &md)?;
    Ok(())
}

/// One backbone graph of `topologies`: a name, node positions (node 0 the depot) and edges.
fn topology_graphs() -> Vec<(&'static str, Vec<(f64, f64)>, Vec<(usize, usize)>)> {
    // Seven nodes: the depot and six stations.
    let chain: Vec<(f64, f64)> = (0..7).map(|i| (i as f64, 0.0)).collect();
    let tree = vec![
        (0.0, 0.0),
        (-2.0, -1.0),
        (0.0, -1.0),
        (2.0, -1.0),
        (-3.0, -2.0),
        (-1.0, -2.0),
        (2.0, -2.0),
    ];
    // A ring of six stations with its three diameters, the depot below linked to the three
    // nearest.
    let mesh: Vec<(f64, f64)> = (0..7)
        .map(|i| {
            if i == 0 {
                (0.0, -3.2)
            } else {
                let a = (30.0 + 60.0 * (i - 1) as f64).to_radians();
                (2.0 * a.cos(), 2.0 * a.sin())
            }
        })
        .collect();
    let mut mesh_edges: Vec<(usize, usize)> = vec![(0, 4), (0, 5), (0, 6)];
    mesh_edges.extend((1..7).map(|i| (i, if i == 6 { 1 } else { i + 1 })));
    mesh_edges.extend([(1, 4), (2, 5), (3, 6)]);
    vec![
        ("chain", chain, (0..6).map(|i| (i, i + 1)).collect()),
        (
            "tree",
            tree,
            vec![(0, 1), (0, 2), (0, 3), (1, 4), (1, 5), (3, 6)],
        ),
        ("mesh", mesh, mesh_edges),
    ]
}

fn topologies(dir: &Path) -> Result<(), LabError> {
    let lambda_req = hdnf_core::scenario::Weights::default().lambda_req;
    let mut csv = String::from("topology,nodes,edges,lambda2,c_conn\n");
    let mut panels = Vec::new();
    let mut md = String::from(
        "# topologies\n\n`hdnf experiment topologies`: three backhaul graphs of the depot and six stations, with the \
         algebraic connectivity λ2 of their Laplacian (`hdnf_core::backhaul::lambda2`) and C_conn = min(λ2 / λ_req, 1) \
         (SPEC §4).\n\n| topology | nodes | edges | λ2 | C_conn |\n|---|---:|---:|---:|---:|\n",
    );
    for (name, nodes, edges) in topology_graphs() {
        let n = nodes.len();
        let mut adj = vec![vec![false; n]; n];
        for &(i, j) in &edges {
            adj[i][j] = true;
            adj[j][i] = true;
        }
        let l2 = hdnf_core::backhaul::lambda2(&adj);
        let c_conn = (l2.max(0.0) / lambda_req).min(1.0);
        let _ = writeln!(csv, "{name},{n},{},{l2:.6},{c_conn:.6}", edges.len());
        let _ = writeln!(
            md,
            "| {name} | {n} | {} | {l2:.3} | {c_conn:.3} |",
            edges.len()
        );
        panels.push(GraphPanel {
            title: format!("{name}: λ2 = {l2:.3}"),
            nodes,
            edges,
        });
    }
    md.push_str("\n![topologies](topologies.png)\n");
    hdnf_plot::graph_panels(
        &dir.join("topologies"),
        "backhaul topologies (square: the depot)",
        &panels,
    )?;
    write(&dir.join("topologies.csv"), &csv)?;
    write(&dir.join("topologies.md"), &md)?;
    Ok(())
}
