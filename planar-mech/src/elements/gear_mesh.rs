//! The gear contact as a force element between two wheel bodies.

use gear_core::{
    require_positive, Dotted, FlankMode, ForcingError, FrictionLaw, FrictionMode, GearContact,
    GearError, GuardValues, MeshEvaluation, MeshModes, StiffnessLaw, Wrench, LOAD_DECISION,
    LOAD_DIRECTION_UNDECIDED,
};

use super::stick_slip::{SlipState, StickSlip};
use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::tree::{Anchor, BodyTable};

/// A gear mesh between wheel bodies A and B (wheel centres at the body origins).
///
/// It applies the contact's (F_x, F_y, τ) to both wheels; the bearings carry the reaction, so
/// epicyclic sets are never over-constrained (paper §2.5). Two discrete states change at
/// located events:
/// - with clearance (backlash, or a centre distance opened past the nominal one) the flank
///   mode Separated / Drive / Coast (guards ξ ∓ h);
/// - with a friction law that has stiction, the Forward / Stuck / Backward mode of the
///   relative rotation ω_A − ω_B ([`StickSlip`]); while stuck the friction moment is the lock
///   moment solved with the accelerations (the tearing variable s_a of the paper);
/// - with stiction, also the load direction s = ±1 (which wheel drives):
///   it flips when s·F falls below −F_hys (hysteresis `load_threshold`, default 0.1 N), so the
///   friction ∝ load passes through a load reversal without a kink. A mesh that starts with
///   |F| < F_hys has no direction yet ([`gear_core::LOAD_DIRECTION_UNDECIDED`]: the friction
///   sees F tanh(F/1 N) ≥ 0) and takes the sign of its first load of
///   [`gear_core::LOAD_DECISION`] (11 N) or more, without an event
///   ([`ForceElement::settle_mode`]).
#[derive(Debug)]
pub struct GearMesh<F = dyn FrictionLaw, S = dyn StiffnessLaw, E = dyn ForcingError>
where
    F: FrictionLaw + ?Sized,
    S: StiffnessLaw + ?Sized,
    E: ForcingError + ?Sized,
{
    name: String,
    wheels: [String; 2],
    contact: GearContact<F, S, E>,
    anchors: [Anchor; 2],
    flank: FlankMode,
    clearance: bool,
    friction: Option<StickSlip>,
    speed_threshold: f64,
    load_sign: Option<f64>,
    load_threshold: f64,
    delegated: Option<Delegated>,
}

/// Cloneable whenever its contact is (boxed laws or concrete ones).
impl<F, S, E> Clone for GearMesh<F, S, E>
where
    F: FrictionLaw + ?Sized,
    S: StiffnessLaw + ?Sized,
    E: ForcingError + ?Sized,
    GearContact<F, S, E>: Clone,
{
    fn clone(&self) -> Self {
        Self {
            name: self.name.clone(),
            wheels: self.wheels.clone(),
            contact: self.contact.clone(),
            anchors: self.anchors,
            flank: self.flank,
            clearance: self.clearance,
            friction: self.friction,
            speed_threshold: self.speed_threshold,
            load_sign: self.load_sign,
            load_threshold: self.load_threshold,
            delegated: self.delegated,
        }
    }
}

/// The friction state a [`GearSet`](super::GearSet) imposes on one of its meshes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Delegated {
    /// The set slides; this mesh slides forwards (ω_A − ω_B > 0).
    Forward,
    /// The set slides; this mesh slides backwards.
    Backward,
    /// The set is stuck and this mesh carries the set's lock moment.
    Locked,
    /// The set is stuck and held by another mesh's lock: this mesh keeps the friction moment
    /// (N·m, positive resisting forward motion) it had when the set stuck, while its flanks
    /// touch (docs/decisions.md §36).
    Held(f64),
}

