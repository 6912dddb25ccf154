//! Bearing friction with stiction (MSL `Rotational.Components.BearingFriction`).

use gear_core::{require, require_non_negative, require_positive, Dotted};

use super::flanges::Flanges;
use super::stick_slip::{SlipState, StickSlip};
use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::tree::{Anchor, BodyTable};

/// Friction in a bearing between a rotor and its stator (the housing or a carrier body):
/// while sliding the friction torque is τ(|w|) from a table of (w rad/s, τ N·m) rows
/// (linear interpolation, linear extrapolation from the last two rows, one row = constant),
/// opposing w = ω_rotor − ω_stator; at rest it holds up to peak·τ(0) (peak ≥ 1) with the
/// Forward / Stuck / Backward machine ([`StickSlip`]), the lock moment solved with the
/// accelerations — so several stuck elements coupled together work. Source: MSL 4.1.0
/// `BearingFriction` and `PartialFriction` (Otter, Elmqvist & Mattsson 1999).
#[derive(Debug, Clone)]
pub struct BearingFriction {
    /// Flange a is the stator, b the rotor: ω_rel = ω_rotor − ω_stator.
    flanges: Flanges,
    table: Vec<[f64; 2]>,
    peak: f64,
    speed_threshold: f64,
    slip: StickSlip,
}

impl BearingFriction {
    /// Friction `name` of `rotor` against `stator` (`housing` or a body) with table `table`
    /// and static `peak` factor.
    pub fn new(name: &str, rotor: &str, stator: &str, table: Vec<[f64; 2]>, peak: f64) -> Self {
        Self {
            flanges: Flanges::new(name, stator, rotor),
            table,
            peak,
            speed_threshold: 1e-6,
            slip: StickSlip::new(0.0, 1e-6),
        }
    }

    /// Sets the speed w_small (rad/s, default 1e-6 rad/s) within which the element starts
    /// stuck; sliding ends at the zero crossing of the relative speed (guard slack 1e-6 w_small).
    pub fn with_speed_threshold(mut self, speed_threshold: f64) -> Self {
        self.speed_threshold = speed_threshold;
        self
    }

    /// The sliding friction torque at |w|.
    fn sliding_torque(&self, speed: f64) -> f64 {
        let t = &self.table;
        if t.len() < 2 {
            return t.first().map_or(0.0, |r| r[1]);
        }
        let i = t.partition_point(|r| r[0] <= speed).clamp(1, t.len() - 1);
        let (r0, r1) = (t[i - 1], t[i]);
        (r0[1] + (r1[1] - r0[1]) * (speed - r0[0]) / (r1[0] - r0[0])).max(0.0)
    }

    fn relative_speed(&self, ctx: &ElementContext) -> f64 {
        self.flanges.relative(ctx).1
    }

    /// Friction torque resisting forward motion (on the rotor it acts with the opposite sign).
    fn torque(&self, ctx: &ElementContext) -> f64 {
        let w = self.relative_speed(ctx);
        match self.slip.state {
            SlipState::Forward => self.sliding_torque(w.abs()),
            SlipState::Backward => -self.sliding_torque(w.abs()),
            SlipState::Stuck => ctx.lock_moment,
        }
    }

    fn static_limit(&self) -> f64 {
        self.peak * self.sliding_torque(0.0)
    }
}

impl ForceElement for BearingFriction {
    fn name(&self) -> &str {
        self.flanges.name()
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        let name = self.flanges.name();
        let rows = self.table.len() as f64;
        require(Dotted(name, "table"), 0.0, rows > 0.0, "at least one row")?;
        for (i, r) in self.table.iter().enumerate() {
            let increasing = i == 0 || r[0] > self.table[i - 1][0];
            require(
                format_args!("{name}.table[{i}].w"),
                r[0],
                r[0].is_finite() && r[0] >= 0.0 && increasing,
                "finite, >= 0, strictly increasing",
            )?;
            require_non_negative(format_args!("{name}.table[{i}].tau"), r[1])?;
        }
        let peak = self.peak;
        let ok = peak.is_finite() && peak >= 1.0;
        require(Dotted(name, "peak"), peak, ok, "finite and >= 1")?;
        require_positive(Dotted(name, "speed_threshold"), self.speed_threshold)?;
        self.flanges.bind(bodies)
    }

    fn prepare(
        &mut self,
        _reference: &ElementContext,
        initial: &ElementContext,
    ) -> Result<(), ModelError> {
        self.slip = StickSlip::new(self.relative_speed(initial), self.speed_threshold);
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        if !self.slip.is_stuck() {
            // The friction torque resists the rotor: −τ on it, +τ on the stator.
            self.flanges.apply(loads, self.torque(ctx));
        }
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        let f = &self.flanges;
        vec![
            f.channel("w_rel", "rad/s"),
            f.channel("tau", "N.m"),
            f.channel("loss_power", "W"),
            f.channel("mode", "1"),
        ]
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        let (w, tau) = (self.relative_speed(ctx), self.torque(ctx));
        out.extend([w, tau, tau * w, self.slip.as_number()]);
    }

    fn guard_count(&self) -> usize {
        2
    }

    fn guards(&self, ctx: &ElementContext, out: &mut [f64]) {
        let limit = self.static_limit();
        out.copy_from_slice(&self.slip.guards(
            self.relative_speed(ctx),
            ctx.lock_moment,
            limit,
            limit,
        ));
    }

    fn update_mode(&mut self, ctx: &ElementContext) -> Option<&'static str> {
        let limit = self.static_limit();
        self.slip
            .update(self.relative_speed(ctx), ctx.lock_moment, limit, limit)
    }

    fn mode_name(&self) -> &'static str {
        self.slip.name()
    }

    fn can_lock(&self) -> bool {
        true
    }

    fn lock(&self) -> Option<(Anchor, Anchor)> {
        let [stator, rotor] = self.flanges.anchors();
        self.slip.is_stuck().then_some((rotor, stator))
    }
}
