//! A whole `hdnf_core::plan::plan` with the default deployer and options: Stage One, mincover
//! deployment, pruning, A* for every UAV (with the bounded Stage One re-plans), the mission
//! simulation and the link-level metrics.
//!
//! Groups `plan_5000m_35bs` (the acceptance case) and `plan_3000m_15bs` (reference), 30 tasks
//! each, one bench id per deployer and generator seed: the default (`mincover`), the built-in
//! with fewer stations (`mincover_detour`) and, as the obvious alternative in the same run,
//! `greedy3d`. The scenario is generated outside the timed
//! closure (the CLI parses or generates it before planning too); everything `plan` does is
//! inside it. The plan's parallel loops run on rayon's default pool (every core, or
//! `RAYON_NUM_THREADS`); the ids `mincover@1thread/…` run the default deployer's plans in a pool
//! of one thread, the single-thread time, in the same run.
//!
//! `cargo bench -p hdnf-core --bench plan`

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, SamplingMode, criterion_group, criterion_main};

mod common;

const SEEDS: [u64; 3] = [0, 1, 2];

fn bench(c: &mut Criterion) {
    let default = common::default_deployer();
    let greedy = hdnf_core::deploy::builtin("greedy3d").expect("greedy3d is built in");
    let detour =
        hdnf_core::deploy::builtin("mincover_detour").expect("mincover_detour is built in");
    let one = common::one_thread();
    for (name, make) in [
        ("plan_5000m_35bs", common::scenario_5000 as fn(u64) -> _),
        ("plan_3000m_15bs", common::scenario_3000 as fn(u64) -> _),
    ] {
        let mut g = c.benchmark_group(name);
        g.sampling_mode(SamplingMode::Flat);
        for deployer in [&default, &detour, &greedy] {
            for seed in SEEDS {
                let s = make(seed);
                let id = BenchmarkId::new(deployer.name(), seed);
                g.bench_with_input(id, &s, |b, s| {
                    b.iter(|| common::run_plan(black_box(s), black_box(&**deployer)))
                });
            }
        }
        for seed in SEEDS {
            let s = make(seed);
            let id = BenchmarkId::new(format!("{}@1thread", default.name()), seed);
            g.bench_with_input(id, &s, |b, s| {
                one.install(|| b.iter(|| common::run_plan(black_box(s), black_box(&*default))))
            });
        }
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(5));
    targets = bench
}
criterion_main!(benches);
