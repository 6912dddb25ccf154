//! Misalignment: a constant offset of a wheel centre, seen along the line of action.

use gear_core::catalogue::ForcingErrorEntry;
use gear_core::{require_finite, ForcingError, ForcingValue, GearError, PairConstants};
use serde::{Deserialize, Serialize};

use crate::DEFAULT_LINE_OF_ACTION_ANGLE;

/// Constant offset (Δr, Δt) of wheel A's centre in the centre-line frame (e towards B, e⊥),
/// projected on the line-of-action normal (sin ψ, cos ψ):
///
/// Δ_AB,0 = Δr sin ψ + Δt cos ψ,  ∂Δ_AB,0/∂φ_A = ∂Δ_AB,0/∂φ_B = 0
///
/// with Δr (`radial`) and Δt (`tangential`) in m and ψ (rad) the angle that orients the line
/// of action (the working pressure angle α_w for an external pair, α_w + π for an internal
/// one). An offset of wheel B's centre enters with the opposite sign. Δ_AB,0 in m.
///
/// Source: involute geometry — a rigid translation Δr of a base circle changes the mesh
/// deflection by Δr·n, n the line-of-action normal.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Misalignment {
    /// Offset Δr along the centre line (towards the other wheel), m.
    pub radial: f64,
    /// Offset Δt perpendicular to the centre line (along e⊥), m.
    pub tangential: f64,
    /// Line-of-action angle ψ, rad (default 20°, the standard pressure angle).
    #[serde(default = "default_line_of_action_angle")]
    pub line_of_action_angle: f64,
}

fn default_line_of_action_angle() -> f64 {
    DEFAULT_LINE_OF_ACTION_ANGLE
}

impl Misalignment {
    /// Validated offset (radial, tangential) in m, with ψ = 20°.
    pub fn new(radial: f64, tangential: f64) -> Result<Self, GearError> {
        let law = Self {
            radial,
            tangential,
            line_of_action_angle: DEFAULT_LINE_OF_ACTION_ANGLE,
        };
        law.validate()?;
        Ok(law)
    }

    /// The same law with line-of-action angle ψ (rad), validated.
    pub fn with_line_of_action_angle(mut self, psi: f64) -> Result<Self, GearError> {
        self.line_of_action_angle = psi;
        self.validate()?;
        Ok(self)
    }

    /// The constant forcing distance Δ_AB,0, m.
    pub fn distance(&self) -> f64 {
        let (sin, cos) = self.line_of_action_angle.sin_cos();
        self.radial * sin + self.tangential * cos
    }
}

impl Default for Misalignment {
    /// 10 µm radial offset, no tangential offset, ψ = 20°.
    fn default() -> Self {
        Self {
            radial: 10e-6,
            tangential: 0.0,
            line_of_action_angle: DEFAULT_LINE_OF_ACTION_ANGLE,
        }
    }
}

#[typetag::serde(name = "misalignment")]
impl ForcingError for Misalignment {
    fn evaluate(&self, _angle_a: f64, _angle_b: f64, _pair: &PairConstants) -> ForcingValue {
        ForcingValue {
            distance: self.distance(),
            d_angle_a: 0.0,
            d_angle_b: 0.0,
        }
    }

    fn validate(&self) -> Result<(), GearError> {
        require_finite("radial", self.radial)?;
        require_finite("tangential", self.tangential)?;
        require_finite("line_of_action_angle", self.line_of_action_angle)?;
        Ok(())
    }
}

gear_core::inventory::submit! {
    ForcingErrorEntry {
        name: "misalignment",
        summary: "constant centre offset: Δ_AB,0 = Δr sin ψ + Δt cos ψ (default 10 µm radial)",
        default: || Box::new(Misalignment::default()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::pair;
    use approx::assert_relative_eq;

    #[test]
    fn projection_on_the_line_of_action() {
        let psi = 0.35;
        let law = Misalignment::new(3e-6, -2e-6)
            .unwrap()
            .with_line_of_action_angle(psi)
            .unwrap();
        let expect = 3e-6 * psi.sin() - 2e-6 * psi.cos();
        for (a, b) in [(0.0, 0.0), (2.0, -7.0)] {
            let v = law.evaluate(a, b, &pair());
            assert_relative_eq!(v.distance, expect, max_relative = 1e-14);
            assert_eq!((v.d_angle_a, v.d_angle_b), (0.0, 0.0));
        }
        // Purely tangential offset at ψ = 0 is seen in full; radial offset not at all.
        let law = Misalignment::new(5e-6, 1e-6)
            .unwrap()
            .with_line_of_action_angle(0.0)
            .unwrap();
        assert_relative_eq!(law.distance(), 1e-6, max_relative = 1e-14);
    }

    #[test]
    fn invalid_values_are_named() {
        let e = Misalignment::new(f64::NAN, 0.0).unwrap_err().to_string();
        assert!(e.contains("radial") && e.contains("NaN"), "{e}");
        let e = Misalignment::new(0.0, f64::NEG_INFINITY)
            .unwrap_err()
            .to_string();
        assert!(e.contains("tangential") && e.contains("-inf"), "{e}");
        let e = Misalignment::default()
            .with_line_of_action_angle(f64::NAN)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("line_of_action_angle") && e.contains("NaN"),
            "{e}"
        );
    }
}
