//! Data-driven unit tests: each case is a tiny instance in a line format and the expected
//! rendering of what is under test.
//!
//! Format, one item per line:
//! `fleet V cap C [speed S]`, `energy carried|linear ETA BATTERY`, `objective distance` or
//! `objective hdnf OMEGA_E OMEGA_WAIT`, `depot X Y [due T]`, and per customer
//! `c X Y DEMAND READY DUE SERVICE`.

use super::*;
use crate::problem::{Problem, Route};

fn tiny(spec: &str) -> Instance {
    let mut inst = Instance {
        depot_pos: [0.0, 0.0],
        depot_due_s: None,
        customers: Vec::new(),
        vehicles: 1,
        capacity: f64::INFINITY,
        speed: 1.0,
        energy: None,
        objective: Objective::Distance,
    };
    for line in spec.lines().map(str::trim).filter(|l| !l.is_empty()) {
        let t: Vec<&str> = line.split_whitespace().collect();
        let f = |i: usize| -> f64 { t[i].parse().unwrap() };
        match t[0] {
            "fleet" => {
                inst.vehicles = t[1].parse().unwrap();
                inst.capacity = f(3);
                if t.len() > 5 {
                    inst.speed = f(5);
                }
            }
            "energy" => {
                let model = match t[1] {
                    "carried" => EnergyModel::CarriedPayload,
                    "linear" => EnergyModel::PaperLinear,
                    other => panic!("model {other}"),
                };
                inst.energy = Some(EnergyLimit {
                    eta_j_per_m_kg: f(2),
                    battery_j: f(3),
                    model,
                });
            }
            "objective" => {
                inst.objective = match t[1] {
                    "distance" => Objective::Distance,
                    _ => Objective::Hdnf {
                        omega_e: f(2),
                        omega_wait: f(3),
                    },
                }
            }
            "depot" => {
                inst.depot_pos = [f(1), f(2)];
                if t.len() > 4 {
                    inst.depot_due_s = Some(f(4));
                }
            }
            "c" => inst.customers.push(Customer {
                id: inst.customers.len() as u32,
                pos: [f(1), f(2)],
                demand: f(3),
                ready_s: f(4),
                due_s: f(5),
                service_s: f(6),
            }),
            other => panic!("unknown line {other}"),
        }
    }
    inst
}

fn num(x: f64) -> String {
    let r = (x * 1000.0).round() / 1000.0;
    if r == 0.0 { "0".into() } else { format!("{r}") }
}

fn render_solution(res: Result<Solution, SolveError>) -> String {
    match res {
        Err(e) => format!("error: {e}"),
        Ok(s) => {
            let un: Vec<String> = s
                .unassigned
                .iter()
                .map(|u| format!("{}:{}", u.customer, u.reason))
                .collect();
            format!(
                "routes={:?} unassigned=[{}] distance={} objective={}",
                s.routes,
                un.join(","),
                num(s.distance),
                num(s.objective)
            )
        }
    }
}

fn opts(strict: bool, local_search: bool) -> Options {
    Options {
        strict,
        local_search,
        seed: 7,
        iterations: 200,
    }
}

/// Solves with Algorithm 1 only, and also with local search: `expect` must hold for both
/// unless the line has a `|`, in which case the part after it is for local search.
fn check_solve(input: &str, strict: bool, expect: &str) {
    let inst = tiny(input);
    let (plain, ls) = expect.split_once(" | ").unwrap_or((expect, expect));
    assert_eq!(
        render_solution(solve(&inst, &opts(strict, false))),
        plain,
        "insertion only:\n{input}"
    );
    assert_eq!(
        render_solution(solve(&inst, &opts(strict, true))),
        ls,
        "local search:\n{input}"
    );
}

