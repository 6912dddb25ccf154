//! Coulomb friction with a constant coefficient.

use gear_core::catalogue::FrictionLawEntry;
use gear_core::{require, require_non_negative, FrictionLaw, GearError, MeshState};
use serde::{Deserialize, Serialize};

use crate::MeshLosses;

/// Coulomb tooth friction with constant μ: the mesh loses μ H_V of the transmitted power,
/// η = 1 − μ H_V (Ohlendorf H_V at the current geometry), in both directions; the stuck mesh
/// holds up to `peak` times the sliding friction. Units: μ and peak dimensionless.
/// Sources: Niemann & Winter, Maschinenelemente II (P_VZP = P_in μ H_V); stiction after
/// Otter, Elmqvist & Mattsson (1999).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Coulomb {
    /// Coefficient of friction μ ≥ 0.
    pub mu: f64,
    /// Static peak factor ≥ 1 (static limit = peak × sliding friction).
    #[serde(default = "one")]
    pub peak: f64,
}

fn one() -> f64 {
    1.0
}

impl Coulomb {
    /// Validated law.
    pub fn new(mu: f64, peak: f64) -> Result<Self, GearError> {
        let law = Self { mu, peak };
        law.validate()?;
        Ok(law)
    }
}

impl Default for Coulomb {
    fn default() -> Self {
        Self {
            mu: 0.05,
            peak: 1.0,
        }
    }
}

#[typetag::serde(name = "coulomb")]
impl FrictionLaw for Coulomb {
    fn sliding_force(&self, mesh: &MeshState) -> f64 {
        MeshLosses::of_coefficient(self.mu, mesh).friction_force(mesh, mesh.direction)
    }

    fn static_force(&self, mesh: &MeshState, direction: f64) -> Option<f64> {
        Some(self.peak * MeshLosses::of_coefficient(self.mu, mesh).friction_force(mesh, direction))
    }

    fn validate(&self) -> Result<(), GearError> {
        require_non_negative("mu", self.mu)?;
        let peak = self.peak;
        require(
            "peak",
            peak,
            peak >= 1.0 && peak.is_finite(),
            "finite and >= 1",
        )?;
        Ok(())
    }
}

gear_core::inventory::submit! {
    FrictionLawEntry {
        name: "coulomb",
        summary: "Coulomb friction, constant μ (η = 1 − μ H_V), static peak factor, with stiction",
        default: || Box::new(Coulomb::default()),
    }
}
