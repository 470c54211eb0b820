//! Position-priority IK with a bounded orientation relaxation, and the IK residual a plan
//! reports.
//!
//! OKAMI and ORION track the human's full hand pose (palm position and orientation), warped or
//! registered into the robot's scene. On the RM65 many of those poses cannot be reached as a
//! whole: where the human lifts or carries an object, the human wrist's orientation at that
//! point lies outside what the 6-DoF arm can do there (measured noise-free: ORION's pose IK
//! then stops 4–5 cm short at 0.13–0.17 rad, OKAMI's differential IK 10 cm short with joint 1
//! at its limit, on every task). A weighted pose IK trades the two against each other, so the
//! palm ends centimetres from where the hand must be. An implementation run on this arm gives
//! up orientation before position, as a task-priority IK does (position the primary task,
//! orientation the secondary one; Siciliano & Slotine 1991), with a bound on how much
//! orientation it gives up.
//!
//! [`relax`] does that with the method's own solver: it solves at the method's orientation
//! weight; if the palm misses by more than [`Relaxation::position_tolerance`], it solves again
//! at successively smaller weights ([`Relaxation::factors`]) and takes the first solution
//! that reaches the position with at most [`Relaxation::max_rotation`] of orientation error;
//! if none does, the one closest in position within that bound (or the method's own solution).
//! The method's own acceptance then judges the result as before. [`IkResidual`] collects the
//! largest residuals over a plan for `trials.csv`.

use serde::{Deserialize, Serialize};

/// A palm that a baseline's IK leaves farther than this from its target stops the robot there,
/// a safety stop [m]; what was done before the stop is judged as usual (a stop after the last
/// place can still succeed). Ours, the same for OKAMI and ORION: neither publishes one. Their
/// controllers execute whatever their IK gives, but on this arm an unreachable target leaves a
/// joint at its limit (the RM65's joint 1 sits 0.48 rad from its limit at home) and the arm
/// would flail towards it. A closer miss is executed as the IK's nearest pose, and its
/// consequence (a missed grasp, a wrong place) is judged physically.
pub const SAFETY_STOP: f64 = 0.1;
/// How long the stopped robot holds before the plan ends [s] (ours).
pub const STOP_HOLD: f64 = 0.5;

/// How far the orientation relaxation goes (all values ours: neither OKAMI nor ORION
/// publishes one for an arm that cannot reach the human's pose).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Relaxation {
    /// A palm within this of its target position is reached [m]: 1 cm (ours; a palm that
    /// close to where the plan needs it still brings the fingers onto the object it follows).
    pub position_tolerance: f64,
    /// The successive factors on the method's orientation weight, down to 1/16 of it.
    pub factors: [f64; 4],
    /// The most orientation error a relaxed solution may have [rad]: 45°, beyond which the
    /// hand no longer approaches the object from the side the human did.
    pub max_rotation: f64,
}

impl Default for Relaxation {
    fn default() -> Self {
        Self {
            position_tolerance: 0.01,
            factors: [0.5, 0.25, 0.125, 0.0625],
            max_rotation: std::f64::consts::FRAC_PI_4,
        }
    }
}

/// A solve's result: the solver's value (a configuration), its palm position error [m] and
/// orientation error [rad], and the factor on the orientation weight it was solved at (1: not
/// relaxed).
#[derive(Debug, Clone, PartialEq)]
pub struct Relaxed<T> {
    pub value: T,
    pub position_error: f64,
    pub rotation_error: f64,
    pub factor: f64,
}

/// Solves at the method's orientation weight `weight`, then, while the position is missed,
/// at `weight × factor` for each of `r`'s factors (see the module doc). `solve(w)` runs the
/// method's solver at orientation weight `w` and returns its value with its position and
/// orientation errors.
pub fn relax<T>(
    weight: f64,
    r: &Relaxation,
    mut solve: impl FnMut(f64) -> (T, f64, f64),
) -> Relaxed<T> {
    let (value, position_error, rotation_error) = solve(weight);
    let mut best = Relaxed {
        value,
        position_error,
        rotation_error,
        factor: 1.0,
    };
    if best.position_error <= r.position_tolerance {
        return best;
    }
    for &factor in &r.factors {
        let (value, pe, re) = solve(weight * factor);
        if re > r.max_rotation {
            continue;
        }
        let c = Relaxed {
            value,
            position_error: pe,
            rotation_error: re,
            factor,
        };
        if pe <= r.position_tolerance {
            return c;
        }
        if pe < best.position_error {
            best = c;
        }
    }
    best
}

/// The largest IK residuals of a plan's hand targets: what the method's arm IK left between
/// the palm it planned and the pose it was asked for (written to `trials.csv` as
/// `ik_position_m`, `ik_rotation_rad`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct IkResidual {
    /// Largest palm position error [m].
    pub position_m: f64,
    /// Largest palm orientation error [rad].
    pub rotation_rad: f64,
    /// Targets solved.
    pub targets: usize,
}

impl IkResidual {
    /// Adds one solved target.
    pub fn add<T>(&mut self, s: &Relaxed<T>) {
        self.add_errors(s.position_error, s.rotation_error);
    }

    /// Adds one solved target by its errors.
    pub fn add_errors(&mut self, position: f64, rotation: f64) {
        self.position_m = self.position_m.max(position);
        self.rotation_rad = self.rotation_rad.max(rotation);
        self.targets += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A solver whose position error falls as the orientation weight does (the trade a
    /// weighted pose IK makes at an unreachable pose).
    fn trade(w: f64) -> ((), f64, f64) {
        ((), 0.25 * w, 0.5 - w)
    }

    #[test]
    fn a_reached_pose_is_not_relaxed() {
        let s = relax(0.2, &Relaxation::default(), |_| ((), 0.001, 0.1));
        assert_eq!(s.factor, 1.0);
        assert_eq!(s.position_error, 0.001);
    }

    #[test]
    fn a_missed_pose_gives_up_orientation_until_the_position_is_reached() {
        // 0.2 → 0.05 m; 0.1 → 0.025; 0.05 → 0.0125; 0.025 → 0.00625 (reached, 0.475 rad).
        let s = relax(0.2, &Relaxation::default(), trade);
        assert_eq!(s.factor, 0.125);
        assert!(s.position_error <= 0.01 && (s.rotation_error - 0.475).abs() < 1e-12);
    }

    #[test]
    fn the_relaxation_stops_at_its_orientation_bound() {
        let r = Relaxation {
            max_rotation: 0.42,
            ..Relaxation::default()
        };
        // Only w = 0.1 (0.40 rad) is within the bound; w = 0.05 (0.45 rad) and below are not.
        let s = relax(0.2, &r, trade);
        assert_eq!(s.factor, 0.5);
        assert!((s.position_error - 0.025).abs() < 1e-12);
        // With nothing within the bound, the method's own solution stands.
        let r = Relaxation {
            max_rotation: 0.2,
            ..Relaxation::default()
        };
        assert_eq!(relax(0.2, &r, trade).factor, 1.0);
    }

    #[test]
    fn the_residual_keeps_the_largest_errors() {
        let mut r = IkResidual::default();
        r.add_errors(0.01, 0.3);
        r.add_errors(0.004, 0.6);
        assert_eq!(
            r,
            IkResidual {
                position_m: 0.01,
                rotation_rad: 0.6,
                targets: 2
            }
        );
    }
}
