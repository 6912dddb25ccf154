//! The chassis element: sprung mass with suspension, four wheel–road contacts whose normal
//! loads are the suspension forces, aerodynamic drag and rolling resistance.

use gear_core::{require_finite, require_non_negative, require_positive};
use nalgebra::Vector2;
use planar_mech::{
    Anchor, BodyTable, ChannelSpec, ElementContext, ElementError, ForceElement, Loads, ModelError,
};

use crate::aero::AeroDrag;
use crate::contact::{evaluate, ContactState};
use crate::error::VehicleError;
use crate::rolling_resistance::RollingResistance;
use crate::sprung_mass::{SprungMass, CORNERS};
use crate::tyre::TyreLaw;

/// The load-carrying part of a planar vehicle, as one force element with six auxiliary states.
///
/// It binds the chassis body (on a planar joint: x, y, yaw; its origin the centre of gravity),
/// four hub bodies and four spin shafts in [`CORNERS`] order. Per RHS:
/// 1. the [`SprungMass`] states give the wheel loads F_i (suspension forces);
/// 2. each wheel's contact ([`crate::contact::evaluate`]) at load F_i puts its tyre force and
///    the rolling resistance on its hub and −F_long r on its spin shaft;
/// 3. the aerodynamic drag acts on the chassis;
/// 4. the heave, roll and pitch derivatives follow from the chassis acceleration of this
///    instant (`ctx.acceleration`) in chassis axes, and the drag's moments at its height.
///
/// Channels (prefix `<name>.`): `heave`, `roll`, `pitch`, `ax`, `ay` (chassis axes), `vx`,
/// `vy`, `drag`, `rolling_resistance` (chassis x), `fx_tyres`, `fy_tyres`, `mz_tyres` (sum of
/// the tyre forces in chassis axes and their yaw moment about the CoG), and per corner
/// `<c>.f_n`, `<c>.f_long`, `<c>.f_lat`, `<c>.v_slip_long`, `<c>.v_lat`, `<c>.slip`.
#[derive(Debug, Clone)]
pub struct Chassis {
    name: String,
    body: String,
    hubs: [String; 4],
    wheels: [String; 4],
    radius: f64,
    law: Box<dyn TyreLaw>,
    sprung: SprungMass,
    aero: AeroDrag,
    rolling: RollingResistance,
    initial: [f64; 3],
    body_anchor: Anchor,
    hub_anchors: [Anchor; 4],
    wheel_anchors: [Anchor; 4],
}

/// Everything the chassis evaluates at one instant.
#[derive(Debug, Clone, Copy)]
struct Snapshot {
    contacts: [ContactState; 4],
    rolling: [f64; 4],
    drag: Vector2<f64>,
}

impl Chassis {
    /// Element `name` on chassis body `body`, with hubs and spin shafts in [`CORNERS`] order,
    /// wheel radius `radius` (m), one tyre law for all four wheels, the sprung mass, drag and
    /// rolling resistance. The sprung mass starts in its design position.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        name: &str,
        body: &str,
        hubs: [&str; 4],
        wheels: [&str; 4],
        radius: f64,
        law: Box<dyn TyreLaw>,
        sprung: SprungMass,
        aero: AeroDrag,
        rolling: RollingResistance,
    ) -> Self {
        Self {
            name: name.into(),
            body: body.into(),
            hubs: hubs.map(String::from),
            wheels: wheels.map(String::from),
            radius,
            law,
            sprung,
            aero,
            rolling,
            initial: [0.0; 3],
            body_anchor: Anchor::Housing,
            hub_anchors: [Anchor::Housing; 4],
            wheel_anchors: [Anchor::Housing; 4],
        }
    }

    /// Starts the sprung mass at heave z (m), roll θ (rad) and pitch φ (rad), at rest.
    pub fn with_initial_body(mut self, heave: f64, roll: f64, pitch: f64) -> Self {
        self.initial = [heave, roll, pitch];
        self
    }

    /// The sprung mass.
    pub fn sprung_mass(&self) -> &SprungMass {
        &self.sprung
    }

    fn snapshot(&self, ctx: &ElementContext) -> Snapshot {
        let loads = self.sprung.wheel_loads(ctx.state);
        let mut rolling = [0.0; 4];
        let contacts = std::array::from_fn(|i| {
            let c = evaluate(
                self.law.as_ref(),
                self.radius,
                Vector2::new(1.0, 0.0),
                &ctx.frame(self.hub_anchors[i]),
                ctx.frame(self.wheel_anchors[i]).angular_velocity,
                loads[i],
            );
            rolling[i] = self.rolling.force(c.input.normal_load, c.input.speed_long);
            c
        });
        Snapshot {
            contacts,
            rolling,
            drag: self.aero.force(ctx.frame(self.body_anchor).velocity),
        }
    }

    /// Unit vectors of the chassis x and y axes in the world frame.
    fn axes(&self, ctx: &ElementContext) -> (Vector2<f64>, Vector2<f64>) {
        let (s, c) = ctx.frame(self.body_anchor).angle.sin_cos();
        (Vector2::new(c, s), Vector2::new(-s, c))
    }

    /// Drag moments (roll M_x, pitch M_y) about the ground point below the CoG, N·m.
    fn drag_moments(&self, drag: Vector2<f64>, ex: Vector2<f64>, ey: Vector2<f64>) -> (f64, f64) {
        let h = self.aero.pressure_height;
        (-h * drag.dot(&ey), h * drag.dot(&ex))
    }

    fn check(&self) -> Result<(), VehicleError> {
        let n = &self.name;
        require_positive(format_args!("{n}.radius"), self.radius)?;
        self.law
            .validate()
            .map_err(|e| e.prefixed(&format!("{n}.law")))?;
        let s = &self.sprung;
        require_positive(format_args!("{n}.mass"), s.mass)?;
        require_positive(format_args!("{n}.roll_inertia"), s.roll_inertia)?;
        require_positive(format_args!("{n}.pitch_inertia"), s.pitch_inertia)?;
        require_finite(format_args!("{n}.cog_height"), s.cog_height)?;
        for (c, name) in s.corners.iter().zip(CORNERS) {
            require_finite(format_args!("{n}.{name}.x"), c.x)?;
            require_finite(format_args!("{n}.{name}.y"), c.y)?;
            require_positive(format_args!("{n}.{name}.rate"), c.rate)?;
            require_non_negative(format_args!("{n}.{name}.damping"), c.damping)?;
            require_non_negative(format_args!("{n}.{name}.static_load"), c.static_load)?;
        }
        self.aero.validate(&format!("{n}.aero"))?;
        self.rolling.validate(&format!("{n}.rolling_resistance"))?;
        for (v, field) in self.initial.iter().zip(["heave", "roll", "pitch"]) {
            require_finite(format_args!("{n}.initial_{field}"), *v)?;
        }
        Ok(())
    }
}

