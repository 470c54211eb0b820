//! Physics and control configuration of the simulated world, with the source of every default.
//!
//! Defaults follow the project's measured Rapier 0.36 findings for honest grasping: each arm
//! with its hand one reduced-coordinate multibody, one stabilization iteration (zero drops
//! objects), contact softness 120 Hz (the 30 Hz default
//! lets fingers sink 8–9 mm), finger motors force-based with torque limits from the URDF, stiff
//! acceleration-based arm motors with gravity compensation, contact recycling off (recycled
//! manifolds report stale distances on curved objects), contact clustering off (with it a
//! composite bottle lying on the table sank into it).

use serde::{Deserialize, Serialize};

/// Gains of one group of joint position motors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MotorGains {
    /// Position gain. For acceleration-based motors [1/s²]; for force-based motors [N·m/rad].
    pub stiffness: f64,
    /// Velocity gain. Acceleration-based [1/s]; force-based [N·m·s/rad].
    pub damping: f64,
    /// `true`: torque PD (`τ = k e + c ė`, clipped at the URDF effort). `false`: Rapier's
    /// acceleration-based model (the spring is scaled by the joint's effective inertia).
    pub force_based: bool,
}

/// How mimic joints are simulated (see [`PhysicsConfig::mimic`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MimicModel {
    Coupled,
    ProportionalMotors,
}

/// Everything that sets how the world steps and how the robot is driven.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PhysicsConfig {
    /// Physics step [s]. 1/500 s with one substep and 4 PGS iterations held the reference
    /// grasps best of the settings swept (net slip 0.2–0.4 mm power wrap, 0.8 mm pinch over
    /// three start offsets); 1/400, 1/300 and 1/200 s each let one or two power wraps slip out,
    /// 1/100 s drops them all (`cargo run --release -p scenes --example settings_sweep`, docs/physics.md).
    pub dt: f64,
    /// Control rate at which joint targets change [Hz]. 100 Hz: within the RealMan arm's
    /// 200 Hz servo interface, and the paper's retargeted trajectories are 30 Hz.
    pub control_hz: f64,
    /// Rapier `num_solver_iterations`: in Rapier 0.36 these are substeps, and each one
    /// recomputes every multibody's mass matrix (~50 % of a step for the two 18-link arms,
    /// callgrind), so they cost far more than PGS iterations.
    pub solver_iterations: usize,
    /// Rapier `num_internal_pgs_iterations` per substep: cheap velocity iterations.
    pub pgs_iterations: usize,
    /// Rapier `num_internal_stabilization_iterations`; 0 makes grasps slip or drop.
    pub stabilization_iterations: usize,
    /// Contact spring natural frequency [Hz] between dynamic bodies (Rapier default 30 Hz).
    pub contact_hz: f64,
    /// Contact spring damping ratio (Rapier default 10; measured insensitive from 0.5 to 20).
    pub contact_damping_ratio: f64,
    /// Contact spring natural frequency [Hz] against fixed bodies (Rapier default 60 Hz).
    pub static_contact_hz: f64,
    /// Reuse contact manifolds between steps (Rapier default on). Off: exact contact geometry,
    /// and a drawer does not jam on stale manifolds.
    pub contact_recycling: bool,
    /// Merge a composite shape's per-part contact manifolds into at most four points per
    /// contact plane before solving (Rapier `contact_clustering`, default on). Off: measured
    /// (`scenes/tests/physics.rs`, `a_bottle_lying_on_its_side_rests_on_the_table`), with
    /// clustering on and recycling off, the bottle (16 wall plates and a floor disc) laid on
    /// its side sank 22 mm into the table within 0.5 s and kept rocking (0.12 m/s) instead of
    /// resting; with clustering off it rests with no penetration. Only composite objects
    /// (containers, the cabinet) are affected; fruit, boxes and links are single shapes.
    pub contact_clustering: bool,
    /// Rapier `length_unit` [m]: sets its internal tolerances; 1 = scene in metres.
    pub length_unit: f64,
    /// Distance within which contacts are generated ahead of touching [m] (Rapier
    /// `prediction_distance`; 2 cm, Rapier's default). A speculative contact acts only once its
    /// gap closes within a step, so the distance has to cover one step's closing travel: 1 cm
    /// is 5 m/s × dt, the health monitor's fastest valid object speed
    /// ([`crate::executor::HealthLimits::max_object_speed`]). At 2 cm, pour water's 60 water
    /// balls (5 mm radius) keep all 1,770 ball–ball pairs and ~1,100 contacts that never act;
    /// 1 cm cut that task's physics time by 35 % and changed noise-free ObjRetarget's success
    /// count no more than 3 cm did (73 and 72 of 120 against 78), but it turns the
    /// demo-layout bimanual_place test's marginal lemon release into a roll-off, so it is not
    /// yet the default (docs/physics.md).
    pub prediction_distance: f64,
    /// Friction coefficient of finger and palm surfaces (rubber-like pads: 0.8–1.0).
    pub finger_friction: f64,
    /// Friction coefficient of arm links and the torso (painted aluminium; an assumption).
    pub arm_friction: f64,
    /// Friction coefficient of the table top (laminate or wood; an assumption, as in the spike).
    pub table_friction: f64,
    /// Arm joint motors. Acceleration-based k = 10⁴ s⁻², c = 200 s⁻¹: a critically damped
    /// 16 Hz servo per joint (the spike measured k 8000–30000, c 180–350 as working).
    pub arm: MotorGains,
    /// Finger joint motors: force-based k 5 N·m/rad, c 0.05 N·m·s/rad, the values the earlier
    /// Rapier spike grasped 150 g–1 kg with (its sweep found k 0.5–100 equivalent once the
    /// torque limit saturates); not tuned on this project's scenarios.
    pub finger: MotorGains,
    /// How mimic joints follow their source joint. `ProportionalMotors` (default): every mimic
    /// joint gets its own motor aimed at `multiplier · target + offset`, so a blocked phalanx
    /// lets the next one curl on (the real linkage cannot). `Coupled`: a rigid linkage, the
    /// reduced-coordinate equality `q_mimic = multiplier · q_source + offset` (Rapier
    /// `MultibodyDofCoupling`), only the source motorised, as on the real hand. Measured
    /// (docs/physics.md): both grasp the reference boxes, proportional motors with less slip, and the
    /// coupled fingers lag their targets by ~50 ms whatever the gains (0.064 vs 0.025 rad in
    /// the tracking test) for a reason not yet found; so proportional is the default.
    pub mimic: MimicModel,
    /// The robot's controller compensates the weight of the robot's own links (as RealMan's
    /// controller does with its dynamic model): robot links get gravity scale 0. Loads carried
    /// by the hand still weigh on the motors.
    pub robot_gravity_compensation: bool,
}

