//! Tyre laws: the horizontal force of the road on a wheel from its slip velocities and normal
//! load. Replaceable by name in scenario files (`{"law": "slip_based", ...}`), like the gear laws.

mod dry_friction;
mod magic_formula;
mod slip_based;
pub mod triple_s;

pub use dry_friction::DryFriction;
pub use magic_formula::{MagicFormula, MagicFormulaShape};
pub use slip_based::SlipBased;

use std::fmt::Debug;

use dyn_clone::DynClone;

use crate::error::VehicleError;

/// Regularisation added to the slip-velocity magnitude by the PlanarMechanics wheel joints,
/// m/s: v_slip = √(v_sx² + v_sy²) + 10⁻⁴, so the force direction is defined at zero slip.
pub const SLIP_REGULARISATION: f64 = 1e-4;

/// What a tyre law sees: the contact's velocities in the tyre frame (longitudinal along the
/// rolling direction, lateral 90° counter-clockwise from it) and the normal load, SI units.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TyreInput {
    /// Longitudinal slip velocity v_sx = v_long − r ω, m/s (positive when the hub moves faster
    /// than the tread rolls: braking).
    pub slip_long: f64,
    /// Lateral slip velocity v_sy = v_lat, m/s.
    pub slip_lat: f64,
    /// Hub speed along the rolling direction v_long, m/s.
    pub speed_long: f64,
    /// Rolling speed of the tread r ω, m/s.
    pub rolling_speed: f64,
    /// Normal load F_N ≥ 0, N.
    pub normal_load: f64,
}

impl TyreInput {
    /// The magnitude of the slip velocity, √(v_sx² + v_sy²), m/s.
    pub fn slip_speed(&self) -> f64 {
        self.slip_long.hypot(self.slip_lat)
    }
}

/// The force of the road on the wheel, in tyre axes, N. It acts on the hub; the spin shaft
/// gets the torque −F_long·r.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TyreForce {
    /// Along the rolling direction (positive forward: traction), N.
    pub longitudinal: f64,
    /// Across it, 90° counter-clockwise from the rolling direction, N.
    pub lateral: f64,
}

impl TyreForce {
    /// Power dissipated in the contact, −(F_long v_sx + F_lat v_sy) ≥ 0, W.
    pub fn loss_power(&self, input: &TyreInput) -> f64 {
        -(self.longitudinal * input.slip_long + self.lateral * input.slip_lat)
    }

    /// Magnitude √(F_long² + F_lat²), N.
    pub fn magnitude(&self) -> f64 {
        self.longitudinal.hypot(self.lateral)
    }
}

/// A tyre law: the horizontal contact force from the slip velocities and the normal load.
///
/// Every law's force opposes the slip velocity (it never delivers power), is bounded by
/// μ_max·F_N with μ_max = [`peak_friction`](TyreLaw::peak_friction), vanishes with the normal
/// load, and is finite at zero speed (standstill, locked or spinning wheels).
#[typetag::serde(tag = "law")]
pub trait TyreLaw: DynClone + Debug + Send + Sync {
    /// The force of the road on the wheel (N) for this contact state. Must not allocate.
    fn force(&self, input: &TyreInput) -> TyreForce;

    /// The largest friction coefficient of the law: |F| ≤ μ_max F_N for every input.
    fn peak_friction(&self) -> f64;

    /// Checks the parameters; errors name the field and the value.
    fn validate(&self) -> Result<(), VehicleError> {
        Ok(())
    }
}

dyn_clone::clone_trait_object!(TyreLaw);
