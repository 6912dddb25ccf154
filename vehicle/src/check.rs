//! The check of a signal parameter, its errors under the vehicle's error type.

use crate::error::VehicleError;

/// Validates a signal; its errors become [`VehicleError::InvalidParameter`] named `field.…`.
pub(crate) fn signal(field: &str, s: &planar_mech::Signal) -> Result<(), VehicleError> {
    s.validate(field).map_err(|e| match e {
        planar_mech::ModelError::InvalidParameter(p) => VehicleError::InvalidParameter(p),
        other => VehicleError::Model(other),
    })
}
