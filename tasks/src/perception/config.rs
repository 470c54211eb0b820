//! The perception model's settings: [`PerceptionConfig`] (every noise level and threshold, with
//! their sources in the parent module's doc), its TOML files and their checks, and
//! [`PerceptionConfig::scaled`] for the robustness sweep.

use scenes::camera::DepthNoise;

/// The paper's stated contact threshold δ (0.05 cm) [m].
pub const PAPER_CONTACT_THRESHOLD: f64 = 0.0005;

/// Noise levels and thresholds (see the module doc for the sources). In a TOML file
/// ([`PerceptionConfig::load`]) a missing field keeps its default and an unknown one is an
/// error.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PerceptionConfig {
    /// No noise, no dropped frames: observations equal the truth.
    pub ideal: bool,
    /// Mean 3-D error of a hand keypoint's articulation [m].
    pub hand_keypoint_error: f64,
    /// Per-axis standard deviation [m] and correlation time [s] of a hand's position offset.
    pub hand_offset_sigma: f64,
    pub hand_offset_tau: f64,
    /// Per-frame body keypoint error, per axis [m].
    pub body_keypoint_sigma: f64,
    /// Per-axis standard deviation [m] and correlation time [s] of the body's offset.
    pub body_offset_sigma: f64,
    pub body_offset_tau: f64,
    /// Probability that a hand is not detected in a frame.
    pub hand_drop_rate: f64,
    /// Object tracking error: translation per axis [m], rotation per axis [rad], correlation
    /// time [s].
    pub object_translation_sigma: f64,
    pub object_rotation_sigma: f64,
    pub object_tau: f64,
    /// Contact threshold δ on the hand–object interaction distance [m].
    pub contact_threshold: f64,
    pub depth_noise: DepthNoise,
}

impl Default for PerceptionConfig {
    fn default() -> Self {
        Self {
            ideal: false,
            hand_keypoint_error: 0.006,
            hand_offset_sigma: 0.02,
            hand_offset_tau: 1.0,
            body_keypoint_sigma: 0.02,
            body_offset_sigma: 0.03,
            body_offset_tau: 2.0,
            hand_drop_rate: 0.02,
            object_translation_sigma: 0.007,
            object_rotation_sigma: 3f64.to_radians(),
            object_tau: 0.5,
            contact_threshold: 0.02,
            depth_noise: DepthNoise::default(),
        }
    }
}

/// A perception configuration that could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum PerceptionError {
    #[error("perception '{0}': expected default, ideal or the path of a TOML file")]
    Unknown(String),
    #[error("perception file {path}: {source}")]
    Read {
        path: String,
        source: std::io::Error,
    },
    #[error("perception file {path}: {message}")]
    Parse { path: String, message: String },
    #[error("perception file {path}: field `{field}` is {value}, expected {expected}")]
    Field {
        path: String,
        field: &'static str,
        value: f64,
        expected: &'static str,
    },
}

impl PerceptionConfig {
    /// Perfect perception (`--perception ideal`).
    pub fn ideal() -> Self {
        Self {
            ideal: true,
            ..Self::default()
        }
    }

    /// `default`, `ideal`, or the path of a TOML file (`--perception`): the file holds the
    /// fields of this struct at its top level (missing ones keep their defaults), or is a
    /// run's `config.toml`, whose `[perception]` table is read; so a noise sweep is a set of
    /// small files, and a run's noise can be repeated from its directory.
    pub fn load(spec: &str) -> Result<Self, PerceptionError> {
        match spec {
            "default" => return Ok(Self::default()),
            "ideal" => return Ok(Self::ideal()),
            _ => {}
        }
        let path = std::path::Path::new(spec);
        if !path.exists() && !spec.ends_with(".toml") {
            return Err(PerceptionError::Unknown(spec.into()));
        }
        let text = std::fs::read_to_string(path).map_err(|source| PerceptionError::Read {
            path: spec.into(),
            source,
        })?;
        Self::parse(&text, spec)
    }

