//! The drive motors: planar_mech's first-order-lag [`Motor`] with the vehicle's time constant.

use gear_core::require_positive;
use planar_mech::{Motor, Signal, HOUSING};
use serde::{Deserialize, Serialize};

use crate::error::VehicleError;

/// Motor settings of the vehicle: the air-gap torque follows its reference through a
/// first-order lag dτ/dt = (τ_ref − τ)/T (the paper's §4: T = 1 ms for the main and the
/// differential motor). The motors' channels are `<motor>.tau`, `.tau_ref`, `.w` (speed) and
/// `.power`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MotorParameters {
    /// Time constant T of the torque lag, s (> 0).
    pub time_constant: f64,
}

impl Default for MotorParameters {
    fn default() -> Self {
        Self {
            time_constant: 1e-3,
        }
    }
}

impl MotorParameters {
    /// Checks T > 0; the field is prefixed with `prefix.`.
    pub fn validate(&self, prefix: &str) -> Result<(), VehicleError> {
        require_positive(format_args!("{prefix}.time_constant"), self.time_constant)?;
        Ok(())
    }

    /// A motor `name` driving shaft `rotor` against the housing (the stator sits in the
    /// chassis, whose out-of-plane reaction is not modelled) with torque reference `reference`.
    pub fn motor(&self, name: &str, rotor: &str, reference: Signal) -> Motor {
        Motor::new(name, rotor, HOUSING, reference, self.time_constant)
    }
}
