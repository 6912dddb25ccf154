//! Errors of model building and simulation.

use gear_core::{GearError, InvalidParameter, Number};
use thiserror::Error;

use crate::run::Event;

/// A model that cannot be built: every variant names the offending item.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    /// A numeric parameter is outside its admissible range (or NaN).
    #[error(transparent)]
    InvalidParameter(#[from] InvalidParameter),
    /// A body name is used twice (or is the reserved name `housing`).
    #[error("duplicate body name `{0}`")]
    DuplicateBody(String),
    /// An element's name is taken: by another element or by a body (channels and errors name
    /// elements and bodies alike, so each name is one thing).
    #[error("duplicate element name `{0}`: another element or a body has it")]
    DuplicateElement(String),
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

/// An element whose force or torque was NaN or infinite.
#[derive(Debug, Clone, PartialEq)]
pub struct NonFinite {
    /// Simulation time of the evaluation, s.
    pub time: f64,
    /// The element's name.
    pub element: String,
    /// Its mode then.
    pub mode: &'static str,
}

/// Where a solver failure happened: the element that went non-finite, the last event and
/// the modes of the switching elements.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverContext {
    /// The first element whose force or torque was NaN or infinite in the failed step, if
    /// any (e.g. a user law returning NaN).
    pub non_finite: Option<NonFinite>,
    /// The last located event before the failure, if any: the switch it follows.
    pub last_event: Option<Event>,
    /// The mode of every element with events (stick-slip, backlash) at the failure, as
    /// (element, mode).
    pub modes: Vec<(String, &'static str)>,
}

impl std::fmt::Display for SolverContext {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some(n) = &self.non_finite {
            write!(
                f,
                "element `{}` ({}) gave a non-finite force or torque at t = {} s; ",
                n.element, n.mode, n.time
            )?;
        }
        match &self.last_event {
            Some(e) => write!(
                f,
                "last event: `{}` {} at t = {} s",
                e.element, e.mode, e.time
            )?,
            None => write!(f, "no event before")?,
        }
        for (i, (element, mode)) in self.modes.iter().enumerate() {
            let lead = if i == 0 { "; modes: " } else { ", " };
            write!(f, "{lead}`{element}` {mode}")?;
        }
        Ok(())
    }
}

/// A simulation that could not finish.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimulationError {
    /// Invalid solver options.
    #[error("invalid option `{field}` = {}: must be {requirement}", Number(*.value))]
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
    /// The integrator failed (e.g. Newton did not converge within one step).
    #[error("at t = {time} s the solver failed: {cause}; {context}")]
    Solver {
        /// Simulation time, s.
        time: f64,
        /// The solver's message.
        cause: String,
        /// The culprit, the last event and the modes.
        context: Box<SolverContext>,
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
    /// A channel asked to be recorded that the model does not have.
    #[error("the model has no channel `{name}`")]
    UnknownChannel {
        /// The name asked for.
        name: String,
    },
    /// The run's monitor stopped it (a wall-clock limit, an interrupt).
    #[error("stopped at t = {time} s: {reason}")]
    Stopped {
        /// Simulation time reached, s.
        time: f64,
        /// Why the monitor stopped the run.
        reason: String,
    },
}

/// A linearisation, modal analysis or frequency response that could not be made.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LinearError {
    /// No element has an input of this name.
    #[error("unknown input `{name}`; the model's inputs: {}", known.join(", "))]
    UnknownInput {
        /// The name asked for.
        name: String,
        /// The inputs the model has.
        known: Vec<String>,
    },
    /// The model has no channel of this name.
    #[error("unknown output `{name}`; the model has {} channels, e.g. {}", known.len(), known.iter().take(8).cloned().collect::<Vec<_>>().join(", "))]
    UnknownOutput {
        /// The name asked for.
        name: String,
        /// The channels the model has.
        known: Vec<String>,
    },
    /// An option out of range.
    #[error("invalid `{field}` = {value}: must be {requirement}")]
    InvalidOption {
        /// The option's name.
        field: &'static str,
        /// The offending value.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// The model's right-hand side or channels were not finite about the operating point.
    #[error("the linearisation at t = {time} s is not finite (an element's force is not differentiable there)")]
    NonFinite {
        /// Time of the operating point, s.
        time: f64,
    },
    /// The eigenvalue iteration did not converge.
    #[error("the eigenvalues of the state matrix at t = {time} s did not converge")]
    Eigen {
        /// Time of the operating point, s.
        time: f64,
    },
    /// jωI − A is singular: an undamped mode exactly at this frequency.
    #[error("jωI − A is singular at {frequency} Hz (an undamped mode at that frequency)")]
    Singular {
        /// The frequency, Hz.
        frequency: f64,
    },
    /// The run to the operating point failed.
    #[error(transparent)]
    Simulation(#[from] SimulationError),
}
