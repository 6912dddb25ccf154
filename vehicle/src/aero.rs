//! Aerodynamic drag of the vehicle body.

use gear_core::require_non_negative;
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::error::VehicleError;

/// Quadratic air drag F = −½ ρ c_d A |v| v (N) at the centre of gravity, opposing the body's
/// planar velocity v (m/s) — PlanarMechanics `AirResistanceLongitudinal` along the velocity.
/// It acts at the centre-of-pressure height h_p (m), which gives the sprung mass the moments
/// of a force at that height. Defaults: c_d = 0.32, A = 2.0 m², ρ = 1.2 kg/m³, h_p = 0.5 m (the
/// default CoG height).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AeroDrag {
    /// Drag coefficient c_d.
    pub drag_coefficient: f64,
    /// Frontal area A, m².
    pub frontal_area: f64,
    /// Air density ρ, kg/m³.
    pub air_density: f64,
    /// Height of the centre of pressure above the road h_p, m.
    pub pressure_height: f64,
}

impl Default for AeroDrag {
    fn default() -> Self {
        Self {
            drag_coefficient: 0.32,
            frontal_area: 2.0,
            air_density: 1.2,
            pressure_height: 0.5,
        }
    }
}

impl AeroDrag {
    /// No drag.
    pub const NONE: Self = Self {
        drag_coefficient: 0.0,
        frontal_area: 0.0,
        air_density: 0.0,
        pressure_height: 0.0,
    };

    /// ½ ρ c_d A, kg/m.
    pub fn factor(&self) -> f64 {
        0.5 * self.air_density * self.drag_coefficient * self.frontal_area
    }

    /// The drag force (N) at velocity `velocity` (m/s).
    pub fn force(&self, velocity: Vector2<f64>) -> Vector2<f64> {
        -velocity * (self.factor() * velocity.norm())
    }

    /// Checks every value (finite, ≥ 0); fields prefixed with `prefix.`.
    pub fn validate(&self, prefix: &str) -> Result<(), VehicleError> {
        require_non_negative(
            format_args!("{prefix}.drag_coefficient"),
            self.drag_coefficient,
        )?;
        require_non_negative(format_args!("{prefix}.frontal_area"), self.frontal_area)?;
        require_non_negative(format_args!("{prefix}.air_density"), self.air_density)?;
        require_non_negative(
            format_args!("{prefix}.pressure_height"),
            self.pressure_height,
        )?;
        Ok(())
    }
}
