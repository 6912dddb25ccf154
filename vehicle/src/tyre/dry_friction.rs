//! PlanarMechanics `DryFrictionWheelJoint`: the triple-S curve at constant velocities.

use gear_core::{require_positive, InvalidParameter};
use serde::{Deserialize, Serialize};

use super::triple_s::{check_friction, slip_force};
use super::{TyreForce, TyreInput, TyreLaw};
use crate::catalogue::TyreLawEntry;
use crate::error::VehicleError;

/// Dry friction of a stiff wheel without a tyre (PlanarMechanics
/// `VehicleComponents.Wheels.DryFrictionWheelJoint`, DLR 2010):
///
/// F = F_N · S3(v_Adh, v_Sl, μ_A, μ_S, v_slip),  v_slip = √(v_sx² + v_sy²) + 10⁻⁴ m/s,
/// F_long = −F v_sx / v_slip,  F_lat = −F v_sy / v_slip,
///
/// with the triple-S curve S3 ([`super::triple_s::triple_s`]) rising to μ_A at the constant
/// adhesion velocity v_Adh (m/s) and falling to μ_S at the sliding velocity v_Sl (m/s).
/// F_N (N) is the contact's normal load; velocities in m/s; forces in N.
/// Requires 0 < v_Adh < v_Sl and 0 ≤ μ_S ≤ μ_A.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DryFriction {
    /// Friction coefficient at adhesion μ_A (the peak).
    pub mu_adhesion: f64,
    /// Friction coefficient at sliding μ_S.
    pub mu_slide: f64,
    /// Adhesion velocity v_Adh, m/s.
    pub v_adhesion: f64,
    /// Sliding velocity v_Sl, m/s.
    pub v_slide: f64,
}

impl DryFriction {
    /// Validated law.
    pub fn new(
        mu_adhesion: f64,
        mu_slide: f64,
        v_adhesion: f64,
        v_slide: f64,
    ) -> Result<Self, VehicleError> {
        let law = Self {
            mu_adhesion,
            mu_slide,
            v_adhesion,
            v_slide,
        };
        law.validate()?;
        Ok(law)
    }
}

impl Default for DryFriction {
    /// PlanarMechanics `TestDryFrictionWheel`: μ_A = 0.8 at 0.1 m/s, μ_S = 0.4 at 0.3 m/s.
    fn default() -> Self {
        Self {
            mu_adhesion: 0.8,
            mu_slide: 0.4,
            v_adhesion: 0.1,
            v_slide: 0.3,
        }
    }
}

#[typetag::serde(name = "dry_friction")]
impl TyreLaw for DryFriction {
    fn force(&self, input: &TyreInput) -> TyreForce {
        slip_force(
            input,
            self.v_adhesion,
            self.v_slide,
            self.mu_adhesion,
            self.mu_slide,
        )
    }

    fn peak_friction(&self) -> f64 {
        self.mu_adhesion.max(self.mu_slide)
    }

    fn validate(&self) -> Result<(), VehicleError> {
        check_friction(self.mu_adhesion, self.mu_slide)?;
        require_positive("v_adhesion", self.v_adhesion)?;
        require_positive("v_slide", self.v_slide)?;
        if self.v_slide <= self.v_adhesion {
            return Err(InvalidParameter::new("v_slide", self.v_slide, "> v_adhesion").into());
        }
        Ok(())
    }
}

inventory::submit! {
    TyreLawEntry {
        name: "dry_friction",
        summary: "PlanarMechanics DryFrictionWheelJoint: triple-S curve at constant adhesion/sliding velocities",
        default: || Box::new(DryFriction::default()),
    }
}
