//! Honest grasp physics: a power wrap and a thumb–index pinch of a 150 g box lift it 15 cm,
//! carry it 30 cm at a 0.31 m/s peak and set it down with < 1 cm slip in the palm frame; with
//! friction 0.1 the same grasps slip more than 2 cm or drop the box.

use scenes::scenario::{Grasp, GraspScenario, HOLD_MAX_SLIP, HOLD_MIN_RISE, run_grasp};

fn check_holds(grasp: Grasp) {
    let o = run_grasp(&GraspScenario::new(grasp)).expect("scenario sets up");
    assert!(
        o.health.is_none(),
        "{grasp:?}: physics health {:?}",
        o.health
    );
    assert!(
        o.max_rise > HOLD_MIN_RISE,
        "{grasp:?}: box rose only {:.3} m",
        o.max_rise
    );
    assert!(
        o.net_slip < HOLD_MAX_SLIP,
        "{grasp:?}: net slip {:.4} m",
        o.net_slip
    );
    assert!(o.held());
    // Set down where the script carried it (the box may settle or tip a little after release).
    let dxy = (o.final_position - o.place_target).xy().norm();
    assert!(
        dxy < 0.05,
        "{grasp:?}: box ended {dxy:.3} m from the place target"
    );
    eprintln!(
        "{grasp:?}: rise {:.3} m, net slip {:.1} mm, cumulative {:.1} mm",
        o.max_rise,
        o.net_slip * 1e3,
        o.cumulative_slip * 1e3
    );
}

fn check_slips_at_low_friction(grasp: Grasp) {
    let o = run_grasp(&GraspScenario::new(grasp).with_friction(0.1)).expect("scenario sets up");
    // The episode must run its course (a physics blow-up is not a slip) and the box must
    // drop or slip.
    assert!(
        o.health.is_none(),
        "{grasp:?} at μ 0.1: physics health {:?}",
        o.health
    );
    assert!(
        o.failed_honestly(),
        "{grasp:?} at μ 0.1 held: rise {:.3} m, slip {:.4} m",
        o.max_rise,
        o.net_slip
    );
}

#[test]
fn power_grasp_carries_the_box() {
    check_holds(Grasp::Power);
}

#[test]
fn pinch_grasp_carries_the_box() {
    check_holds(Grasp::Pinch);
}

#[test]
fn power_grasp_fails_with_low_friction() {
    check_slips_at_low_friction(Grasp::Power);
}

#[test]
fn pinch_grasp_fails_with_low_friction() {
    check_slips_at_low_friction(Grasp::Pinch);
}
