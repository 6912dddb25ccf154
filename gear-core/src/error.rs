//! The error type of gear-core: every invalid input names its field and value.

use thiserror::Error;

use crate::parameter::InvalidParameter;

/// An invalid gear parameter or an impossible mesh configuration.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GearError {
    /// A numeric parameter is outside its admissible range (or NaN).
    #[error(transparent)]
    InvalidParameter(#[from] InvalidParameter),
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

impl GearError {
    /// The same error with `prefix.` put before an invalid parameter's field name (a law's
    /// parameter named where the law sits, e.g. `terms[1].eccentricity`); other errors as
    /// they are.
    pub fn prefixed(self, prefix: &str) -> Self {
        match self {
            GearError::InvalidParameter(p) => GearError::InvalidParameter(p.prefixed(prefix)),
            other => other,
        }
    }
}
