//! Property: on random small instances, every returned route is feasible and every customer is
//! either on exactly one route or unassigned (exactly once overall).

use hdnf_vrp::{
    Customer, EnergyLimit, EnergyModel, Instance, Objective, Options, SolveError, route_schedule,
    solve,
};
use proptest::prelude::*;

const EPS: f64 = 1e-6;

fn customer() -> impl Strategy<Value = Customer> {
    (
        (0.0..100.0f64, 0.0..100.0f64),
        0.0..4.0f64,
        0.0..200.0f64,
        0.0..300.0f64,
        0.0..10.0f64,
    )
        .prop_map(|((x, y), demand, ready_s, width_s, service_s)| Customer {
            id: 0,
            pos: [x, y],
            demand,
            ready_s,
            due_s: ready_s + width_s,
            service_s,
        })
}

fn instance() -> impl Strategy<Value = Instance> {
    (
        prop::collection::vec(customer(), 0..12),
        1..4usize,
        1.0..10.0f64,
        prop::option::of(200.0..600.0f64),
        0.5..2.0f64,
        prop::option::of((0.0..2.0f64, 50.0..2000.0f64, any::<bool>())),
        prop::option::of((0.0..2.0f64, 0.0..2.0f64)),
    )
        .prop_map(
            |(mut customers, vehicles, capacity, depot_due_s, speed, energy, weights)| {
                for (i, c) in customers.iter_mut().enumerate() {
                    c.id = i as u32;
                }
                Instance {
                    depot_pos: [50.0, 50.0],
                    depot_due_s,
                    customers,
                    vehicles,
                    capacity,
                    speed,
                    energy: energy.map(|(eta, battery_j, carried)| EnergyLimit {
                        eta_j_per_m_kg: eta,
                        battery_j,
                        model: if carried {
                            EnergyModel::CarriedPayload
                        } else {
                            EnergyModel::PaperLinear
                        },
                    }),
                    objective: match weights {
                        None => Objective::Distance,
                        Some((omega_e, omega_wait)) => Objective::Hdnf {
                            omega_e,
                            omega_wait,
                        },
                    },
                }
            },
        )
}

/// Independent feasibility check of one route (customer indices).
fn route_is_feasible(inst: &Instance, route: &[usize]) -> bool {
    let d = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
    let mut t = 0.0;
    let mut prev = inst.depot_pos;
    let mut legs = Vec::new();
    for &k in route {
        let c = &inst.customers[k];
        let leg = d(prev, c.pos);
        legs.push((leg, c.demand));
        t = (t + leg / inst.speed).max(c.ready_s);
        if t > c.due_s + EPS {
            return false;
        }
        t += c.service_s;
        prev = c.pos;
    }
    let back = d(prev, inst.depot_pos);
    t += back / inst.speed;
    if inst.depot_due_s.is_some_and(|due| t > due + EPS) {
        return false;
    }
    let load: f64 = legs.iter().map(|l| l.1).sum();
    if load > inst.capacity + EPS {
        return false;
    }
    if let Some(e) = inst.energy {
        let length: f64 = legs.iter().map(|l| l.0).sum::<f64>() + back;
        let energy = match e.model {
            EnergyModel::PaperLinear => e.eta_j_per_m_kg * length * load,
            EnergyModel::CarriedPayload => {
                let mut on_board = load;
                let mut sum = 0.0;
                for (leg, demand) in &legs {
                    sum += leg * on_board;
                    on_board -= demand;
                }
                e.eta_j_per_m_kg * sum
            }
        };
        if energy > e.battery_j * (1.0 + 1e-9) + EPS {
            return false;
        }
    }
    true
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn routes_feasible_and_customers_once(
        inst in instance(),
        local_search in any::<bool>(),
        strict in any::<bool>(),
        seed in any::<u64>(),
    ) {
        let opts = Options { strict, local_search, seed, iterations: 100 };
        match solve(&inst, &opts) {
            Err(SolveError::Infeasible { customer, .. }) => {
                prop_assert!(strict);
                prop_assert!(customer < inst.customers.len());
            }
            Err(e) => prop_assert!(false, "unexpected error {e}"),
            Ok(sol) => {
                prop_assert_eq!(sol.routes.len(), inst.vehicles);
                let mut seen = vec![0usize; inst.customers.len()];
                for route in &sol.routes {
                    prop_assert!(route_is_feasible(&inst, route), "infeasible route {:?}", route);
                    prop_assert!(route_schedule(&inst, route).feasible);
                    for &k in route {
                        seen[k] += 1;
                    }
                }
                for u in &sol.unassigned {
                    seen[u.customer] += 1;
                }
                prop_assert!(seen.iter().all(|&s| s == 1), "seen {:?}", seen);
                if strict {
                    prop_assert!(sol.unassigned.is_empty());
                }
                // Local search never does worse than Algorithm 1 alone.
                if local_search {
                    let plain = solve(&inst, &Options { local_search: false, ..opts.clone() });
                    if let Ok(plain) = plain {
                        prop_assert!(sol.unassigned.len() <= plain.unassigned.len());
                        if sol.unassigned.len() == plain.unassigned.len() {
                            prop_assert!(sol.objective <= plain.objective + 1e-9 * plain.objective.abs().max(1.0));
                        }
                    }
                }
            }
        }
    }
}
