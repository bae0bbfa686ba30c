//! `hdnf compare`: run `plan` over configurations × seeds × deployers × interference modes and
//! print the mean metrics as a Markdown table (and, optionally, every run as CSV).

use hdnf_core::deploy::Deployer;
use hdnf_core::generator::{GenSpec, generate};
use hdnf_core::plan::{self, PlanOptions};
use hdnf_core::scenario::{EnergyModel, Interference};

use crate::LabError;

/// One run's numbers.
#[derive(Debug, Clone)]
pub struct Row {
    pub area_m: f64,
    pub max_bs: usize,
    pub seed: u64,
    pub deployer: String,
    pub interference: Interference,
    pub success_rate: f64,
    pub outage_slots: usize,
    pub bs_count: usize,
    /// The lower bound on the stations the plan's flown demand needs
    /// ([`hdnf_core::deploy::routes_lower_bound`]).
    pub lower_bound: usize,
    pub c_syn: f64,
    pub c_conn: f64,
    /// Mean arrival time of the completed tasks, s (none when no task was completed).
    pub mean_delivery_s: Option<f64>,
    /// Energy spent / completed tasks, kJ (none when no task was completed).
    pub energy_per_success_kj: Option<f64>,
    pub total_ms: f64,
}

/// What to run.
pub struct Grid {
    pub configs: Vec<(f64, usize)>,
    pub seeds: Vec<u64>,
    pub tasks: usize,
    pub deployers: Vec<String>,
    pub modes: Vec<Interference>,
    pub threads: usize,
    pub options: PlanOptions,
    /// `radio.c2_end_to_end` of every scenario (false: the paper's link-level model, where a
    /// station serves whether or not it reaches the depot).
    pub c2_end_to_end: bool,
    /// `fleet.energy_model` of every scenario (SPEC §6).
    pub energy_model: EnergyModel,
    /// Where the plans run: here, or as jobs of a planning service (`--server`), which gives
    /// the same results.
    pub server: Option<crate::remote::Remote>,
}

/// How a batch finds a deployer by name: the registry's names, and for the CLI also policy
/// files (which the lab itself never reads).
pub type Resolve<'a> = &'a (dyn Fn(&str) -> Result<Box<dyn Deployer>, String> + Sync);

/// A deployer of the registry by name (built-in or shipped policy).
pub fn by_name(name: &str) -> Result<Box<dyn Deployer>, String> {
    hdnf_policy::registry::deployer(name).ok_or_else(|| {
        format!(
            "unknown deployer `{name}`; known: {}",
            hdnf_policy::registry::known()
        )
    })
}

/// Runs every combination on `g.threads` threads, with the deployers `resolve` names, calling
/// `done` after every plan (for a progress bar). Rows come sorted by interference, area,
/// deployer and seed.
pub fn run(g: &Grid, resolve: Resolve<'_>, done: &(dyn Fn() + Sync)) -> Result<Vec<Row>, LabError> {
    let mut jobs = Vec::new();
    for &(area_m, max_bs) in &g.configs {
        for &seed in &g.seeds {
            for &mode in &g.modes {
                for d in &g.deployers {
                    jobs.push((area_m, max_bs, seed, mode, d.clone()));
                }
            }
        }
    }
    let out = crate::parallel::map(
        &jobs,
        g.threads,
        done,
        |(area_m, max_bs, seed, mode, name)| -> Result<Row, String> {
            let (area_m, max_bs, seed, mode) = (*area_m, *max_bs, *seed, *mode);
            let mut s = generate(&GenSpec {
                area_m,
                tasks: g.tasks,
                max_bs,
                seed,
            });
            s.radio.interference = mode;
            s.radio.c2_end_to_end = g.c2_end_to_end;
            s.fleet.energy_model = g.energy_model;
            let r = match &g.server {
                Some(remote) => remote.plan(&s, name, &g.options),
                None => {
                    let dep = resolve(name)?;
                    plan::plan(&s, dep.as_ref(), &g.options, &mut |_| true)
                        .map_err(|e| e.to_string())
                }
            }
            .map_err(|e| format!("{area_m} m seed {seed} {name}: {e}"))?;
            let m = &r.metrics;
            let routes = plan::task_indices(&s, &r);
            let lower_bound = hdnf_core::deploy::routes_lower_bound(
                &s,
                &hdnf_core::channel::Channel::new(&s),
                &routes,
            )
            .value;
            Ok(Row {
                area_m,
                max_bs,
                seed,
                deployer: name.clone(),
                interference: mode,
                success_rate: m.success_rate,
                outage_slots: m.outage_slots,
                bs_count: m.bs_count,
                lower_bound,
                c_syn: m.c_syn,
                c_conn: m.c_conn,
                mean_delivery_s: m.mean_delivery_s,
                energy_per_success_kj: m.energy_per_success_kj,
                total_ms: r.timings_ms.total,
            })
        },
    );
    let mut rows = out
        .into_iter()
        .collect::<Result<Vec<Row>, String>>()
        .map_err(LabError::Plan)?;
    rows.sort_by(|a, b| {
        (a.interference as u8, a.area_m as u64, &a.deployer, a.seed).cmp(&(
            b.interference as u8,
            b.area_m as u64,
            &b.deployer,
            b.seed,
        ))
    });
    Ok(rows)
}

