//! One module per example: the model, its run, and the CSV it writes.

pub mod backlash;
pub mod bearing_friction;
pub mod dry_friction_wheel;
pub mod epicyclic;
pub mod free_body;
pub mod lossy_gear;
pub mod pendulum;
pub mod rolling_car;
pub mod scaling;
pub mod spring_damper;
pub mod spur_gear;
pub mod tvd_rig;
pub mod two_track;

use gear_core::{GearContact, PairGeometry};
use gear_elasticity::Linear;
use gear_forcing::NoError;
use gear_friction::NoFriction;

/// Steel density, kg/m³.
pub const STEEL_DENSITY: f64 = 7850.0;

/// A lossless contact with the paper's linear mesh (20e6 N/m, 20e3 N·s/m per mm face width).
pub fn paper_contact(pair: PairGeometry) -> GearContact<NoFriction, Linear, NoError> {
    GearContact::new(
        pair,
        Box::new(NoFriction),
        Box::new(Linear::default()),
        Box::new(NoError),
    )
}

/// Mass (kg) and polar inertia (kg·m²) of a solid steel disc of radius r and width b (m).
pub fn steel_disc(radius: f64, width: f64) -> (f64, f64) {
    let m = std::f64::consts::PI * radius * radius * width * STEEL_DENSITY;
    (m, 0.5 * m * radius * radius)
}
