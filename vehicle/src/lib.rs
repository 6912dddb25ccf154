//! # vehicle
//!
//! A planar vehicle for drivetrain studies on [`planar_mech`], after van der Linden &
//! Tobolář (2015) §4: a chassis moving in the road plane (longitudinal, lateral, yaw), a sprung
//! mass with heave, roll and pitch whose suspension forces are the dynamic wheel loads, slip
//! tyres with replaceable laws ([`TyreLaw`]: PlanarMechanics' slip-based and dry-friction
//! wheels, Pacejka's Magic Formula), free or prescribed steering with caster trail, elastic
//! driveshafts, motors with a 1 ms torque lag, aerodynamic drag and rolling resistance.
//!
//! The pieces are planar-mech force elements: [`WheelRoad`] (one wheel on the road with its own
//! normal load), [`Chassis`] (the four contacts fed by the suspension), [`Differential`],
//! [`WheelBrake`]; [`Vehicle`] assembles a complete car for a [`Maneuver`].
//!
//! ## Example: accelerating straight ahead
//!
//! ```
//! use planar_mech::{simulate, Signal, SimulationOptions};
//! use vehicle::{Maneuver, Vehicle, VehicleParameters};
//!
//! let ramp = Signal::Ramp { height: 150.0, duration: 0.5, offset: 0.0, start_time: 0.0 };
//! let car = Vehicle::new(VehicleParameters::default(), Maneuver::straight(ramp));
//! let run = simulate(car.model()?, &SimulationOptions::new(1.0, 0.01))?;
//! let speed = run.last("vehicle.vx").unwrap();
//! assert!(speed > 0.3 && speed < 1.0, "{speed}");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![deny(missing_docs)]

mod aero;
mod brake;
pub mod catalogue;
mod chassis;
mod check;
pub mod contact;
mod differential;
mod driveshaft;
mod error;
mod maneuver;
mod motor;
pub mod names;
mod parameters;
mod rolling_resistance;
mod sprung_mass;
mod steering;
mod suspension;
pub mod tvd;
pub mod tyre;
mod vehicle;
mod wheel_road;

pub use aero::AeroDrag;
pub use brake::WheelBrake;
pub use catalogue::{tyre_laws, TyreLawEntry};
pub use chassis::Chassis;
pub use contact::ContactState;
pub use differential::{Differential, DifferentialParameters};
pub use driveshaft::Driveshaft;
pub use error::VehicleError;
pub use maneuver::{DriveInput, Maneuver};
pub use motor::MotorParameters;
pub use parameters::VehicleParameters;
pub use rolling_resistance::RollingResistance;
pub use sprung_mass::{Corner, SprungMass, CORNERS};
pub use steering::{SteeringInput, SteeringParameters};
pub use suspension::Suspension;
pub use tyre::{
    DryFriction, MagicFormula, MagicFormulaShape, SlipBased, TyreForce, TyreInput, TyreLaw,
};
pub use vehicle::Vehicle;
pub use wheel_road::WheelRoad;

/// Re-exported for `inventory::submit!` of tyre-law catalogue entries in other crates.
pub use inventory;

/// The version of this crate (results record it as provenance).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
