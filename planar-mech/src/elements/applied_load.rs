//! Torques and forces applied from time signals (sources).

use nalgebra::Vector2;

use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::signal::Signal;
use crate::tree::{Anchor, BodyTable};

/// A torque τ(t) = signal on a body (counter-clockwise positive), N·m.
#[derive(Debug, Clone)]
pub struct AppliedTorque {
    name: String,
    body: String,
    signal: Signal,
    anchor: Anchor,
}

impl AppliedTorque {
    /// Torque `signal` (N·m) on body `body`.
    pub fn new(name: &str, body: &str, signal: Signal) -> Self {
        Self {
            name: name.into(),
            body: body.into(),
            signal,
            anchor: Anchor::Housing,
        }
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
        loads.add(self.anchor, Vector2::zeros(), self.signal.value(ctx.time));
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        vec![ChannelSpec::new(format!("{}.tau", self.name), "N.m")]
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        out.push(self.signal.value(ctx.time));
    }

    fn breakpoints(&self) -> Vec<f64> {
        self.signal.breakpoints()
    }
}

/// A force F(t) = signal · direction at a body's frame origin, direction fixed in the world, N.
#[derive(Debug, Clone)]
pub struct AppliedForce {
    name: String,
    body: String,
    direction: Vector2<f64>,
    signal: Signal,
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
            anchor: Anchor::Housing,
        }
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
        loads.add(
            self.anchor,
            self.direction * self.signal.value(ctx.time),
            0.0,
        );
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        vec![ChannelSpec::new(format!("{}.f", self.name), "N")]
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        out.push(self.signal.value(ctx.time));
    }

    fn breakpoints(&self) -> Vec<f64> {
        self.signal.breakpoints()
    }
}