/// Mean metrics per (interference, configuration, deployer), as Markdown.
pub fn markdown(rows: &[Row]) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let mut keys: Vec<(u8, u64, usize, String)> = rows
        .iter()
        .map(|r| {
            (
                r.interference as u8,
                r.area_m as u64,
                r.max_bs,
                r.deployer.clone(),
            )
        })
        .collect();
    keys.sort();
    keys.dedup();
    let mut mode = u8::MAX;
    for (m, area, max_bs, dep) in keys {
        if m != mode {
            mode = m;
            let name = if m == Interference::Orthogonal as u8 {
                Interference::Orthogonal
            } else {
                Interference::CoChannel
            };
            let _ = writeln!(out, "\n**Interference: `{name}`**\n");
            let _ = writeln!(
                out,
                "| area (m) | max_bs | deployer | runs | success rate | outage slots | BS count | lower bound | BS / bound | c_syn | C_conn |"
            );
            let _ = writeln!(
                out,
                "|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|"
            );
        }
        let sel: Vec<&Row> = rows
            .iter()
            .filter(|r| r.interference as u8 == m && r.area_m as u64 == area && r.deployer == dep)
            .collect();
        let n = sel.len() as f64;
        let mean = |f: &dyn Fn(&Row) -> f64| sel.iter().map(|r| f(r)).sum::<f64>() / n;
        let _ = writeln!(
            out,
            "| {area} | {max_bs} | {dep} | {} | {:.3} | {:.1} | {:.1} | {:.1} | {:.2} | {:.3} | {:.3} |",
            sel.len(),
            mean(&|r| r.success_rate),
            mean(&|r| r.outage_slots as f64),
            mean(&|r| r.bs_count as f64),
            mean(&|r| r.lower_bound as f64),
            mean(&|r| r.bs_count as f64) / mean(&|r| r.lower_bound as f64).max(f64::MIN_POSITIVE),
            mean(&|r| r.c_syn),
            mean(&|r| r.c_conn),
        );
    }
    out
}

/// Every run, as CSV.
pub fn csv(rows: &[Row]) -> String {
    let mut out = String::from(
        "area_m,max_bs,seed,deployer,interference,success_rate,outage_slots,bs_count,lower_bound,c_syn,c_conn,plan_ms\n",
    );
    for r in rows {
        out.push_str(&format!(
            "{},{},{},{},{},{:.6},{},{},{},{:.6},{:.6},{:.1}\n",
            r.area_m,
            r.max_bs,
            r.seed,
            r.deployer,
            r.interference.as_str(),
            r.success_rate,
            r.outage_slots,
            r.bs_count,
            r.lower_bound,
            r.c_syn,
            r.c_conn,
            r.total_ms
        ));
    }
    out
}