impl Default for PhysicsConfig {
    fn default() -> Self {
        Self {
            dt: 1.0 / 500.0,
            control_hz: 100.0,
            solver_iterations: 1,
            pgs_iterations: 4,
            stabilization_iterations: 1,
            contact_hz: 120.0,
            contact_damping_ratio: 10.0,
            static_contact_hz: 240.0,
            contact_recycling: false,
            contact_clustering: false,
            length_unit: 1.0,
            prediction_distance: 0.02,
            finger_friction: 1.0,
            arm_friction: 0.5,
            table_friction: 0.6,
            arm: MotorGains {
                stiffness: 1.0e4,
                damping: 200.0,
                force_based: false,
            },
            finger: MotorGains {
                stiffness: 5.0,
                damping: 0.05,
                force_based: true,
            },
            mimic: MimicModel::ProportionalMotors,
            robot_gravity_compensation: true,
        }
    }
}

/// A configuration value out of its valid range.
#[derive(Debug, thiserror::Error)]
#[error("physics config field '{field}' = {value}: expected {expected}")]
pub struct ConfigError {
    pub field: &'static str,
    pub value: String,
    pub expected: &'static str,
}

impl PhysicsConfig {
    /// Number of physics steps per control tick (the control period must be a whole number
    /// of steps).
    pub fn steps_per_control(&self) -> usize {
        (1.0 / (self.control_hz * self.dt)).round().max(1.0) as usize
    }

    /// The control period actually used [s] (a whole number of physics steps).
    pub fn control_dt(&self) -> f64 {
        self.steps_per_control() as f64 * self.dt
    }

    /// Checks every field's range.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let pos = |field: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(ConfigError {
                    field,
                    value: v.to_string(),
                    expected: "a finite number > 0",
                })
            }
        };
        let nonneg = |field: &'static str, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(ConfigError {
                    field,
                    value: v.to_string(),
                    expected: "a finite number ≥ 0",
                })
            }
        };
        pos("dt", self.dt)?;
        pos("control_hz", self.control_hz)?;
        if self.control_hz * self.dt > 1.0 + 1e-9 {
            return Err(ConfigError {
                field: "control_hz",
                value: self.control_hz.to_string(),
                expected: "at most 1/dt (a control tick spans whole physics steps)",
            });
        }
        let ratio = 1.0 / (self.control_hz * self.dt);
        if (ratio - ratio.round()).abs() > 1e-6 {
            return Err(ConfigError {
                field: "control_hz",
                value: self.control_hz.to_string(),
                expected: "a rate whose period is a whole number of physics steps (1/(control_hz·dt) an integer)",
            });
        }
        if self.solver_iterations == 0 {
            return Err(ConfigError {
                field: "solver_iterations",
                value: "0".into(),
                expected: "≥ 1",
            });
        }
        pos("contact_hz", self.contact_hz)?;
        pos("contact_damping_ratio", self.contact_damping_ratio)?;
        pos("static_contact_hz", self.static_contact_hz)?;
        pos("length_unit", self.length_unit)?;
        pos("prediction_distance", self.prediction_distance)?;
        nonneg("finger_friction", self.finger_friction)?;
        nonneg("arm_friction", self.arm_friction)?;
        nonneg("table_friction", self.table_friction)?;
        for (f, g) in [("arm", &self.arm), ("finger", &self.finger)] {
            nonneg(
                if f == "arm" {
                    "arm.stiffness"
                } else {
                    "finger.stiffness"
                },
                g.stiffness,
            )?;
            nonneg(
                if f == "arm" {
                    "arm.damping"
                } else {
                    "finger.damping"
                },
                g.damping,
            )?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_valid_and_ticks_are_whole_steps() {
        let c = PhysicsConfig::default();
        c.validate().unwrap();
        assert_eq!(c.steps_per_control(), 5);
        assert!((c.control_dt() - 0.01).abs() < 1e-12);
    }

    #[test]
    fn bad_values_name_the_field() {
        let c = PhysicsConfig {
            dt: -1.0,
            ..Default::default()
        };
        assert!(c.validate().unwrap_err().to_string().contains("'dt'"));
        let c = PhysicsConfig {
            control_hz: 1000.0,
            ..Default::default()
        };
        assert!(
            c.validate()
                .unwrap_err()
                .to_string()
                .contains("'control_hz'")
        );
        let c = PhysicsConfig {
            finger: MotorGains {
                stiffness: f64::NAN,
                damping: 0.0,
                force_based: true,
            },
            ..Default::default()
        };
        assert!(
            c.validate()
                .unwrap_err()
                .to_string()
                .contains("finger.stiffness")
        );
    }
}
