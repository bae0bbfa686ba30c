//! Quality and feasibility on six Solomon instances, checked by an independent checker that
//! re-reads the files itself and shares no code with the crate.
//!
//! Shared data: `$HDNF_SHARED`, or else `<CARGO_MANIFEST_DIR>/../../../shared`.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use hdnf_vrp::{Options, Solution, solomon, solve};

const INSTANCES: [&str; 6] = ["C101", "C201", "R101", "R201", "RC101", "RC201"];
/// Slack on every time and capacity bound in the checker.
const EPS: f64 = 1e-6;

fn shared_dir() -> PathBuf {
    match std::env::var("HDNF_SHARED") {
        Ok(dir) => PathBuf::from(dir),
        Err(_) => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared"),
    }
}

fn solomon_file(name: &str) -> String {
    let path = shared_dir()
        .join("data/solomon")
        .join(format!("{name}.txt"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn bks(name: &str) -> f64 {
    let path = shared_dir().join("data/solomon/BKS.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let json: serde_json::Value = serde_json::from_str(&text).unwrap();
    json[name]["distance_bks"].as_f64().unwrap()
}

/// The checker's own reading of a Solomon file.
struct Raw {
    vehicles: usize,
    capacity: f64,
    /// Rows: [id, x, y, demand, ready, due, service]; row 0 is the depot.
    rows: Vec<[f64; 7]>,
}

fn read_raw(text: &str) -> Raw {
    let lines: Vec<&str> = text.lines().map(str::trim).collect();
    let fleet_at = lines.iter().position(|l| l.starts_with("NUMBER")).unwrap() + 1;
    let fleet: Vec<f64> = lines[fleet_at]
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    let table_at = lines
        .iter()
        .position(|l| l.starts_with("CUST NO."))
        .unwrap()
        + 1;
    let rows = lines[table_at..]
        .iter()
        .filter(|l| !l.is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
            assert_eq!(v.len(), 7, "row {l:?}");
            [v[0], v[1], v[2], v[3], v[4], v[5], v[6]]
        })
        .collect();
    Raw {
        vehicles: fleet[0] as usize,
        capacity: fleet[1],
        rows,
    }
}

/// Checks every constraint from scratch and returns the recomputed total distance. Route
/// entries are customer indices `k`, i.e. file row `k + 1`.
fn independent_check(name: &str, raw: &Raw, sol: &Solution) -> f64 {
    let n = raw.rows.len() - 1;
    let depot = raw.rows[0];
    let dist = |a: &[f64; 7], b: &[f64; 7]| ((a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
    assert!(
        sol.unassigned.is_empty(),
        "{name}: unassigned {:?}",
        sol.unassigned
    );
    assert_eq!(
        sol.routes.len(),
        raw.vehicles,
        "{name}: one route per vehicle"
    );
    let used = sol.routes.iter().filter(|r| !r.is_empty()).count();
    assert!(
        used <= raw.vehicles,
        "{name}: {used} routes > fleet {}",
        raw.vehicles
    );
    let mut seen = vec![0usize; n];
    let mut total = 0.0;
    for (v, route) in sol.routes.iter().enumerate() {
        let mut t = 0.0;
        let mut load = 0.0;
        let mut prev = depot;
        for &k in route {
            assert!(k < n, "{name}: index {k} out of range");
            seen[k] += 1;
            let row = raw.rows[k + 1];
            let leg = dist(&prev, &row);
            total += leg;
            t += leg;
            t = t.max(row[4]);
            assert!(
                t <= row[5] + EPS,
                "{name}: vehicle {v} starts customer {} at {t} after due {}",
                row[0],
                row[5]
            );
            t += row[6];
            load += row[3];
            prev = row;
        }
        let back = dist(&prev, &depot);
        total += back;
        t += back;
        assert!(
            t <= depot[5] + EPS,
            "{name}: vehicle {v} returns at {t} after {}",
            depot[5]
        );
        assert!(
            load <= raw.capacity + EPS,
            "{name}: vehicle {v} load {load} > {}",
            raw.capacity
        );
    }
    for (k, &count) in seen.iter().enumerate() {
        assert_eq!(
            count,
            1,
            "{name}: customer {} visited {count} times",
            raw.rows[k + 1][0]
        );
    }
    assert!(
        (total - sol.distance).abs() <= 1e-6 * total.max(1.0),
        "{name}: reported distance {} but routes measure {total}",
        sol.distance
    );
    total
}

#[test]
fn parse_matches_the_file() {
    for name in INSTANCES {
        let text = solomon_file(name);
        let raw = read_raw(&text);
        let inst = solomon::parse(&text).unwrap();
        assert_eq!(inst.vehicles, raw.vehicles);
        assert_eq!(inst.capacity, raw.capacity);
        assert_eq!(inst.depot_due_s, Some(raw.rows[0][5]));
        assert_eq!(inst.customers.len(), raw.rows.len() - 1);
        for (c, row) in inst.customers.iter().zip(&raw.rows[1..]) {
            assert_eq!(c.id as f64, row[0]);
            assert_eq!([c.pos[0], c.pos[1], c.demand], [row[1], row[2], row[3]]);
            assert_eq!([c.ready_s, c.due_s, c.service_s], [row[4], row[5], row[6]]);
        }
    }
}

#[test]
fn default_options_are_feasible_within_5_percent_and_fast() {
    let mut gaps = Vec::new();
    let mut report = String::new();
    for name in INSTANCES {
        let text = solomon_file(name);
        let raw = read_raw(&text);
        let inst = solomon::parse(&text).unwrap();
        let t = Instant::now();
        let sol = solve(&inst, &Options::default()).unwrap();
        let elapsed = t.elapsed();
        let total = independent_check(name, &raw, &sol);
        let best = bks(name);
        let gap = 100.0 * (total - best) / best;
        report += &format!("{name}: {total:.2} vs {best:.2} ({gap:.2} %) in {elapsed:?}\n");
        // The time limit is for optimised builds; a debug build is about ten times slower.
        if !cfg!(debug_assertions) {
            assert!(elapsed < Duration::from_secs(1), "{name} took {elapsed:?}");
        }
        gaps.push(gap);
    }
    let mean = gaps.iter().sum::<f64>() / gaps.len() as f64;
    println!("{report}mean gap {mean:.2} %");
    assert!(mean <= 5.0, "mean gap {mean:.2} % > 5 %\n{report}");
}

#[test]
fn pure_insertion_is_feasible() {
    let opts = Options {
        local_search: false,
        ..Options::default()
    };
    for name in INSTANCES {
        let text = solomon_file(name);
        let raw = read_raw(&text);
        let sol = solve(&solomon::parse(&text).unwrap(), &opts).unwrap();
        independent_check(name, &raw, &sol);
    }
}

#[test]
fn strict_mode_succeeds_on_solomon() {
    // The file's fleet always suffices for Algorithm 1 on these instances.
    let opts = Options {
        strict: true,
        local_search: false,
        ..Options::default()
    };
    for name in INSTANCES {
        let text = solomon_file(name);
        let sol = solve(&solomon::parse(&text).unwrap(), &opts).unwrap();
        independent_check(name, &read_raw(&text), &sol);
    }
}
