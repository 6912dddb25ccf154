//! Front-wheel steering: geometry and dynamics of the free steering, and the steering input.

use gear_core::{require_non_negative, require_positive};
use planar_mech::Signal;
use serde::{Deserialize, Serialize};

use crate::error::VehicleError;

/// The steering of the front wheels: each wheel sits on a knuckle that turns about a vertical
/// king pin at the axle end; the contact (hub) is `trail` behind the pin (caster trail), so the
/// lateral tyre force turns the wheel back (self-aligning moment −F_lat·trail).
///
/// With free steering (PlanarMechanics' vehicle examples) the knuckles have the steering
/// inertia `inertia` about the pin and no steering torque; a stiff tie rod (a rotational
/// spring-damper between the two knuckles) makes them turn together (parallel steering).
/// Defaults: trail 0.05 m (as PlanarMechanics `TwoTrackWithDifferentialGear`), 1.0 kg·m² per
/// side, tie rod 1e5 N·m/rad and 50 N·m·s/rad, no king-pin damping.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SteeringParameters {
    /// Caster trail: hub (contact) behind the king pin, m (≥ 0).
    pub trail: f64,
    /// Steering inertia of one knuckle and wheel about its king pin, kg·m² (> 0 for free steering).
    pub inertia: f64,
    /// Tie-rod stiffness between the knuckles, N·m/rad (≥ 0).
    pub tie_rod_stiffness: f64,
    /// Tie-rod damping, N·m·s/rad (≥ 0).
    pub tie_rod_damping: f64,
    /// Damping of each knuckle against the chassis, N·m·s/rad (≥ 0; 0: none).
    pub damping: f64,
}

impl Default for SteeringParameters {
    fn default() -> Self {
        Self {
            trail: 0.05,
            inertia: 1.0,
            tie_rod_stiffness: 1e5,
            tie_rod_damping: 50.0,
            damping: 0.0,
        }
    }
}

impl SteeringParameters {
    /// Checks every value (finite, ≥ 0; the inertia > 0); fields prefixed with `prefix.`.
    pub fn validate(&self, prefix: &str) -> Result<(), VehicleError> {
        require_non_negative(format_args!("{prefix}.trail"), self.trail)?;
        require_positive(format_args!("{prefix}.inertia"), self.inertia)?;
        require_non_negative(
            format_args!("{prefix}.tie_rod_stiffness"),
            self.tie_rod_stiffness,
        )?;
        require_non_negative(
            format_args!("{prefix}.tie_rod_damping"),
            self.tie_rod_damping,
        )?;
        require_non_negative(format_args!("{prefix}.damping"), self.damping)?;
        Ok(())
    }
}

/// How the front wheels are steered during a maneuver.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(tag = "steering", rename_all = "snake_case", deny_unknown_fields)]
pub enum SteeringInput {
    /// Free steering: no steering torque; the wheels follow their self-aligning moments.
    #[default]
    Free,
    /// Prescribed steering angle δ(t) of both front wheels (rad, positive to the left), as a
    /// position motion of the knuckle joints.
    Angle {
        /// δ(t), rad.
        signal: Signal,
    },
}
