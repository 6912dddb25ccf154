//! Forcing (transmission) errors: a position-dependent forcing distance Δ_AB,0.

use std::fmt::Debug;

use dyn_clone::DynClone;

use crate::error::GearError;
use crate::pair::PairConstants;
use crate::wheel_side::WheelSide;

/// Value and partial derivatives of a forcing distance Δ_AB,0(φ_A, φ_B).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ForcingValue {
    /// Δ_AB,0, m (positive: adds compression on the drive flank).
    pub distance: f64,
    /// ∂Δ_AB,0/∂φ_A, m/rad.
    pub d_angle_a: f64,
    /// ∂Δ_AB,0/∂φ_B, m/rad.
    pub d_angle_b: f64,
}

impl ForcingValue {
    /// A forcing distance Δ₀ that depends on the angle of `wheel` only, with its derivative
    /// dΔ₀/dφ_w (m/rad) in that wheel's slot and zero in the other.
    pub fn following(wheel: WheelSide, distance: f64, derivative: f64) -> Self {
        let (d_angle_a, d_angle_b) = wheel.pick((derivative, 0.0), (0.0, derivative));
        ForcingValue {
            distance,
            d_angle_a,
            d_angle_b,
        }
    }
}

/// A forcing error: extra deformation Δ_AB,0 as a function of both wheel angles relative to
/// the centre line; the total deformation is Δ_AB = Δ_AB,0 + Δ_AB,e (paper §2.3).
#[typetag::serde(tag = "law")]
pub trait ForcingError: DynClone + Debug + Send + Sync {
    /// Δ_AB,0 and its partial derivatives at wheel angles φ_A − θ and φ_B − θ (rad);
    /// `pair` gives the teeth (for mesh orders) and radii.
    fn evaluate(&self, angle_a: f64, angle_b: f64, pair: &PairConstants) -> ForcingValue;

    /// Checks the parameters; errors name the field and the value.
    fn validate(&self) -> Result<(), GearError> {
        Ok(())
    }
}

dyn_clone::clone_trait_object!(ForcingError);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_value_following_one_wheel_has_its_derivative_in_that_wheels_slot() {
        let v = ForcingValue::following(WheelSide::B, 3.0, 4.0);
        assert_eq!((v.distance, v.d_angle_a, v.d_angle_b), (3.0, 0.0, 4.0));
        let v = ForcingValue::following(WheelSide::A, 3.0, 4.0);
        assert_eq!((v.distance, v.d_angle_a, v.d_angle_b), (3.0, 4.0, 0.0));
    }
}
