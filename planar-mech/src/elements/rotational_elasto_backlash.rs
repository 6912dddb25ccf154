//! Rotational spring-damper with backlash (driveline lash), sharing the gear contact's
//! backlash law.

use super::flanges::Flanges;
use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::tree::BodyTable;
use gear_core::backlash::{self, FlankMode};
use gear_core::{require_non_negative, Dotted, StiffnessParts};

/// Torsional coupling with a total backlash b between two rotating bodies (or a body and the
/// housing), MSL `ElastoBacklash` semantics via [`gear_core::backlash`]: with
/// φ_rel = φ_b − φ_a − φ_0 and w_rel its rate, no torque inside |φ_rel| ≤ b/2, outside
/// τ = c (φ_rel ∓ b/2) + d w_rel with the damping limited so the coupling never pulls; −τ
/// acts on b, +τ on a. Contact and separation are located events (guards φ_rel ∓ b/2).
/// Units: c in N·m/rad, d in N·m·s/rad, b in rad.
#[derive(Debug, Clone)]
pub struct RotationalElastoBacklash {
    flanges: Flanges,
    stiffness: f64,
    damping: f64,
    backlash: f64,
    mode: FlankMode,
}

impl RotationalElastoBacklash {
    /// Coupling `name` between `a` and `b` (either may be `housing`): stiffness c, damping d,
    /// total backlash b; centred at φ_b − φ_a = 0.
    pub fn new(name: &str, a: &str, b: &str, stiffness: f64, damping: f64, backlash: f64) -> Self {
        Self {
            flanges: Flanges::new(name, a, b),
            stiffness,
            damping,
            backlash,
            mode: FlankMode::Separated,
        }
    }

    /// Sets the relative angle φ_0 (rad) at the centre of the gap.
    pub fn with_rest_angle(mut self, rest_angle: f64) -> Self {
        self.flanges.set_rest_angle(rest_angle);
        self
    }

    fn relative(&self, ctx: &ElementContext) -> (f64, f64) {
        self.flanges.relative(ctx)
    }

    fn torque(&self, ctx: &ElementContext) -> f64 {
        let (phi, w) = self.relative(ctx);
        let (c, d) = (self.stiffness, self.damping);
        backlash::dead_zone_force(self.mode, phi, w, 0.5 * self.backlash, 0.0, |x, v| {
            StiffnessParts {
                elastic: c * x,
                damping: d * v,
            }
        })
        .0
    }
}

impl ForceElement for RotationalElastoBacklash {
    fn name(&self) -> &str {
        self.flanges.name()
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        for (field, v) in [
            ("stiffness", self.stiffness),
            ("damping", self.damping),
            ("backlash", self.backlash),
        ] {
            require_non_negative(Dotted(self.flanges.name(), field), v)?;
        }
        self.flanges.bind(bodies)
    }

    fn prepare(
        &mut self,
        _reference: &ElementContext,
        initial: &ElementContext,
    ) -> Result<(), ModelError> {
        let (phi, w) = self.relative(initial);
        self.mode = backlash::flank_mode(phi, w, 0.5 * self.backlash);
        Ok(())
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
            f.channel("flank", "1"),
        ]
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        let (phi, w) = self.relative(ctx);
        out.extend([phi, w, self.torque(ctx), self.mode.as_number()]);
    }

    fn guard_count(&self) -> usize {
        2
    }

    fn guards(&self, ctx: &ElementContext, out: &mut [f64]) {
        out.copy_from_slice(&backlash::guards(self.relative(ctx).0, 0.5 * self.backlash));
    }

    fn update_mode(&mut self, ctx: &ElementContext) -> Option<&'static str> {
        let (phi, w) = self.relative(ctx);
        let mode = backlash::flank_mode(phi, w, 0.5 * self.backlash);
        if mode == self.mode {
            return None;
        }
        self.mode = mode;
        Some(self.mode_name())
    }

    fn mode_name(&self) -> &'static str {
        match self.mode {
            FlankMode::Separated => "separated",
            FlankMode::Drive => "positive contact",
            FlankMode::Coast => "negative contact",
        }
    }
}
