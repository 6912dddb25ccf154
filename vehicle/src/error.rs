//! Errors of vehicle parameters and assembly.

use planar_mech::ModelError;
use thiserror::Error;

/// Bad vehicle input: every variant names the offending field and value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum VehicleError {
    /// A numeric parameter is outside its admissible range (or NaN).
    #[error("invalid parameter `{field}` = {}: must be {requirement}", gear_core::Number(*.value))]
    InvalidParameter {
        /// Dotted name of the parameter, e.g. `vehicle.mass` or `tyre.mu_slide`.
        field: String,
        /// The offending value.
        value: f64,
        /// What the value must satisfy.
        requirement: &'static str,
    },
    /// The model assembled from the vehicle could not be built.
    #[error(transparent)]
    Model(#[from] ModelError),
}

impl VehicleError {
    /// Shorthand for [`VehicleError::InvalidParameter`].
    pub fn invalid(field: impl Into<String>, value: f64, requirement: &'static str) -> Self {
        VehicleError::InvalidParameter {
            field: field.into(),
            value,
            requirement,
        }
    }

    /// The same error with `prefix.` put before the field name.
    pub fn prefixed(self, prefix: &str) -> Self {
        match self {
            VehicleError::InvalidParameter {
                field,
                value,
                requirement,
            } => VehicleError::InvalidParameter {
                field: format!("{prefix}.{field}"),
                value,
                requirement,
            },
            other => other,
        }
    }
}

impl From<VehicleError> for ModelError {
    fn from(e: VehicleError) -> Self {
        match e {
            VehicleError::InvalidParameter {
                field,
                value,
                requirement,
            } => ModelError::InvalidParameter {
                field,
                value,
                requirement,
            },
            VehicleError::Model(m) => m,
        }
    }
}