fn check_schedule(input: &str, route: &[usize], expect: &str) {
    let inst = tiny(input);
    let s = route_schedule(&inst, route);
    let stops: Vec<String> = s
        .stops
        .iter()
        .map(|st| {
            format!(
                "{}@{}+{}w->{}",
                st.customer,
                num(st.arrival_s),
                num(st.wait_s),
                num(st.departure_s)
            )
        })
        .collect();
    let got = format!(
        "stops=[{}] return={} distance={} energy_j={} load={} wait={} feasible={}",
        stops.join(" "),
        num(s.return_s),
        num(s.distance),
        num(s.energy_j),
        num(s.load),
        num(s.wait_s),
        s.feasible
    );
    assert_eq!(got, expect, "input:\n{input}");
}

// Legs: depot→(3,4) 5 m, (3,4)→(3,0) 4 m, (3,0)→depot 3 m; L = 12 m; demands 2 kg and 1 kg.
const TWO_STOPS: &str = "fleet 1 cap 10
    c 3 4 2 0 100 1
    c 3 0 1 0 100 1";

#[test]
fn energy_of_both_models() {
    // carried_payload: η·(5·3 + 4·1 + 3·0) = 10·19 = 190 J.
    check_schedule(
        &format!("{TWO_STOPS}\nenergy carried 10 1000"),
        &[0, 1],
        "stops=[0@5+0w->6 1@10+0w->11] return=14 distance=12 energy_j=190 load=3 wait=0 feasible=true",
    );
    // paper_linear: η·L·Σw = 10·12·3 = 360 J, over a 300 J battery.
    check_schedule(
        &format!("{TWO_STOPS}\nenergy linear 10 300"),
        &[0, 1],
        "stops=[0@5+0w->6 1@10+0w->11] return=14 distance=12 energy_j=360 load=3 wait=0 feasible=false",
    );
    // The reverse order: carried_payload 10·(3·3 + 4·2 + 5·0) = 170 J; linear unchanged.
    check_schedule(
        &format!("{TWO_STOPS}\nenergy carried 10 1000"),
        &[1, 0],
        "stops=[1@3+0w->4 0@8+0w->9] return=14 distance=12 energy_j=170 load=3 wait=0 feasible=true",
    );
    check_schedule(
        &format!("{TWO_STOPS}\nenergy linear 10 1000"),
        &[1, 0],
        "stops=[1@3+0w->4 0@8+0w->9] return=14 distance=12 energy_j=360 load=3 wait=0 feasible=true",
    );
    // No energy model: Ẽ = 0. An index out of range is skipped and makes the route infeasible.
    check_schedule(
        TWO_STOPS,
        &[0, 9],
        "stops=[0@5+0w->6] return=11 distance=10 energy_j=0 load=2 wait=0 feasible=false",
    );
}

#[test]
fn insertion_energy_delta_matches_recomputation() {
    for model in ["carried", "linear"] {
        let inst = tiny(&format!(
            "{TWO_STOPS}\nc 6 2 0.5 0 100 0\nenergy {model} 10 1e9\nobjective hdnf 1 0"
        ));
        let pb = Problem::new(&inst, &[0, 1, 2], true);
        let mut base = Route {
            nodes: vec![1, 2],
            ..Route::default()
        };
        base.update(&pb);
        for p in 0..=2 {
            let delta = base.insertion_cost(&pb, p, 3, true);
            let mut after = base.clone();
            after.nodes.insert(p, 3);
            after.update(&pb);
            assert!(
                (after.energy_j - base.energy_j - delta).abs() < 1e-9,
                "{model} p={p}: {} vs {}",
                after.energy_j - base.energy_j,
                delta
            );
        }
    }
}

