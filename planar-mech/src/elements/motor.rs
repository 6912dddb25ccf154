//! An electric motor as a torque actuator with a first-order lag.

use gear_core::{require_finite, require_positive, Dotted};

use super::flanges::Flanges;
use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::signal::Signal;
use crate::tree::BodyTable;

/// A motor whose air-gap torque τ follows a reference τ_ref(t) through a first-order lag,
/// dτ/dt = (τ_ref − τ)/T (the paper's main and differential motors, T = 1 ms). The torque
/// acts +τ on the rotor and −τ on the stator (the housing or a body). One auxiliary state, τ.
/// The input `<name>.tau_ref` (default 0) is added to the reference.
#[derive(Debug, Clone)]
pub struct Motor {
    /// Flange a is the stator, b the rotor.
    flanges: Flanges,
    reference: Signal,
    time_constant: f64,
    initial_torque: f64,
    input: f64,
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
            flanges: Flanges::new(name, stator, rotor),
            reference,
            time_constant,
            initial_torque: 0.0,
            input: 0.0,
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
        self.flanges.relative(ctx).1
    }
}

impl ForceElement for Motor {
    fn name(&self) -> &str {
        self.flanges.name()
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        let name = self.flanges.name();
        self.reference.validate(&format!("{name}.reference"))?;
        require_positive(Dotted(name, "time_constant"), self.time_constant)?;
        require_finite(Dotted(name, "initial_torque"), self.initial_torque)?;
        self.flanges.bind(bodies)
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        // +τ on the rotor (flange b), −τ on the stator.
        self.flanges.apply(loads, -ctx.state[0]);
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
        let f = &self.flanges;
        vec![
            f.channel("tau", "N.m"),
            f.channel("tau_ref", "N.m"),
            f.channel("w", "rad/s"),
            f.channel("power", "W"),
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
        vec![self.flanges.channel("tau_ref", "N.m")]
    }

    fn set_input(&mut self, _index: usize, value: f64) {
        self.input = value;
    }
}
