#[test]
fn outage_intervals_group_consecutive_slots() {
    let db = [20.0, 10.0, 11.0, 20.0, 5.0, 20.0, 13.9, 13.9];
    assert_eq!(
        super::outage_intervals_s(&db, 14.0),
        vec![[1.0, 2.0], [4.0, 4.0], [6.0, 7.0]]
    );
    assert!(super::outage_intervals_s(&[15.0; 4], 14.0).is_empty());
}

#[test]
fn a_plan_builds_one_c2_field_for_its_final_deployment() {
    // The A*, the simulation and the metrics read the same field: one per plan, not one per
    // reader (the deployer may evaluate candidates; the grid deployer does not).
    let s = super::example_scenario();
    let opts = super::PlanOptions::default();
    let before = crate::c2::built_on_this_thread();
    let result = super::plan(&s, &crate::deploy::Grid, &opts, &mut |_| true).expect("plans");
    let built = crate::c2::built_on_this_thread() - before;
    assert_eq!(built, 1, "a plan built {built} C2 fields");
    assert!(!result.uavs.is_empty());
}

#[test]
fn every_event_a_plan_emits_is_named_by_its_stage_tag() {
    let s = super::example_scenario();
    let mut seen = Vec::new();
    super::plan(
        &s,
        &crate::deploy::Greedy3d::default(),
        &super::PlanOptions::default(),
        &mut |e| {
            let json = serde_json::to_value(&e).expect("serialises");
            assert_eq!(json["stage"], e.name());
            if !seen.contains(&e.name()) {
                seen.push(e.name());
            }
            true
        },
    )
    .expect("plans");
    // Every name, first seen in NAMES' order.
    assert_eq!(seen, super::PlanEvent::NAMES);
}

/// The stop probe ends a plan inside the stages that emit no event for long: Stage One's
/// local search, and the A* legs (after pruning, before the first trajectory).
#[test]
fn the_stop_probe_ends_a_plan_in_stage_one_and_in_the_astar() {
    use super::{PlanError, PlanOptions, example_scenario, plan, plan_until};
    use std::cell::RefCell;
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    let s = example_scenario();
    let dep = crate::deploy::builtin("greedy3d").expect("built in");
    let opts = PlanOptions::default();
    // Stop at once: Stage One never reports.
    let seen = RefCell::new(Vec::new());
    let r = plan_until(
        &s,
        dep.as_ref(),
        &opts,
        &mut |e| {
            seen.borrow_mut().push(e.name());
            true
        },
        &|| true,
    );
    assert!(matches!(r, Err(PlanError::Cancelled)), "{r:?}");
    assert!(seen.borrow().is_empty(), "{:?}", seen.borrow());
    // Stop once the stations are pruned: no trajectory is reported.
    // Atomics: the A* legs ask from every worker.
    let pruned = AtomicBool::new(false);
    let asked = AtomicUsize::new(0);
    let seen = RefCell::new(Vec::new());
    let r = plan_until(
        &s,
        dep.as_ref(),
        &opts,
        &mut |e| {
            if e.name() == "pruned" {
                pruned.store(true, Ordering::SeqCst);
            }
            seen.borrow_mut().push(e.name());
            true
        },
        &|| {
            asked.fetch_add(1, Ordering::SeqCst);
            pruned.load(Ordering::SeqCst)
        },
    );
    assert!(matches!(r, Err(PlanError::Cancelled)), "{r:?}");
    let seen = seen.into_inner();
    assert_eq!(seen.last(), Some(&"pruned"), "{seen:?}");
    assert!(asked.load(Ordering::SeqCst) > 1, "asked in Stage One too");
    // A probe that never stops gives `plan`'s result.
    let a = plan(&s, dep.as_ref(), &opts, &mut |_| true).unwrap();
    let b = plan_until(&s, dep.as_ref(), &opts, &mut |_| true, &|| false).unwrap();
    assert_eq!(a.uavs, b.uavs);
    assert_eq!(a.deployment, b.deployment);
}

/// The plan's parallel parts (`crate::par`: Stage One beside the candidate graph, the A* legs,
/// the cover, the pruning, the simulation) give the plan of one worker, on a pool of four (more
/// workers than this machine may have cores, so that the legs interleave in other orders).
#[test]
fn a_plan_is_the_same_on_one_worker_and_on_four() {
    use super::{PlanOptions, plan};
    use crate::generator::{GenSpec, generate};
    let pool = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .expect("a pool")
    };
    let (one, four) = (pool(1), pool(4));
    let dep = crate::deploy::builtin(crate::deploy::DEFAULT_DEPLOYER).expect("built in");
    let s = generate(&GenSpec {
        area_m: 5000.0,
        tasks: 30,
        max_bs: 35,
        seed: 1,
    });
    let run = |p: &rayon::ThreadPool| {
        p.install(|| plan(&s, dep.as_ref(), &PlanOptions::default(), &mut |_| true))
            .expect("plans")
    };
    let (a, b) = (run(&one), run(&four));
    assert_eq!(a.deployment, b.deployment);
    assert_eq!(a.uavs, b.uavs);
    assert_eq!(a.metrics, b.metrics);
    assert!(a.metrics.bs_count > 0 && !a.uavs.is_empty());
}
