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
mod phases;
mod scaling;
mod topologies;

use phases::{sinr_phases, weights};
use scaling::{C2_MODELS, distributions, models, scaling};
use topologies::topologies;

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

/// The schemes every comparison runs, in the paper's order, then the non-learned optimisers.
pub const SCHEMES: [&str; 8] = [
    "hdnf",
    "matd3_2d",
    "maddpg",
    "grid",
    "hdnf_no_per",
    "hdnf_no_backbone",
    "greedy3d",
    "mincover",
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
    /// Run the plans as jobs of this planning service instead of here (`hdnf experiment
    /// --server`): the same results, the work spread over its replicas.
    pub server: Option<crate::remote::Remote>,
}

/// Every run of `scaling` under one model combination, with its C2 model.
type ScalingRuns = Arc<Vec<(&'static str, Row)>>;

/// The runs of `scaling` per model combination, shared with `distributions` and `models` so
/// that `all` plans each of them once.
#[derive(Default)]
struct Cache {
    scaling: Mutex<Vec<(Models, ScalingRuns)>>,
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

/// Plans `s` with the deployer `name`: here, or on the request's planning service.
fn plan_with(
    req: &Request,
    s: &hdnf_core::scenario::Scenario,
    name: &str,
) -> Result<hdnf_core::plan::PlanResult, String> {
    if let Some(remote) = &req.server {
        return remote
            .plan(s, name, &PlanOptions::default())
            .map_err(|e| format!("{name}: {e}"));
    }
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