impl<F, S, E> GearMesh<F, S, E>
where
    F: FrictionLaw + ?Sized,
    S: StiffnessLaw + ?Sized,
    E: ForcingError + ?Sized,
{
    /// Mesh `name` between bodies `wheel_a` and `wheel_b`.
    pub fn new(name: &str, wheel_a: &str, wheel_b: &str, contact: GearContact<F, S, E>) -> Self {
        Self {
            name: name.into(),
            wheels: [wheel_a.into(), wheel_b.into()],
            contact,
            anchors: [Anchor::Housing; 2],
            flank: FlankMode::Separated,
            clearance: false,
            friction: None,
            speed_threshold: 1e-6,
            load_sign: None,
            load_threshold: 0.1,
            delegated: None,
        }
    }

    /// Sets the speed w_small (rad/s, default 1e-6 rad/s) within which the element starts
    /// stuck; sliding ends at the zero crossing of the relative speed (guard slack 1e-6 w_small).
    pub fn with_speed_threshold(mut self, speed_threshold: f64) -> Self {
        self.speed_threshold = speed_threshold;
        self
    }

    /// Sets the hysteresis F_hys (N) of the load direction (default 0.1 N).
    pub fn with_load_threshold(mut self, load_threshold: f64) -> Self {
        self.load_threshold = load_threshold;
        self
    }

    /// The contact model.
    pub fn contact(&self) -> &GearContact<F, S, E> {
        &self.contact
    }

    /// Current flank mode (meaningful with clearance).
    pub fn flank_mode(&self) -> FlankMode {
        self.flank
    }

    /// Current stick-slip state, for a friction law with stiction (`None` in a gear set,
    /// whose machine is the set's).
    pub fn slip_state(&self) -> Option<SlipState> {
        self.friction.map(|f| f.state)
    }

    /// Hands the friction state to a gear set (before `prepare`, and at the set's events).
    pub(crate) fn delegate(&mut self, state: Delegated) {
        self.delegated = Some(state);
    }

    /// Takes the friction state back (a set whose laws are event-free).
    pub(crate) fn undelegate(&mut self) {
        self.delegated = None;
    }

    /// Whether the contact's friction law has stiction (after `prepare`: the load direction
    /// is then a mode).
    pub(crate) fn has_stiction(&self) -> bool {
        self.load_sign.is_some()
    }

    /// The friction moment (N·m, positive resisting forward motion) this mesh keeps while its
    /// set is stuck and held by another mesh's lock: the one it had when the set stuck, zero
    /// with its flanks apart (they carry no friction); zero when it is not held.
    pub(crate) fn held_moment(&self) -> f64 {
        match self.delegated {
            Some(Delegated::Held(_)) if self.flank == FlankMode::Separated && self.clearance => 0.0,
            Some(Delegated::Held(moment)) => moment,
            _ => 0.0,
        }
    }

    /// The bodies of wheels A and B (after `bind`).
    pub(crate) fn anchors(&self) -> [Anchor; 2] {
        self.anchors
    }

    /// Evaluates the contact at this instant (friction from the stick-slip state; while stuck
    /// the friction moment is `ctx.lock_moment`). The contact's own error type: the result
    /// (520 bytes) is then handed on without a copy into another `Result`.
    pub fn evaluate(&self, ctx: &ElementContext) -> Result<MeshEvaluation, GearError> {
        let (a, b) = (ctx.frame(self.anchors[0]), ctx.frame(self.anchors[1]));
        self.contact.evaluate(&a, &b, self.modes(ctx))
    }

    /// The discrete state the contact is evaluated in.
    fn modes(&self, ctx: &ElementContext) -> MeshModes {
        let friction = match (self.delegated, self.friction.map(|f| f.state)) {
            (Some(Delegated::Forward), _) | (None, Some(SlipState::Forward)) => {
                FrictionMode::Forward
            }
            (Some(Delegated::Backward), _) | (None, Some(SlipState::Backward)) => {
                FrictionMode::Backward
            }
            (Some(Delegated::Locked), _) | (None, Some(SlipState::Stuck)) => {
                FrictionMode::Stuck(ctx.lock_moment)
            }
            (Some(Delegated::Held(_)), _) => FrictionMode::Stuck(self.held_moment()),
            (None, None) => FrictionMode::EventFree,
        };
        MeshModes {
            flank: self.flank,
            friction,
            load_sign: self.load_sign.unwrap_or(1.0),
        }
    }

    /// Takes an undecided load direction from the load of `e` once |F| ≥ `LOAD_DECISION` (the
    /// friction saw s = tanh(F/F_u) = ±1 to 6e-10 there: nothing changes). Returns whether
    /// the direction is decided (or not a mode).
    fn decide_load_direction(&mut self, e: &MeshEvaluation) -> bool {
        if self.load_sign != Some(LOAD_DIRECTION_UNDECIDED) {
            return true;
        }
        let force = e.mesh.flank_force;
        if force.abs() < LOAD_DECISION {
            return false;
        }
        self.load_sign = Some(force.signum());
        true
    }

    /// Relative speed ω_A − ω_B (rad/s) and the static limits (N·m) forward and backward.
    pub(crate) fn friction_terms(
        &self,
        e: &MeshEvaluation,
        ctx: &ElementContext,
    ) -> (f64, f64, f64) {
        let lever = e.kinematics.geometry.friction_lever;
        let limit = |d| self.contact.static_force(e, d).unwrap_or(0.0) * lever;
        (self.relative_speed(ctx), limit(1.0), limit(-1.0))
    }

    /// Relative speed ω_A − ω_B of the wheels, rad/s.
    fn relative_speed(&self, ctx: &ElementContext) -> f64 {
        let (a, b) = (ctx.frame(self.anchors[0]), ctx.frame(self.anchors[1]));
        a.angular_velocity - b.angular_velocity
    }

    fn gear_error(&self, e: GearError) -> ModelError {
        ModelError::Gear {
            element: self.name.clone(),
            source: e,
        }
    }
}

