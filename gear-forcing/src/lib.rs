//! # gear-forcing
//!
//! Forcing-error laws Δ_AB,0(φ_A, φ_B) for the gear contact of `gear-core` (paper §2.3),
//! each registered under its name (typetag) and in the law catalogue.
//!
//! | name | law |
//! |---|---|
//! | `none` | [`NoError`]: Δ_AB,0 = 0 |
//!
//! ## Example
//!
//! ```
//! use gear_core::{ForcingError, PairGeometry, WheelParameters};
//! use gear_forcing::NoError;
//!
//! let w = WheelParameters::external(20, 2e-3, 0.349, 0.02).build("w").unwrap();
//! let pair = PairGeometry::new(w.clone(), w).unwrap();
//! let v = NoError.evaluate(1.0, 2.0, &pair.constants);
//! assert_eq!(v.distance, 0.0);
//! ```
#![deny(missing_docs)]

mod no_error;

pub use no_error::NoError;
