//! Eccentricity of one wheel: a once-per-revolution error along the line of action.

use gear_core::catalogue::ForcingErrorEntry;
use gear_core::{
    require_finite, require_non_negative, ForcingError, ForcingValue, GearError, PairConstants,
    WheelSide,
};
use serde::{Deserialize, Serialize};

use crate::DEFAULT_LINE_OF_ACTION_ANGLE;

/// Eccentricity e of one wheel's geometric centre from its axis of rotation:
///
/// Δ_AB,0 = e sin(φ_w + φ₀ + ψ),  ∂Δ_AB,0/∂φ_w = e cos(φ_w + φ₀ + ψ)
///
/// with φ_w the chosen wheel's angle relative to the centre line (rad), φ₀ the angle of the
/// offset at φ_w = 0 (rad), and ψ the angle that orients the line of action in the centre-line
/// frame (rad; the working pressure angle α_w for an external pair, α_w + π for an internal
/// one). The derivative with respect to the other wheel is zero. Δ_AB,0 and e in m.
///
/// The offset e (cos(φ_w + φ₀), sin(φ_w + φ₀)) in the centre-line frame (e, e⊥) is projected
/// on the line-of-action normal (sin ψ, cos ψ). For wheel B the same formula applies; an
/// offset of B's centre towards B reduces the compression, which is a phase of π in φ₀.
///
/// Source: the projection of a centre offset on the line of action (an involute flank's
/// normal is the line of action), as in the PHM-BGU Lab (Ben-Gurion University) gear model
/// `calcEccentricityMeshForceT.m`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Eccentricity {
    /// The eccentric wheel.
    pub wheel: WheelSide,
    /// Eccentricity e, m (≥ 0).
    pub eccentricity: f64,
    /// Phase φ₀ of the offset at φ_w = 0, rad.
    pub phase: f64,
    /// Line-of-action angle ψ, rad (default 20°, the standard pressure angle).
    #[serde(default = "default_line_of_action_angle")]
    pub line_of_action_angle: f64,
}

fn default_line_of_action_angle() -> f64 {
    DEFAULT_LINE_OF_ACTION_ANGLE
}

impl Eccentricity {
    /// Validated eccentricity e (m) of `wheel` with phase φ₀ (rad) and ψ = 20°.
    pub fn new(wheel: WheelSide, eccentricity: f64, phase: f64) -> Result<Self, GearError> {
        let law = Self {
            wheel,
            eccentricity,
            phase,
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
}

impl Default for Eccentricity {
    /// 10 µm on wheel A, phase 0, ψ = 20°.
    fn default() -> Self {
        Self {
            wheel: WheelSide::A,
            eccentricity: 10e-6,
            phase: 0.0,
            line_of_action_angle: DEFAULT_LINE_OF_ACTION_ANGLE,
        }
    }
}

#[typetag::serde(name = "eccentricity")]
impl ForcingError for Eccentricity {
    fn evaluate(&self, angle_a: f64, angle_b: f64, _pair: &PairConstants) -> ForcingValue {
        let x = self.wheel.pick(angle_a, angle_b) + self.phase + self.line_of_action_angle;
        let (sin, cos) = x.sin_cos();
        ForcingValue::following(self.wheel, self.eccentricity * sin, self.eccentricity * cos)
    }

    fn validate(&self) -> Result<(), GearError> {
        require_non_negative("eccentricity", self.eccentricity)?;
        require_finite("phase", self.phase)?;
        require_finite("line_of_action_angle", self.line_of_action_angle)?;
        Ok(())
    }
}

gear_core::inventory::submit! {
    ForcingErrorEntry {
        name: "eccentricity",
        summary: "eccentric wheel: Δ_AB,0 = e sin(φ_w + φ₀ + ψ) (default 10 µm on wheel A)",
        default: || Box::new(Eccentricity::default()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{central_difference, pair};
    use approx::assert_relative_eq;
    use std::f64::consts::{FRAC_PI_2, TAU};

    #[test]
    fn value_follows_the_sine() {
        let law = Eccentricity::new(WheelSide::A, 1e-5, 0.3).unwrap();
        let psi = DEFAULT_LINE_OF_ACTION_ANGLE;
        let v = law.evaluate(FRAC_PI_2 - 0.3 - psi, 7.0, &pair());
        assert_relative_eq!(v.distance, 1e-5, max_relative = 1e-14);
        assert!(v.d_angle_a.abs() < 1e-18 && v.d_angle_b == 0.0);
        let v = law.evaluate(-0.3 - psi, 7.0, &pair());
        assert!(v.distance.abs() < 1e-20);
        assert_relative_eq!(v.d_angle_a, 1e-5, max_relative = 1e-14);
    }

    #[test]
    fn derivative_matches_finite_difference_for_both_wheels() {
        for wheel in [WheelSide::A, WheelSide::B] {
            let law = Eccentricity::new(wheel, 2e-5, -1.1)
                .unwrap()
                .with_line_of_action_angle(0.4)
                .unwrap();
            for (a, b) in [(0.0, 0.0), (1.3, -2.0), (-5.0, 9.0)] {
                let v = law.evaluate(a, b, &pair());
                let (da, db) = central_difference(&law, a, b, 1e-6);
                assert_relative_eq!(v.d_angle_a, da, epsilon = 1e-13);
                assert_relative_eq!(v.d_angle_b, db, epsilon = 1e-13);
            }
        }
        let v = Eccentricity::new(WheelSide::B, 1e-5, 0.0)
            .unwrap()
            .evaluate(0.2, 0.5, &pair());
        assert_eq!(v.d_angle_a, 0.0);
    }

    #[test]
    fn periodic_in_one_revolution() {
        let law = Eccentricity::default();
        for x in [0.0, 0.7, -2.5] {
            let v0 = law.evaluate(x, 0.0, &pair());
            let v1 = law.evaluate(x + TAU, 0.0, &pair());
            assert_relative_eq!(v0.distance, v1.distance, epsilon = 1e-18);
            assert_relative_eq!(v0.d_angle_a, v1.d_angle_a, epsilon = 1e-18);
        }
    }

    #[test]
    fn invalid_values_are_named() {
        let e = Eccentricity::new(WheelSide::A, -1e-6, 0.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("eccentricity") && e.contains("-1e-6"), "{e}");
        let e = Eccentricity::new(WheelSide::A, 1e-6, f64::NAN)
            .unwrap_err()
            .to_string();
        assert!(e.contains("phase") && e.contains("NaN"), "{e}");
        let e = Eccentricity::default()
            .with_line_of_action_angle(f64::INFINITY)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("line_of_action_angle") && e.contains("inf"),
            "{e}"
        );
        assert!(matches!(
            Eccentricity::new(WheelSide::A, f64::NAN, 0.0),
            Err(GearError::InvalidParameter(_))
        ));
    }

    #[test]
    fn line_of_action_angle_defaults_when_missing() {
        let law: Eccentricity =
            serde_json::from_str(r#"{"wheel": "b", "eccentricity": 1e-5, "phase": 0.5}"#).unwrap();
        assert_eq!(law.wheel, WheelSide::B);
        assert_eq!(law.line_of_action_angle, 20f64.to_radians());
    }
}