impl<F, S, E> ForceElement for GearMesh<F, S, E>
where
    F: FrictionLaw + ?Sized,
    S: StiffnessLaw + ?Sized,
    E: ForcingError + ?Sized,
    GearContact<F, S, E>: Clone,
{
    fn name(&self) -> &str {
        &self.name
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        self.contact.validate().map_err(|e| self.gear_error(e))?;
        require_positive(Dotted(&self.name, "load_threshold"), self.load_threshold)?;
        require_positive(Dotted(&self.name, "speed_threshold"), self.speed_threshold)?;
        self.anchors = bodies.resolve_pair(&self.name, &self.wheels)?;
        Ok(())
    }

    fn prepare(
        &mut self,
        reference: &ElementContext,
        initial: &ElementContext,
    ) -> Result<(), ModelError> {
        let (ra, rb) = (
            reference.frame(self.anchors[0]),
            reference.frame(self.anchors[1]),
        );
        self.contact
            .assemble_at(&ra, &rb)
            .map_err(|e| self.gear_error(e))?;
        let (a, b) = (
            initial.frame(self.anchors[0]),
            initial.frame(self.anchors[1]),
        );
        self.clearance = self.contact.has_clearance();
        self.flank = self
            .contact
            .flank_mode(&a, &b)
            .map_err(|e| self.gear_error(e))?;
        let e = self
            .contact
            .evaluate(
                &a,
                &b,
                MeshModes {
                    flank: self.flank,
                    ..MeshModes::default()
                },
            )
            .map_err(|e| self.gear_error(e))?;
        let stiction = self.contact.has_stiction(&e);
        // A member of a gear set leaves the stick-slip machine to the set.
        self.friction = (stiction && self.delegated.is_none()).then(|| {
            StickSlip::new(
                a.angular_velocity - b.angular_velocity,
                self.speed_threshold,
            )
        });
        // With the stick-slip machine the load direction is a mode too (event-free laws stay
        // event-free).
        self.load_sign = stiction.then_some(LOAD_DIRECTION_UNDECIDED);
        self.decide_load_direction(&e);
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        let (a, b) = (ctx.frame(self.anchors[0]), ctx.frame(self.anchors[1]));
        let wrenches = self.contact.wrenches(&a, &b, self.modes(ctx))?;
        self.add_wrenches(wrenches, loads);
        Ok(())
    }

    /// Records from the applied evaluation unless the mesh is stuck (its friction is the
    /// lock moment, known after the solve).
    fn apply_and_record(
        &self,
        ctx: &ElementContext,
        loads: &mut Loads,
        out: &mut Vec<f64>,
    ) -> Result<bool, ElementError> {
        if self.lock().is_some() || matches!(self.delegated, Some(Delegated::Locked)) {
            return self.apply(ctx, loads).map(|()| false);
        }
        let e = self.evaluate(ctx)?;
        self.add_wrenches([e.wheel_a, e.wheel_b], loads);
        self.record_evaluation(Some(&e), out);
        Ok(true)
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        let n = &self.name;
        let mut c = vec![
            ChannelSpec::new(format!("{n}.force"), "N"),
            ChannelSpec::new(format!("{n}.friction"), "N"),
            ChannelSpec::new(format!("{n}.deformation"), "m"),
            ChannelSpec::new(format!("{n}.tau_a"), "N.m"),
            ChannelSpec::new(format!("{n}.tau_b"), "N.m"),
            ChannelSpec::new(format!("{n}.pressure_angle"), "rad"),
            ChannelSpec::new(format!("{n}.centre_line_angle"), "rad"),
            ChannelSpec::new(format!("{n}.loss_power"), "W"),
            ChannelSpec::new(format!("{n}.damping_power"), "W"),
            ChannelSpec::new(format!("{n}.mode"), "1"),
        ];
        if self.clearance {
            c.push(ChannelSpec::new(format!("{n}.flank"), "1"));
        }
        c
    }

    fn excitations(&self, ctx: &ElementContext, out: &mut Vec<(String, f64)>) {
        let Ok(e) = self.evaluate(ctx) else { return };
        let pair = self.contact.pair();
        let turn = std::f64::consts::TAU;
        let (rate_a, rate_b) = (e.kinematics.rate_a.abs(), e.kinematics.rate_b.abs());
        out.push((
            format!("{}.mesh", self.name),
            pair.constants.teeth_a * rate_a / turn,
        ));
        for (wheel, rate) in [(&self.wheels[0], rate_a), (&self.wheels[1], rate_b)] {
            for order in [1.0, 2.0] {
                out.push((format!("{wheel}.order{order}"), order * rate / turn));
            }
        }
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        self.record_evaluation(self.evaluate(ctx).ok().as_ref(), out);
    }

    fn guard_count(&self) -> usize {
        2 * usize::from(self.clearance)
            + 2 * usize::from(self.friction.is_some())
            + usize::from(self.load_sign.is_some())
    }

    /// The contact is evaluated only as far as its guards read it: a stuck mesh's limits
    /// take the whole evaluation, the load direction the stiffness law, the clearance guards
    /// the kinematics, a sliding mesh's friction guards only the relative speed.
    fn guards(&self, ctx: &ElementContext, out: &mut [f64]) {
        let stuck = self.friction.is_some_and(|f| f.is_stuck());
        let (values, limits) = if stuck {
            let Ok(e) = self.evaluate(ctx) else { return };
            let (_, forward, backward) = self.friction_terms(&e, ctx);
            let values = GuardValues {
                clearance: self.contact.guards(&e),
                friction_load: Some(e.mesh.friction_load),
            };
            (values, (forward, backward))
        } else if self.clearance || self.load_sign.is_some() {
            let (a, b) = (ctx.frame(self.anchors[0]), ctx.frame(self.anchors[1]));
            let with_load = self.load_sign.is_some();
            let Ok(values) = self
                .contact
                .guard_values(&a, &b, self.modes(ctx), with_load)
            else {
                return;
            };
            (values, (0.0, 0.0))
        } else {
            let values = GuardValues {
                clearance: [0.0; 2], // not a guard: no clearance
                friction_load: None,
            };
            (values, (0.0, 0.0))
        };
        let mut i = 0;
        if self.clearance {
            out[..2].copy_from_slice(&values.clearance);
            i = 2;
        }
        if let Some(f) = self.friction {
            let (forward, backward) = limits;
            let w = self.relative_speed(ctx);
            out[i..i + 2].copy_from_slice(&f.guards(w, ctx.lock_moment, forward, backward));
            i += 2;
        }
        if let (Some(_), Some(load)) = (self.load_sign, values.friction_load) {
            out[i] = load + self.load_threshold; // s·F + F_hys
        }
    }

    fn update_mode(&mut self, ctx: &ElementContext) -> Option<&'static str> {
        let (a, b) = (ctx.frame(self.anchors[0]), ctx.frame(self.anchors[1]));
        let mut changed = None;
        if self.clearance {
            let flank = self.contact.flank_mode(&a, &b).ok()?;
            if flank != self.flank {
                self.flank = flank;
                changed = Some(self.flank_name());
            }
        }
        if let Some(s) = self.load_sign {
            let e = self.evaluate(ctx).ok()?;
            self.decide_load_direction(&e);
            if e.mesh.friction_load <= -self.load_threshold * (1.0 - 1e-9) {
                self.load_sign = Some(-s);
                changed = Some("load reversed");
            }
        }
        if self.friction.is_some() {
            let e = self.evaluate(ctx).ok()?;
            let (w, forward, backward) = self.friction_terms(&e, ctx);
            if let Some(f) = self.friction.as_mut() {
                if let Some(name) = f.update(w, ctx.lock_moment, forward, backward) {
                    changed = Some(name);
                }
            }
        }
        changed
    }

    fn settle_mode(&mut self, ctx: &ElementContext) -> bool {
        if self.load_sign != Some(LOAD_DIRECTION_UNDECIDED) {
            return false;
        }
        match self.evaluate(ctx) {
            Ok(e) => !self.decide_load_direction(&e),
            Err(_) => true,
        }
    }

    fn mode_name(&self) -> &'static str {
        match self.friction {
            Some(f) if !self.clearance => f.name(),
            _ => self.flank_name(),
        }
    }

    fn can_lock(&self) -> bool {
        self.friction.is_some()
    }

    fn lock(&self) -> Option<(Anchor, Anchor)> {
        self.friction
            .filter(StickSlip::is_stuck)
            .map(|_| (self.anchors[0], self.anchors[1]))
    }
}

