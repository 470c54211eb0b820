//! End to end: the robot self-check (the main command until the tasks exist) passes.

#[test]
fn self_check_passes() {
    let report = harness::selfcheck::run().expect("self-check runs");
    for c in &report.checks {
        assert!(
            c.passed,
            "{}: {} (required {})",
            c.name, c.measured, c.requirement
        );
    }
    assert!(report.checks.len() >= 6);
}