#[test]
fn reasons() {
    // Payload: demand alone over the capacity.
    check_solve(
        "fleet 2 cap 3\nc 1 0 5 0 100 0",
        false,
        "routes=[[], []] unassigned=[0:payload] distance=0 objective=0",
    );
    // Time window: 100 m away at 1 m/s, due at 50 s.
    check_solve(
        "fleet 2 cap 3\nc 100 0 1 0 50 0",
        false,
        "routes=[[], []] unassigned=[0:time_window] distance=0 objective=0",
    );
    // Depot due time counts as a time window.
    check_solve(
        "fleet 1 cap 3\ndepot 0 0 due 150\nc 100 0 1 0 500 0",
        false,
        "routes=[[]] unassigned=[0:time_window] distance=0 objective=0",
    );
    // Energy: carried_payload 10·(10·1) = 100 J over a 50 J battery.
    check_solve(
        "fleet 1 cap 3\nenergy carried 10 50\nc 10 0 1 0 100 0",
        false,
        "routes=[[]] unassigned=[0:energy] distance=0 objective=0",
    );
    // Most frequent first failure: customer 0 (more urgent) fills vehicle 0, so customer 1 fails
    // payload at its 2 positions there and time window at the 1 position of each empty vehicle.
    let mixed =
        |vehicles: usize| format!("fleet {vehicles} cap 3\nc 1 0 3 0 10 0\nc 100 0 1 0 50 0");
    // 2 payload vs 1 time window.
    check_solve(
        &mixed(2),
        false,
        "routes=[[0], []] unassigned=[1:payload] distance=2 objective=2",
    );
    // 2 vs 2: the tie goes to payload.
    check_solve(
        &mixed(3),
        false,
        "routes=[[0], [], []] unassigned=[1:payload] distance=2 objective=2",
    );
    // 2 vs 3: time window.
    check_solve(
        &mixed(4),
        false,
        "routes=[[0], [], [], []] unassigned=[1:time_window] distance=2 objective=2",
    );
    // Time window is checked before energy: customer 0 only breaks the energy limit, customer 1
    // breaks both and is a time-window case.
    check_solve(
        "fleet 2 cap 3\nenergy carried 1 1\nc 1 0 3 0 10 0\nc 100 0 1 0 50 0",
        false,
        "routes=[[], []] unassigned=[0:energy,1:time_window] distance=0 objective=0",
    );
}

#[test]
fn strict_and_partial_modes() {
    let input = "fleet 1 cap 3\nc 10 0 1 0 100 0\nc 100 0 1 0 50 0\nc 0 10 1 0 200 0";
    check_solve(
        input,
        true,
        "error: customer 1 cannot be inserted anywhere (time_window)",
    );
    check_solve(
        input,
        false,
        "routes=[[2, 0]] unassigned=[1:time_window] distance=34.142 objective=34.142",
    );
    // Strict mode with everything insertable gives the same plan as partial mode.
    let ok = "fleet 2 cap 2\nc 10 0 1 0 15 0\nc 20 0 1 0 100 0\nc 0 10 1 0 100 0";
    check_solve(
        ok,
        true,
        "routes=[[0, 1], [2]] unassigned=[] distance=60 objective=60",
    );
    check_solve(
        ok,
        false,
        "routes=[[0, 1], [2]] unassigned=[] distance=60 objective=60",
    );
}

#[test]
fn wait_penalty() {
    // One customer 10 m away, ready at 50 s: it waits 40 s.
    check_solve(
        "fleet 1 cap 3\nobjective hdnf 0 1\nc 10 0 1 50 100 0",
        false,
        "routes=[[0]] unassigned=[] distance=20 objective=40",
    );
    check_schedule(
        "fleet 1 cap 3\nc 10 0 1 50 100 5",
        &[0],
        "stops=[0@10+40w->55] return=65 distance=20 energy_j=0 load=1 wait=40 feasible=true",
    );
    // ΔW picks the position: customer 1 (ready 15 s) alone in the empty vehicle would arrive at
    // 10 s and wait 5 s; after customer 0 it arrives at 24.1 s and waits 0 s.
    check_solve(
        "fleet 2 cap 3\nobjective hdnf 0 1\nc 10 0 1 0 100 0\nc 0 10 1 15 200 0",
        false,
        "routes=[[0, 1], []] unassigned=[] distance=34.142 objective=0",
    );
    // ω_e·ΔẼ + ω_wait·ΔW together: the 200 J of a direct trip plus 40 s of waiting.
    check_solve(
        "fleet 1 cap 3\nenergy carried 10 1000\nobjective hdnf 0.5 2\nc 10 0 2 50 100 0",
        false,
        "routes=[[0]] unassigned=[] distance=20 objective=180",
    );
}

