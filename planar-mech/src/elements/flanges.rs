//! The part every element between two rotations shares (as MSL's `PartialTwoFlanges` and
//! `PartialCompliant` leave a spring-damper its law): its name, its two bodies, their anchors,
//! the relative rotation and the equal and opposite torque.

use gear_core::{require_finite, Dotted};
use nalgebra::Vector2;

use super::{ChannelSpec, ElementContext, Loads};
use crate::error::ModelError;
use crate::tree::{Anchor, BodyTable};

/// Flanges a and b of a rotational element: φ_rel = φ_b − φ_a − φ_0 and ω_rel = ω_b − ω_a;
/// the element's torque τ acts +τ on a and −τ on b (either may be the housing).
#[derive(Debug, Clone)]
pub(crate) struct Flanges {
    name: String,
    bodies: [String; 2],
    rest_angle: f64,
    anchors: [Anchor; 2],
}

impl Flanges {
    /// Element `name` between bodies `a` and `b`, φ_0 = 0.
    pub fn new(name: &str, a: &str, b: &str) -> Self {
        Self {
            name: name.into(),
            bodies: [a.into(), b.into()],
            rest_angle: 0.0,
            anchors: [Anchor::Housing; 2],
        }
    }

    /// The element's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Sets the relative angle φ_0 (rad) at which φ_rel is zero.
    pub fn set_rest_angle(&mut self, rest_angle: f64) {
        self.rest_angle = rest_angle;
    }

    /// Checks φ_0 and resolves the bodies.
    pub fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        require_finite(Dotted(&self.name, "rest_angle"), self.rest_angle)?;
        self.anchors = bodies.resolve_pair(&self.name, &self.bodies)?;
        Ok(())
    }

    /// The anchors of a and b (after `bind`).
    pub fn anchors(&self) -> [Anchor; 2] {
        self.anchors
    }

    /// (φ_rel, ω_rel), rad and rad/s.
    pub fn relative(&self, ctx: &ElementContext) -> (f64, f64) {
        let (phi, w) = ctx.relative_rotation(self.anchors[1], self.anchors[0]);
        (phi - self.rest_angle, w)
    }

    /// Adds +τ on a and −τ on b (N·m).
    pub fn apply(&self, loads: &mut Loads, tau: f64) {
        loads.add(self.anchors[0], Vector2::zeros(), tau);
        loads.add(self.anchors[1], Vector2::zeros(), -tau);
    }

    /// The channel `<name>.<quantity>` in `unit`.
    pub fn channel(&self, quantity: &str, unit: &'static str) -> ChannelSpec {
        ChannelSpec::new(format!("{}.{quantity}", self.name), unit)
    }
}
