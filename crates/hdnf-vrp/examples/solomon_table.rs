//! Solves the six reference Solomon instances and prints a Markdown table of the distances
//! against the best known solutions.
//!
//! ```text
//! cargo run --release -p hdnf-vrp --example solomon_table -- ../shared/data/solomon [--no-local-search] [--iterations N] [--seed S]
//! ```

use std::time::Instant;

use hdnf_vrp::{Options, solomon, solve};

const INSTANCES: [&str; 6] = ["C101", "C201", "R101", "R201", "RC101", "RC201"];

/// `"distance_bks": <number>` of `name` in BKS.json (flat, hand-parsed).
fn bks(json: &str, name: &str) -> Option<f64> {
    let start = json.find(&format!("\"{name}\""))?;
    let rest = &json[start..];
    let key = rest.find("\"distance_bks\"")?;
    let rest = &rest[key + "\"distance_bks\"".len()..];
    let rest = rest.trim_start().strip_prefix(':')?.trim_start();
    let end = rest
        .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e' || c == 'E'))
        .unwrap_or(rest.len());
    rest[..end].parse().ok()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = args
        .next()
        .ok_or("usage: solomon_table DIR [--no-local-search] [--iterations N] [--seed S]")?;
    let mut opts = Options::default();
    while let Some(a) = args.next() {
        match a.as_str() {
            "--no-local-search" => opts.local_search = false,
            "--iterations" => opts.iterations = args.next().ok_or("--iterations N")?.parse()?,
            "--seed" => opts.seed = args.next().ok_or("--seed S")?.parse()?,
            other => return Err(format!("unknown argument {other}").into()),
        }
    }
    let json = std::fs::read_to_string(format!("{dir}/BKS.json"))?;
    println!("| instance | distance | vehicles | BKS | gap % | time ms |");
    println!("|---|---:|---:|---:|---:|---:|");
    let mut gaps = Vec::new();
    for name in INSTANCES {
        let text = std::fs::read_to_string(format!("{dir}/{name}.txt"))?;
        let inst = solomon::parse(&text)?;
        let t = Instant::now();
        let sol = solve(&inst, &opts)?;
        let ms = t.elapsed().as_secs_f64() * 1e3;
        let used = sol.routes.iter().filter(|r| !r.is_empty()).count();
        let best = bks(&json, name).ok_or(format!("no distance_bks for {name}"))?;
        let gap = 100.0 * (sol.distance - best) / best;
        gaps.push(gap);
        let note = if sol.unassigned.is_empty() {
            String::new()
        } else {
            format!(" ({} unassigned)", sol.unassigned.len())
        };
        println!(
            "| {name} | {:.2}{note} | {used} | {best:.2} | {gap:.2} | {ms:.1} |",
            sol.distance
        );
    }
    let mean = gaps.iter().sum::<f64>() / gaps.len() as f64;
    println!();
    println!(
        "Mean gap: {mean:.2} % (local search: {}, iterations: {}, seed: {})",
        if opts.local_search { "on" } else { "off" },
        opts.iterations,
        opts.seed
    );
    Ok(())
}
