//! Torques and forces applied from time signals (sources).

use nalgebra::Vector2;

use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::signal::Signal;
use crate::tree::{Anchor, BodyTable};

/// A torque τ(t) = signal + input on a body (counter-clockwise positive), N·m; the input
/// `<name>.tau` (default 0) is set by a linearisation or a co-simulation master.
#[derive(Debug, Clone)]
pub struct AppliedTorque {
    name: String,
    body: String,
    signal: Signal,
    input: f64,
    anchor: Anchor,
}

impl AppliedTorque {
    /// Torque `signal` (N·m) on body `body`.
    pub fn new(name: &str, body: &str, signal: Signal) -> Self {
        Self {
            name: name.into(),
            body: body.into(),
            signal,
            input: 0.0,
            anchor: Anchor::Housing,
        }
    }

    /// The torque at time `t`: the signal plus the input, N·m.
    fn value(&self, t: f64) -> f64 {
        self.signal.value(t) + self.input
    }
}

impl ForceElement for AppliedTorque {
    fn name(&self) -> &str {
        &self.name
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        self.signal.validate(&format!("{}.signal", self.name))?;
        self.anchor = bodies.resolve(&self.name, &self.body)?;
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        loads.add(self.anchor, Vector2::zeros(), self.value(ctx.time));
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        vec![ChannelSpec::new(format!("{}.tau", self.name), "N.m")]
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        out.push(self.value(ctx.time));
    }

    fn breakpoints(&self) -> Vec<f64> {
        self.signal.breakpoints()
    }

    fn inputs(&self) -> Vec<ChannelSpec> {
        self.channels()
    }

    fn set_input(&mut self, _index: usize, value: f64) {
        self.input = value;
    }
}

/// A force F(t) = (signal + input) · direction at a body's frame origin, direction fixed in the
/// world, N; the input `<name>.f` (default 0) is set by a linearisation or a co-simulation
/// master.
#[derive(Debug, Clone)]
pub struct AppliedForce {
    name: String,
    body: String,
    direction: Vector2<f64>,
    signal: Signal,
    input: f64,
    anchor: Anchor,
}

impl AppliedForce {
    /// Force `signal` (N) along the world direction `direction` on body `body`.
    pub fn new(name: &str, body: &str, direction: [f64; 2], signal: Signal) -> Self {
        Self {
            name: name.into(),
            body: body.into(),
            direction: Vector2::new(direction[0], direction[1]),
            signal,
            input: 0.0,
            anchor: Anchor::Housing,
        }
    }

    /// The force magnitude at time `t`: the signal plus the input, N.
    fn value(&self, t: f64) -> f64 {
        self.signal.value(t) + self.input
    }
}

impl ForceElement for AppliedForce {
    fn name(&self) -> &str {
        &self.name
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        self.signal.validate(&format!("{}.signal", self.name))?;
        let n = self.direction.norm();
        if !(n.is_finite() && n > 0.0) {
            return Err(ModelError::invalid(
                format!("{}.direction", self.name),
                n,
                "a finite non-zero vector",
            ));
        }
        self.direction /= n;
        self.anchor = bodies.resolve(&self.name, &self.body)?;
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        loads.add(self.anchor, self.direction * self.value(ctx.time), 0.0);
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        vec![ChannelSpec::new(format!("{}.f", self.name), "N")]
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        out.push(self.value(ctx.time));
    }

    fn breakpoints(&self) -> Vec<f64> {
        self.signal.breakpoints()
    }

    fn inputs(&self) -> Vec<ChannelSpec> {
        self.channels()
    }

    fn set_input(&mut self, _index: usize, value: f64) {
        self.input = value;
    }
}