    /// Parses and checks a perception file's TOML text; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<Self, PerceptionError> {
        let parse_err = |message: String| PerceptionError::Parse {
            path: origin.into(),
            message: message.trim().replace('\n', " "),
        };
        let mut table: toml::Table = toml::from_str(text).map_err(|e| parse_err(e.to_string()))?;
        let prefix = match table.remove("perception") {
            Some(toml::Value::Table(t)) => {
                table = t;
                "perception."
            }
            Some(_) => return Err(parse_err("`perception` is not a table".into())),
            None => "",
        };
        let config: Self =
            serde_path_to_error::deserialize(toml::Value::Table(table)).map_err(|e| {
                let field = e.path().to_string();
                let message = e.into_inner().to_string();
                if field == "." {
                    parse_err(message)
                } else {
                    parse_err(format!("field `{prefix}{field}`: {message}"))
                }
            })?;
        config.validate(origin)?;
        Ok(config)
    }

    /// This configuration with every noise source multiplied by `scale`, for the robustness
    /// curve (`objr sweep`, issue 28): the hand keypoint error, the hand and body offsets, the
    /// body keypoint error, the hand-drop rate, the object tracking errors and the depth
    /// camera's subpixel disparity error. The correlation times, the contact threshold and the
    /// camera's geometry are not noise and stay. Scale 0 is [`PerceptionConfig::ideal`]; an
    /// ideal configuration stays ideal. The result may need [`PerceptionConfig::validate`]
    /// (a drop rate scaled to 1 or more is not a probability).
    pub fn scaled(&self, scale: f64) -> Self {
        if self.ideal || scale == 0.0 {
            return Self {
                ideal: true,
                ..self.clone()
            };
        }
        let mut c = self.clone();
        for v in [
            &mut c.hand_keypoint_error,
            &mut c.hand_offset_sigma,
            &mut c.body_keypoint_sigma,
            &mut c.body_offset_sigma,
            &mut c.hand_drop_rate,
            &mut c.object_translation_sigma,
            &mut c.object_rotation_sigma,
            &mut c.depth_noise.subpixel,
        ] {
            *v *= scale;
        }
        c
    }

    /// Checks every field's range; `origin` names the configuration in errors.
    pub fn validate(&self, origin: &str) -> Result<(), PerceptionError> {
        let fail = |field: &'static str, value: f64, expected: &'static str| {
            Err(PerceptionError::Field {
                path: origin.into(),
                field,
                value,
                expected,
            })
        };
        let at_least_zero = [
            ("hand_keypoint_error", self.hand_keypoint_error),
            ("hand_offset_sigma", self.hand_offset_sigma),
            ("body_keypoint_sigma", self.body_keypoint_sigma),
            ("body_offset_sigma", self.body_offset_sigma),
            ("object_translation_sigma", self.object_translation_sigma),
            ("object_rotation_sigma", self.object_rotation_sigma),
            ("depth_noise.subpixel", self.depth_noise.subpixel),
        ];
        for (field, v) in at_least_zero {
            if !(v.is_finite() && v >= 0.0) {
                return fail(field, v, "a finite number >= 0");
            }
        }
        let positive = [
            ("hand_offset_tau", self.hand_offset_tau),
            ("body_offset_tau", self.body_offset_tau),
            ("object_tau", self.object_tau),
            ("contact_threshold", self.contact_threshold),
            ("depth_noise.baseline", self.depth_noise.baseline),
            ("depth_noise.focal_native", self.depth_noise.focal_native),
        ];
        for (field, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return fail(field, v, "a finite number > 0");
            }
        }
        if !(0.0..1.0).contains(&self.hand_drop_rate) {
            return fail(
                "hand_drop_rate",
                self.hand_drop_rate,
                "a probability in [0, 1)",
            );
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scaling_multiplies_every_noise_source_and_keeps_the_rest() {
        let d = PerceptionConfig::default();
        assert_eq!(d.scaled(1.0), d);
        assert_eq!(d.scaled(0.0), PerceptionConfig::ideal());
        assert!(PerceptionConfig::ideal().scaled(2.0).ideal);
        let h = d.scaled(0.5);
        assert!(!h.ideal);
        let noise = |c: &PerceptionConfig| {
            [
                c.hand_keypoint_error,
                c.hand_offset_sigma,
                c.body_keypoint_sigma,
                c.body_offset_sigma,
                c.hand_drop_rate,
                c.object_translation_sigma,
                c.object_rotation_sigma,
                c.depth_noise.subpixel,
            ]
        };
        for (a, b) in noise(&h).iter().zip(noise(&d)) {
            assert_eq!(*a, 0.5 * b);
        }
        // What is not noise stays.
        assert_eq!(
            (h.hand_offset_tau, h.body_offset_tau, h.object_tau),
            (d.hand_offset_tau, d.body_offset_tau, d.object_tau)
        );
        assert_eq!(h.contact_threshold, d.contact_threshold);
        assert_eq!(h.depth_noise.baseline, d.depth_noise.baseline);
        assert_eq!(h.depth_noise.focal_native, d.depth_noise.focal_native);
        // Every serialized field is either scaled or kept: a new noise field must be added to
        // `scaled` (this count fails when the struct grows).
        let fields = toml::Table::try_from(&d).unwrap();
        let flat: usize = fields
            .values()
            .map(|v| v.as_table().map_or(1, |t| t.len()))
            .sum();
        assert_eq!(
            flat,
            1 + 8 + 3 + 1 + 2,
            "ideal, 8 scaled, 3 taus, threshold, camera"
        );
        // A drop rate scaled past 1 is refused by validation.
        let bad = PerceptionConfig {
            hand_drop_rate: 0.6,
            ..d
        }
        .scaled(2.0);
        assert!(bad.validate("test").is_err());
    }

    #[test]
    fn a_perception_file_sets_its_fields_and_keeps_the_defaults_of_the_rest() {
        let c = PerceptionConfig::parse(
            "object_translation_sigma = 0.003\n[depth_noise]\nsubpixel = 0.2\n",
            "sweep.toml",
        )
        .unwrap();
        let expected = PerceptionConfig {
            object_translation_sigma: 0.003,
            depth_noise: DepthNoise {
                subpixel: 0.2,
                ..DepthNoise::default()
            },
            ..PerceptionConfig::default()
        };
        assert_eq!(c, expected);
        assert_eq!(
            PerceptionConfig::load("default").unwrap(),
            PerceptionConfig::default()
        );
        assert_eq!(
            PerceptionConfig::load("ideal").unwrap(),
            PerceptionConfig::ideal()
        );
        // A run's config.toml: its [perception] table, the other keys ignored.
        #[derive(serde::Serialize)]
        struct Run {
            trials: u64,
            methods: Vec<String>,
            perception: PerceptionConfig,
        }
        let text = toml::to_string(&Run {
            trials: 3,
            methods: vec!["direct".into()],
            perception: expected.clone(),
        })
        .unwrap();
        assert_eq!(
            PerceptionConfig::parse(&text, "config.toml").unwrap(),
            expected
        );
    }

    #[test]
    fn a_bad_perception_file_is_refused_naming_the_file_and_the_field() {
        let err = |text: &str| {
            PerceptionConfig::parse(text, "sweep.toml")
                .unwrap_err()
                .to_string()
        };
        for (text, field) in [
            ("object_sigma = 0.1", "object_sigma"),
            ("object_tau = \"slow\"", "object_tau"),
            (
                "[perception]\nobject_tau = \"slow\"",
                "perception.object_tau",
            ),
            ("[depth_noise]\nsubpixels = 0.1", "subpixels"),
            ("object_tau = 0.0", "object_tau"),
            ("hand_drop_rate = 1.0", "hand_drop_rate"),
            ("hand_offset_sigma = -0.01", "hand_offset_sigma"),
            ("[depth_noise]\nbaseline = 0.0", "depth_noise.baseline"),
            ("perception = 3", "perception"),
        ] {
            let e = err(text);
            assert!(e.contains("sweep.toml") && e.contains(field), "{text}: {e}");
            assert_eq!(e.lines().count(), 1, "{e}");
        }
        assert!(matches!(
            PerceptionConfig::load("psychic"),
            Err(PerceptionError::Unknown(_))
        ));
        assert!(matches!(
            PerceptionConfig::load("/no/such/noise.toml"),
            Err(PerceptionError::Read { .. })
        ));
    }
}
