//! A small planned mission recorded as `.rrd`: the bytes, the file, and (when the Rerun CLI of
//! the `rerun-sdk` Python package is on PATH, or named by `HDNF_RERUN_CLI`) what `rerun rrd
//! verify`, `rerun rrd stats` and `rerun rrd print` make of it. Without the CLI those checks
//! are skipped with a message (`pip install rerun-sdk==0.36.3` provides it).

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

use hdnf_core::generator::{GenSpec, generate};
use hdnf_core::plan::{self, PlanEvent, PlanResult};
use hdnf_core::scenario::Scenario;
use hdnf_rrd::{DEPLOY_STEP, RRD_MAGIC, RrdError, SIM_TIME, paths};

struct Fixture {
    s: Scenario,
    r: PlanResult,
    snapshots: Vec<Vec<[f64; 3]>>,
    bytes: Vec<u8>,
}

/// One plan and one recording for every test: the paper's largest configuration (5000 m,
/// 30 tasks, 35 stations, K = 100).
fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
        let s = generate(&GenSpec {
            area_m: 5000.0,
            tasks: 30,
            max_bs: 35,
            seed: 0,
        });
        let deployer = hdnf_core::deploy::builtin("greedy3d").expect("greedy3d is built in");
        let mut snapshots = Vec::new();
        let r = plan::plan(&s, deployer.as_ref(), &Default::default(), &mut |e| {
            if let PlanEvent::DeploySnapshot { bs, .. } = e {
                snapshots.push(bs);
            }
            true
        })
        .expect("the scenario plans");
        let bytes = hdnf_rrd::record(&s, &r, &snapshots).expect("the plan records");
        Fixture {
            s,
            r,
            snapshots,
            bytes,
        }
    })
}

/// A file under the temp dir, removed when dropped.
struct TempFile(PathBuf);

