//! `mincover` with its legs as demand only where they must be ([`MinCover::detour`]), against
//! every leg as demand, over the paper's five configurations (30 tasks, orthogonal channels,
//! end-to-end C2, the default plan options). Prints, per configuration and variant, the mean
//! stations, success rate and outage slots, the seeds of the plans with an outage, and the
//! median plan time (one thread). docs/RESULTS.md and docs/PERFORMANCE.md cite it:
//!
//! ```sh
//! cargo run --release --example mincover_detour -- 0.5 0 9     # detour, first and last seed
//! cargo run --release --example mincover_detour -- 0.5 10 19   # seeds that chose nothing
//! MC_BUDGET=none cargo run --release --example mincover_detour -- 0.2 0 9   # no route budget
//! MC_SIDE=32 MC_MIN_AREA=4500 cargo run --release --example mincover_detour -- 0.2 0 9
//! ```
//!
//! "Legs as needed" is the built-in `mincover_detour` (`MinCover::legs_as_needed`) with the
//! detour given (default `DEFAULT_DETOUR`) and the route budget `MC_BUDGET` (default
//! `DEFAULT_ROUTE_BUDGET`; `none` for none). `MC_SIDE`, `MC_ALT`, `MC_SWAP`, `MC_ROUNDS` and
//! `MC_MARGIN` set the cover's other settings (`MinCover`'s `side`, `altitudes`, `swap_rounds`,
//! `cover_rounds`, `margin_db`) for both variants; `MC_MIN_AREA` skips the configurations below
//! that side; `MC_VARIANT` ("every leg" or "legs as needed") runs one variant alone (for
//! callgrind); `MC_VERBOSE=1` prints each plan's stations, tasks done, time (with its stages'), the
//! UAVs that failed a task and a hash of the stations' positions (on stderr); `MC_RESTARTS=R` sets `MinCover::restarts` for both variants (by default
//! each keeps its built-in's: none for `mincover`, `DEFAULT_RESTARTS` for `mincover_detour`),
//! and `MC_TIE_SEED=k` the first cover's `MinCover::tie_seed`.

use std::time::Instant;

use hdnf_core::deploy::{DEFAULT_DETOUR, MinCover};
use hdnf_core::generator::{GenSpec, PAPER_CONFIGS, generate};
use hdnf_core::plan::{PlanOptions, plan};
use hdnf_core::scenario::Interference;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize, d: f64| args.get(i).and_then(|a| a.parse::<f64>().ok()).unwrap_or(d);
    let detour = arg(0, DEFAULT_DETOUR);
    let (first, last) = (arg(1, 0.0) as u64, arg(2, 9.0) as u64);
    // Settings other than the defaults, for sweeps (docs/RESULTS.md): MC_SIDE, MC_ALT,
    // MC_SWAP, MC_ROUNDS, MC_MARGIN; MC_MIN_AREA skips the smaller configurations.
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<f64>().ok());
    let d0 = MinCover::legs_as_needed();
    let base = MinCover {
        side: env("MC_SIDE").map_or(d0.side, |v| v as usize),
        altitudes: env("MC_ALT").map_or(d0.altitudes, |v| v as usize),
        swap_rounds: env("MC_SWAP").map_or(d0.swap_rounds, |v| v as usize),
        cover_rounds: env("MC_ROUNDS").map_or(d0.cover_rounds, |v| v as usize),
        margin_db: env("MC_MARGIN").unwrap_or(d0.margin_db),
        tie_seed: env("MC_TIE_SEED").map(|v| v as u64),
        route_budget: match std::env::var("MC_BUDGET").ok().as_deref() {
            Some("none") => None,
            Some(v) => Some(v.parse().expect("MC_BUDGET: a number or none")),
            None => d0.route_budget,
        },
        ..d0
    };
    let min_area_m = env("MC_MIN_AREA").unwrap_or(0.0);
    let only = std::env::var("MC_VARIANT").ok();
    // Each variant keeps its built-in's restarts (`mincover` none, `mincover_detour`
    // `DEFAULT_RESTARTS`) unless MC_RESTARTS sets both.
    let restarts = |builtin: usize| env("MC_RESTARTS").map_or(builtin, |v| v as usize);
    let variants = [
        (
            "every leg",
            MinCover {
                detour: None,
                restarts: restarts(MinCover::default().restarts),
                ..base.clone()
            },
        ),
        (
            "legs as needed",
            MinCover {
                detour: Some(detour),
                restarts: restarts(d0.restarts),
                ..base.clone()
            },
        ),
    ];
    println!(
        "detour {detour}, route budget {:?}, restarts {} and {}, seeds {first}..={last}",
        base.route_budget, variants[0].1.restarts, variants[1].1.restarts
    );
    println!(
        "| area (m) | max_bs | variant | stations | success rate | outage slots | plans with an outage | median plan (ms) |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for (area_m, max_bs) in PAPER_CONFIGS {
        if area_m < min_area_m {
            continue;
        }
        for (name, mc) in &variants {
            if only.as_deref().is_some_and(|o| o != *name) {
                continue;
            }
            let (mut bs, mut ok, mut out) = (0.0, 0.0, 0.0);
            let (mut bad, mut ms) = (Vec::new(), Vec::new());
            for seed in first..=last {
                let mut s = generate(&GenSpec {
                    area_m,
                    tasks: 30,
                    max_bs,
                    seed,
                });
                s.radio.interference = Interference::Orthogonal;
                let t = Instant::now();
                let r = match plan(&s, mc, &PlanOptions::default(), &mut |_| true) {
                    Ok(r) => r,
                    Err(e) => {
                        eprintln!("{area_m} m, seed {seed}: {e}");
                        std::process::exit(1);
                    }
                };
                ms.push(t.elapsed().as_secs_f64() * 1e3);
                if std::env::var_os("MC_VERBOSE").is_some() {
                    eprintln!(
                        "{area_m} m, {name}, seed {seed}: {} stations, {} of {} tasks done, \
                         {:.0} ms (Stage One {:.0}, deployment {:.0}, pruning {:.0}, A* {:.0}); \
                         UAVs with a failed task (id, energy kJ, tasks): {:?}; stations' hash {:016x}",
                        r.metrics.bs_count,
                        r.metrics.completed,
                        s.tasks.len(),
                        ms.last().copied().unwrap_or(0.0),
                        r.timings_ms.stage_one,
                        r.timings_ms.deploy,
                        r.timings_ms.prune,
                        r.timings_ms.astar,
                        r.uavs
                            .iter()
                            .map(|u| (u.id, u.energy_kj.round(), u.failed.clone()))
                            .filter(|x| !x.2.is_empty())
                            .collect::<Vec<_>>(),
                        r.deployment
                            .bs
                            .iter()
                            .flatten()
                            .fold(0xcbf2_9ce4_8422_2325u64, |h, x| {
                                (h ^ x.to_bits()).wrapping_mul(0x0100_0000_01b3)
                            })
                    );
                }
                bs += r.metrics.bs_count as f64;
                ok += r.metrics.success_rate;
                out += r.metrics.outage_slots as f64;
                if r.metrics.outage_slots > 0 {
                    bad.push(seed);
                }
            }
            let n = (last + 1 - first) as f64;
            ms.sort_by(f64::total_cmp);
            println!(
                "| {area_m} | {max_bs} | {name} | {:.1} | {:.3} | {:.1} | {bad:?} | {:.0} |",
                bs / n,
                ok / n,
                out / n,
                ms[ms.len() / 2]
            );
        }
    }
}
