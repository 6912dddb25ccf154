//! Linearisation about an operating point: the state-space matrices A, B, C, D of a model with
//! every element in its current mode, its modes ([`modes`]) and frequency responses
//! ([`response`]).
//!
//! An [`OperatingPoint`] is a copy of the system (state and element modes) at one instant: the
//! consistent initial point ([`OperatingPoint::initial`]) or points taken during a run
//! ([`operating_points`](crate::operating_points)). In its modes, a stuck friction element
//! or a locked gear set is a constraint (the lock holds the relative acceleration at zero, so
//! the locked relative motion is a zero eigenvalue pair), a mesh in backlash contributes no
//! stiffness, and a closed mesh its tangent stiffness.

pub mod modes;
pub mod response;

use nalgebra::DMatrix;

use crate::error::LinearError;
use crate::model::Model;
use crate::system::Dynamics;

pub use modes::{ModalOptions, Mode, ModeKind, ModeShapeEntry, Modes};
pub use response::FrequencyResponse;

/// The absolute step of the central differences for ∂f/∂x and ∂y/∂x (rad, m, rad/s, m/s,
/// N·m: every state is in SI units of order one or larger). Exact for elements linear in the
/// state, O(h²) otherwise; small enough that a closed mesh stays in contact (its deformation
/// under load is ~1e-5 m, a state step of 1e-7 rad moves it by ~1e-9 m).
pub const STATE_STEP: f64 = 1e-7;

/// The step of the central differences for ∂f/∂u and ∂y/∂u in the inputs' units (N·m, N);
/// every input enters its element linearly.
pub const INPUT_STEP: f64 = 1e-3;

/// A copy of the system at one instant: time, state and every element's mode.
#[derive(Debug, Clone)]
pub struct OperatingPoint {
    pub(crate) time: f64,
    pub(crate) state: Vec<f64>,
    pub(crate) dynamics: Dynamics,
}

impl OperatingPoint {
    pub(crate) fn new(time: f64, state: Vec<f64>, dynamics: Dynamics) -> Self {
        Self {
            time,
            state,
            dynamics,
        }
    }

    /// The model's initial point at t = 0 with consistent modes (a mesh at rest under a load
    /// below its static limit is stuck), as a simulation starts.
    pub fn initial(model: Model) -> Self {
        let mut dynamics = Dynamics::new(model);
        let mut state = dynamics.initial_state();
        dynamics.update_modes(0.0, &mut state);
        Self::new(0.0, state, dynamics)
    }

    /// Time of the point, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The state x = (q, u, element states) at the point.
    pub fn state(&self) -> &[f64] {
        &self.state
    }

    /// The system at the point (its model with the elements in their modes).
    pub fn dynamics(&self) -> &Dynamics {
        &self.dynamics
    }

    /// The value of every channel of the model at the point, in channel order.
    pub fn channel_values(&self) -> Vec<f64> {
        let mut row = vec![];
        self.dynamics
            .clone()
            .channel_values(self.time, &self.state, &mut row);
        row
    }

    /// The excitation frequencies (Hz) at the point: every mesh's tooth-mesh frequency and the
    /// first two rotation orders of its wheels (relative to the centre line).
    pub fn excitations(&self) -> Vec<(String, f64)> {
        self.dynamics.clone().excitations(self.time, &self.state)
    }

    /// Linearises the model at the point: A = ∂f/∂x, B = ∂f/∂u for the named `inputs`
    /// (see [`Dynamics::inputs`]), C = ∂y/∂x and D = ∂y/∂u for the named channels `outputs`,
    /// by central differences (steps [`STATE_STEP`], [`INPUT_STEP`]).
    pub fn linearise(
        &self,
        inputs: &[&str],
        outputs: &[&str],
    ) -> Result<Linearisation, LinearError> {
        let mut system = self.dynamics.clone();
        let known_inputs = system.inputs();
        let input_index = lookup(inputs, &known_inputs, |name, known| {
            LinearError::UnknownInput { name, known }
        })?;
        let channels = system.model.channels();
        let output_index = lookup(outputs, &channels, |name, known| {
            LinearError::UnknownOutput { name, known }
        })?;
        let (t, x) = (self.time, self.state.as_slice());
        let n = x.len();
        let mut f = |system: &mut Dynamics, x: &[f64], out: &mut Vec<f64>| {
            out.resize(n, 0.0);
            system.derivative(t, x, out);
            system.failure = None;
        };
        let mut y = |system: &mut Dynamics, x: &[f64], out: &mut Vec<f64>| {
            let mut row = vec![];
            system.channel_values(t, x, &mut row);
            out.clear();
            out.extend(output_index.iter().map(|&k| row[k]));
        };
        let (a, c) = (
            state_jacobian(&mut system, x, n, &mut f),
            state_jacobian(&mut system, x, outputs.len(), &mut y),
        );
        let b = input_jacobian(&mut system, x, &input_index, n, &mut f);
        let d = input_jacobian(&mut system, x, &input_index, outputs.len(), &mut y);
        let finite = |m: &DMatrix<f64>| m.iter().all(|v| v.is_finite());
        if !(finite(&a) && finite(&b) && finite(&c) && finite(&d)) {
            return Err(LinearError::NonFinite { time: t });
        }
        Ok(Linearisation {
            time: t,
            states: system.state_names(),
            inputs: input_index
                .iter()
                .map(|&k| known_inputs[k].clone())
                .collect(),
            outputs: output_index.iter().map(|&k| channels[k].clone()).collect(),
            a,
            b,
            c,
            d,
        })
    }
}

