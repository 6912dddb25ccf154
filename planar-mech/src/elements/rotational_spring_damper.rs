//! Rotational spring-damper between two rotating bodies (or a body and the housing).

use gear_core::{require_non_negative, Dotted};

use super::flanges::Flanges;
use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::tree::BodyTable;

/// Linear torsional coupling: τ = c (φ_b − φ_a − φ_0) + d (ω_b − ω_a), acting −τ on b and +τ
/// on a (MSL Rotational.Components.SpringDamper). The paper's unit couplings use
/// c = 1e7 N·m/rad and d = 1e5 N·m·s/rad.
#[derive(Debug, Clone)]
pub struct RotationalSpringDamper {
    flanges: Flanges,
    stiffness: f64,
    damping: f64,
}

impl RotationalSpringDamper {
    /// Coupling `name` between bodies `a` and `b` (either may be `housing`), stiffness c
    /// (N·m/rad), damping d (N·m·s/rad), unstretched at φ_b − φ_a = 0.
    pub fn new(name: &str, a: &str, b: &str, stiffness: f64, damping: f64) -> Self {
        Self {
            flanges: Flanges::new(name, a, b),
            stiffness,
            damping,
        }
    }

    /// Sets the unstretched relative angle φ_0 (rad).
    pub fn with_rest_angle(mut self, rest_angle: f64) -> Self {
        self.flanges.set_rest_angle(rest_angle);
        self
    }

    fn torque(&self, ctx: &ElementContext) -> f64 {
        let (phi, w) = self.flanges.relative(ctx);
        self.stiffness * phi + self.damping * w
    }
}

impl ForceElement for RotationalSpringDamper {
    fn name(&self) -> &str {
        self.flanges.name()
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        for (field, v) in [("stiffness", self.stiffness), ("damping", self.damping)] {
            require_non_negative(Dotted(self.flanges.name(), field), v)?;
        }
        self.flanges.bind(bodies)
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        self.flanges.apply(loads, self.torque(ctx));
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        let f = &self.flanges;
        vec![
            f.channel("phi_rel", "rad"),
            f.channel("w_rel", "rad/s"),
            f.channel("tau", "N.m"),
        ]
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        let (phi, w) = self.flanges.relative(ctx);
        out.extend([phi, w, self.torque(ctx)]);
    }
}