impl ForceElement for Chassis {
    fn name(&self) -> &str {
        &self.name
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        self.check()?;
        self.body_anchor = bodies.resolve(&self.name, &self.body)?;
        for i in 0..4 {
            self.hub_anchors[i] = bodies.resolve(&self.name, &self.hubs[i])?;
            self.wheel_anchors[i] = bodies.resolve(&self.name, &self.wheels[i])?;
        }
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        let s = self.snapshot(ctx);
        for i in 0..4 {
            let c = &s.contacts[i];
            loads.add(
                self.hub_anchors[i],
                c.world_force + c.direction * s.rolling[i],
                0.0,
            );
            loads.add(self.wheel_anchors[i], Vector2::zeros(), c.spin_torque);
        }
        loads.add(self.body_anchor, s.drag, 0.0);
        Ok(())
    }

    fn state_count(&self) -> usize {
        SprungMass::STATES
    }

    fn initial_state(&self, out: &mut [f64]) {
        out.fill(0.0);
        out[..3].copy_from_slice(&self.initial);
    }

    fn state_derivative(&self, ctx: &ElementContext, out: &mut [f64]) {
        let (ex, ey) = self.axes(ctx);
        let a = ctx.acceleration(self.body_anchor);
        let a = Vector2::new(a.x, a.y);
        let drag = self.aero.force(ctx.frame(self.body_anchor).velocity);
        let (mx, my) = self.drag_moments(drag, ex, ey);
        self.sprung
            .derivative(ctx.state, a.dot(&ex), a.dot(&ey), mx, my, out);
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        let n = &self.name;
        let mut c: Vec<ChannelSpec> = [
            ("heave", "m"),
            ("roll", "rad"),
            ("pitch", "rad"),
            ("ax", "m/s2"),
            ("ay", "m/s2"),
            ("vx", "m/s"),
            ("vy", "m/s"),
            ("drag", "N"),
            ("rolling_resistance", "N"),
            ("fx_tyres", "N"),
            ("fy_tyres", "N"),
            ("mz_tyres", "N.m"),
        ]
        .into_iter()
        .map(|(s, unit)| ChannelSpec::new(format!("{n}.{s}"), unit))
        .collect();
        for corner in CORNERS {
            for (s, unit) in [
                ("f_n", "N"),
                ("f_long", "N"),
                ("f_lat", "N"),
                ("v_slip_long", "m/s"),
                ("v_lat", "m/s"),
                ("slip", "1"),
            ] {
                c.push(ChannelSpec::new(format!("{n}.{corner}.{s}"), unit));
            }
        }
        c
    }

    /// The acceleration channels `ax`, `ay` read the body's acceleration.
    fn records_accelerations(&self) -> bool {
        true
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        let s = self.snapshot(ctx);
        let (ex, ey) = self.axes(ctx);
        let body = ctx.frame(self.body_anchor);
        let a = ctx.acceleration(self.body_anchor);
        let a = Vector2::new(a.x, a.y);
        let (mut fx, mut fy, mut mz, mut rr) = (0.0, 0.0, 0.0, 0.0);
        for i in 0..4 {
            let c = &s.contacts[i];
            let f = c.world_force;
            fx += f.dot(&ex);
            fy += f.dot(&ey);
            let r = ctx.frame(self.hub_anchors[i]).position - body.position;
            mz += r.x * f.y - r.y * f.x;
            rr += (c.direction * s.rolling[i]).dot(&ex);
        }
        out.extend_from_slice(&ctx.state[..3]);
        out.extend([
            a.dot(&ex),
            a.dot(&ey),
            body.velocity.dot(&ex),
            body.velocity.dot(&ey),
            s.drag.dot(&ex),
            rr,
            fx,
            fy,
            mz,
        ]);
        for c in &s.contacts {
            out.extend([
                c.input.normal_load,
                c.force.longitudinal,
                c.force.lateral,
                c.input.slip_long,
                c.input.slip_lat,
                c.slip_ratio(),
            ]);
        }
    }
}
