//! # gear-friction
//!
//! Tooth-friction laws for the gear contact of `gear-core`, each registered under its name
//! (typetag) and in the law catalogue. The mesh-cycle averaged friction force F_t acts as
//! equal and opposite moments F_t ḡ on the two wheels (see `gear_core::FrictionLaw` and
//! docs/friction.md). Laws with stiction run the mesh element's Forward / Stuck / Backward
//! state machine; the others are event-free.
//!
//! | name | law | stiction |
//! |---|---|---|
//! | `none` | [`NoFriction`]: F_t = 0 | no |
//! | `viscous` | [`Viscous`]: F_t = c \|v\| | no |
//! | `fixed_efficiency` | [`FixedEfficiency`]: η by power-flow direction | yes |
//! | `coulomb` | [`Coulomb`]: constant μ, η = 1 − μ H_V, static peak | yes |
//! | `din3990` | [`Din3990`]: ISO/TR 13989-2 μ_mC | yes |
//! | `niemann_winter` | [`NiemannWinter`]: Schlenk μ_mz | yes |
//! | `regularized` | [`Regularized`]: F_μ tanh(\|v\|/v0), paper Eq. 1 | no |
//! | `loss_table` | [`LossTable`]: MSL LossyGear table | yes |
//! | `smoothed` | [`Smoothed`]: any law × tanh(\|v\|/v0) | no |
//!
//! ## Example
//!
//! ```
//! use gear_core::FrictionLaw;
//! use gear_friction::Din3990;
//!
//! let law: Box<dyn FrictionLaw> =
//!     serde_json::from_str(r#"{"law": "din3990", "viscosity": 0.01, "roughness": 0.5e-6}"#).unwrap();
//! law.validate().unwrap();
//! assert_eq!(serde_json::to_value(&law).unwrap()["law"], "din3990");
//! # let _ = Din3990::default();
//! ```
#![deny(missing_docs)]

mod coulomb;
mod din3990;
mod efficiency;
mod fixed_efficiency;
mod loss_table;
mod lubricant;
mod niemann_winter;
mod no_friction;
mod regularized;
mod smoothed;
mod viscous;

pub use coulomb::Coulomb;
pub use din3990::Din3990;
pub use efficiency::MeshLosses;
pub use fixed_efficiency::FixedEfficiency;
pub use loss_table::LossTable;
pub use lubricant::Lubricant;
pub use niemann_winter::NiemannWinter;
pub use no_friction::NoFriction;
pub use regularized::Regularized;
pub use smoothed::Smoothed;
pub use viscous::{Viscous, ViscousSpeed};

/// The version of this crate (results record it as provenance).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
