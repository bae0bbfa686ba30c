//! The subcommands of `hdnf`: arguments, and the calls they make. Every limit is checked where
//! its rule lives (`PlanOptions::validate`, `GenSpec::validate`, …); this file only names the
//! flag.

use std::path::{Path, PathBuf};

use anyhow::Context;
use clap::{Parser, Subcommand};
use hdnf_core::deploy::PruneRule;
use hdnf_core::generator::{self, GenSpec};
use hdnf_core::plan::{self, PlanOptions};
use hdnf_core::scenario::{Deployment, FieldError, InputError, Scenario};
use hdnf_core::{coverage, deploy};
use hdnf_policy::registry;

use crate::policy_file::deployer_or_file;

/// Emergency UAV delivery planner: the HDNF pipeline from the command line.
#[derive(Parser, Debug)]
#[command(name = "hdnf", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub cmd: Cmd,
}

/// The Stage One options of `plan` (and the defaults of `compare`).
#[derive(Debug, Clone, clap::Args)]
pub struct PlanArgs {
    /// The paper's strict Stage One: fail the whole plan if any task cannot be assigned.
    #[arg(long)]
    strict: bool,
    /// Pure sequential insertion in Stage One, without local search.
    #[arg(long)]
    no_local_search: bool,
    /// Share of the battery Stage One keeps in reserve for the flown path's 3D overhead.
    #[arg(long, default_value_t = plan::DEFAULT_ENERGY_RESERVE)]
    energy_reserve: f64,
    /// Most Stage One re-plans when the flown path fails tasks on energy or time (0 to 8).
    #[arg(long, default_value_t = plan::MAX_REPLANS)]
    max_replans: usize,
    /// The pruning rule after deployment (SPEC §9).
    #[arg(long, value_enum, default_value_t = PruneRule::default())]
    prune: PruneRule,
}

impl PlanArgs {
    /// The options, checked (the error names the flag).
    fn options(&self) -> Result<PlanOptions, CliError> {
        let o = PlanOptions {
            strict: self.strict,
            local_search: !self.no_local_search,
            energy_reserve: self.energy_reserve,
            max_replans: self.max_replans,
            prune: self.prune,
        };
        o.validate().map_err(|e| flag_error(&e))?;
        Ok(o)
    }
}

