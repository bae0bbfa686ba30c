#[test]
fn outage_intervals_group_consecutive_slots() {
    let db = [20.0, 10.0, 11.0, 20.0, 5.0, 20.0, 13.9, 13.9];
    assert_eq!(
        super::outage_intervals_s(&db, 14.0),
        vec![[1.0, 2.0], [4.0, 4.0], [6.0, 7.0]]
    );
    assert!(super::outage_intervals_s(&[15.0; 4], 14.0).is_empty());
}
