//! An electric motor as a torque actuator with a first-order lag.

use nalgebra::Vector2;

use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::signal::Signal;
use crate::tree::{Anchor, BodyTable};

/// A motor whose air-gap torque τ follows a reference τ_ref(t) through a first-order lag,
/// dτ/dt = (τ_ref − τ)/T (the paper's main and differential motors, T = 1 ms). The torque
/// acts +τ on the rotor and −τ on the stator (the housing or a body). One auxiliary state, τ.
/// The input `<name>.tau_ref` (default 0) is added to the reference.
#[derive(Debug, Clone)]
pub struct Motor {
    name: String,
    bodies: [String; 2],
    reference: Signal,
    time_constant: f64,
    initial_torque: f64,
    input: f64,
    anchors: [Anchor; 2],
}

impl Motor {
    /// Motor `name` driving `rotor` against `stator` (`housing` or a body) with reference
    /// torque `reference` (N·m) and lag `time_constant` T (s); the torque starts at zero.
    pub fn new(
        name: &str,
        rotor: &str,
        stator: &str,
        reference: Signal,
        time_constant: f64,
    ) -> Self {
        Self {
            name: name.into(),
            bodies: [rotor.into(), stator.into()],
            reference,
            time_constant,
            initial_torque: 0.0,
            input: 0.0,
            anchors: [Anchor::Housing; 2],
        }
    }

    /// Starts the lag at torque `torque` (N·m) instead of zero.
    pub fn with_initial_torque(mut self, torque: f64) -> Self {
        self.initial_torque = torque;
        self
    }

    /// The reference torque at time `t`: the signal plus the input, N·m.
    fn reference(&self, t: f64) -> f64 {
        self.reference.value(t) + self.input
    }

    fn speed(&self, ctx: &ElementContext) -> f64 {
        ctx.relative_rotation(self.anchors[0], self.anchors[1]).1
    }
}

impl ForceElement for Motor {
    fn name(&self) -> &str {
        &self.name
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        self.reference
            .validate(&format!("{}.reference", self.name))?;
        ModelError::require_positive(&self.name, "time_constant", self.time_constant)?;
        ModelError::require_finite(&self.name, "initial_torque", self.initial_torque)?;
        self.anchors = bodies.resolve_pair(&self.name, &self.bodies)?;
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        let tau = ctx.state[0];
        loads.add(self.anchors[0], Vector2::zeros(), tau);
        loads.add(self.anchors[1], Vector2::zeros(), -tau);
        Ok(())
    }

    fn state_count(&self) -> usize {
        1
    }

    fn initial_state(&self, out: &mut [f64]) {
        out[0] = self.initial_torque;
    }

    fn state_derivative(&self, ctx: &ElementContext, out: &mut [f64]) {
        out[0] = (self.reference(ctx.time) - ctx.state[0]) / self.time_constant;
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        vec![
            ChannelSpec::new(format!("{}.tau", self.name), "N.m"),
            ChannelSpec::new(format!("{}.tau_ref", self.name), "N.m"),
            ChannelSpec::new(format!("{}.w", self.name), "rad/s"),
            ChannelSpec::new(format!("{}.power", self.name), "W"),
        ]
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        let (tau, w) = (ctx.state[0], self.speed(ctx));
        out.extend([tau, self.reference(ctx.time), w, tau * w]);
    }

    fn breakpoints(&self) -> Vec<f64> {
        self.reference.breakpoints()
    }

    fn inputs(&self) -> Vec<ChannelSpec> {
        vec![ChannelSpec::new(format!("{}.tau_ref", self.name), "N.m")]
    }

    fn set_input(&mut self, _index: usize, value: f64) {
        self.input = value;
    }
}
