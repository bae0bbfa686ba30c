//! HDNF-style instances (SPEC §7 generator, Table I fleet): both energy models, Algorithm 1
//! alone and with local search.

use std::time::Instant;

use hdnf_vrp::{
    Customer, EnergyLimit, EnergyModel, Instance, Objective, Options, Reason, route_schedule, solve,
};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// `n` tasks uniform in `[0, side_m]²`, payload U[0.5, 1.5] kg, `a ~ U[0, 900] s`,
/// `b = a + U[1800, 2700] s`; depot (200, 100); 7 UAVs at 20 m/s, 15 kg, 10 000 kJ,
/// η = 500 J/(m·kg); ω_e = 1, ω_wait = 0.5.
fn scenario(seed: u64, n: usize, side_m: f64, model: EnergyModel) -> Instance {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let customers = (0..n)
        .map(|i| {
            let ready_s = rng.random_range(0.0..900.0);
            Customer {
                id: i as u32,
                pos: [rng.random_range(0.0..side_m), rng.random_range(0.0..side_m)],
                demand: rng.random_range(0.5..1.5),
                ready_s,
                due_s: ready_s + rng.random_range(1800.0..2700.0),
                service_s: 0.0,
            }
        })
        .collect();
    Instance {
        depot_pos: [200.0, 100.0],
        depot_due_s: None,
        customers,
        vehicles: 7,
        capacity: 15.0,
        speed: 20.0,
        energy: Some(EnergyLimit {
            eta_j_per_m_kg: 500.0,
            battery_j: 10_000e3,
            model,
        }),
        objective: Objective::Hdnf {
            omega_e: 1.0,
            omega_wait: 0.5,
        },
    }
}

#[test]
fn table_one_scenarios() {
    let mut report = String::new();
    for model in [EnergyModel::CarriedPayload, EnergyModel::PaperLinear] {
        for side_m in [3000.0, 5000.0] {
            let mut served = [0usize; 2];
            for seed in 0..5 {
                let inst = scenario(seed, 30, side_m, model);
                let plain = solve(
                    &inst,
                    &Options {
                        local_search: false,
                        ..Options::default()
                    },
                )
                .unwrap();
                let t = Instant::now();
                let ls = solve(&inst, &Options::default()).unwrap();
                let ms = t.elapsed().as_secs_f64() * 1e3;
                for sol in [&plain, &ls] {
                    assert_eq!(sol.routes.len(), 7);
                    let mut count = [0; 30];
                    for r in &sol.routes {
                        assert!(route_schedule(&inst, r).feasible);
                        r.iter().for_each(|&k| count[k] += 1);
                    }
                    sol.unassigned.iter().for_each(|u| count[u.customer] += 1);
                    assert!(count.iter().all(|&c| c == 1));
                    // Nothing exceeds 15 kg alone, and the windows are long: only energy binds.
                    assert!(sol.unassigned.iter().all(|u| u.reason == Reason::Energy));
                }
                assert!(ls.unassigned.len() <= plain.unassigned.len());
                if ls.unassigned.len() == plain.unassigned.len() {
                    assert!(ls.objective <= plain.objective);
                }
                served[0] += 30 - plain.unassigned.len();
                served[1] += 30 - ls.unassigned.len();
                report += &format!(
                    "{} {side_m} m seed {seed}: unassigned {} -> {}, objective {:.0} -> {:.0} ({ms:.0} ms)\n",
                    model.as_str(),
                    plain.unassigned.len(),
                    ls.unassigned.len(),
                    plain.objective,
                    ls.objective
                );
            }
            report += &format!(
                "  served of 150: insertion {}, local search {}\n",
                served[0], served[1]
            );
        }
    }
    println!("{report}");
}
