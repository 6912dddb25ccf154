//! # gear-core
//!
//! Involute spur-gear geometry, mesh kinematics and the planar gear contact of
//! van der Linden & Tobolář (Modelica Conference 2015): the forces and torques on both wheels
//! (F_xA, F_yA, τ_A, F_xB, F_yB, τ_B) from three replaceable laws —
//! [`FrictionLaw`], [`StiffnessLaw`] and [`ForcingError`] — for external and internal pairs.
//!
//! The laws are traits serialised by name (typetag, `{"law": "linear", ...}`) and listed in a
//! link-time [`catalogue`]. Implementations live in `gear-friction`, `gear-elasticity` and
//! `gear-forcing`; users add their own the same way (docs/extending.md).
//!
//! Conventions (docs/conventions.md): SI units, counter-clockwise angles and torques positive,
//! the transmission coordinate ξ positive when wheel A turns into wheel B.
//!
//! ## Example
//!
//! ```
//! use gear_core::{PairGeometry, WheelParameters};
//!
//! let pinion = WheelParameters::external(20, 2e-3, 20f64.to_radians(), 0.02).build("pinion")?;
//! let wheel = WheelParameters::external(40, 2e-3, 20f64.to_radians(), 0.02).build("wheel")?;
//! let pair = PairGeometry::new(pinion, wheel)?;
//! let mesh = pair.at_centre_distance(pair.nominal_centre_distance)?;
//! assert!((mesh.transverse_contact_ratio - 1.6352).abs() < 1e-4);
//! assert!((mesh.loss_factor - 0.16606).abs() < 1e-5);
//! # Ok::<(), gear_core::GearError>(())
//! ```

#![deny(missing_docs)]

pub mod backlash;
pub mod bounds;
pub mod catalogue;
mod contact;
mod error;
mod kinematics;
pub mod laws;
pub mod outline;
mod pair;
mod parameter;
mod wheel;
mod wheel_side;

pub use backlash::FlankMode;
pub use bounds::{Bound, BACKLASH_RESOLUTION};
pub use contact::{
    FrictionMode, GearContact, GuardValues, MeshEvaluation, MeshModes, Wrench,
    EVENT_FREE_LOAD_SMOOTHING, LOAD_DECISION, LOAD_DIRECTION_UNDECIDED, UNDECIDED_LOAD_SCALE,
};
pub use error::GearError;
pub use kinematics::{AssembledPlacement, MeshKinematics, WheelState};
pub use laws::{
    Compression, ForcingError, ForcingValue, FrictionLaw, MeshState, StiffnessLaw, StiffnessParts,
};
pub use pair::{inverse_involute, involute, MeshGeometry, PairConstants, PairGeometry, PairKind};
pub use parameter::{
    require, require_efficiency, require_finite, require_non_negative, require_positive, Dotted,
    InvalidParameter, Number,
};
pub use wheel::{Toothing, Wheel, WheelParameters};
pub use wheel_side::WheelSide;

/// Re-exported so law crates can register catalogue entries without naming the dependency.
pub use inventory;

/// The version of this crate (results record it as provenance).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
