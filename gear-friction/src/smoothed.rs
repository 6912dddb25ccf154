//! Any friction law made event-free: its sliding force faded to zero at zero sliding speed,
//! the regularisation of the paper's Eq. (1) applied to every law.

use gear_core::catalogue::FrictionLawEntry;
use gear_core::{FrictionLaw, GearError, MeshState};
use serde::{Deserialize, Serialize};

use crate::FixedEfficiency;

/// A base law with its stiction replaced by a tanh regularisation:
///
/// ```text
/// F_t = F_t,base · tanh(|v_g| / v_0)
/// ```
///
/// with F_t,base the base law's sliding force (N) at the current load and speeds, v_g the mean
/// sliding speed (m/s) and v_0 the characteristic speed (m/s, small against the nominal
/// sliding speed). It has no static force: the mesh never enters the Stuck mode and switches
/// no friction events, and below v_0 the friction acts as a steep viscous drag
/// F_t,base/v_0 — a stuck mesh creeps at a speed of order v_0 instead of locking.
///
/// Use it where a drive has many meshes whose relative speeds hover around zero together
/// (the planets of a differential driving straight): with stiction each re-stick can trigger
/// the break-away of the adjacent mesh, and the Forward/Stuck/Backward machines of the
/// elastic planets chatter (paper §3.1 and §6; docs/decisions.md §12). With `base` =
/// Coulomb(μ) this is exactly the paper's Eq. (1) ([`crate::Regularized`]).
///
/// In files the base law is the field `base`:
/// `{"law": "smoothed", "base": {"law": "din3990", …}, "reference_speed": 1e-4}`.
///
/// Source: van der Linden & Tobolář 2015, §2.1 Eq. (1) and §6 (regularisation against event
/// chattering).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Smoothed {
    /// The law whose sliding force is regularised (serialised as `base`).
    pub base: Box<dyn FrictionLaw>,
    /// Characteristic sliding speed v_0 > 0, m/s.
    pub reference_speed: f64,
}

impl Smoothed {
    /// Validated law: `base` regularised below `reference_speed` (m/s).
    pub fn new(base: Box<dyn FrictionLaw>, reference_speed: f64) -> Result<Self, GearError> {
        let law = Self {
            base,
            reference_speed,
        };
        law.validate()?;
        Ok(law)
    }
}

impl Default for Smoothed {
    fn default() -> Self {
        Self {
            base: Box::new(FixedEfficiency::default()),
            reference_speed: 1e-4,
        }
    }
}

#[typetag::serde(name = "smoothed")]
impl FrictionLaw for Smoothed {
    fn sliding_force(&self, mesh: &MeshState) -> f64 {
        self.base.sliding_force(mesh) * (mesh.sliding_speed.abs() / self.reference_speed).tanh()
    }

    fn validate(&self) -> Result<(), GearError> {
        self.base.validate()?;
        gear_core::bounds::VELOCITY_SCALE.check("reference_speed", self.reference_speed)?;
        Ok(())
    }
}

gear_core::inventory::submit! {
    FrictionLawEntry {
        name: "smoothed",
        summary: "any law made event-free: F_t = F_t,base tanh(|v|/v0), paper Eq. 1 generalised; no stiction",
        default: || Box::new(Smoothed::default()),
    }
}