#[derive(Subcommand, Debug)]
pub enum Cmd {
    /// Print a seeded scenario (SPEC §7) as JSON.
    Scenario {
        /// Side of the square area, m.
        #[arg(long, default_value_t = 3000.0)]
        area: f64,
        /// Number of tasks.
        #[arg(long, default_value_t = 30)]
        tasks: usize,
        /// Most UAV base stations (default: paired with the area, 15 at 3000 m … 35 at 5000 m).
        #[arg(long)]
        max_bs: Option<usize>,
        /// Seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
    },
    /// Evaluate a deployment: the multi-layer C2 metrics of SPEC §5 and §12, as JSON.
    Evaluate {
        /// Scenario JSON file.
        #[arg(long)]
        scenario: PathBuf,
        /// Deployment JSON file (`{"bs": [[x, y, h], ...]}`).
        #[arg(long)]
        deployment: PathBuf,
    },
    /// Run the whole pipeline: Stage One, deployment, pruning, A*, mission simulation.
    Plan {
        /// Scenario JSON file (or use --example).
        #[arg(long, required_unless_present = "example")]
        scenario: Option<PathBuf>,
        /// Use the embedded default scenario (3000 m, 30 tasks, 15 stations, seed 0).
        #[arg(long, conflicts_with = "scenario")]
        example: bool,
        /// Deployer: see `hdnf deployers`, or a path to an `.onnx` policy.
        #[arg(long, default_value = deploy::DEFAULT_DEPLOYER)]
        deployer: String,
        /// Write the result JSON here instead of stdout.
        #[arg(long)]
        out: Option<PathBuf>,
        #[command(flatten)]
        options: PlanArgs,
        /// Also write the mission recording for the Rerun viewer here (`.rrd`).
        #[arg(long)]
        rrd: Option<PathBuf>,
        /// Also write the plan as GeoJSON here (RFC 7946, WGS 84; the scenario needs `geo_origin`).
        #[arg(long)]
        geojson: Option<PathBuf>,
        /// Also write one QGroundControl mission per vehicle into this folder
        /// (`delivery-K.plan`, `station-K.plan`; the scenario needs `geo_origin`).
        #[arg(long)]
        qgc: Option<PathBuf>,
        /// Print a readable summary (to stdout) instead of the JSON.
        #[arg(long)]
        summary: bool,
    },
    /// Solve a Solomon VRPTW instance with the Stage One solver.
    Vrptw {
        /// Solomon instance file.
        file: PathBuf,
        /// Fleet size (default: the file's).
        #[arg(long)]
        fleet: Option<usize>,
        /// Pure sequential insertion, without local search.
        #[arg(long)]
        no_local_search: bool,
        /// Seed of the local search.
        #[arg(long, default_value_t = 0)]
        seed: u64,
    },
    /// Compare deployers: `plan` over area sizes × seeds × interference modes, mean metrics as
    /// a Markdown table.
    #[cfg(feature = "lab")]
    Compare(crate::lab::CompareArgs),
    /// Regenerate one of the paper's Section V evaluations (docs/REPRODUCTION.md): its CSV,
    /// its figures (PNG and SVG) and a Markdown summary.
    #[cfg(feature = "lab")]
    Experiment(crate::lab::ExperimentArgs),
    /// Serve the HTTP API and the UI from one origin.
    Serve {
        /// Address to listen on.
        #[arg(long, default_value = "127.0.0.1:8080")]
        addr: std::net::SocketAddr,
        /// Directory of the embedded job store (redb; created if missing), when no `--store`
        /// is given.
        #[arg(long, default_value = "data")]
        data: PathBuf,
        /// A PostgreSQL job store shared by replicas, as `postgres://user@host:port/db` (in
        /// place of `--data`; docs/DEPLOY.md). Builds without the `postgres` feature refuse it.
        #[arg(long)]
        store: Option<String>,
        /// With `--store`: how long a replica's claim on a running job holds without a
        /// heartbeat before another replica runs the job again, s.
        #[arg(long, default_value_t = 10.0)]
        lease_s: f64,
        /// The built UI (default: `static/` of this checkout).
        #[arg(long = "static")]
        static_dir: Option<PathBuf>,
        /// Plan workers (default: all cores); at most this many plans run at once.
        #[arg(long)]
        workers: Option<usize>,
        /// Most jobs waiting; past it a submission gets 429 with Retry-After.
        #[arg(long, default_value_t = 64)]
        max_queue: usize,
        /// Time limit of one plan, s.
        #[arg(long, default_value_t = 120.0)]
        job_timeout_s: f64,
        /// On SIGINT/SIGTERM, how long running plans may finish before they are stopped and
        /// left queued for the next start, s.
        #[arg(long, default_value_t = 10.0)]
        grace_s: f64,
        /// Delete finished jobs (record, result, events) this many days after they finished
        /// (default: keep them).
        #[arg(long)]
        keep_jobs_days: Option<f64>,
        /// The host names a request's `Host` may carry, comma-separated (`*`: any). Default:
        /// on a loopback address `localhost`, 127.0.0.1 and ::1 (against DNS rebinding);
        /// elsewhere any.
        #[arg(long, value_delimiter = ',')]
        allowed_hosts: Option<Vec<String>>,
        /// An origin that browsers may call the API from (CORS), as `https://ops.example:8443`;
        /// repeatable. Default: none (the page is served from the same origin).
        #[arg(long = "cors-origin")]
        cors_origins: Vec<String>,
        /// A file whose first line is the token every API call must bring (`Authorization:
        /// Bearer TOKEN`; the page asks for it once and keeps it in a cookie). Default: none.
        #[arg(long)]
        auth_token_file: Option<PathBuf>,
        /// How the log lines are written (`json`: one object per line).
        #[arg(long, value_enum, default_value_t = crate::serve::LogFormat::Text)]
        log_format: crate::serve::LogFormat,
    },
    /// List the deployers.
    Deployers,
    /// Print the scenario a GeoJSON FeatureCollection describes (the area as a Polygon, the
    /// depot and the tasks as Points; docs/FIELD.md), as JSON.
    ImportGeojson {
        /// GeoJSON file.
        file: PathBuf,
    },
    /// Train a learned deployer (paper Algorithm 2) on the CPU and export it to ONNX.
    #[cfg(feature = "lab")]
    Train(crate::train::TrainArgs),
    /// Draw the training figures (reward per episode, training time) from the CSV logs.
    #[cfg(feature = "lab")]
    TrainFigures {
        /// Directory with the NAME.csv logs.
        #[arg(long, default_value = "models")]
        logs: PathBuf,
        /// Output directory (PNG and SVG).
        #[arg(long, default_value = "docs/results/training")]
        out: PathBuf,
    },
}

