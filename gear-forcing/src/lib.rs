//! # gear-forcing
//!
//! Forcing-error laws Δ_AB,0(φ_A, φ_B) for the gear contact of `gear-core` (paper §2.3),
//! each registered under its name (typetag) and in the law catalogue. The angles are the
//! wheels' angles relative to the centre line, φ_w = φ − θ (rad); Δ_AB,0 is in m and adds to
//! the transmission coordinate ξ (positive: more compression of the drive flank).
//!
//! | name | law |
//! |---|---|
//! | `none` | [`NoError`]: Δ_AB,0 = 0 |
//! | `eccentricity` | [`Eccentricity`]: Δ_AB,0 = e sin(φ_w + φ₀ + ψ), one wheel's eccentricity |
//! | `misalignment` | [`Misalignment`]: Δ_AB,0 = Δr sin ψ + Δt cos ψ, a constant centre offset |
//! | `fourier` | [`Fourier`]: Δ_AB,0 = Σ a_k sin(k n φ_w + p_k), n = 1 or z_w |
//! | `sum` | [`Sum`]: Δ_AB,0 = Σ Δ_i, several errors together |
//! | `table` | [`Table`]: Δ_AB,0 = f(φ_w mod 2π), linear or periodic cubic interpolation |
//!
//! ## Example
//!
//! ```
//! use gear_core::{ForcingError, PairGeometry, WheelParameters, WheelSide};
//! use gear_forcing::{Eccentricity, NoError};
//!
//! let w = WheelParameters::external(20, 2e-3, 0.349, 0.02).build("w").unwrap();
//! let pair = PairGeometry::new(w.clone(), w).unwrap();
//! let v = NoError.evaluate(1.0, 2.0, &pair.constants);
//! assert_eq!(v.distance, 0.0);
//!
//! let e = Eccentricity::new(WheelSide::A, 10e-6, 0.0)?;
//! let v = e.evaluate(0.0, 0.0, &pair.constants);
//! assert!((v.distance - 10e-6 * 20f64.to_radians().sin()).abs() < 1e-18);
//! assert_eq!(v.d_angle_b, 0.0);
//! # Ok::<(), gear_core::GearError>(())
//! ```
#![deny(missing_docs)]
mod eccentricity;
mod fourier;
mod misalignment;
mod no_error;
mod sum;
mod table;
#[cfg(test)]
mod test_support;

pub use eccentricity::Eccentricity;
pub use fourier::{Fourier, Order};
pub use misalignment::Misalignment;
pub use no_error::NoError;
pub use sum::Sum;
pub use table::{Interpolation, Table};

/// Default line-of-action angle ψ of [`Eccentricity`] and [`Misalignment`]: 20° (the
/// standard pressure angle), rad.
pub const DEFAULT_LINE_OF_ACTION_ANGLE: f64 = 20f64.to_radians();

/// The version of this crate (results record it as provenance).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
