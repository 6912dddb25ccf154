//! # gear-elasticity
//!
//! Mesh stiffness and damping laws for the gear contact of `gear-core` (paper §2.2), each
//! registered under its name (typetag) and in the law catalogue. SI units: stiffness per metre
//! of face width (N/m²), damping per metre of face width (N·s/m²); δ ≥ 0 is the compression of
//! the loaded flank, b the face width.
//!
//! | name | law |
//! |---|---|
//! | `linear` | [`Linear`]: F = c_γ b δ + d b δ̇ |
//! | `nonlinear` | [`Nonlinear`]: F = (c_γ b δ_k/p)(δ/δ_k)^p below the knee δ_k, c_γ b (δ − δ_k) + c_γ b δ_k/p above (C¹; ISO 6336 p = 4/3), a cubic below 10 nm, + d b δ̇ |
//! | `mesh_cycle` | [`MeshCycle`]: F = c(x) b δ + d b δ̇, c(x) single/double-contact zones over each base pitch (x = roll fraction), mean exactly c_γα |
//! | `damaged_tooth` | [`DamagedTooth`]: any law, both parts × factor while one tooth of wheel A or B is within ±ε_α/2 pitches of the pitch point |
//! | `table` | [`Table`]: F = b w(δ), w interpolated linearly in a `[δ, w]` table (N/m per face width), + d b δ̇ |
//!
//! ## Example
//!
//! ```
//! use gear_core::WheelSide;
//! use gear_elasticity::{DamagedTooth, Linear, MeshCycle};
//!
//! // The paper's mesh: 20e6 N/m and 20e3 N·s/m per mm of face width.
//! let law = Linear::per_mm(20e6, 20e3).unwrap();
//! assert_eq!(law.stiffness(0.020), 4e8); // 20 mm face width
//!
//! // Varying stiffness over the mesh cycle, tooth 3 of wheel B cracked (40 % less stiff).
//! let cycle = MeshCycle::new(2e10, 0.7, 2e7, 0.1).unwrap();
//! let cracked = DamagedTooth::new(Box::new(cycle), WheelSide::B, 3, 0.6).unwrap();
//! assert_eq!(cracked.factor, 0.6);
//! ```
#![deny(missing_docs)]

mod damaged_tooth;
mod linear;
mod mesh_cycle;
mod nonlinear;
mod table;
#[cfg(test)]
mod test_support;

pub use damaged_tooth::DamagedTooth;
pub use linear::Linear;
pub use mesh_cycle::MeshCycle;
pub use nonlinear::{Nonlinear, DEFORMATION_RESOLUTION};
pub use table::Table;

/// The version of this crate (results record it as provenance).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
