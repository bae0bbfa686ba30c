//! `hdnf compare` and `hdnf experiment`: their arguments, over `hdnf-lab`.

use std::path::PathBuf;

use anyhow::Context;
use hdnf_core::deploy::PruneRule;
use hdnf_core::generator::GenSpec;
use hdnf_core::plan;
use hdnf_core::scenario::{EnergyModel, Interference};
use hdnf_lab::{compare, experiment};

use crate::cli::{CliError, flag_error};
use crate::policy_file::deployer_or_file;

/// Seeds, as `0..9` (inclusive), `4` or `1,2,3`.
#[derive(Debug, Clone)]
pub struct Seeds(pub Vec<u64>);

impl std::str::FromStr for Seeds {
    type Err = String;

    fn from_str(text: &str) -> Result<Seeds, String> {
        let bad = || format!("`{text}` is not a seed list (e.g. 0..9, 5, or 1,2,3)");
        let seeds: Vec<u64> = if let Some((a, b)) = text.split_once("..") {
            let (a, b): (u64, u64) = (
                a.trim().parse().map_err(|_| bad())?,
                b.trim().parse().map_err(|_| bad())?,
            );
            if b < a || b - a >= 1000 {
                return Err(bad());
            }
            (a..=b).collect()
        } else {
            text.split(',')
                .map(|p| p.trim().parse().map_err(|_| bad()))
                .collect::<Result<_, _>>()?
        };
        if seeds.is_empty() || seeds.len() > 1000 {
            Err(bad())
        } else {
            Ok(Seeds(seeds))
        }
    }
}

/// Worker threads: the given number, or every core.
fn threads(t: Option<usize>) -> Result<usize, CliError> {
    match t {
        Some(0) => Err(CliError::Input("--threads: must be at least 1".into())),
        Some(t) => Ok(t.min(256)),
        None => Ok(std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)),
    }
}

#[derive(Debug, Clone, clap::Args)]
pub struct CompareArgs {
    /// Seeds, as `0..9` (inclusive), `4` or `1,2,3`.
    #[arg(long, default_value = "0..9")]
    seeds: Seeds,
    /// Deployers, comma-separated (names, or paths to `.onnx` policies).
    #[arg(long, value_delimiter = ',', default_value = "grid,greedy3d,mincover")]
    deployers: Vec<String>,
    /// Interference modes, comma-separated (`orthogonal`, `co_channel`).
    #[arg(long, value_delimiter = ',', default_value = "orthogonal,co_channel")]
    interference: Vec<Interference>,
    /// Area sides in m, comma-separated; `max_bs` is paired (15 at 3000 m … 35 at 5000 m).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "3000,3500,4000,4500,5000"
    )]
    areas: Vec<f64>,
    /// Tasks per scenario.
    #[arg(long, default_value_t = 30)]
    tasks: usize,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Also write every run as CSV here (and the machine beside it, `NAME.machine.json`).
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Most Stage One re-plans per plan (0 to 8).
    #[arg(long, default_value_t = plan::MAX_REPLANS)]
    max_replans: usize,
    /// Count every station as a C2 source, linked to the depot or not
    /// (`radio.c2_end_to_end = false`: the paper's link-level model, SPEC §11).
    #[arg(long)]
    link_level_c2: bool,
    /// The pruning rule after deployment (SPEC §9).
    #[arg(long, value_enum, default_value_t = PruneRule::default())]
    prune: PruneRule,
    /// Run the plans as jobs of this planning service (`http://host:port`, `hdnf serve`)
    /// instead of here: the same CSV, with the work spread over its replicas. Deployers by name.
    #[arg(long)]
    server: Option<String>,
    /// The service's bearer token, from the first line of this file (`hdnf serve
    /// --auth-token-file`).
    #[arg(long, requires = "server")]
    token_file: Option<PathBuf>,
}

/// The planning service of `--server`, with the token of `--token-file`.
fn remote(
    server: Option<&str>,
    token_file: Option<&std::path::Path>,
) -> Result<Option<hdnf_lab::remote::Remote>, CliError> {
    let Some(url) = server else { return Ok(None) };
    let token = match token_file {
        Some(p) => Some(
            std::fs::read_to_string(p)
                .map_err(|e| CliError::Input(format!("--token-file: {}: {e}", p.display())))?
                .lines()
                .next()
                .unwrap_or("")
                .trim()
                .to_string(),
        ),
        None => None,
    };
    hdnf_lab::remote::Remote::new(url, token)
        .map(Some)
        .map_err(|e| CliError::Input(format!("--server: {e}")))
}

