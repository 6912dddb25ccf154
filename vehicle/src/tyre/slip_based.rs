//! PlanarMechanics `SlipBasedWheelJoint`: the triple-S curve with velocities scaled by the
//! rolling speed.

use gear_core::{require_positive, InvalidParameter};
use serde::{Deserialize, Serialize};

use super::triple_s::{check_friction, slip_force};
use super::{TyreForce, TyreInput, TyreLaw};
use crate::catalogue::TyreLawEntry;
use crate::error::VehicleError;

/// Slip-based friction of a rubber tyre (PlanarMechanics
/// `VehicleComponents.Wheels.SlipBasedWheelJoint`, DLR 2010, after Zimmer & Otter 2010):
///
/// v_Adh = max(s_Adh·|r ω|, v_Adh,min),  v_Sl = max(s_Sl·|r ω|, v_Sl,min),
/// F = F_N · S3(v_Adh, v_Sl, μ_A, μ_S, v_slip),  v_slip = √(v_sx² + v_sy²) + 10⁻⁴ m/s,
/// F_long = −F v_sx / v_slip,  F_lat = −F v_sy / v_slip.
///
/// Above v_Adh,min/s_Adh the curve is a function of the slip v_slip/|r ω| (peak μ_A at slip
/// s_Adh, sliding μ_S beyond s_Sl); at low rolling speed it falls back to dry friction with the
/// minimum velocities, so it stays finite at standstill. Longitudinal slip stiffness
/// dF/dκ = 1.5 μ_A F_N / s_Adh. F_N (N) is an input (the contact's normal load: constant, a
/// signal, or the suspension's dynamic load); velocities m/s, forces N.
/// Requires 0 < s_Adh < s_Sl, 0 < v_Adh,min < v_Sl,min and 0 ≤ μ_S ≤ μ_A.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SlipBased {
    /// Friction coefficient at adhesion μ_A (the peak).
    pub mu_adhesion: f64,
    /// Friction coefficient at sliding μ_S.
    pub mu_slide: f64,
    /// Adhesion slip s_Adh (slip velocity per rolling speed at the peak).
    pub s_adhesion: f64,
    /// Sliding slip s_Sl.
    pub s_slide: f64,
    /// Minimum adhesion velocity v_Adh,min, m/s.
    pub v_adhesion_min: f64,
    /// Minimum sliding velocity v_Sl,min, m/s.
    pub v_slide_min: f64,
}

impl SlipBased {
    /// A car tyre on a dry road, the vehicle's default: μ_A = 1.0 at 6 % slip, μ_S = 0.8 from
    /// 20 % slip (slip stiffness 25 F_N per unit slip), minimum velocities 0.1 and 0.3 m/s.
    pub fn car_dry() -> Self {
        Self {
            mu_adhesion: 1.0,
            mu_slide: 0.8,
            s_adhesion: 0.06,
            s_slide: 0.2,
            v_adhesion_min: 0.1,
            v_slide_min: 0.3,
        }
    }

    /// Adhesion and sliding velocities (m/s) at rolling speed `rolling_speed` (m/s).
    pub fn velocities(&self, rolling_speed: f64) -> (f64, f64) {
        let v = rolling_speed.abs();
        (
            (self.s_adhesion * v).max(self.v_adhesion_min),
            (self.s_slide * v).max(self.v_slide_min),
        )
    }
}

impl Default for SlipBased {
    /// PlanarMechanics `TestSlipBasedWheel`: μ_A = 0.8, μ_S = 0.4, s_Adh = 0.04, s_Sl = 0.12,
    /// v_Adh,min = 0.05 m/s, v_Sl,min = 0.15 m/s.
    fn default() -> Self {
        Self {
            mu_adhesion: 0.8,
            mu_slide: 0.4,
            s_adhesion: 0.04,
            s_slide: 0.12,
            v_adhesion_min: 0.05,
            v_slide_min: 0.15,
        }
    }
}

#[typetag::serde(name = "slip_based")]
impl TyreLaw for SlipBased {
    fn force(&self, input: &TyreInput) -> TyreForce {
        let (v_adhesion, v_slide) = self.velocities(input.rolling_speed);
        slip_force(input, v_adhesion, v_slide, self.mu_adhesion, self.mu_slide)
    }

    fn peak_friction(&self) -> f64 {
        self.mu_adhesion.max(self.mu_slide)
    }

    fn validate(&self) -> Result<(), VehicleError> {
        check_friction(self.mu_adhesion, self.mu_slide)?;
        require_positive("s_adhesion", self.s_adhesion)?;
        require_positive("s_slide", self.s_slide)?;
        require_positive("v_adhesion_min", self.v_adhesion_min)?;
        require_positive("v_slide_min", self.v_slide_min)?;
        if self.s_slide <= self.s_adhesion {
            return Err(InvalidParameter::new("s_slide", self.s_slide, "> s_adhesion").into());
        }
        if self.v_slide_min <= self.v_adhesion_min {
            return Err(
                InvalidParameter::new("v_slide_min", self.v_slide_min, "> v_adhesion_min").into(),
            );
        }
        Ok(())
    }
}

inventory::submit! {
    TyreLawEntry {
        name: "slip_based",
        summary: "PlanarMechanics SlipBasedWheelJoint: triple-S curve over slip, velocities scaled by the rolling speed",
        default: || Box::new(SlipBased::default()),
    }
}