/// Indices of `names` among `known` (name, unit) pairs, or the error `unknown` builds.
fn lookup(
    names: &[&str],
    known: &[(String, &'static str)],
    unknown: impl Fn(String, Vec<String>) -> LinearError,
) -> Result<Vec<usize>, LinearError> {
    names
        .iter()
        .map(|&name| {
            known.iter().position(|(k, _)| k == name).ok_or_else(|| {
                unknown(
                    name.to_string(),
                    known.iter().map(|(k, _)| k.clone()).collect(),
                )
            })
        })
        .collect()
}

/// ∂g/∂x (rows: g's length `m`) by central differences of `g` with step [`STATE_STEP`].
fn state_jacobian(
    system: &mut Dynamics,
    x: &[f64],
    m: usize,
    g: &mut impl FnMut(&mut Dynamics, &[f64], &mut Vec<f64>),
) -> DMatrix<f64> {
    let mut jacobian = DMatrix::zeros(m, x.len());
    let (mut shifted, mut plus, mut minus) = (x.to_vec(), vec![], vec![]);
    for j in 0..x.len() {
        shifted[j] = x[j] + STATE_STEP;
        g(system, &shifted, &mut plus);
        shifted[j] = x[j] - STATE_STEP;
        g(system, &shifted, &mut minus);
        shifted[j] = x[j];
        for i in 0..m {
            jacobian[(i, j)] = (plus[i] - minus[i]) / (2.0 * STATE_STEP);
        }
    }
    jacobian
}

/// ∂g/∂u for the inputs `inputs` (indices of [`Dynamics::inputs`]) by central differences
/// with step [`INPUT_STEP`] about zero input offsets.
fn input_jacobian(
    system: &mut Dynamics,
    x: &[f64],
    inputs: &[usize],
    m: usize,
    g: &mut impl FnMut(&mut Dynamics, &[f64], &mut Vec<f64>),
) -> DMatrix<f64> {
    let mut jacobian = DMatrix::zeros(m, inputs.len());
    let (mut plus, mut minus) = (vec![], vec![]);
    for (j, &k) in inputs.iter().enumerate() {
        system.set_input(k, INPUT_STEP);
        g(system, x, &mut plus);
        system.set_input(k, -INPUT_STEP);
        g(system, x, &mut minus);
        system.set_input(k, 0.0);
        for i in 0..m {
            jacobian[(i, j)] = (plus[i] - minus[i]) / (2.0 * INPUT_STEP);
        }
    }
    jacobian
}

/// The state-space model ẋ = A δx + B δu, δy = C δx + D δu about an operating point.
#[derive(Debug, Clone)]
pub struct Linearisation {
    /// Time of the operating point, s.
    pub time: f64,
    /// The name of every state (see [`Dynamics::state_names`]).
    pub states: Vec<String>,
    /// The inputs (name, unit), the columns of B and D.
    pub inputs: Vec<(String, &'static str)>,
    /// The outputs (channel name, unit), the rows of C and D.
    pub outputs: Vec<(String, &'static str)>,
    /// State matrix ∂f/∂x.
    pub a: DMatrix<f64>,
    /// Input matrix ∂f/∂u.
    pub b: DMatrix<f64>,
    /// Output matrix ∂y/∂x.
    pub c: DMatrix<f64>,
    /// Feed-through matrix ∂y/∂u.
    pub d: DMatrix<f64>,
}
