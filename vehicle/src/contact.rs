//! The kinematics of a wheel on the road: slip velocities from the hub's planar motion and the
//! wheel's spin, and the resulting wrenches on hub and spin shaft.

use nalgebra::{Matrix2, Vector2};
use planar_mech::FrameState;

use crate::tyre::{TyreForce, TyreInput, TyreLaw};

/// A wheel's contact with the road, evaluated at one instant (SI units, world frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactState {
    /// What the tyre law saw.
    pub input: TyreInput,
    /// The law's force in tyre axes (on the hub), N.
    pub force: TyreForce,
    /// Unit rolling direction e₀ in the world frame.
    pub direction: Vector2<f64>,
    /// The force on the hub in the world frame, F_long e₀ + F_lat e₀⊥, N.
    pub world_force: Vector2<f64>,
    /// The torque on the spin shaft, −F_long r, N·m.
    pub spin_torque: f64,
}

impl ContactState {
    /// Slip ratio −v_sx / max(|r ω|, |v_long|, 0.1 m/s): positive when driving (for records).
    pub fn slip_ratio(&self) -> f64 {
        -self.input.slip_long
            / self
                .input
                .rolling_speed
                .abs()
                .max(self.input.speed_long.abs())
                .max(0.1)
    }
}

/// Evaluates a contact (PlanarMechanics 2.0 `VehicleComponents.Wheels` wheel joints): with e₀ the rolling
/// direction `direction` (unit, hub frame) turned by the hub angle and v the hub velocity,
/// v_long = v·e₀, v_lat = v·e₀⊥ (e₀⊥ = e₀ turned by +90°), v_sx = v_long − r ω, v_sy = v_lat;
/// the law gives F_long, F_lat at normal load `normal_load` (clamped at ≥ 0); the hub gets
/// F_long e₀ + F_lat e₀⊥ at its origin and the spin shaft −F_long r. Does not allocate.
pub fn evaluate(
    law: &dyn TyreLaw,
    radius: f64,
    direction: Vector2<f64>,
    hub: &FrameState,
    spin_rate: f64,
    normal_load: f64,
) -> ContactState {
    let (s, c) = hub.angle.sin_cos();
    let e0 = Matrix2::new(c, -s, s, c) * direction;
    let n0 = Vector2::new(-e0.y, e0.x);
    let speed_long = hub.velocity.dot(&e0);
    let rolling_speed = radius * spin_rate;
    let input = TyreInput {
        slip_long: speed_long - rolling_speed,
        slip_lat: hub.velocity.dot(&n0),
        speed_long,
        rolling_speed,
        normal_load: normal_load.max(0.0),
    };
    let force = law.force(&input);
    ContactState {
        input,
        force,
        direction: e0,
        world_force: e0 * force.longitudinal + n0 * force.lateral,
        spin_torque: -force.longitudinal * radius,
    }
}
