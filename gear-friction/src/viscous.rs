//! Viscous (speed-proportional) tooth friction.

use gear_core::catalogue::FrictionLawEntry;
use gear_core::{require_non_negative, FrictionLaw, GearError, MeshState};
use serde::{Deserialize, Serialize};

/// Which speed the viscous force is proportional to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ViscousSpeed {
    /// The mean sliding speed v_g = (ω_A − ω_B) ḡ.
    #[default]
    Sliding,
    /// The pitch-line (rolling) speed v_w.
    PitchLine,
}

/// Viscous friction: F_t = c |v| with v the sliding or the pitch-line speed, c in N·s/m.
/// Continuous and zero at rest: no stiction, no events. Loss power F_t |v_g|.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Viscous {
    /// Coefficient c ≥ 0, N·s/m.
    pub coefficient: f64,
    /// The speed the force follows.
    #[serde(default)]
    pub speed: ViscousSpeed,
}

impl Viscous {
    /// Validated law.
    pub fn new(coefficient: f64, speed: ViscousSpeed) -> Result<Self, GearError> {
        let law = Self { coefficient, speed };
        law.validate()?;
        Ok(law)
    }
}

impl Default for Viscous {
    fn default() -> Self {
        Self {
            coefficient: 10.0,
            speed: ViscousSpeed::Sliding,
        }
    }
}

#[typetag::serde(name = "viscous")]
impl FrictionLaw for Viscous {
    fn sliding_force(&self, mesh: &MeshState) -> f64 {
        let v = match self.speed {
            ViscousSpeed::Sliding => mesh.sliding_speed,
            ViscousSpeed::PitchLine => mesh.pitch_line_speed,
        };
        self.coefficient * v.abs()
    }

    fn validate(&self) -> Result<(), GearError> {
        require_non_negative("coefficient", self.coefficient)?;
        Ok(())
    }
}

gear_core::inventory::submit! {
    FrictionLawEntry {
        name: "viscous",
        summary: "viscous friction F_t = c |v| (sliding or pitch-line speed): event-free, no stiction",
        default: || Box::new(Viscous::default()),
    }
}