/// How a command failed: bad input (exit 2) or anything else (exit 1).
#[derive(Debug)]
pub enum CliError {
    /// One line naming the offending field or file.
    Input(String),
    /// Not the user's fault.
    Other(anyhow::Error),
}

impl From<anyhow::Error> for CliError {
    fn from(e: anyhow::Error) -> Self {
        CliError::Other(e)
    }
}

#[cfg(feature = "lab")]
impl From<hdnf_lab::LabError> for CliError {
    fn from(e: hdnf_lab::LabError) -> Self {
        match e {
            hdnf_lab::LabError::Input(m) => CliError::Input(m),
            other => CliError::Other(anyhow::anyhow!(other)),
        }
    }
}

/// The first of a domain check's errors, its field named as the flag (`max_replans` →
/// `--max-replans`).
pub fn flag_error(errors: &[FieldError]) -> CliError {
    let first = errors
        .first()
        .map(|f| format!("--{}: {}", f.path.replace('_', "-"), f.message))
        .unwrap_or_else(|| "invalid arguments".into());
    CliError::Input(first)
}

fn input_err(what: &str, e: InputError) -> CliError {
    let first = e.errors.first().map(|f| f.to_string()).unwrap_or_default();
    let more = if e.errors.len() > 1 {
        format!(" (and {} more)", e.errors.len() - 1)
    } else {
        String::new()
    };
    let first = first.replace('\n', " ");
    CliError::Input(format!("{what}: {first}{more}"))
}

pub fn read(flag: &str, path: &Path) -> Result<String, CliError> {
    let meta = std::fs::metadata(path)
        .map_err(|e| CliError::Input(format!("{flag}: cannot read {}: {e}", path.display())))?;
    if meta.len() > hdnf_core::scenario::limits::MAX_JSON_BYTES as u64 * 4 {
        return Err(CliError::Input(format!(
            "{flag}: {} is too large ({} bytes)",
            path.display(),
            meta.len()
        )));
    }
    std::fs::read_to_string(path)
        .map_err(|e| CliError::Input(format!("{flag}: cannot read {}: {e}", path.display())))
}

fn load_scenario(path: &Path) -> Result<Scenario, CliError> {
    let text = read("--scenario", path)?;
    Scenario::from_json(&text).map_err(|e| input_err("scenario", e))
}

fn print_json<T: serde::Serialize>(v: &T) -> Result<(), CliError> {
    let s = serde_json::to_string(v).context("serialising the result")?;
    println!("{s}");
    Ok(())
}

/// The policy kernels of `HDNF_POLICY_KERNELS` (`portable`, the default, or `native`: see
/// `hdnf_policy::kernels`), fixed before any policy loads.
fn select_policy_kernels() -> Result<(), CliError> {
    use hdnf_policy::kernels::{self, Kernels};
    let k = match std::env::var("HDNF_POLICY_KERNELS") {
        Err(_) => Kernels::Portable,
        Ok(v) => v
            .parse::<Kernels>()
            .map_err(|e| CliError::Input(format!("HDNF_POLICY_KERNELS: {e}")))?,
    };
    kernels::select(k)
        .map(|_| ())
        .map_err(|e| CliError::Input(format!("HDNF_POLICY_KERNELS: {e}")))
}

