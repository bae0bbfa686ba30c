//! Plans a scenario with the `greedy3d` deployer and saves the mission as a Rerun recording.
//!
//! ```text
//! cargo run --release -p hdnf-rrd --example record -- SCENARIO.json OUT.rrd
//! cargo run --release -p hdnf-rrd --example record -- gen:5000:30:0 OUT.rrd   # generated: area m, tasks, seed
//! ```
//!
//! A generated scenario (`gen:AREA_M:TASKS[:SEED]`) pairs `ecsn.max_bs` with the area as the
//! paper does (`hdnf_core::generator::paired_max_bs`).

use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;

use hdnf_core::generator::{GenSpec, generate, paired_max_bs};
use hdnf_core::plan::{self, PlanEvent};
use hdnf_core::scenario::Scenario;

fn scenario(arg: &str) -> Result<Scenario, String> {
    if let Some(spec) = arg.strip_prefix("gen:") {
        let parts: Vec<&str> = spec.split(':').collect();
        let num = |i: usize, default: Option<u64>| -> Result<u64, String> {
            match parts.get(i) {
                Some(p) => p
                    .parse()
                    .map_err(|e| format!("gen: part {} ({p:?}): {e}", i + 1)),
                None => default.ok_or_else(|| "gen: expected gen:AREA_M:TASKS[:SEED]".to_string()),
            }
        };
        let area_m = num(0, None)? as f64;
        let s = generate(&GenSpec {
            area_m,
            tasks: num(1, None)? as usize,
            max_bs: paired_max_bs(area_m),
            seed: num(2, Some(0))?,
        });
        s.validate()
            .map_err(|e| format!("generated scenario: {e}"))?;
        return Ok(s);
    }
    let text = std::fs::read_to_string(arg).map_err(|e| format!("reading {arg}: {e}"))?;
    Scenario::from_json(&text).map_err(|e| format!("{arg}: {e}"))
}

fn run(args: &[String]) -> Result<(), String> {
    let [input, out] = args else {
        return Err("usage: record SCENARIO.json|gen:AREA_M:TASKS[:SEED] OUT.rrd".into());
    };
    let s = scenario(input)?;
    let deployer = hdnf_core::deploy::builtin("greedy3d").ok_or("greedy3d is not built in")?;
    let t0 = Instant::now();
    let mut snapshots = Vec::new();
    let r = plan::plan(&s, deployer.as_ref(), &Default::default(), &mut |e| {
        if let PlanEvent::DeploySnapshot { bs, .. } = e {
            snapshots.push(bs);
        }
        true
    })
    .map_err(|e| format!("plan: {e}"))?;
    let plan_s = t0.elapsed().as_secs_f64();
    print!("{}", plan::summary(&s, &r));
    let t1 = Instant::now();
    let bytes = hdnf_rrd::record(&s, &r, &snapshots).map_err(|e| e.to_string())?;
    let record_s = t1.elapsed().as_secs_f64();
    std::fs::write(Path::new(out), &bytes).map_err(|e| format!("writing {out}: {e}"))?;
    println!(
        "recorded {} deploy snapshots and {} UAVs to {out}: {} bytes ({:.2} MiB); plan {plan_s:.2} s, record {record_s:.3} s",
        snapshots.len(),
        r.uavs.len(),
        bytes.len(),
        bytes.len() as f64 / (1024.0 * 1024.0)
    );
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("record: {e}");
            ExitCode::FAILURE
        }
    }
}
