//! `hdnf_core::coverage::evaluate` (what `hdnf evaluate` computes: SINR at every sample of the
//! three layers, then the backhaul analysis) on the largest shared conformance vector by sample
//! count. Files are read from `$HDNF_SHARED` or `<CARGO_MANIFEST_DIR>/../../../shared`; parsing
//! is outside the timed closure.
//!
//! `cargo bench -p hdnf-core --bench evaluate`

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use hdnf_core::coverage;
use hdnf_core::scenario::{Deployment, Scenario};

mod common;

fn bench(c: &mut Criterion) {
    let dir = common::shared().join("conformance/vectors");
    let mut cases: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e} (set HDNF_SHARED)", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("scenario.json").is_file() && p.join("deployment.json").is_file())
        .collect();
    cases.sort();
    let read = |case: &std::path::Path, f: &str| std::fs::read_to_string(case.join(f)).unwrap();
    // The largest vector by sample count (terminal + vertical + corridor); first on a tie.
    let (case, s, d, n) = cases
        .iter()
        .map(|case| {
            let s = Scenario::from_json(&read(case, "scenario.json")).unwrap();
            let d = Deployment::from_json(&read(case, "deployment.json"), &s).unwrap();
            let smp = coverage::samples(&s);
            let n = smp.terminal.len() + smp.vertical.len() + smp.corridor.len();
            (case.clone(), s, d, n)
        })
        .fold(
            None,
            |best: Option<(std::path::PathBuf, Scenario, Deployment, usize)>, x| match best {
                Some(b) if b.3 >= x.3 => Some(b),
                _ => Some(x),
            },
        )
        .expect("at least one conformance vector");
    let name = case.file_name().unwrap().to_string_lossy().to_string();
    eprintln!(
        "evaluate: {name}: {} tasks, {} stations, {} interference, {n} samples",
        s.tasks.len(),
        d.bs.len(),
        s.radio.interference.as_str()
    );
    let mut g = c.benchmark_group("evaluate");
    g.bench_function(name.as_str(), |b| {
        b.iter(|| coverage::evaluate(black_box(&s), black_box(&d.bs)))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(30)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
