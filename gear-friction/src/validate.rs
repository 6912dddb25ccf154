//! Parameter checks shared by the friction laws.

use gear_core::GearError;

/// An efficiency must lie in (0, 1].
pub fn require_efficiency(field: &str, value: f64) -> Result<f64, GearError> {
    if value > 0.0 && value <= 1.0 {
        Ok(value)
    } else {
        Err(GearError::InvalidParameter {
            field: field.to_string(),
            value,
            requirement: "in (0, 1]",
        })
    }
}
