//! The wheel–road force element: one wheel with its own normal load (constant or a signal).

use gear_core::{require_positive, InvalidParameter};
use nalgebra::Vector2;
use planar_mech::{
    Anchor, BodyTable, ChannelSpec, ElementContext, ElementError, ForceElement, Loads, ModelError,
    Signal,
};

use crate::contact::{evaluate, ContactState};
use crate::error::VehicleError;
use crate::tyre::TyreLaw;

/// A wheel rolling on the road plane (PlanarMechanics `SlipBasedWheelJoint` /
/// `DryFrictionWheelJoint` as a force element).
///
/// It connects the wheel's spin DOF — a 1-D shaft body ([`planar_mech::BodySpec::shaft`])
/// whose angle is the spin angle — to the hub body that moves in the road plane. The slip
/// velocities come from the hub velocity along and across the rolling direction and r ω
/// ([`crate::contact::evaluate`]); the tyre law's force acts on the hub at its origin, the
/// torque −F_long r on the spin shaft, and no torque on the hub. The normal load F_N(t) (N) is a
/// signal (constant by default), clamped at ≥ 0 (PlanarMechanics: max(0, N + dynamicLoad)).
#[derive(Debug, Clone)]
pub struct WheelRoad {
    name: String,
    hub: String,
    wheel: String,
    radius: f64,
    direction: [f64; 2],
    law: Box<dyn TyreLaw>,
    load: Signal,
    unit_direction: Vector2<f64>,
    anchors: [Anchor; 2],
}

impl WheelRoad {
    /// Wheel `name` of radius `radius` (m) between hub body `hub` and spin shaft `wheel`, with
    /// tyre law `law` and constant normal load `normal_load` (N); it rolls along the hub's x axis.
    pub fn new(
        name: &str,
        hub: &str,
        wheel: &str,
        radius: f64,
        law: Box<dyn TyreLaw>,
        normal_load: f64,
    ) -> Self {
        Self {
            name: name.into(),
            hub: hub.into(),
            wheel: wheel.into(),
            radius,
            direction: [1.0, 0.0],
            law,
            load: Signal::constant(normal_load),
            unit_direction: Vector2::new(1.0, 0.0),
            anchors: [Anchor::Housing; 2],
        }
    }

    /// Sets the rolling direction in the hub frame (PlanarMechanics parameter `r`; normalised).
    pub fn with_rolling_direction(mut self, direction: [f64; 2]) -> Self {
        self.direction = direction;
        self
    }

    /// Makes the normal load a signal F_N(t), N (PlanarMechanics N + dynamicLoad).
    pub fn with_load(mut self, load: Signal) -> Self {
        self.load = load;
        self
    }

    /// The contact state at `ctx`.
    pub fn contact(&self, ctx: &ElementContext) -> ContactState {
        evaluate(
            self.law.as_ref(),
            self.radius,
            self.unit_direction,
            &ctx.frame(self.anchors[0]),
            ctx.frame(self.anchors[1]).angular_velocity,
            self.load.value(ctx.time),
        )
    }

    fn check(&self) -> Result<(), VehicleError> {
        require_positive(format_args!("{}.radius", self.name), self.radius)?;
        let d = Vector2::new(self.direction[0], self.direction[1]);
        let n = d.norm();
        if !(n.is_finite() && n > 0.0) {
            return Err(InvalidParameter::new(
                format!("{}.rolling_direction", self.name),
                n,
                "a finite non-zero vector",
            )
            .into());
        }
        self.law
            .validate()
            .map_err(|e| e.prefixed(&format!("{}.law", self.name)))?;
        self.load.validate(&format!("{}.normal_load", self.name))?;
        Ok(())
    }
}

impl ForceElement for WheelRoad {
    fn name(&self) -> &str {
        &self.name
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        self.check()?;
        self.unit_direction = Vector2::new(self.direction[0], self.direction[1]).normalize();
        self.anchors = [
            bodies.resolve(&self.name, &self.hub)?,
            bodies.resolve(&self.name, &self.wheel)?,
        ];
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        let c = self.contact(ctx);
        loads.add(self.anchors[0], c.world_force, 0.0);
        loads.add(self.anchors[1], Vector2::zeros(), c.spin_torque);
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        let n = &self.name;
        vec![
            ChannelSpec::new(format!("{n}.v_long"), "m/s"),
            ChannelSpec::new(format!("{n}.v_lat"), "m/s"),
            ChannelSpec::new(format!("{n}.v_slip_long"), "m/s"),
            ChannelSpec::new(format!("{n}.slip"), "1"),
            ChannelSpec::new(format!("{n}.f_n"), "N"),
            ChannelSpec::new(format!("{n}.f_long"), "N"),
            ChannelSpec::new(format!("{n}.f_lat"), "N"),
            ChannelSpec::new(format!("{n}.loss_power"), "W"),
        ]
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        let c = self.contact(ctx);
        out.extend([
            c.input.speed_long,
            c.input.slip_lat,
            c.input.slip_long,
            c.slip_ratio(),
            c.input.normal_load,
            c.force.longitudinal,
            c.force.lateral,
            c.force.loss_power(&c.input),
        ]);
    }

    fn breakpoints(&self) -> Vec<f64> {
        self.load.breakpoints()
    }
}
