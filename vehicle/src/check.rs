//! Parameter checks shared by the laws and elements: each names the field and the value.

use crate::error::VehicleError;

/// Fails unless `value` is finite.
pub(crate) fn finite(field: &str, value: f64) -> Result<(), VehicleError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(VehicleError::invalid(field, value, "finite"))
    }
}

/// Fails unless `value` is finite and > 0.
pub(crate) fn positive(field: &str, value: f64) -> Result<(), VehicleError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(VehicleError::invalid(field, value, "finite and > 0"))
    }
}

/// Fails unless `value` is finite and ≥ 0.
pub(crate) fn non_negative(field: &str, value: f64) -> Result<(), VehicleError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(VehicleError::invalid(field, value, "finite and >= 0"))
    }
}

/// Validates a signal; its errors become [`VehicleError::InvalidParameter`] named `field.…`.
pub(crate) fn signal(field: &str, s: &planar_mech::Signal) -> Result<(), VehicleError> {
    s.validate(field).map_err(|e| match e {
        planar_mech::ModelError::InvalidParameter {
            field,
            value,
            requirement,
        } => VehicleError::InvalidParameter {
            field,
            value,
            requirement,
        },
        other => VehicleError::Model(other),
    })
}