#[test]
fn invalid_instances_are_errors() {
    let cases = [
        (
            "fleet 1 cap 3\nc 1 0 NaN 0 10 0",
            "invalid instance: customers[0].demand must be finite and >= 0, got NaN",
        ),
        (
            "fleet 1 cap 3\nc 1 0 -1 0 10 0",
            "invalid instance: customers[0].demand must be finite and >= 0, got -1",
        ),
        (
            "fleet 1 cap 3\nc 1 0 1 20 10 0",
            "invalid instance: customers[0].due_s must be >= ready_s, got 10",
        ),
        (
            "fleet 1 cap 3\nc inf 0 1 0 10 0",
            "invalid instance: customers[0].pos must be finite, got [inf, 0.0]",
        ),
        (
            "fleet 0 cap 3",
            "invalid instance: vehicles must be between 1 and 100000, got 0",
        ),
        (
            "fleet 100001 cap 3",
            "invalid instance: vehicles must be between 1 and 100000, got 100001",
        ),
        (
            "fleet 1 cap -3",
            "invalid instance: capacity must be >= 0, got -3",
        ),
        (
            "fleet 1 cap 3 speed 0",
            "invalid instance: speed must be finite and > 0, got 0",
        ),
        (
            "fleet 1 cap 3\nenergy carried NaN 5",
            "invalid instance: energy.eta_j_per_m_kg must be finite and >= 0, got NaN",
        ),
        (
            "fleet 1 cap 3\nobjective hdnf 1 -1",
            "invalid instance: objective.omega_wait must be finite and >= 0, got -1",
        ),
        (
            "fleet 1 cap 3\nc 1e308 0 1 0 10 0\nc -1e308 0 1 0 10 0",
            "invalid instance: coordinates too large: distances or travel times overflow",
        ),
    ];
    for (input, expect) in cases {
        assert_eq!(
            render_solution(solve(&tiny(input), &Options::default())),
            format!("error: {expect}")
        );
    }
}

#[test]
fn deterministic_for_a_seed() {
    let input = "fleet 3 cap 4
        c 10 0 1 0 100 0
        c 20 5 2 0 100 0
        c 0 10 1 5 60 0
        c -5 -5 1 0 100 2
        c 7 7 2 10 90 1
        c 12 -3 1 0 100 0";
    let inst = tiny(input);
    let a = solve(&inst, &opts(false, true)).unwrap();
    let b = solve(&inst, &opts(false, true)).unwrap();
    assert_eq!(a, b);
    let plain = solve(&inst, &opts(false, false)).unwrap();
    assert!(a.objective <= plain.objective + 1e-9);
}

#[test]
fn empty_instance() {
    check_solve(
        "fleet 2 cap 3",
        false,
        "routes=[[], []] unassigned=[] distance=0 objective=0",
    );
}

mod o1_checks {
    //! The O(1) insertion check and cost must agree with a full re-simulation of the route.
    use super::*;
    use crate::construct::sequential_insertion;
    use crate::problem::Check;
    use proptest::prelude::*;