pub fn compare(a: CompareArgs) -> Result<(), CliError> {
    let options = plan::PlanOptions {
        max_replans: a.max_replans,
        prune: a.prune,
        ..Default::default()
    };
    options.validate().map_err(|e| flag_error(&e))?;
    let server = remote(a.server.as_deref(), a.token_file.as_deref())?;
    for d in &a.deployers {
        if server.is_some() {
            if d.ends_with(".onnx") {
                return Err(CliError::Input(format!(
                    "--deployers: {d}: a policy file runs only here; with --server, give the service's deployer names"
                )));
            }
            continue;
        }
        deployer_or_file(d).map_err(|e| CliError::Input(format!("--deployers: {e}")))?;
    }
    let mut configs = Vec::new();
    for &area in &a.areas {
        let spec = GenSpec {
            tasks: a.tasks,
            ..GenSpec::paper(area)
        };
        spec.validate().map_err(|e| {
            let f = &e[0];
            CliError::Input(format!(
                "--{}: {}",
                if f.path == "area_m" { "areas" } else { &f.path },
                f.message
            ))
        })?;
        configs.push((spec.area_m, spec.max_bs));
    }
    let grid = compare::Grid {
        configs,
        seeds: a.seeds.0,
        tasks: a.tasks,
        deployers: a.deployers,
        modes: a.interference,
        threads: threads(a.threads)?,
        options,
        c2_end_to_end: !a.link_level_c2,
        energy_model: EnergyModel::default(),
        server,
    };
    let rows = compare::run(&grid, &deployer_or_file, &|| {})?;
    if let Some(path) = a.csv {
        std::fs::write(&path, compare::csv(&rows))
            .with_context(|| format!("writing {}", path.display()))?;
        let sidecar = path.with_extension("machine.json");
        hdnf_lab::machine::write(&sidecar)
            .with_context(|| format!("writing {}", sidecar.display()))?;
    }
    print!("{}", compare::markdown(&rows));
    Ok(())
}

#[derive(Debug, Clone, clap::Args)]
pub struct ExperimentArgs {
    /// Which one (`all`: each into OUT/NAME/).
    #[arg(value_enum)]
    name: experiment::Name,
    /// Seeds, as `0..9` (inclusive), `4` or `1,2,3`.
    #[arg(long, default_value = "0..9")]
    seeds: Seeds,
    /// Output directory (default: docs/results/NAME, or docs/results for `all`).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Interference mode of every scenario (SPEC §3): `orthogonal` or `co_channel`.
    #[arg(long, default_value = "orthogonal")]
    interference: Interference,
    /// Energy model of every scenario (SPEC §6): `carried_payload` or `paper_linear`.
    #[arg(long, default_value = "carried_payload")]
    energy_model: EnergyModel,
    /// Run the plans as jobs of this planning service (`http://host:port`, `hdnf serve`)
    /// instead of here: the same CSVs and figures, the work spread over its replicas.
    #[arg(long)]
    server: Option<String>,
    /// The service's bearer token, from the first line of this file.
    #[arg(long, requires = "server")]
    token_file: Option<PathBuf>,
}

pub fn experiment(a: ExperimentArgs) -> Result<(), CliError> {
    let server = remote(a.server.as_deref(), a.token_file.as_deref())?;
    let models = experiment::Models {
        interference: a.interference,
        energy: a.energy_model,
    };
    let out = a.out.unwrap_or_else(|| {
        let base = PathBuf::from("docs/results");
        let base = if models == experiment::Models::DEFAULT {
            base
        } else {
            base.join("models").join(models.dir())
        };
        if a.name == experiment::Name::All {
            base
        } else {
            base.join(a.name.dir())
        }
    });
    let req = experiment::Request {
        name: a.name,
        seeds: a.seeds.0,
        out,
        threads: threads(a.threads)?,
        quiet: a.quiet,
        models,
        server,
    };
    experiment::run(&req, &|line| eprintln!("{line}"))?;
    Ok(())
}