/// Runs one subcommand.
pub fn run(cli: Cli) -> Result<(), CliError> {
    select_policy_kernels()?;
    match cli.cmd {
        Cmd::Scenario {
            area,
            tasks,
            max_bs,
            seed,
        } => {
            let spec = GenSpec {
                area_m: area,
                tasks,
                max_bs: max_bs.unwrap_or_else(|| generator::paired_max_bs(area)),
                seed,
            };
            spec.validate().map_err(|e| {
                // The flags are `--area` and `--tasks`, and `--max-bs`.
                let e: Vec<FieldError> = e
                    .into_iter()
                    .map(|f| FieldError {
                        path: if f.path == "area_m" {
                            "area".into()
                        } else {
                            f.path
                        },
                        ..f
                    })
                    .collect();
                flag_error(&e)
            })?;
            let text = serde_json::to_string_pretty(&generator::generate(&spec))
                .context("serialising the scenario")?;
            println!("{text}");
            Ok(())
        }
        Cmd::Evaluate {
            scenario,
            deployment,
        } => {
            let s = load_scenario(&scenario)?;
            let text = read("--deployment", &deployment)?;
            let d = Deployment::from_json(&text, &s).map_err(|e| input_err("deployment", e))?;
            print_json(&coverage::evaluate(&s, &d.bs))
        }
        Cmd::Plan {
            scenario,
            example: _,
            deployer,
            out,
            options,
            rrd,
            geojson,
            qgc,
            summary,
        } => {
            let opts = options.options()?;
            let s = match &scenario {
                Some(p) => load_scenario(p)?,
                None => plan::example_scenario(),
            };
            for (flag, wanted) in [("--geojson", geojson.is_some()), ("--qgc", qgc.is_some())] {
                if wanted {
                    hdnf_geo::georef(&s)
                        .map_err(|e| CliError::Input(format!("{flag}: scenario: {e}")))?;
                }
            }
            let dep = deployer_or_file(&deployer)
                .map_err(|e| CliError::Input(format!("--deployer: {e}")))?;
            let mut snapshots: Vec<Vec<[f64; 3]>> = Vec::new();
            let mut keep = |ev: plan::PlanEvent| {
                if let plan::PlanEvent::DeploySnapshot { bs, .. } = ev {
                    snapshots.push(bs);
                }
                true
            };
            let result = match plan::plan(&s, dep.as_ref(), &opts, &mut keep) {
                Ok(r) => r,
                Err(plan::PlanError::Infeasible { task_id, reason }) => {
                    return Err(CliError::Input(format!(
                        "scenario: tasks with id {task_id} cannot be assigned ({reason}); strict Stage One fails the whole plan"
                    )));
                }
                Err(e) => return Err(CliError::Other(anyhow::anyhow!(e))),
            };
            if let Some(path) = &out {
                let text = serde_json::to_string_pretty(&result).context("serialising the plan")?;
                std::fs::write(path, text)
                    .with_context(|| format!("writing {}", path.display()))?;
            }
            if let Some(path) = &rrd {
                hdnf_rrd::save(path, &s, &result, &snapshots)
                    .with_context(|| format!("writing {}", path.display()))?;
            }
            if let Some(path) = &geojson {
                let fc = hdnf_geo::plan_geojson(&s, &result)
                    .map_err(|e| CliError::Input(format!("--geojson: scenario: {e}")))?;
                let text = serde_json::to_string_pretty(&fc).context("serialising the GeoJSON")?;
                std::fs::write(path, text)
                    .with_context(|| format!("writing {}", path.display()))?;
            }
            if let Some(dir) = &qgc {
                let plans = hdnf_geo::qgc_plans(&s, &result)
                    .map_err(|e| CliError::Input(format!("--qgc: scenario: {e}")))?;
                std::fs::create_dir_all(dir)
                    .with_context(|| format!("creating {}", dir.display()))?;
                for (name, plan) in plans {
                    let path = dir.join(name);
                    let text =
                        serde_json::to_string_pretty(&plan).context("serialising a mission")?;
                    std::fs::write(&path, text)
                        .with_context(|| format!("writing {}", path.display()))?;
                }
            }
            if summary || out.is_some() {
                print!("{}", plan::summary(&s, &result));
            } else {
                print_json(&result)?;
            }
            Ok(())
        }
        Cmd::Vrptw {
            file,
            fleet,
            no_local_search,
            seed,
        } => vrptw(&file, fleet, no_local_search, seed),
        #[cfg(feature = "lab")]
        Cmd::Compare(args) => crate::lab::compare(args),
        #[cfg(feature = "lab")]
        Cmd::Experiment(args) => crate::lab::experiment(args),
        Cmd::Serve {
            addr,
            data,
            store,
            lease_s,
            static_dir,
            workers,
            max_queue,
            job_timeout_s,
            grace_s,
            keep_jobs_days,
            log_format,
            allowed_hosts,
            cors_origins,
            auth_token_file,
        } => {
            let workers = workers.unwrap_or_else(|| {
                std::thread::available_parallelism()
                    .map(|n| n.get())
                    .unwrap_or(1)
            });
            if !(1..=256).contains(&workers) {
                return Err(CliError::Input(format!(
                    "--workers: {workers} is outside [1, 256]"
                )));
            }
            if !(1..=100_000).contains(&max_queue) {
                return Err(CliError::Input(format!(
                    "--max-queue: {max_queue} is outside [1, 100000]"
                )));
            }
            if !(job_timeout_s.is_finite() && (0.1..=86_400.0).contains(&job_timeout_s)) {
                return Err(CliError::Input(format!(
                    "--job-timeout-s: {job_timeout_s} is outside [0.1, 86400]"
                )));
            }
            if !(grace_s.is_finite() && (0.0..=3600.0).contains(&grace_s)) {
                return Err(CliError::Input(format!(
                    "--grace-s: {grace_s} is outside [0, 3600]"
                )));
            }
            if !(lease_s.is_finite() && (1.0..=3600.0).contains(&lease_s)) {
                return Err(CliError::Input(format!(
                    "--lease-s: {lease_s} is outside [1, 3600]"
                )));
            }
            if let Some(url) = &store
                && !(url.starts_with("postgres://") || url.starts_with("postgresql://"))
            {
                return Err(CliError::Input(format!(
                    "--store: `{url}` is not a postgres:// URL (the embedded store is chosen \
                     with --data)"
                )));
            }
            if let Some(d) = keep_jobs_days
                && !(d.is_finite() && (0.0..=36_500.0).contains(&d))
            {
                return Err(CliError::Input(format!(
                    "--keep-jobs-days: {d} is outside [0, 36500]"
                )));
            }
            let mut access = hdnf_http::Access::default_for(addr.ip());
            if let Some(hosts) = allowed_hosts {
                access.allowed_hosts = if hosts.iter().any(|h| h == "*") {
                    None
                } else {
                    Some(hosts)
                };
            }
            for o in &cors_origins {
                // An origin is sent back as a header value: visible ASCII only.
                let ok = (o.starts_with("http://") || o.starts_with("https://"))
                    && o.bytes().all(|b| b.is_ascii_graphic());
                if !ok {
                    return Err(CliError::Input(format!(
                        "--cors-origin: {o:?} is not an origin (scheme://host[:port])"
                    )));
                }
            }
            access.cors_origins = cors_origins;
            if let Some(path) = &auth_token_file {
                let text = std::fs::read_to_string(path).map_err(|e| {
                    CliError::Input(format!("--auth-token-file: {}: {e}", path.display()))
                })?;
                let token = text.lines().next().unwrap_or("").trim().to_string();
                // A cookie value and a header value: visible ASCII, no separators.
                let ok = token.len() >= 16
                    && token
                        .bytes()
                        .all(|b| b.is_ascii_graphic() && b != b';' && b != b',');
                if !ok {
                    return Err(CliError::Input(format!(
                        "--auth-token-file: {}: the first line must be a token of at least 16 \
                         visible ASCII characters (no ';' or ',')",
                        path.display()
                    )));
                }
                access.auth_token = Some(token);
            }
            let static_dir = static_dir.unwrap_or_else(default_static_dir);
            let cfg = hdnf_http::jobs::Config {
                workers,
                max_queue,
                job_timeout: std::time::Duration::from_secs_f64(job_timeout_s),
                keep_finished: keep_jobs_days
                    .map(|d| std::time::Duration::from_secs_f64(d * 86_400.0)),
                lease: std::time::Duration::from_secs_f64(lease_s),
            };
            let store = match store {
                Some(url) => crate::serve::StoreAt::Postgres(url),
                None => crate::serve::StoreAt::Dir(data),
            };
            crate::serve::serve(
                addr,
                &store,
                static_dir,
                cfg,
                std::time::Duration::from_secs_f64(grace_s),
                log_format,
                access,
            )
        }
        #[cfg(feature = "lab")]
        Cmd::Train(args) => crate::train::train(&args),
        #[cfg(feature = "lab")]
        Cmd::TrainFigures { logs, out } => {
            hdnf_lab::training::figures(&logs, &out)?;
            println!(
                "wrote the training figures (.png, .svg) and training.csv into {}",
                out.display()
            );
            Ok(())
        }
        Cmd::ImportGeojson { file } => {
            let text = read("FILE", &file)?;
            let s = hdnf_geo::scenario_from_geojson(&text)
                .map_err(|e| CliError::Input(format!("{}: {e}", file.display())))?;
            println!(
                "{}",
                serde_json::to_string_pretty(&s).context("serialising the scenario")?
            );
            Ok(())
        }
        Cmd::Deployers => {
            for (name, kind) in registry::names() {
                let marker = if name == deploy::DEFAULT_DEPLOYER {
                    " (default)"
                } else {
                    ""
                };
                let summary = registry::deployer(&name).map(|d| d.summary().to_string());
                println!("{name}\t{kind}{marker}\t{}", summary.unwrap_or_default());
            }
            for name in registry::untrained_names() {
                println!(
                    "{name}\tuntrained policy (the initial weights of its training run)\t{}",
                    hdnf_policy::summary(&name)
                );
            }
            Ok(())
        }
    }
}