impl TempFile {
    fn new(name: &str) -> TempFile {
        TempFile(std::env::temp_dir().join(format!("hdnf-rrd-{}-{name}.rrd", std::process::id())))
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// The Rerun CLI and its `--version` line, if it is installed (not another `rerun` program).
fn rerun_cli() -> Option<(String, String)> {
    let bin = std::env::var("HDNF_RERUN_CLI").unwrap_or_else(|_| "rerun".to_string());
    let out = Command::new(&bin)
        .arg("--version")
        .env("CI", "1")
        .output()
        .ok()?;
    let version = String::from_utf8_lossy(&out.stdout)
        .lines()
        .next()
        .unwrap_or_default()
        .to_string();
    (out.status.success() && version.starts_with("rerun-cli ")).then_some((bin, version))
}

/// Runs `rerun rrd ARGS FILE`; `CI` is set so that the CLI never sends usage analytics.
fn rrd(bin: &str, args: &[&str], file: &std::path::Path) -> std::process::Output {
    Command::new(bin)
        .arg("rrd")
        .args(args)
        .arg(file)
        .env("CI", "1")
        .output()
        .expect("the rerun CLI runs")
}

fn skip(test: &str) {
    // scripts/test.sh installs the CLI and sets this: there, a missing CLI is a failure.
    if std::env::var_os("HDNF_REQUIRE_RERUN_CLI").is_some() {
        panic!("{test}: the Rerun CLI is required (HDNF_REQUIRE_RERUN_CLI is set) but not on PATH");
    }
    eprintln!(
        "{test}: skipped, the Rerun CLI is not on PATH (pip install rerun-sdk==0.36.3, or set HDNF_RERUN_CLI)"
    );
}

#[test]
fn records_rrd_bytes() {
    let f = fixture();
    assert!(!f.snapshots.is_empty(), "greedy3d reports deploy snapshots");
    assert!(f.bytes.len() > 1000, "{} bytes", f.bytes.len());
    assert_eq!(&f.bytes[..4], b"RRF2", "the RRD FourCC");
    assert_eq!(f.bytes[..4], RRD_MAGIC);
}

#[test]
fn save_writes_an_rrd_file() {
    let f = fixture();
    let file = TempFile::new("save");
    hdnf_rrd::save(&file.0, &f.s, &f.r, &f.snapshots).expect("saves");
    let written = std::fs::read(&file.0).expect("the file exists");
    assert_eq!(written[..4], RRD_MAGIC);
    // The same content, up to the random recording and chunk ids.
    let (a, b) = (written.len() as f64, f.bytes.len() as f64);
    assert!((a - b).abs() < 0.05 * b, "{a} vs {b} bytes");

    let missing = std::env::temp_dir()
        .join("hdnf-rrd-no-such-dir")
        .join("x.rrd");
    assert!(matches!(
        hdnf_rrd::save(&missing, &f.s, &f.r, &f.snapshots),
        Err(RrdError::Io { .. })
    ));
}

#[test]
fn rerun_rrd_verify_accepts_the_file() {
    let Some((bin, version)) = rerun_cli() else {
        return skip("rerun_rrd_verify_accepts_the_file");
    };
    let f = fixture();
    let file = TempFile::new("verify");
    std::fs::write(&file.0, &f.bytes).expect("writes");
    let out = rrd(&bin, &["verify"], &file.0);
    assert!(
        out.status.success(),
        "{version}: rerun rrd verify failed:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The `name: count` lines of one section of `rerun rrd stats` (a title, a dashed rule, lines,
/// a blank line).
fn stats_section(text: &str, title: &str) -> BTreeMap<String, usize> {
    let mut out = BTreeMap::new();
    let mut lines = text.lines().skip_while(|l| l.trim() != title).skip(2);
    for line in lines.by_ref() {
        let Some((name, n)) = line.rsplit_once(": ") else {
            break;
        };
        let Ok(n) = n.trim().parse() else { break };
        out.insert(name.trim().to_string(), n);
    }
    out
}

#[test]
fn rerun_rrd_stats_lists_the_entities_and_timelines() {
    let Some((bin, version)) = rerun_cli() else {
        return skip("rerun_rrd_stats_lists_the_entities_and_timelines");
    };
    let f = fixture();
    let file = TempFile::new("stats");
    std::fs::write(&file.0, &f.bytes).expect("writes");
    let out = rrd(&bin, &["stats"], &file.0);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{version}: rerun rrd stats failed:\n{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );

    let entities = stats_section(&text, "Num chunks per entity");
    let mut expected: Vec<String> = [
        paths::WORLD,
        paths::AREA,
        paths::DEPOT,
        paths::TASKS,
        paths::STATIONS,
        paths::BACKHAUL,
        paths::COVERAGE,
        paths::DELIVERIES,
        paths::SINR_THRESHOLD,
        paths::DEPLOY_LOG,
        paths::SUMMARY,
    ]
    .map(String::from)
    .to_vec();
    for u in &f.r.uavs {
        expected.extend([
            paths::uav_path(u.id),
            paths::uav_position(u.id),
            paths::uav_trail(u.id),
            paths::uav_sinr(u.id),
            paths::uav_events(u.id),
        ]);
    }
    if !f.r.deployment.pruned_bs.is_empty() {
        expected.push(paths::STATIONS_PRUNED.to_string());
    }
    if !f.r.unassigned.is_empty() {
        expected.push(paths::PLAN_LOG.to_string());
    }
    for e in &expected {
        assert!(
            entities.contains_key(e),
            "{version}: entity {e} missing from rerun rrd stats:\n{text}"
        );
    }

    let indexes = stats_section(&text, "Num chunks per index");
    for timeline in [DEPLOY_STEP, SIM_TIME] {
        assert!(
            indexes.get(timeline).is_some_and(|&n| n > 0),
            "{version}: timeline {timeline} missing:\n{text}"
        );
    }
    // The viewer layout travels as a blueprint store in the same file.
    assert!(
        entities.contains_key("/viewport"),
        "{version}: no blueprint:\n{text}"
    );
}

/// Rows per entity, summed over the chunks that `rerun rrd print` lists
/// (`Chunk(…) with N rows (…) - /entity - data columns: […]`).
fn rows_per_entity(text: &str) -> BTreeMap<String, usize> {
    let mut out = BTreeMap::new();
    for line in text.lines().filter(|l| l.starts_with("Chunk(")) {
        let Some((_, rest)) = line.split_once(" with ") else {
            continue;
        };
        let Some((n, rest)) = rest.split_once(" rows") else {
            continue;
        };
        let Some((_, rest)) = rest.split_once(" - ") else {
            continue;
        };
        let Some((entity, _)) = rest.split_once(" - ") else {
            continue;
        };
        if let Ok(n) = n.trim().parse::<usize>() {
            *out.entry(entity.trim().to_string()).or_default() += n;
        }
    }
    out
}

#[test]
fn rerun_rrd_print_shows_one_station_row_per_deploy_step() {
    let Some((bin, version)) = rerun_cli() else {
        return skip("rerun_rrd_print_shows_one_station_row_per_deploy_step");
    };
    if !version.starts_with("rerun-cli 0.36.") {
        eprintln!(
            "rerun_rrd_print_shows_one_station_row_per_deploy_step: skipped, its output format is that of 0.36, not {version}"
        );
        return;
    }
    let f = fixture();
    let file = TempFile::new("print");
    std::fs::write(&file.0, &f.bytes).expect("writes");
    let out = rrd(&bin, &["print"], &file.0);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{version}: rerun rrd print failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows = rows_per_entity(&text);
    // Every snapshot, then the final set.
    assert_eq!(
        rows.get(paths::STATIONS),
        Some(&(f.snapshots.len() + 1)),
        "{text}"
    );
    assert_eq!(
        rows.get(paths::BACKHAUL),
        Some(&(f.snapshots.len() + 1)),
        "{text}"
    );
    // The UAVs that fly are sampled on every slot where they move.
    for u in f.r.uavs.iter().filter(|u| u.trajectory.len() > 1) {
        let n = rows.get(&paths::uav_position(u.id)).copied().unwrap_or(0);
        assert!(
            n >= (u.distance_m / f.s.fleet.speed_mps) as usize,
            "UAV {}: {n} position rows",
            u.id
        );
    }
    assert!(
        text.contains("/world/coverage") && text.contains("Mesh3D"),
        "{text}"
    );
}
