//! A parameter outside its admissible range, and the checks that find one.
//!
//! Every crate of the workspace reports bad numeric input with this one type: its error enum
//! wraps it (`#[from]`), so the message reads the same wherever the value was given —
//! ``invalid parameter `wheel_a.module` = -0.002: must be finite and > 0``.

use std::fmt::{self, Display};

use thiserror::Error;

/// A numeric parameter outside its admissible range (or NaN): its dotted name, its value and
/// what it must satisfy.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("invalid parameter `{field}` = {}: must be {requirement}", Number(*.value))]
pub struct InvalidParameter {
    /// Dotted name of the parameter, e.g. `wheel_a.teeth` or `planet.mass`.
    pub field: String,
    /// The offending value.
    pub value: f64,
    /// What the value must satisfy, in words.
    pub requirement: &'static str,
}

impl InvalidParameter {
    /// The error for `field` = `value`, which must satisfy `requirement`.
    pub fn new(field: impl Into<String>, value: f64, requirement: &'static str) -> Self {
        InvalidParameter {
            field: field.into(),
            value,
            requirement,
        }
    }

    /// The same error with `prefix.` put before the field name (a part's parameter named
    /// where the part sits, e.g. `healthy.stiffness_per_width`).
    pub fn prefixed(self, prefix: &str) -> Self {
        InvalidParameter {
            field: format!("{prefix}.{}", self.field),
            ..self
        }
    }
}

/// The dotted name `owner.field` of a parameter, written out only when an error names it
/// (so a check that passes allocates nothing).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dotted<'a>(pub &'a str, pub &'a str);

impl Display for Dotted<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}", self.0, self.1)
    }
}

/// `value` if `ok`, else the error naming `field` = `value` and `requirement`.
pub fn require(
    field: impl Display,
    value: f64,
    ok: bool,
    requirement: &'static str,
) -> Result<f64, InvalidParameter> {
    if ok {
        Ok(value)
    } else {
        Err(InvalidParameter::new(field.to_string(), value, requirement))
    }
}

/// Checks that `value` is finite and strictly positive.
pub fn require_positive(field: impl Display, value: f64) -> Result<f64, InvalidParameter> {
    require(
        field,
        value,
        value.is_finite() && value > 0.0,
        "finite and > 0",
    )
}

/// Checks that `value` is finite and not negative.
pub fn require_non_negative(field: impl Display, value: f64) -> Result<f64, InvalidParameter> {
    require(
        field,
        value,
        value.is_finite() && value >= 0.0,
        "finite and >= 0",
    )
}

/// Checks that `value` is finite (any sign).
pub fn require_finite(field: impl Display, value: f64) -> Result<f64, InvalidParameter> {
    require(field, value, value.is_finite(), "finite")
}

/// Checks that `value` is an efficiency η ∈ (0, 1].
pub fn require_efficiency(field: impl Display, value: f64) -> Result<f64, InvalidParameter> {
    require(field, value, value > 0.0 && value <= 1.0, "in (0, 1]")
}

/// A value as an error shows it: in exponent form when it is very small or very large
/// (`5e-324`, `2e19`), else as written (`0.5`, `NaN`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Number(pub f64);

impl Display for Number {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let magnitude = self.0.abs();
        if magnitude != 0.0 && !(1e-4..1e16).contains(&magnitude) {
            write!(f, "{:e}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_message_names_field_value_and_requirement() {
        let e = require_positive(Dotted("pinion", "module"), -2e-3).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid parameter `pinion.module` = -0.002: must be finite and > 0"
        );
        let e = require_non_negative("backlash", -5e-324).unwrap_err();
        assert_eq!(e.field, "backlash");
        assert!(e.to_string().contains("= -5e-324:"), "{e}");
        let e = require_finite("x", f64::NAN).unwrap_err().prefixed("shaft");
        assert_eq!(
            e.to_string(),
            "invalid parameter `shaft.x` = NaN: must be finite"
        );
    }

    #[test]
    fn admissible_values_pass_through() {
        assert_eq!(require_positive("a", 1.5), Ok(1.5));
        assert_eq!(require_non_negative("a", 0.0), Ok(0.0));
        assert_eq!(require_finite("a", -3.0), Ok(-3.0));
        assert_eq!(require_efficiency("eta", 1.0), Ok(1.0));
        assert!(require_efficiency("eta", 0.0).is_err());
        assert!(require_efficiency("eta", f64::NAN).is_err());
        assert!(require_positive("a", f64::INFINITY).is_err());
        assert!(require_non_negative("a", -0.0).is_ok());
    }
}
