//! Force elements: everything that acts between bodies without constraining them — gear
//! contacts, spring-dampers, applied loads. An element reads the tree's kinematics, adds
//! wrenches to bodies, and may own a discrete mode with guard functions (hybrid element).

mod applied_load;
mod bearing_friction;
mod flanges;
mod gear_mesh;
mod gear_set;
mod motor;
mod planar_spring_damper;
mod rotational_elasto_backlash;
mod rotational_spring_damper;
mod stick_slip;
mod translational_spring_damper;

pub use applied_load::{Applied, AppliedForce, AppliedTorque, ForceLoad, LoadKind, TorqueLoad};
pub use bearing_friction::BearingFriction;
pub use gear_mesh::GearMesh;
pub use gear_set::GearSet;
pub use motor::Motor;
pub use planar_spring_damper::PlanarSpringDamper;
pub use rotational_elasto_backlash::RotationalElastoBacklash;
pub use rotational_spring_damper::RotationalSpringDamper;
pub use stick_slip::{SlipState, StickSlip};
pub use translational_spring_damper::TranslationalSpringDamper;

use std::fmt::Debug;

use dyn_clone::DynClone;

use nalgebra::{Vector2, Vector3};

use crate::error::{ElementError, ModelError};
use crate::tree::{Anchor, BodyTable, FrameState, Kinematics};

/// A recorded signal: its name (without the element prefix) and unit.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChannelSpec {
    /// Signal name, e.g. `mesh.force`.
    pub name: String,
    /// Unit, e.g. `N`.
    pub unit: &'static str,
}

impl ChannelSpec {
    /// A channel `name [unit]`.
    pub fn new(name: impl Into<String>, unit: &'static str) -> Self {
        Self {
            name: name.into(),
            unit,
        }
    }
}

/// What an element sees at one instant: the time, every body's frame state, the element's
/// own auxiliary states, — for an element that is locked (stuck) — its lock moment, and —
/// while its auxiliary derivatives are evaluated — the bodies' accelerations.
#[derive(Debug, Clone, Copy)]
pub struct ElementContext<'a> {
    /// Simulation time, s.
    pub time: f64,
    /// Kinematics of the tree.
    pub kinematics: &'a Kinematics,
    /// The moment M (N·m) that holds this element's lock, acting −M on the lock's first
    /// anchor and +M on its second; zero when the element is not locked.
    pub lock_moment: f64,
    /// The element's auxiliary states (see [`ForceElement::state_count`]).
    pub state: &'a [f64],
    /// Accelerations (ẍ, ÿ, φ̈) of every body, in `state_derivative` and in the `record` of
    /// an element whose [`ForceElement::records_accelerations`] is true; elsewhere empty (or
    /// not to be relied on).
    pub accelerations: &'a [Vector3<f64>],
}

impl<'a> ElementContext<'a> {
    /// A context at time `t` with no lock moment, states or accelerations.
    pub fn new(time: f64, kinematics: &'a Kinematics) -> Self {
        Self {
            time,
            kinematics,
            lock_moment: 0.0,
            state: &[],
            accelerations: &[],
        }
    }

    /// Frame state of an anchor.
    #[inline]
    pub fn frame(&self, anchor: Anchor) -> FrameState {
        self.kinematics.frame(anchor)
    }

    /// The rotation of anchor `of` relative to anchor `against`: (φ_of − φ_against,
    /// ω_of − ω_against), rad and rad/s.
    pub fn relative_rotation(&self, of: Anchor, against: Anchor) -> (f64, f64) {
        let (a, b) = (self.frame(of), self.frame(against));
        (a.angle - b.angle, a.angular_velocity - b.angular_velocity)
    }

    /// Acceleration (ẍ, ÿ, φ̈) of an anchor, when available (the housing does not move).
    pub fn acceleration(&self, anchor: Anchor) -> Vector3<f64> {
        match anchor {
            Anchor::Housing => Vector3::zeros(),
            Anchor::Body(i) => self
                .accelerations
                .get(i)
                .copied()
                .unwrap_or_else(Vector3::zeros),
        }
    }
}

