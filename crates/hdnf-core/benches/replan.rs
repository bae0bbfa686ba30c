//! Interactive re-planning (`replan::Replanner`) at 5000 m / 35 stations / 30 tasks, K = 100:
//! the time of one drag step of one station (A* of the affected legs, simulation, metrics),
//! against re-planning every leg from scratch on the same deployment, in the same run.
//!
//! `cargo bench -p hdnf-core --bench replan` prints medians; under `cargo test --benches` it
//! runs one step as a smoke test.

use std::time::Instant;

use hdnf_core::deploy::{self, DEFAULT_DEPLOYER};
use hdnf_core::generator::{GenSpec, generate};
use hdnf_core::plan::{PlanOptions, plan};
use hdnf_core::replan::{Replanner, sinr_slice_db};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let full = std::env::args().any(|a| a == "--bench");
    let seeds: &[u64] = if full { &[0, 1, 2] } else { &[0] };
    for &seed in seeds {
        let s = generate(&GenSpec { area_m: 5000.0, tasks: 30, max_bs: 35, seed });
        let d = deploy::builtin(DEFAULT_DEPLOYER).expect("default deployer");
        let p = plan(&s, d.as_ref(), &PlanOptions::default(), &mut |_| true).expect("plan");
        let routes: Vec<Vec<u64>> = p.uavs.iter().map(|u| u.tasks.clone()).collect();
        let bs = p.deployment.bs.clone();
        let mut r = Replanner::new(&s, &bs, &routes).expect("replanner");
        // A drag: each station in turn, 8 steps of 25 m east then back, 3 m up and down.
        let (mut step_ms, mut scratch_ms, mut slice_ms) = (Vec::new(), Vec::new(), Vec::new());
        let (mut replanned, mut legs, mut rebuilds) = (0usize, 0usize, 0usize);
        let mut reasons = std::collections::BTreeMap::new();
        let stations = if full { bs.len() } else { 1 };
        for i in 0..stations {
            let q0 = r.stations()[i];
            for k in 0..8 {
                let dx = if k < 4 { 25.0 * (k + 1) as f64 } else { 25.0 * (8 - k - 1) as f64 };
                let to = [q0[0] + dx, q0[1], q0[2] + if k % 2 == 0 { 3.0 } else { -3.0 }];
                let t = Instant::now();
                let out = r.move_station(i, to).expect("move");
                step_ms.push(t.elapsed().as_secs_f64() * 1e3);
                replanned += out.stats.legs_replanned;
                legs += out.stats.legs_total;
                rebuilds += out.stats.full_rebuild as usize;
                if out.stats.full_rebuild {
                    *reasons.entry(out.stats.reason).or_insert(0usize) += 1;
                }
                let t = Instant::now();
                let z = sinr_slice_db(r.scenario(), &hdnf_core::channel::Channel::new(r.scenario()), r.sources(), 100.0, 100);
                slice_ms.push(t.elapsed().as_secs_f64() * 1e3);
                std::hint::black_box(z);
            }
            if full || i == 0 {
                let t = Instant::now();
                let fresh = Replanner::new(&s, r.stations(), &routes).expect("replanner");
                scratch_ms.push(t.elapsed().as_secs_f64() * 1e3);
                assert_eq!(fresh.result().uavs, r.result().uavs, "incremental and from-scratch routes differ");
            }
        }
        eprintln!(
            "seed {seed}: {} drag steps; step median {:.1} ms (max {:.1}); from scratch median {:.1} ms; \
             ratio {:.1}x; legs re-planned {replanned}/{legs} ({:.0} %); full rebuilds {rebuilds} {reasons:?}; slice 100x100 median {:.1} ms",
            step_ms.len(),
            median(step_ms.clone()),
            step_ms.iter().cloned().fold(0.0, f64::max),
            median(scratch_ms.clone()),
            median(scratch_ms) / median(step_ms),
            100.0 * replanned as f64 / legs.max(1) as f64,
            median(slice_ms),
        );
    }
}