fn vrptw(
    file: &Path,
    fleet: Option<usize>,
    no_local_search: bool,
    seed: u64,
) -> Result<(), CliError> {
    let text = read("FILE", file)?;
    let mut inst = hdnf_vrp::solomon::parse(&text)
        .map_err(|e| CliError::Input(format!("{}: {e}", file.display())))?;
    if let Some(n) = fleet {
        if n == 0 || n > 10_000 {
            return Err(CliError::Input(format!(
                "--fleet: {n} is outside [1, 10000]"
            )));
        }
        inst.vehicles = n;
    }
    let opts = hdnf_vrp::Options {
        local_search: !no_local_search,
        seed,
        ..hdnf_vrp::Options::default()
    };
    let sol = hdnf_vrp::solve(&inst, &opts)
        .map_err(|e| CliError::Input(format!("{}: {e}", file.display())))?;
    let routes: Vec<Vec<u32>> = sol
        .routes
        .iter()
        .filter(|r| !r.is_empty())
        .map(|r| r.iter().map(|&i| inst.customers[i].id).collect())
        .collect();
    let unassigned: Vec<u32> = sol
        .unassigned
        .iter()
        .map(|u| inst.customers[u.customer].id)
        .collect();
    let mut out =
        serde_json::json!({"distance": sol.distance, "vehicles": routes.len(), "routes": routes});
    if !unassigned.is_empty() {
        out["unassigned"] = serde_json::json!(unassigned);
    }
    print_json(&out)
}

/// `static/` next to the current directory if there is one, else the checkout's.
fn default_static_dir() -> PathBuf {
    let here = PathBuf::from("static");
    if here.join("index.html").exists() {
        return here;
    }
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../static")
}