/// Accumulates the wrenches (force at the frame origin, torque) that elements apply to bodies.
#[derive(Debug, Clone)]
pub struct Loads {
    forces: Vec<Vector2<f64>>,
    torques: Vec<f64>,
}

impl Loads {
    pub(crate) fn new(bodies: usize) -> Self {
        Self {
            forces: vec![Vector2::zeros(); bodies],
            torques: vec![0.0; bodies],
        }
    }

    pub(crate) fn clear(&mut self) {
        self.forces.iter_mut().for_each(|f| *f = Vector2::zeros());
        self.torques.iter_mut().for_each(|t| *t = 0.0);
    }

    /// Every force and torque is finite (no NaN, no infinity).
    pub(crate) fn is_finite(&self) -> bool {
        self.forces
            .iter()
            .all(|f| f.x.is_finite() && f.y.is_finite())
            && self.torques.iter().all(|t| t.is_finite())
    }

    /// Adds a force at the frame origin and a torque to `anchor` (ignored for the housing).
    #[inline]
    pub fn add(&mut self, anchor: Anchor, force: Vector2<f64>, torque: f64) {
        if let Anchor::Body(i) = anchor {
            self.forces[i] += force;
            self.torques[i] += torque;
        }
    }

    /// Adds a force acting at world point `point` of the body (its moment about the origin too).
    pub fn add_at_point(
        &mut self,
        anchor: Anchor,
        frame: &FrameState,
        point: Vector2<f64>,
        force: Vector2<f64>,
    ) {
        let r = point - frame.position;
        self.add(anchor, force, r.x * force.y - r.y * force.x);
    }

    /// Total force on body `i`, N.
    pub fn force(&self, i: usize) -> Vector2<f64> {
        self.forces[i]
    }

    /// Total torque on body `i`, N·m.
    pub fn torque(&self, i: usize) -> f64 {
        self.torques[i]
    }

    /// Every body's total force and torque, by body index (what the tree projects onto its
    /// rates).
    pub(crate) fn wrenches(&self) -> (&[Vector2<f64>], &[f64]) {
        (&self.forces, &self.torques)
    }
}

/// A force element of a planar model.
///
/// `apply` runs inside the ODE right-hand side: it must not allocate. Discrete modes change
/// only in `update_mode`, called at located events (sign changes of `guards`). Elements are
/// cloneable (`#[derive(Clone)]` suffices), so a model can be copied with its modes — an
/// operating point for linearisation, an FMU state.
pub trait ForceElement: DynClone + Debug + Send + Sync {
    /// The element's unique name (prefix of its channels).
    fn name(&self) -> &str;

    /// Resolves the body names the element refers to. The bodies resolved here are the only
    /// ones the element may read (frames, accelerations) and load: the Jacobian's sparsity
    /// pattern is built from them ([`crate::JacobianPattern`]).
    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError>;

    /// Called once before the run: `reference` is the configuration with every joint
    /// coordinate zero (where meshes are assembled), `initial` the initial state.
    fn prepare(
        &mut self,
        _reference: &ElementContext,
        _initial: &ElementContext,
    ) -> Result<(), ModelError> {
        Ok(())
    }

    /// Adds the element's wrenches to `loads`.
    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError>;

    /// [`ForceElement::apply`] while a sample is taken, and — where the element's channels
    /// need nothing that only the solve of the equations of motion gives (its lock moment,
    /// the accelerations) — its [`ForceElement::record`] values from the same evaluation,
    /// appended to `out`: returns whether it recorded. The sample then takes them instead of
    /// calling `record` after the solve; they must be the values `record` would write. The
    /// default applies and records nothing (`record` is called, which is always right).
    fn apply_and_record(
        &self,
        ctx: &ElementContext,
        loads: &mut Loads,
        _out: &mut Vec<f64>,
    ) -> Result<bool, ElementError> {
        self.apply(ctx, loads).map(|()| false)
    }