impl<F, S, E> GearMesh<F, S, E>
where
    F: FrictionLaw + ?Sized,
    S: StiffnessLaw + ?Sized,
    E: ForcingError + ?Sized,
{
    /// Adds the wrenches on wheels A and B to `loads`.
    fn add_wrenches(&self, [on_a, on_b]: [Wrench; 2], loads: &mut Loads) {
        loads.add(self.anchors[0], on_a.force, on_a.torque);
        loads.add(self.anchors[1], on_b.force, on_b.torque);
    }

    /// Appends the channel values of evaluation `e` (NaN where it failed: `None`) to `out`.
    fn record_evaluation(&self, e: Option<&MeshEvaluation>, out: &mut Vec<f64>) {
        match e {
            Some(e) => {
                let mode = match (self.delegated, self.friction) {
                    (Some(Delegated::Forward), _) => 1.0,
                    (Some(Delegated::Backward), _) => -1.0,
                    (Some(_), _) => 0.0,
                    (None, Some(f)) => f.as_number(),
                    (None, None) => {
                        e.kinematics.sliding_speed.signum()
                            * f64::from(e.kinematics.sliding_speed != 0.0)
                    }
                };
                out.extend([
                    e.normal_force,
                    e.friction_force,
                    e.kinematics.transmission,
                    e.wheel_a.torque,
                    e.wheel_b.torque,
                    e.kinematics.geometry.pressure_angle,
                    e.kinematics.centre_line_angle,
                    e.loss_power,
                    e.damping_power,
                    mode,
                ])
            }
            None => out.extend([f64::NAN; 10]),
        }
        if self.clearance {
            out.push(self.flank.as_number());
        }
    }

    fn flank_name(&self) -> &'static str {
        if !self.clearance {
            return "no clearance";
        }
        match self.flank {
            FlankMode::Separated => "separated",
            FlankMode::Drive => "drive flank",
            FlankMode::Coast => "coast flank",
        }
    }
}
