//! # gear-friction
//!
//! Tooth-friction laws for the gear contact of `gear-core`, each registered under its name
//! (typetag) and in the law catalogue. The mesh-cycle averaged friction force F_t acts as
//! equal and opposite moments F_t ḡ on the two wheels (see `gear_core::FrictionLaw`).
//!
//! | name | law |
//! |---|---|
//! | `none` | [`NoFriction`]: F_t = 0 |
//!
//! ## Example
//!
//! ```
//! use gear_core::FrictionLaw;
//! use gear_friction::NoFriction;
//!
//! let law: Box<dyn FrictionLaw> = serde_json::from_str(r#"{"law": "none"}"#).unwrap();
//! assert_eq!(serde_json::to_string(&law).unwrap(), r#"{"law":"none"}"#);
//! # let _ = NoFriction;
//! ```
#![deny(missing_docs)]

mod no_friction;

pub use no_friction::NoFriction;
