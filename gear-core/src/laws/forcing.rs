//! Forcing (transmission) errors: a position-dependent forcing distance Δ_AB,0.

use std::fmt::Debug;

use dyn_clone::DynClone;

use crate::error::GearError;
use crate::pair::PairConstants;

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
