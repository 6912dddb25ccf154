//! # planar-mech
//!
//! Planar multibody mechanics in minimal coordinates for gear trains: bodies sit on joints of a
//! kinematic tree (bearings to the housing or to a carrier), and gear contacts are *force
//! elements* between wheel bodies — so epicyclic sets are never over-constrained and bearing
//! forces come out of the contact forces (van der Linden & Tobolář 2015, §2.5).
//!
//! The equations M(q) u̇ = Q(q, u, t) are integrated by diffsol's stiff solvers (BDF by
//! default, ESDIRK34 and TR-BDF2 selectable) under a hybrid layer: element guards are root
//! functions, located events switch element modes and restart the integrator with a
//! consistent derivative, signal breakpoints restart it too, and output is interpolated on a
//! grid.
//!
//! ## Example: a spur pair on fixed bearings
//!
//! ```
//! use gear_core::{GearContact, PairGeometry, WheelParameters};
//! use planar_mech::{simulate, AppliedTorque, BodySpec, GearMesh, Joint, ModelBuilder, Signal, SimulationOptions, HOUSING};
//! # use gear_core::{FrictionLaw, MeshState, StiffnessLaw, Compression, StiffnessParts, ForcingError, ForcingValue};
//! # #[derive(Debug, Clone, serde::Serialize, serde::Deserialize)] struct Frictionless;
//! # #[typetag::serde] impl FrictionLaw for Frictionless { fn sliding_force(&self, _: &MeshState) -> f64 { 0.0 } }
//! # #[derive(Debug, Clone, serde::Serialize, serde::Deserialize)] struct Spring;
//! # #[typetag::serde] impl StiffnessLaw for Spring { fn force(&self, c: &Compression) -> StiffnessParts { StiffnessParts { elastic: 1e8 * c.deformation, damping: 1e4 * c.rate } } }
//! # #[derive(Debug, Clone, serde::Serialize, serde::Deserialize)] struct Perfect;
//! # #[typetag::serde] impl ForcingError for Perfect { fn evaluate(&self, _: f64, _: f64, _: &gear_core::PairConstants) -> ForcingValue { ForcingValue::default() } }
//!
//! let deg20 = 20f64.to_radians();
//! let pinion = WheelParameters::external(20, 2e-3, deg20, 0.02).build("pinion")?;
//! let wheel = WheelParameters::external(40, 2e-3, deg20, 0.02).build("wheel")?;
//! let pair = PairGeometry::new(pinion, wheel)?;
//! let a = pair.nominal_centre_distance;
//! let contact = GearContact::new(pair, Box::new(Frictionless), Box::new(Spring), Box::new(Perfect));
//!
//! let mut m = ModelBuilder::new();
//! m.body(BodySpec::new("pinion", 0.2, 4e-5, HOUSING, Joint::revolute(0.0, 0.0)))
//!     .body(BodySpec::new("wheel", 0.8, 6e-4, HOUSING, Joint::revolute(a, 0.0)))
//!     .element(GearMesh::new("mesh", "pinion", "wheel", contact))
//!     .element(AppliedTorque::new("drive", "pinion", Signal::constant(1.0)));
//! let run = simulate(m.build()?, &SimulationOptions::new(0.01, 1e-3))?;
//! // The wheel turns the other way, at half the pinion's angle.
//! let (phi_p, phi_w) = (run.last("pinion.phi").unwrap(), run.last("wheel.phi").unwrap());
//! assert!((phi_w / phi_p + 0.5).abs() < 1e-3);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![deny(missing_docs)]

mod block_cholesky;
mod body;
mod cosimulation;
mod elements;
mod equations;
mod error;
pub mod linear;
mod mat_v4;
mod model;
mod position_reduced_lu;
mod run;
mod signal;
mod simulation;
mod sparsity;
mod system;
mod tree;

pub use body::{BodySpec, Joint, Motion, HOUSING};
pub use cosimulation::{CoSimulation, SavedState};
pub use elements::{
    Applied, AppliedForce, AppliedTorque, BearingFriction, ChannelSpec, ElementContext,
    ForceElement, ForceLoad, GearMesh, GearSet, LoadKind, Loads, Motor, PlanarSpringDamper,
    RotationalElastoBacklash, RotationalSpringDamper, SlipState, StickSlip, TorqueLoad,
    TranslationalSpringDamper,
};
pub use error::{ElementError, LinearError, ModelError, NonFinite, SimulationError, SolverContext};
pub use linear::{Linearisation, OperatingPoint};
pub use model::{Model, ModelBuilder};
pub use run::{Event, Run, Statistics};
pub use signal::{Signal, SIGNAL_FREQUENCY, SIGNAL_MAGNITUDE};
pub use simulation::{
    operating_points, simulate, simulate_recording, simulate_with, Control, LinearSolver, Method,
    SimulationOptions, END_TIME, JACOBIAN_REFRESH_STEPS, RELATIVE_TOLERANCE, SPARSE_STATES,
    TIME_RESOLUTION,
};
pub use sparsity::JacobianPattern;
pub use system::{jacobian_step, Dynamics, JACOBIAN_STEP};
pub use tree::{Anchor, BodyTable, FrameState, Kinematics};

/// The version of this crate (results record it as provenance).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
