//! The error type of gear-core: every invalid input names its field and value.

use thiserror::Error;

/// An invalid gear parameter or an impossible mesh configuration.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GearError {
    /// A numeric parameter is outside its admissible range (or NaN).
    #[error("invalid parameter `{field}` = {}: must be {requirement}", Number(*.value))]
    InvalidParameter {
        /// Dotted name of the parameter, e.g. `wheel_a.teeth`.
        field: String,
        /// The offending value.
        value: f64,
        /// What the value must satisfy, in words.
        requirement: &'static str,
    },
    /// Two wheels cannot mesh (different module, both internal, …).
    #[error("wheels cannot mesh: {reason}")]
    Incompatible {
        /// Why the two wheels cannot form a pair.
        reason: String,
    },
    /// The centre distance does not allow an involute mesh.
    #[error(
        "centre distance {distance} m is not larger than the base-radius limit {limit} m \
         (|r_bB ± r_bA|); the line of action is undefined"
    )]
    CentreDistance {
        /// The actual centre distance, m.
        distance: f64,
        /// The limit the distance must exceed, m.
        limit: f64,
    },
    /// The wheels are placed where their teeth cannot mesh: closer than the nominal centre
    /// distance a₀ (the teeth would overlap) or so far apart that the contact ratio ε_α < 1.
    #[error(
        "the wheels are {distance} m apart, but their geometry needs the nominal centre \
         distance a₀ = {nominal} m: {reason}"
    )]
    Misfit {
        /// The actual centre distance, m.
        distance: f64,
        /// The nominal (backlash-free) centre distance a₀, m.
        nominal: f64,
        /// What goes wrong there.
        reason: String,
    },
}

/// A value as an error shows it: in exponent form when it is very small or very large
/// (`5e-324`, `2e19`), else as written (`0.5`, `NaN`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Number(pub f64);

impl std::fmt::Display for Number {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let magnitude = self.0.abs();
        if magnitude != 0.0 && !(1e-4..1e16).contains(&magnitude) {
            write!(f, "{:e}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

/// Checks that `value` is finite and strictly positive.
pub fn require_positive(field: &str, value: f64) -> Result<f64, GearError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(GearError::InvalidParameter {
            field: field.to_string(),
            value,
            requirement: "finite and > 0",
        })
    }
}

/// Checks that `value` is finite and not negative.
pub fn require_non_negative(field: &str, value: f64) -> Result<f64, GearError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(GearError::InvalidParameter {
            field: field.to_string(),
            value,
            requirement: "finite and >= 0",
        })
    }
}

/// Checks that `value` is finite (any sign).
pub fn require_finite(field: &str, value: f64) -> Result<f64, GearError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(GearError::InvalidParameter {
            field: field.to_string(),
            value,
            requirement: "finite",
        })
    }
}
