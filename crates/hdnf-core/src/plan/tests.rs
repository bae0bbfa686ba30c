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
