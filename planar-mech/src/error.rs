//! Errors of model building and simulation.

use gear_core::GearError;
use thiserror::Error;

/// A model that cannot be built: every variant names the offending item.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    /// A numeric parameter is outside its admissible range (or NaN).
    #[error("invalid parameter `{field}` = {value}: must be {requirement}")]
    InvalidParameter {
        /// Dotted name of the parameter, e.g. `planet.mass`.
        field: String,
        /// The offending value.
        value: f64,
        /// What the value must satisfy.
        requirement: &'static str,
    },
    /// A body name is used twice (or is the reserved name `housing`).
    #[error("duplicate body name `{0}`")]
    DuplicateBody(String),
    /// A joint's parent or an element's body does not exist.
    #[error("`{owner}` refers to body `{name}`, which does not exist")]
    UnknownBody {
        /// The joint or element that refers to the body.
        owner: String,
        /// The missing body name.
        name: String,
    },
    /// The joint tree has a cycle through these bodies.
    #[error("the joint tree has a cycle through bodies {0:?}")]
    Cycle(Vec<String>),
    /// An element's gear data is invalid.
    #[error("element `{element}`: {source}")]
    Gear {
        /// The element's name.
        element: String,
        /// The underlying gear error.
        #[source]
        source: GearError,
    },
    /// An element cannot be built from its parts (e.g. a gear set of unconnected meshes).
    #[error("element `{element}`: {reason}")]
    InvalidElement {
        /// The element's name.
        element: String,
        /// What is wrong.
        reason: String,
    },
}

impl ModelError {
    /// Shorthand for [`ModelError::InvalidParameter`].
    pub fn invalid(field: impl Into<String>, value: f64, requirement: &'static str) -> Self {
        ModelError::InvalidParameter {
            field: field.into(),
            value,
            requirement,
        }
    }

    /// `owner.field` must be finite and ≥ 0.
    pub fn require_non_negative(owner: &str, field: &str, value: f64) -> Result<(), Self> {
        Self::require(
            owner,
            field,
            value,
            value.is_finite() && value >= 0.0,
            "finite and >= 0",
        )
    }

    /// `owner.field` must be finite and > 0.
    pub fn require_positive(owner: &str, field: &str, value: f64) -> Result<(), Self> {
        Self::require(
            owner,
            field,
            value,
            value.is_finite() && value > 0.0,
            "finite and > 0",
        )
    }

    /// `owner.field` must be finite.
    pub fn require_finite(owner: &str, field: &str, value: f64) -> Result<(), Self> {
        Self::require(owner, field, value, value.is_finite(), "finite")
    }

    /// `owner.field` = `value` must satisfy `ok` (described by `requirement`).
    pub fn require(
        owner: &str,
        field: &str,
        value: f64,
        ok: bool,
        requirement: &'static str,
    ) -> Result<(), Self> {
        if ok {
            Ok(())
        } else {
            Err(Self::invalid(
                format!("{owner}.{field}"),
                value,
                requirement,
            ))
        }
    }
}

/// A failure while an element evaluates its forces (inside the right-hand side).
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{cause}")]
pub struct ElementError {
    /// What went wrong, in words.
    pub cause: String,
}

impl From<GearError> for ElementError {
    fn from(e: GearError) -> Self {
        ElementError {
            cause: e.to_string(),
        }
    }
}

/// A simulation that could not finish.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimulationError {
    /// Invalid solver options.
    #[error("invalid option `{field}` = {value}: must be {requirement}")]
    InvalidOption {
        /// The option's name.
        field: &'static str,
        /// The offending value.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// An element failed to evaluate (e.g. a mesh whose centre distance became impossible).
    #[error("at t = {time} s, element `{element}` (mode {mode}) failed: {cause}")]
    Element {
        /// Simulation time, s.
        time: f64,
        /// The element's name.
        element: String,
        /// The element's mode at the time, in words.
        mode: String,
        /// The cause.
        cause: String,
    },
    /// The integrator failed.
    #[error("at t = {time} s the solver failed: {cause}")]
    Solver {
        /// Simulation time, s.
        time: f64,
        /// The solver's message.
        cause: String,
    },
    /// Too many events in a short window: the named element chatters.
    #[error("element `{element}` switched {count} times between t = {from} s and t = {to} s (chattering)")]
    Chattering {
        /// The element that switches.
        element: String,
        /// Number of events in the window.
        count: usize,
        /// Start of the window, s.
        from: f64,
        /// End of the window, s.
        to: f64,
    },
}