    /// Channels the element records, in the order `record` writes them.
    fn channels(&self) -> Vec<ChannelSpec> {
        vec![]
    }

    /// Appends the values of `channels()` at this instant. `ctx.accelerations` holds the
    /// bodies' accelerations only where [`ForceElement::records_accelerations`] says the
    /// element reads them; `ctx.lock_moment` is zero unless the element is locked.
    fn record(&self, _ctx: &ElementContext, _out: &mut Vec<f64>) {}

    /// Whether [`ForceElement::record`] reads `ctx.accelerations` (a vehicle's acceleration
    /// channels do). A sample of such an element solves the equations of motion; a sample of
    /// elements that do not, none of them locked, and of no bearing force, only updates the
    /// kinematics (docs/decisions.md §39). Default: false.
    fn records_accelerations(&self) -> bool {
        false
    }

    /// Number of guard functions (root functions) of the element.
    fn guard_count(&self) -> usize {
        0
    }

    /// Writes the guard values; an event is located where one changes sign.
    fn guards(&self, _ctx: &ElementContext, _out: &mut [f64]) {}

    /// Sets the mode implied by the state after an event; returns the new mode's name when
    /// it changed.
    fn update_mode(&mut self, _ctx: &ElementContext) -> Option<&'static str> {
        None
    }

    /// After an accepted step: settles a mode the state has made definite where the switch
    /// changes none of the element's wrenches (no event, no restart: a stiction mesh that
    /// started unloaded takes the direction of its first load). Returns whether a mode is
    /// still open; the driver stops asking once no element has one. None by default.
    fn settle_mode(&mut self, _ctx: &ElementContext) -> bool {
        false
    }

    /// The current mode in words (for error messages); `-` for elements without modes.
    fn mode_name(&self) -> &'static str {
        "-"
    }

    /// Number of auxiliary first-order states the element owns (motor lags, suspension
    /// states, …); they are integrated with the mechanics and handed back in `ctx.state`.
    fn state_count(&self) -> usize {
        0
    }

    /// Writes the initial values of the auxiliary states.
    fn initial_state(&self, _out: &mut [f64]) {}

    /// Writes the derivatives of the auxiliary states; `ctx.accelerations` holds the bodies'
    /// accelerations of this instant.
    fn state_derivative(&self, _ctx: &ElementContext, _out: &mut [f64]) {}

    /// Whether the element can ever lock a relative rotation (stiction); sizes work space.
    fn can_lock(&self) -> bool {
        false
    }

    /// The relative rotation the element holds locked now (a stuck friction element): the
    /// angular acceleration of anchor `a` relative to anchor `b` is held at zero by a moment
    /// solved together with the accelerations and handed back as `ctx.lock_moment`.
    fn lock(&self) -> Option<(Anchor, Anchor)> {
        None
    }

    /// Times at which the element's inputs jump (restart points for the integrator).
    fn breakpoints(&self) -> Vec<f64> {
        vec![]
    }

    /// The element's inputs: offsets added to its signals, which a linearisation perturbs
    /// (the B matrix) and a co-simulation master sets. None by default.
    fn inputs(&self) -> Vec<ChannelSpec> {
        vec![]
    }

    /// Sets input `index` (of [`ForceElement::inputs`]) to `value` in its unit.
    fn set_input(&mut self, _index: usize, _value: f64) {}

    /// The excitation frequencies (Hz) the element imposes at this instant, appended to `out`
    /// as (name, frequency): a gear mesh gives its tooth-mesh frequency and the first two
    /// rotation orders of both wheels (a Campbell diagram overlays them on the modes).
    fn excitations(&self, _ctx: &ElementContext, _out: &mut Vec<(String, f64)>) {}
}

dyn_clone::clone_trait_object!(ForceElement);
