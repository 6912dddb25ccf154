//! Suspension rates: one vertical spring-damper per corner, the same on both sides of an axle.

use gear_core::{require_non_negative, require_positive};
use serde::{Deserialize, Serialize};

use crate::error::VehicleError;

/// Wheel rates and damping of the four suspension spring-dampers (per corner, at the wheel).
///
/// Defaults (docs/vehicle.md): 20 kN/m front and 24 kN/m rear, giving corner bounce
/// frequencies of about 1.5 Hz at the default corner masses (225 and 275 kg), and dampers of
/// 1.8 and 2.2 kN·s/m (about 42 % of critical per corner).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Suspension {
    /// Wheel rate of each front corner k_f, N/m (> 0).
    pub front_rate: f64,
    /// Wheel rate of each rear corner k_r, N/m (> 0).
    pub rear_rate: f64,
    /// Damping of each front corner d_f, N·s/m (≥ 0).
    pub front_damping: f64,
    /// Damping of each rear corner d_r, N·s/m (≥ 0).
    pub rear_damping: f64,
}

impl Default for Suspension {
    fn default() -> Self {
        Self {
            front_rate: 20e3,
            rear_rate: 24e3,
            front_damping: 1.8e3,
            rear_damping: 2.2e3,
        }
    }
}

impl Suspension {
    /// Checks the rates (> 0) and damping (≥ 0); fields are prefixed with `prefix.`.
    pub fn validate(&self, prefix: &str) -> Result<(), VehicleError> {
        require_positive(format_args!("{prefix}.front_rate"), self.front_rate)?;
        require_positive(format_args!("{prefix}.rear_rate"), self.rear_rate)?;
        require_non_negative(format_args!("{prefix}.front_damping"), self.front_damping)?;
        require_non_negative(format_args!("{prefix}.rear_damping"), self.rear_damping)?;
        Ok(())
    }
}
