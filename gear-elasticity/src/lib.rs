//! # gear-elasticity
//!
//! Mesh stiffness and damping laws for the gear contact of `gear-core` (paper §2.2), each
//! registered under its name (typetag) and in the law catalogue.
//!
//! | name | law |
//! |---|---|
//! | `linear` | [`Linear`]: F = c b δ + d b δ̇ |
//!
//! ## Example
//!
//! ```
//! use gear_elasticity::Linear;
//!
//! // The paper's mesh: 20e6 N/m and 20e3 N·s/m per mm of face width.
//! let law = Linear::per_mm(20e6, 20e3).unwrap();
//! assert_eq!(law.stiffness(0.020), 4e8); // 20 mm face width
//! ```
#![deny(missing_docs)]

mod linear;

pub use linear::Linear;
