//! Stage shares of a whole plan: `plan()` run `REPS` times per seed, outside criterion, and the
//! median of each `timings_ms` field printed (per seed, and over every run of a configuration).
//! Shares are each stage's median over the median total; `other` is the median of
//! `total − Σ stages` (channel set-up, the pruning's sample sets, event clones, result
//! assembly).
//!
//! Each plan runs twice, one after the other: on rayon's default pool (every core, or
//! `RAYON_NUM_THREADS`), then in a pool of one thread (the single-thread time), so that both
//! tables come from the same minutes of a machine whose speed drifts; the last line gives the
//! ratio of the median totals.
//!
//! `cargo bench -p hdnf-core --bench plan_stages`
//!
//! Without `--bench` (e.g. `cargo test --benches`) it plans once per configuration, as a smoke test.

use hdnf_core::plan::Timings;

mod common;

const SEEDS: [u64; 3] = [0, 1, 2];
const REPS: usize = 10;

const FIELDS: [&str; 8] = [
    "stage_one",
    "deploy",
    "prune",
    "astar",
    "simulate",
    "evaluate",
    "other",
    "total",
];

fn fields(t: &Timings) -> [f64; 8] {
    let stages = t.stage_one + t.deploy + t.prune + t.astar + t.simulate + t.evaluate;
    [
        t.stage_one,
        t.deploy,
        t.prune,
        t.astar,
        t.simulate,
        t.evaluate,
        t.total - stages,
        t.total,
    ]
}

fn row(label: &str, runs: &[[f64; 8]]) {
    let med: Vec<f64> = (0..8)
        .map(|k| common::median(&runs.iter().map(|r| r[k]).collect::<Vec<_>>()))
        .collect();
    let total = med[7];
    let cells: Vec<String> = med.iter().map(|m| format!("{m:8.1}")).collect();
    let shares: Vec<String> = med[..7]
        .iter()
        .map(|m| format!("{:5.1}", 100.0 * m / total))
        .collect();
    eprintln!(
        "{label:<14} ms {}   % {}",
        cells.join(" "),
        shares.join(" ")
    );
}

fn main() {
    let timed = std::env::args().any(|a| a == "--bench");
    let reps = if timed { REPS } else { 1 };
    let deployer = common::default_deployer();
    eprintln!(
        "plan_stages: {reps} plan() per seed; medians of timings_ms, then each median's share of the median total"
    );
    eprintln!(
        "{:<14}    {}",
        "",
        FIELDS.map(|f| format!("{f:>8}")).join(" ")
    );
    let one = common::one_thread();
    let mut ratios = Vec::new();
    for (name, make) in [
        ("5000m_35bs", common::scenario_5000 as fn(u64) -> _),
        ("3000m_15bs", common::scenario_3000 as fn(u64) -> _),
    ] {
        let (mut all, mut all_one) = (Vec::new(), Vec::new());
        for seed in SEEDS {
            let s = make(seed);
            let mut info = String::new();
            let mut runs = Vec::new();
            let mut runs_one = Vec::new();
            for _ in 0..reps {
                let r = common::run_plan(std::hint::black_box(&s), &*deployer);
                let r1 = one.install(|| common::run_plan(std::hint::black_box(&s), &*deployer));
                assert_eq!(
                    r.deployment.bs, r1.deployment.bs,
                    "one thread deploys as many"
                );
                assert_eq!(r.uavs, r1.uavs, "one thread flies as many");
                // The plan is deterministic per seed; describe it once.
                if info.is_empty() {
                    info = format!(
                        "{} stations ({} placed), {}/{} tasks done, energy_reserve {:.3} ({})",
                        r.metrics.bs_count,
                        r.deployment.initial_bs.len(),
                        r.metrics.completed,
                        s.tasks.len(),
                        r.models.energy_reserve,
                        if r.models.energy_reserve > hdnf_core::plan::DEFAULT_ENERGY_RESERVE {
                            "Stage One re-planned"
                        } else {
                            "no re-plan"
                        },
                    );
                }
                runs.push(fields(&r.timings_ms));
                runs_one.push(fields(&r1.timings_ms));
            }
            row(&format!("{name}/s{seed}"), &runs);
            row(&format!("{name}/s{seed}@1"), &runs_one);
            eprintln!("{:<14}    {info}", "");
            all.extend(runs);
            all_one.extend(runs_one);
            if !timed {
                break;
            }
        }
        row(&format!("{name}/all"), &all);
        row(&format!("{name}/all@1"), &all_one);
        let total =
            |runs: &[[f64; 8]]| common::median(&runs.iter().map(|r| r[7]).collect::<Vec<_>>());
        ratios.push(format!("{name}: {:.2}x", total(&all_one) / total(&all)));
    }
    eprintln!(
        "{} workers against one, median totals: {}",
        rayon::current_num_threads(),
        ratios.join(", ")
    );
}
