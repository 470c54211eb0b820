//! Demonstrator profiles: the body, hand size and motion habits of a synthetic human, as data.
//! Three are built in (`1`, `2`, `3`, files under `tasks/demonstrators/`); users add more as
//! TOML files with the same fields. Every field is checked with a clear error.

use scenes::human::BodyDims;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// How a demonstrator prefers to hold objects.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GraspStyle {
    /// The object against the palm, the fingers wrapped around it.
    Power,
    /// The object held in the fingertips, away from the palm.
    Pinch,
}

/// One demonstrator. Lengths in m, angles in rad, speeds in m/s.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Demonstrator {
    /// The built-in id or the file it came from (set by the loader, not read from the file).
    #[serde(skip)]
    pub id: String,
    pub name: String,
    /// Hand size relative to the model's 0.19 m (wrist → middle fingertip) hand.
    pub hand_scale: f64,
    pub upper_arm: f64,
    pub forearm: f64,
    pub shoulder_half_width: f64,
    /// Shoulder joints above the table top (seated).
    pub shoulder_height: f64,
    /// Shoulder joints along the world x axis (the table's near edge is at x = 0.10 m).
    pub shoulder_x: f64,
    /// Pelvis → shoulder line; the trunk leans about the pelvis to reach far objects.
    pub trunk: f64,
    /// Typical hand speed on transports.
    pub speed: f64,
    /// Sideways/upward bulge of a transport path as a fraction of its length.
    pub path_curvature: f64,
    /// Habitual elbow swivel out of its lowest position.
    pub elbow_swivel: f64,
    pub grasp: GraspStyle,
    /// Physiological tremor of the wrist: amplitude [m] and frequency [Hz].
    pub tremor_amplitude: f64,
    pub tremor_frequency: f64,
}

/// A profile that could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum DemonstratorError {
    #[error(
        "demonstrator '{0}': no such built-in id (expected 1, 2, 3 or the path of a TOML profile)"
    )]
    Unknown(String),
    #[error("demonstrator file {path}: {source}")]
    Read {
        path: String,
        source: std::io::Error,
    },
    #[error("demonstrator file {path}: {message}")]
    Parse { path: String, message: String },
    #[error("demonstrator file {path}: field `{field}` is {value}, expected {expected}")]
    Field {
        path: String,
        field: &'static str,
        value: f64,
        expected: &'static str,
    },
}

const BUILT_IN: [(&str, &str); 3] = [
    ("1", include_str!("../demonstrators/1.toml")),
    ("2", include_str!("../demonstrators/2.toml")),
    ("3", include_str!("../demonstrators/3.toml")),
];

/// The built-in ids.
pub fn built_in_ids() -> Vec<&'static str> {
    BUILT_IN.iter().map(|(id, _)| *id).collect()
}

impl Demonstrator {
    /// A built-in id (`1`, `2`, `3`) or the path of a TOML profile.
    pub fn load(id_or_path: &str) -> Result<Self, DemonstratorError> {
        if let Some((id, text)) = BUILT_IN.iter().find(|(id, _)| *id == id_or_path) {
            return Self::parse(text, id);
        }
        let path = Path::new(id_or_path);
        if !path.exists() && !id_or_path.ends_with(".toml") {
            return Err(DemonstratorError::Unknown(id_or_path.into()));
        }
        let text = std::fs::read_to_string(path).map_err(|source| DemonstratorError::Read {
            path: id_or_path.into(),
            source,
        })?;
        Self::parse(&text, id_or_path)
    }

    /// A built-in profile.
    pub fn built_in(id: &str) -> Self {
        Self::load(id).unwrap_or_else(|e| panic!("built-in demonstrator {id}: {e}"))
    }

