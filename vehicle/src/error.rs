//! Errors of vehicle parameters and assembly.

use gear_core::InvalidParameter;
use planar_mech::ModelError;
use thiserror::Error;

/// Bad vehicle input: every variant names the offending field and value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum VehicleError {
    /// A numeric parameter is outside its admissible range (or NaN).
    #[error(transparent)]
    InvalidParameter(#[from] InvalidParameter),
    /// The model assembled from the vehicle could not be built.
    #[error(transparent)]
    Model(#[from] ModelError),
}

impl VehicleError {
    /// The same error with `prefix.` put before an invalid parameter's field name.
    pub fn prefixed(self, prefix: &str) -> Self {
        match self {
            VehicleError::InvalidParameter(p) => VehicleError::InvalidParameter(p.prefixed(prefix)),
            other => other,
        }
    }
}

impl From<VehicleError> for ModelError {
    fn from(e: VehicleError) -> Self {
        match e {
            VehicleError::InvalidParameter(p) => ModelError::InvalidParameter(p),
            VehicleError::Model(m) => m,
        }
    }
}
