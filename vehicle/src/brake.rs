//! A friction brake on a wheel, regularised at standstill.

use gear_core::require_positive;
use nalgebra::Vector2;
use planar_mech::{
    Anchor, BodyTable, ChannelSpec, ElementContext, ElementError, ForceElement, Loads, ModelError,
    Signal,
};

/// Brake torque τ = −T(t) ω / √(ω² + ω₀²) on a spin shaft (N·m), reacted by the housing: the
/// Coulomb brake torque T(t) ≥ 0 (negative values count as zero) opposing the wheel speed ω
/// (rad/s), smoothed below ω₀ (rad/s) so the wheel comes to rest without an event (it then
/// holds like a stiff damper T/ω₀). Default ω₀ = 0.1 rad/s.
#[derive(Debug, Clone)]
pub struct WheelBrake {
    name: String,
    wheel: String,
    torque: Signal,
    smoothing_speed: f64,
    anchor: Anchor,
}

impl WheelBrake {
    /// Brake `name` on spin shaft `wheel` with brake torque `torque` (N·m).
    pub fn new(name: &str, wheel: &str, torque: Signal) -> Self {
        Self {
            name: name.into(),
            wheel: wheel.into(),
            torque,
            smoothing_speed: 0.1,
            anchor: Anchor::Housing,
        }
    }

    /// Sets the smoothing speed ω₀ (rad/s).
    pub fn with_smoothing_speed(mut self, smoothing_speed: f64) -> Self {
        self.smoothing_speed = smoothing_speed;
        self
    }

    fn brake_torque(&self, ctx: &ElementContext) -> f64 {
        let w = ctx.frame(self.anchor).angular_velocity;
        -self.torque.value(ctx.time).max(0.0) * w / w.hypot(self.smoothing_speed)
    }
}

impl ForceElement for WheelBrake {
    fn name(&self) -> &str {
        &self.name
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        self.torque.validate(&format!("{}.torque", self.name))?;
        require_positive(
            format_args!("{}.smoothing_speed", self.name),
            self.smoothing_speed,
        )?;
        self.anchor = bodies.resolve(&self.name, &self.wheel)?;
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        loads.add(self.anchor, Vector2::zeros(), self.brake_torque(ctx));
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        vec![ChannelSpec::new(format!("{}.tau", self.name), "N.m")]
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        out.push(self.brake_torque(ctx));
    }

    fn breakpoints(&self) -> Vec<f64> {
        self.torque.breakpoints()
    }
}