    fn instance() -> impl Strategy<Value = Instance> {
        let customer = (
            0.0..100.0f64,
            0.0..100.0f64,
            0.0..3.0f64,
            0.0..150.0f64,
            0.0..250.0f64,
            0.0..10.0f64,
        )
            .prop_map(|(x, y, demand, ready_s, w, service_s)| Customer {
                id: 0,
                pos: [x, y],
                demand,
                ready_s,
                due_s: ready_s + w,
                service_s,
            });
        (
            prop::collection::vec(customer, 1..14),
            1..4usize,
            2.0..12.0f64,
            prop::option::of(250.0..600.0f64),
            prop::option::of((0.1..2.0f64, 100.0..3000.0f64, any::<bool>())),
            0.0..2.0f64,
        )
            .prop_map(
                |(customers, vehicles, capacity, depot_due_s, energy, omega_wait)| Instance {
                    depot_pos: [50.0, 50.0],
                    depot_due_s,
                    customers,
                    vehicles,
                    capacity,
                    speed: 1.0,
                    energy: energy.map(|(eta, battery_j, carried)| EnergyLimit {
                        eta_j_per_m_kg: eta,
                        battery_j,
                        model: if carried {
                            EnergyModel::CarriedPayload
                        } else {
                            EnergyModel::PaperLinear
                        },
                    }),
                    objective: Objective::Hdnf {
                        omega_e: 1.0,
                        omega_wait,
                    },
                },
            )
    }

    proptest! {
        #[test]
        fn check_and_cost_match_resimulation(inst in instance()) {
            let all: Vec<usize> = (0..inst.customers.len()).collect();
            let pb = Problem::new(&inst, &all, true);
            let Ok(built) = sequential_insertion(&pb, inst.vehicles, false) else {
                return Err(TestCaseError::fail("partial mode cannot fail"));
            };
            for route in &built.routes {
                prop_assert!(route.feasible());
                for c in 1..pb.nn {
                    if route.nodes.contains(&c) {
                        continue;
                    }
                    for p in 0..=route.len() {
                        let mut after = route.clone();
                        after.nodes.insert(p, c);
                        after.update(&pb);
                        let ok = matches!(route.check(&pb, p, c), Check::Ok);
                        prop_assert_eq!(ok, after.feasible(), "c={} p={} route={:?}", c, p, route.nodes);
                        let delta = route.insertion_cost(&pb, p, c, true);
                        prop_assert!((after.cost - route.cost - delta).abs() < 1e-6 * after.cost.abs().max(1.0),
                            "cost delta {} vs {}", delta, after.cost - route.cost);
                    }
                }
            }
        }

        /// The local search's scan of a route takes the position that the loop of
        /// `insertion_cost` and `check` takes, with the same blinks and the same best cost,
        /// from any best so far.
        #[test]
        fn best_insertion_is_the_plain_loop(inst in instance(), blinks in any::<u64>(), start in prop::option::of(0.0..3000.0f64)) {
            let all: Vec<usize> = (0..inst.customers.len()).collect();
            let pb = Problem::new(&inst, &all, true);
            let Ok(built) = sequential_insertion(&pb, inst.vehicles, false) else {
                return Err(TestCaseError::fail("partial mode cannot fail"));
            };
            for route in &built.routes {
                for c in (1..pb.nn).filter(|c| !route.nodes.contains(c)) {
                    let blink = |p: usize| (blinks >> ((p + c) % 64)) & 1 == 1 && p.is_multiple_of(3);
                    let (mut want_best, mut want) = (start.unwrap_or(f64::INFINITY), None);
                    for p in 0..=route.len() {
                        if blink(p) {
                            continue;
                        }
                        let cost = route.insertion_cost(&pb, p, c, true);
                        if cost < want_best && matches!(route.check(&pb, p, c), Check::Ok) {
                            want_best = cost;
                            want = Some(p);
                        }
                    }
                    let (mut best, mut p) = (start.unwrap_or(f64::INFINITY), 0);
                    let got = route.best_insertion(&pb, c, &mut best, || {
                        p += 1;
                        blink(p - 1)
                    });
                    prop_assert_eq!(got, want, "c={} route={:?}", c, route.nodes);
                    prop_assert_eq!(best.to_bits(), want_best.to_bits());
                    prop_assert_eq!(p, route.len() + 1, "a blink asked at every position");
                }
            }
        }
    }
}
