//! Torques and forces applied from time signals (sources): one element, [`Applied`], whose
//! kind ([`TorqueLoad`] or [`ForceLoad`]) says how the signal's value loads the body.

use std::fmt::Debug;

use nalgebra::Vector2;

use gear_core::InvalidParameter;

use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::signal::Signal;
use crate::tree::{Anchor, BodyTable};

/// A load from a signal on a body: value(t) = signal(t) + input, applied as its kind says;
/// the input `<name>.<channel>` (default 0) is set by a linearisation or a co-simulation
/// master. Built as [`AppliedTorque`] or [`AppliedForce`].
#[derive(Debug, Clone)]
pub struct Applied<K> {
    name: String,
    body: String,
    kind: K,
    signal: Signal,
    input: f64,
    anchor: Anchor,
}

/// How an applied load's value loads its body.
pub trait LoadKind: Debug + Clone + Send + Sync + 'static {
    /// The channel (and input) suffix and its unit.
    const CHANNEL: (&'static str, &'static str);
    /// Checks (and normalises) the kind's parameters of element `name`.
    fn check(&mut self, name: &str) -> Result<(), ModelError>;
    /// The (force in the world frame at the body's origin, N; torque, N·m) of value `value`.
    fn load(&self, value: f64) -> (Vector2<f64>, f64);
}

/// A torque on a body, counter-clockwise positive, N·m (channel `<name>.tau`).
#[derive(Debug, Clone, Copy)]
pub struct TorqueLoad;

/// A force along a direction fixed in the world, at a body's frame origin, N (channel
/// `<name>.f`).
#[derive(Debug, Clone, Copy)]
pub struct ForceLoad {
    direction: Vector2<f64>,
}

/// A torque τ(t) = signal + input on a body (counter-clockwise positive), N·m.
pub type AppliedTorque = Applied<TorqueLoad>;

/// A force F(t) = (signal + input) · direction at a body's frame origin, direction fixed in
/// the world, N.
pub type AppliedForce = Applied<ForceLoad>;

impl LoadKind for TorqueLoad {
    const CHANNEL: (&'static str, &'static str) = ("tau", "N.m");

    fn check(&mut self, _name: &str) -> Result<(), ModelError> {
        Ok(())
    }

    fn load(&self, value: f64) -> (Vector2<f64>, f64) {
        (Vector2::zeros(), value)
    }
}

impl LoadKind for ForceLoad {
    const CHANNEL: (&'static str, &'static str) = ("f", "N");

    fn check(&mut self, name: &str) -> Result<(), ModelError> {
        let n = self.direction.norm();
        if !(n.is_finite() && n > 0.0) {
            return Err(InvalidParameter::new(
                format!("{name}.direction"),
                n,
                "a finite non-zero vector",
            )
            .into());
        }
        self.direction /= n;
        Ok(())
    }

    fn load(&self, value: f64) -> (Vector2<f64>, f64) {
        (self.direction * value, 0.0)
    }
}

impl<K> Applied<K> {
    fn of(name: &str, body: &str, kind: K, signal: Signal) -> Self {
        Self {
            name: name.into(),
            body: body.into(),
            kind,
            signal,
            input: 0.0,
            anchor: Anchor::Housing,
        }
    }

    /// The load's value at time `t`: the signal plus the input.
    fn value(&self, t: f64) -> f64 {
        self.signal.value(t) + self.input
    }
}

impl AppliedTorque {
    /// Torque `signal` (N·m) on body `body`.
    pub fn new(name: &str, body: &str, signal: Signal) -> Self {
        Self::of(name, body, TorqueLoad, signal)
    }
}

impl AppliedForce {
    /// Force `signal` (N) along the world direction `direction` on body `body`.
    pub fn new(name: &str, body: &str, direction: [f64; 2], signal: Signal) -> Self {
        let direction = Vector2::new(direction[0], direction[1]);
        Self::of(name, body, ForceLoad { direction }, signal)
    }
}

impl<K: LoadKind> ForceElement for Applied<K> {
    fn name(&self) -> &str {
        &self.name
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        self.signal.validate(&format!("{}.signal", self.name))?;
        self.kind.check(&self.name)?;
        self.anchor = bodies.resolve(&self.name, &self.body)?;
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        let (force, torque) = self.kind.load(self.value(ctx.time));
        loads.add(self.anchor, force, torque);
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        let (suffix, unit) = K::CHANNEL;
        vec![ChannelSpec::new(format!("{}.{suffix}", self.name), unit)]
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