    /// Parses and checks a profile's TOML text; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<Self, DemonstratorError> {
        let mut d: Demonstrator = toml::from_str(text).map_err(|e| DemonstratorError::Parse {
            path: origin.into(),
            message: e.to_string().trim().replace('\n', " "),
        })?;
        d.id = origin.into();
        d.validate()?;
        Ok(d)
    }

    /// Checks every numeric field against a human range.
    pub fn validate(&self) -> Result<(), DemonstratorError> {
        let checks: [(&'static str, f64, f64, f64, &'static str); 13] = [
            (
                "hand_scale",
                self.hand_scale,
                0.7,
                1.3,
                "0.7–1.3 (relative to a 0.19 m hand)",
            ),
            ("upper_arm", self.upper_arm, 0.22, 0.42, "0.22–0.42 m"),
            ("forearm", self.forearm, 0.18, 0.34, "0.18–0.34 m"),
            (
                "shoulder_half_width",
                self.shoulder_half_width,
                0.12,
                0.26,
                "0.12–0.26 m",
            ),
            (
                "shoulder_height",
                self.shoulder_height,
                0.15,
                0.60,
                "0.15–0.60 m above the table",
            ),
            (
                "shoulder_x",
                self.shoulder_x,
                -0.30,
                0.10,
                "−0.30–0.10 m (behind the table edge)",
            ),
            ("trunk", self.trunk, 0.35, 0.70, "0.35–0.70 m"),
            ("speed", self.speed, 0.05, 1.5, "0.05–1.5 m/s"),
            ("path_curvature", self.path_curvature, 0.0, 0.5, "0–0.5"),
            ("elbow_swivel", self.elbow_swivel, -0.5, 1.2, "−0.5–1.2 rad"),
            (
                "tremor_amplitude",
                self.tremor_amplitude,
                0.0,
                0.005,
                "0–0.005 m",
            ),
            (
                "tremor_frequency",
                self.tremor_frequency,
                0.0,
                20.0,
                "0–20 Hz",
            ),
            (
                "name length",
                self.name.len() as f64,
                0.0,
                200.0,
                "at most 200 characters",
            ),
        ];
        for (field, value, lo, hi, expected) in checks {
            if !value.is_finite() || value < lo || value > hi {
                return Err(DemonstratorError::Field {
                    path: self.id.clone(),
                    field,
                    value,
                    expected,
                });
            }
        }
        Ok(())
    }

    /// The body dimensions of the kinematic model.
    pub fn body(&self) -> BodyDims {
        BodyDims {
            upper_arm: self.upper_arm,
            forearm: self.forearm,
            shoulder_half_width: self.shoulder_half_width,
            trunk: self.trunk,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn built_ins_load_and_differ() {
        let ds: Vec<Demonstrator> = built_in_ids()
            .iter()
            .map(|id| Demonstrator::built_in(id))
            .collect();
        assert_eq!(ds.len(), 3);
        assert_eq!(ds[0].id, "1");
        assert_ne!(ds[0].hand_scale, ds[1].hand_scale);
        assert_ne!(ds[1].grasp, ds[2].grasp);
    }

    #[test]
    fn bad_profiles_name_the_field() {
        let good = include_str!("../demonstrators/1.toml");
        let bad = good.replace("upper_arm = 0.335", "upper_arm = 3.35");
        let e = Demonstrator::parse(&bad, "mine.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("mine.toml") && e.contains("`upper_arm`") && e.contains("3.35"),
            "{e}"
        );
        let unknown = format!("{good}\nwingspan = 2.0\n");
        let e = Demonstrator::parse(&unknown, "mine.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("wingspan"), "{e}");
        let missing = good.replace("speed = 0.35", "");
        let e = Demonstrator::parse(&missing, "mine.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("speed"), "{e}");
        let style = good.replace("\"power\"", "\"fist\"");
        let e = Demonstrator::parse(&style, "mine.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("fist"), "{e}");
        let e = Demonstrator::load("7").unwrap_err().to_string();
        assert!(e.contains("no such built-in"), "{e}");
        let e = Demonstrator::load("/nonexistent/p.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("/nonexistent/p.toml"), "{e}");
    }
}
