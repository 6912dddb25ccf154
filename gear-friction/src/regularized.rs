//! The event-free regularised friction of the paper's Eq. (1).

use gear_core::catalogue::FrictionLawEntry;
use gear_core::{require_non_negative, FrictionLaw, GearError, MeshState};
use serde::{Deserialize, Serialize};

use crate::MeshLosses;

/// Regularised friction, paper Eq. (1): F_t = F_μ tanh(|v_mesh| / v_mesh,0), where F_μ is the
/// Coulomb friction force of coefficient μ (η = 1 − μ H_V, see [`crate::Coulomb`]) and v_mesh
/// the mean sliding speed. Continuous, zero at zero speed: no stiction and no events — the
/// alternative the paper recommends for gearboxes with many contacts. v_mesh,0 in m/s.
/// Source: van der Linden & Tobolář 2015, Eq. (1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Regularized {
    /// Coefficient of friction μ ≥ 0.
    pub mu: f64,
    /// Characteristic meshing speed v_mesh,0 > 0, m/s (small against the nominal sliding speed).
    pub reference_speed: f64,
}

impl Regularized {
    /// Validated law.
    pub fn new(mu: f64, reference_speed: f64) -> Result<Self, GearError> {
        let law = Self {
            mu,
            reference_speed,
        };
        law.validate()?;
        Ok(law)
    }
}

impl Default for Regularized {
    fn default() -> Self {
        Self {
            mu: 0.05,
            reference_speed: 1e-3,
        }
    }
}

#[typetag::serde(name = "regularized")]
impl FrictionLaw for Regularized {
    fn sliding_force(&self, mesh: &MeshState) -> f64 {
        let coulomb =
            MeshLosses::of_coefficient(self.mu, mesh).friction_force(mesh, mesh.direction);
        coulomb * (mesh.sliding_speed.abs() / self.reference_speed).tanh()
    }

    fn validate(&self) -> Result<(), GearError> {
        require_non_negative("mu", self.mu)?;
        gear_core::bounds::VELOCITY_SCALE.check("reference_speed", self.reference_speed)?;
        Ok(())
    }
}

gear_core::inventory::submit! {
    FrictionLawEntry {
        name: "regularized",
        summary: "regularised Coulomb friction F_t = F_μ tanh(|v|/v0), paper Eq. 1: event-free, no stiction",
        default: || Box::new(Regularized::default()),
    }
}
