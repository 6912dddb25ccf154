//! Pacejka's Magic Formula with combined slip by the normalised slip vector.

use gear_core::{require_finite, require_positive, InvalidParameter};
use serde::{Deserialize, Serialize};

use super::{TyreForce, TyreInput, TyreLaw};
use crate::catalogue::TyreLawEntry;
use crate::error::VehicleError;

/// One direction's Magic Formula shape: B (stiffness factor), C (shape factor), E (curvature).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MagicFormulaShape {
    /// Stiffness factor B (per unit slip).
    pub stiffness: f64,
    /// Shape factor C, in (0, 2] (so the force never reverses).
    pub shape: f64,
    /// Curvature factor E, ≤ 1.
    pub curvature: f64,
}

impl MagicFormulaShape {
    /// The commonly tabulated dry-tarmac set B = 10, C = 1.9, E = 0.97 (with D = 1).
    pub const DRY_TARMAC: Self = Self {
        stiffness: 10.0,
        shape: 1.9,
        curvature: 0.97,
    };

    /// sin(C·atan(Bσ − E(Bσ − atan Bσ))) / σ for σ ≥ 0 (the limit B·C at σ = 0).
    fn per_slip(&self, sigma: f64) -> f64 {
        let (b, c, e) = (self.stiffness, self.shape, self.curvature);
        if sigma < 1e-12 {
            return b * c;
        }
        let bs = b * sigma;
        (c * (bs - e * (bs - bs.atan())).atan()).sin() / sigma
    }

    fn validate(&self, prefix: &str) -> Result<(), VehicleError> {
        require_positive(format_args!("{prefix}.stiffness"), self.stiffness)?;
        require_positive(format_args!("{prefix}.shape"), self.shape)?;
        if self.shape > 2.0 {
            return Err(InvalidParameter::new(
                format!("{prefix}.shape"),
                self.shape,
                "<= 2 (the force must not reverse)",
            )
            .into());
        }
        require_finite(format_args!("{prefix}.curvature"), self.curvature)?;
        if self.curvature > 1.0 {
            return Err(InvalidParameter::new(
                format!("{prefix}.curvature"),
                self.curvature,
                "<= 1 (the force must not reverse)",
            )
            .into());
        }
        Ok(())
    }
}

/// Pacejka's Magic Formula (Pacejka & Bakker 1992) with combined slip by the
/// normalised slip vector:
///
/// V = max(|r ω|, |v_long|, v_min),  σ_x = v_sx / V,  σ_y = v_sy / V,  σ = √(σ_x² + σ_y²),
/// f_i(σ) = D sin(C_i atan(B_i σ − E_i (B_i σ − atan B_i σ))),  i = long, lat,
/// F_long = −F_N f_long(σ) σ_x / σ,  F_lat = −F_N f_lat(σ) σ_y / σ.
///
/// σ_x is the longitudinal slip ratio (braking positive), σ_y the tangent of the slip angle.
/// Both directions saturate at the same combined slip, so the force lies inside the friction
/// circle |F| ≤ D F_N and opposes the slip velocity. At low speed the reference velocity is
/// held at v_min (m/s), which makes the law a finite linear damper F = −B C D F_N v_s / v_min
/// at standstill. Units: velocities m/s, F_N and forces N; B, C, D, E dimensionless.
/// Default: the commonly tabulated dry-tarmac set B = 10, C = 1.9, D = 1, E = 0.97 in both
/// directions (a textbook set, not verified against a measured tyre),
/// v_min = 0.5 m/s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MagicFormula {
    /// Peak factor D = μ_peak.
    pub peak: f64,
    /// Longitudinal shape.
    pub longitudinal: MagicFormulaShape,
    /// Lateral shape.
    pub lateral: MagicFormulaShape,
    /// Lowest reference speed v_min, m/s (> 0).
    pub min_speed: f64,
}

impl Default for MagicFormula {
    fn default() -> Self {
        Self {
            peak: 1.0,
            longitudinal: MagicFormulaShape::DRY_TARMAC,
            lateral: MagicFormulaShape::DRY_TARMAC,
            min_speed: 0.5,
        }
    }
}

#[typetag::serde(name = "magic_formula")]
impl TyreLaw for MagicFormula {
    fn force(&self, input: &TyreInput) -> TyreForce {
        let v = input
            .rolling_speed
            .abs()
            .max(input.speed_long.abs())
            .max(self.min_speed);
        let (sx, sy) = (input.slip_long / v, input.slip_lat / v);
        let sigma = sx.hypot(sy);
        let load = input.normal_load.max(0.0) * self.peak;
        TyreForce {
            longitudinal: -load * self.longitudinal.per_slip(sigma) * sx,
            lateral: -load * self.lateral.per_slip(sigma) * sy,
        }
    }

    fn peak_friction(&self) -> f64 {
        self.peak
    }

    fn validate(&self) -> Result<(), VehicleError> {
        require_positive("peak", self.peak)?;
        require_positive("min_speed", self.min_speed)?;
        self.longitudinal.validate("longitudinal")?;
        self.lateral.validate("lateral")
    }
}

inventory::submit! {
    TyreLawEntry {
        name: "magic_formula",
        summary: "Pacejka Magic Formula, combined slip by the normalised slip vector (dry tarmac B=10, C=1.9, D=1, E=0.97)",
        default: || Box::new(MagicFormula::default()),
    }
}
