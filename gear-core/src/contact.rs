//! The planar gear contact: forces and torques on both wheels (F_xA, F_yA, τ_A, F_xB, F_yB,
//! τ_B) from the stiffness, friction and forcing-error laws (paper Fig. 2).
//!
//! Generic over its three laws: `GearContact<Din3990, Linear, NoError>` dispatches statically,
//! `GearContact` (the defaults, `dyn` laws) is what a scenario file builds. Both run the same code.

use nalgebra::Vector2;

use crate::backlash::{self, FlankMode};
use crate::error::GearError;
use crate::kinematics::{AssembledPlacement, MeshKinematics, WheelState};
use crate::laws::{Compression, ForcingError, ForcingValue, FrictionLaw, MeshState, StiffnessLaw};
use crate::pair::PairGeometry;
use crate::parameter::require_non_negative;

/// Force and torque on one wheel centre, world frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Wrench {
    /// Force on the wheel centre, N.
    pub force: Vector2<f64>,
    /// Torque about the wheel centre, N·m.
    pub torque: f64,
}

/// How the tooth friction acts at this instant (the friction state of the mesh element).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum FrictionMode {
    /// Event-free friction: the law's sliding force with the sign of the sliding speed (zero at
    /// zero speed), no stick-slip state machine (laws without stiction).
    #[default]
    EventFree,
    /// Sliding forwards (ω_A − ω_B > 0): the law's sliding force, opposing forward motion.
    Forward,
    /// Sliding backwards (ω_A − ω_B < 0).
    Backward,
    /// Stuck: the friction moment M (N·m) is the constraint moment holding ω_A − ω_B, acting
    /// −M on wheel A and +M on wheel B (positive M resists forward motion).
    Stuck(f64),
}

/// The overlap of the flanks, in base pitches, below which an assembled mesh is taken as
/// fitting (rounding of the wheel positions); a larger overlap is a [`GearError::Misfit`].
pub const ASSEMBLY_TOLERANCE: f64 = 1e-9;

/// Load scale F_s = 100 N below which event-free friction sees a smoothed load magnitude:
/// s·F with s = tanh(F/F_s) instead of |F|, so friction ∝ load has no kink at a load reversal.
/// Above 2 F_s the load is |F| within 4 % (within 1e-9 above 11 F_s); below, the friction is
/// underestimated. Why 100 N: docs/decisions.md §13.
pub const EVENT_FREE_LOAD_SMOOTHING: f64 = 100.0;

/// The load direction of a mesh with stiction that starts without load (|F| below its
/// hysteresis F_hys): until its load first reaches [`LOAD_DECISION`] the friction sees the
/// soft sign s = tanh(F/F_u) (F_u = [`UNDECIDED_LOAD_SCALE`]), so s·F ≥ 0 — it never acts
/// with a negative load — and smooth through zero; the direction is then taken from that load
/// without an event (s = ±1 there to 6e-10: the forces do not change). A mesh that starts
/// unloaded and is loaded backwards thus needs no load-reversal event.
pub const LOAD_DIRECTION_UNDECIDED: f64 = 0.0;

/// The load scale F_u = 1 N of an undecided load direction (s = tanh(F/F_u)): ten times the
/// default hysteresis F_hys, so that the soft sign's curvature is not crossed by the Newton
/// corrections of a nearly unloaded stiff mesh (decisions §41).
pub const UNDECIDED_LOAD_SCALE: f64 = 1.0;

/// The load |F| = 11 F_u (11 N) at which an undecided load direction is decided: tanh(11) =
/// 1 − 5.6e-10.
pub const LOAD_DECISION: f64 = 11.0 * UNDECIDED_LOAD_SCALE;

/// The discrete state of a mesh, kept by the element and changed only at events.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshModes {
    /// Flank in contact (meaningful with clearance).
    pub flank: FlankMode,
    /// How the friction acts.
    pub friction: FrictionMode,
    /// Load direction s (±1) the friction sees the load with in the Forward / Stuck / Backward
    /// modes (see `MeshState::friction_load`), or [`LOAD_DIRECTION_UNDECIDED`] while the mesh
    /// has not been loaded yet (s = tanh(F/F_u)); the `EventFree` mode uses tanh(F/F_s)
    /// ([`EVENT_FREE_LOAD_SMOOTHING`]).
    pub load_sign: f64,
}

impl Default for MeshModes {
    fn default() -> Self {
        Self {
            flank: FlankMode::Drive,
            friction: FrictionMode::EventFree,
            load_sign: 1.0,
        }
    }
}

/// Everything the contact computes at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshEvaluation {
    /// Kinematics including the forcing error in `transmission`.
    pub kinematics: MeshKinematics,
    /// Forcing distance Δ_AB,0 included in the transmission coordinate, m.
    pub forcing_distance: f64,
    /// Half clearance per flank h, m (≤ 0: no clearance).
    pub clearance: f64,
    /// Signed normal force F, N: positive on the drive flank, negative on the coast flank.
    pub normal_force: f64,
    /// Signed friction force F_t, N (positive resists forward relative motion ω_A − ω_B > 0).
    pub friction_force: f64,
    /// The state the friction law saw (forces, speeds, geometry).
    pub mesh: MeshState,
    /// Force and torque on wheel A.
    pub wheel_a: Wrench,
    /// Force and torque on wheel B.
    pub wheel_b: Wrench,
    /// Friction loss power F_t v_g ≥ 0, W.
    pub loss_power: f64,
    /// Power dissipated by the mesh damping, (F_n − F_elastic) dδ/dt, W.
    pub damping_power: f64,
}

impl MeshEvaluation {
    /// The friction moment M = F_f · l_f (N·m): the friction force times the mesh's friction
    /// lever, acting −M on wheel A and +M on wheel B (positive M resists forward motion);
    /// in the stuck state the moment [`FrictionMode::Stuck`] was given.
    pub fn friction_moment(&self) -> f64 {
        self.friction_force * self.kinematics.geometry.friction_lever
    }

    /// Unit direction of the line of action of the loaded flank (direction of the force on B).
    pub fn line_of_action(&self) -> Vector2<f64> {
        let f = self.wheel_b.force;
        let n = f.norm();
        if n > 0.0 {
            f / n
        } else {
            Vector2::zeros()
        }
    }
}

/// A gear contact between wheel A and wheel B: a force element, never a constraint.
#[derive(Debug)]
pub struct GearContact<F = dyn FrictionLaw, S = dyn StiffnessLaw, E = dyn ForcingError>
where
    F: FrictionLaw + ?Sized,
    S: StiffnessLaw + ?Sized,
    E: ForcingError + ?Sized,
{
    pair: PairGeometry,
    backlash: f64,
    friction: Box<F>,
    stiffness: Box<S>,
    forcing: Box<E>,
    assembly_offset: f64,
    clearance: bool,
    /// The assembled placement (centre line and working geometry): reused by every evaluation
    /// at exactly that centre vector or distance (wheels on fixed axes, planets on a carrier),
    /// computed afresh at any other.
    assembled_placement: Option<AssembledPlacement>,
}

/// Cloneable for boxed trait objects and concrete laws alike (the laws are `DynClone`).
impl<F, S, E> Clone for GearContact<F, S, E>
where
    F: FrictionLaw + ?Sized,
    S: StiffnessLaw + ?Sized,
    E: ForcingError + ?Sized,
    Box<F>: Clone,
    Box<S>: Clone,
    Box<E>: Clone,
{
    fn clone(&self) -> Self {
        Self {
            pair: self.pair.clone(),
            backlash: self.backlash,
            friction: self.friction.clone(),
            stiffness: self.stiffness.clone(),
            forcing: self.forcing.clone(),
            assembly_offset: self.assembly_offset,
            clearance: self.clearance,
            assembled_placement: self.assembled_placement,
        }
    }
}

impl<F, S, E> GearContact<F, S, E>
where
    F: FrictionLaw + ?Sized,
    S: StiffnessLaw + ?Sized,
    E: ForcingError + ?Sized,
{
    /// A backlash-free contact assembled at ξ = 0 for wheels at their reference angles.
    pub fn new(pair: PairGeometry, friction: Box<F>, stiffness: Box<S>, forcing: Box<E>) -> Self {
        Self {
            pair,
            backlash: 0.0,
            friction,
            stiffness,
            forcing,
            assembly_offset: 0.0,
            clearance: false,
            assembled_placement: None,
        }
    }

    /// Sets the total backlash along the line of action (m, ≥ 0), split equally over the flanks.
    /// A backlash below [`BACKLASH_RESOLUTION`](crate::BACKLASH_RESOLUTION) (1 µm) is none: the
    /// mesh stays backlash-free (bilateral, no flank events).
    pub fn with_backlash(mut self, backlash: f64) -> Result<Self, GearError> {
        require_non_negative("backlash", backlash)?;
        self.backlash = if backlash < crate::bounds::BACKLASH_RESOLUTION {
            0.0
        } else {
            backlash
        };
        self.clearance = self.backlash > 0.0;
        Ok(self)
    }

    /// Declares the configuration in which the mesh is assembled without deformation. A mesh
    /// assembled at a centre distance other than the nominal one has clearance (flank modes).
    pub fn assemble_at(&mut self, a: &WheelState, b: &WheelState) -> Result<(), GearError> {
        let centre = b.position - a.position;
        let d = centre.norm();
        let g = self.pair.at_centre_distance(d)?;
        let misfit = |reason: String| GearError::Misfit {
            distance: d,
            nominal: self.pair.nominal_centre_distance,
            reason,
        };
        // A negative clearance is an overlap of the flanks in the assembled state.
        if g.geometric_clearance < -ASSEMBLY_TOLERANCE * self.pair.base_pitch {
            return Err(misfit(format!(
                "the teeth would overlap by {:.3e} m per flank",
                -g.geometric_clearance
            )));
        }
        if g.transverse_contact_ratio < 1.0 {
            return Err(misfit(format!(
                "the transverse contact ratio there is {:.3} < 1 (no continuous contact)",
                g.transverse_contact_ratio
            )));
        }
        self.assembly_offset = MeshKinematics::raw_transmission(&self.pair, a, b);
        self.clearance = self.backlash > 0.0 || g.geometric_clearance > 1e-9 * self.pair.base_pitch;
        self.assembled_placement = Some(AssembledPlacement::new(centre, g));
        Ok(())
    }

    /// Validates the three laws (errors name the field and the value).
    pub fn validate(&self) -> Result<(), GearError> {
        self.friction.validate()?;
        self.stiffness.validate()?;
        self.stiffness.validate_for(&self.pair.constants)?;
        self.forcing.validate()
    }

    /// The pair geometry.
    pub fn pair(&self) -> &PairGeometry {
        &self.pair
    }

    /// Total backlash, m.
    pub fn backlash(&self) -> f64 {
        self.backlash
    }

    /// Whether the flanks can separate (backlash, or assembled at a centre distance opened
    /// past a₀), so the contact has flank modes and events. Without clearance both flanks
    /// stay in contact: the mesh acts as a spring-damper through zero.
    pub fn has_clearance(&self) -> bool {
        self.clearance
    }

    /// The flank mode implied by the current state (used after located events).
    pub fn flank_mode(&self, a: &WheelState, b: &WheelState) -> Result<FlankMode, GearError> {
        let (kin, forcing) = self.kinematics(a, b)?;
        Ok(backlash::flank_mode(
            kin.transmission + forcing,
            kin.transmission_rate,
            self.clearance_of(&kin),
        ))
    }

    /// Guard functions whose sign changes are the contact/separation events: ξ − h and ξ + h.
    pub fn guards(&self, eval: &MeshEvaluation) -> [f64; 2] {
        backlash::guards(eval.kinematics.transmission, eval.clearance)
    }

    fn clearance_of(&self, kin: &MeshKinematics) -> f64 {
        0.5 * self.backlash + kin.geometry.geometric_clearance
    }

    fn kinematics(
        &self,
        a: &WheelState,
        b: &WheelState,
    ) -> Result<(MeshKinematics, f64), GearError> {
        let kin = MeshKinematics::with_known_placement(
            &self.pair,
            a,
            b,
            self.assembly_offset,
            self.assembled_placement.as_ref(),
        )?;
        let f = self
            .forcing
            .evaluate(kin.angle_a, kin.angle_b, &self.pair.constants);
        Ok((kin, f.distance))
    }

    /// The largest friction force (N) the stuck mesh holds against motion in `direction`,
    /// with the true load |F| and driving wheel (not the hysteresis load direction: limits are
    /// only compared at guards, where a kink does no harm); `None` without stiction.
    pub fn static_force(&self, eval: &MeshEvaluation, direction: f64) -> Option<f64> {
        let mut mesh = eval.mesh;
        mesh.load_sign = if mesh.flank_force < 0.0 { -1.0 } else { 1.0 };
        mesh.friction_load = mesh.flank_force.abs();
        self.friction.static_force(&mesh, direction)
    }

    /// Whether the friction law has stiction (runs the Forward / Stuck / Backward machine).
    pub fn has_stiction(&self, eval: &MeshEvaluation) -> bool {
        self.static_force(eval, 1.0).is_some()
    }

    /// What the guards of a mesh read at one instant in the discrete state `modes`, to the
    /// bit as [`GearContact::evaluate`] gives them, without the friction law and the wrenches:
    /// the clearance guards from the kinematics alone, and — with `with_load` — the friction
    /// load s·F, which takes the stiffness law too.
    pub fn guard_values(
        &self,
        a: &WheelState,
        b: &WheelState,
        modes: MeshModes,
        with_load: bool,
    ) -> Result<GuardValues, GearError> {
        if with_load {
            let loaded = self.loaded_flank(a, b, modes.flank)?;
            Ok(GuardValues {
                clearance: backlash::guards(loaded.kinematics.transmission, loaded.clearance),
                friction_load: Some(load_sign(modes, loaded.normal_force) * loaded.normal_force),
            })
        } else {
            let (kin, forcing) = self.kinematics(a, b)?;
            Ok(GuardValues {
                clearance: backlash::guards(kin.transmission + forcing, self.clearance_of(&kin)),
                friction_load: None,
            })
        }
    }

    /// The kinematics with the forcing error applied, and the normal force of the flank
    /// `flank`: the part of [`GearContact::evaluate`] that the friction does not change.
    /// Inlined: returned by value, its 400 bytes would be copied on every evaluation.
    #[inline(always)]
    fn loaded_flank(
        &self,
        a: &WheelState,
        b: &WheelState,
        flank: FlankMode,
    ) -> Result<LoadedFlank, GearError> {
        let mut kin = MeshKinematics::with_known_placement(
            &self.pair,
            a,
            b,
            self.assembly_offset,
            self.assembled_placement.as_ref(),
        )?;
        let g = kin.geometry;
        let forcing = self
            .forcing
            .evaluate(kin.angle_a, kin.angle_b, &self.pair.constants);
        kin.transmission += forcing.distance;
        kin.transmission_rate += forcing.d_angle_a * kin.rate_a + forcing.d_angle_b * kin.rate_b;
        let (xi, xi_rate) = (kin.transmission, kin.transmission_rate);
        let clearance = self.clearance_of(&kin);
        let compression = |deformation: f64, rate: f64| Compression {
            deformation,
            rate,
            angle_a: kin.angle_a,
            angle_b: kin.angle_b,
            pair: self.pair.constants,
            geometry: g,
        };
        // (F, dissipated power (F_n − F_elastic) dδ/dt of the damping).
        let (normal_force, damping_power) = if self.clearance {
            let clearance_rate = g.clearance_slope * kin.centre_distance_rate;
            backlash::dead_zone_force(flank, xi, xi_rate, clearance, clearance_rate, |d, r| {
                self.stiffness.force(&compression(d, r))
            })
        } else {
            backlash::bilateral_force(xi, xi_rate, |d, r| self.stiffness.force(&compression(d, r)))
        };
        Ok(LoadedFlank {
            kinematics: kin,
            forcing,
            clearance,
            normal_force,
            damping_power,
        })
    }

    /// The wrenches on wheels A and B at one instant, in the discrete state `modes`: those of
    /// [`GearContact::evaluate`] to the bit, without the rest of the evaluation (what a
    /// simulation's right-hand side asks).
    pub fn wrenches(
        &self,
        a: &WheelState,
        b: &WheelState,
        modes: MeshModes,
    ) -> Result<[Wrench; 2], GearError> {
        self.evaluate(a, b, modes).map(|e| [e.wheel_a, e.wheel_b])
    }

    /// Forces, torques and mesh quantities at one instant, in the discrete state `modes`.
    /// Inlined into its callers, so that one which reads a part of it (as
    /// [`GearContact::wrenches`] does) computes and copies that part alone.
    #[inline(always)]
    pub fn evaluate(
        &self,
        a: &WheelState,
        b: &WheelState,
        modes: MeshModes,
    ) -> Result<MeshEvaluation, GearError> {
        let friction = modes.friction;
        let LoadedFlank {
            kinematics: kin,
            forcing,
            clearance,
            normal_force,
            damping_power,
        } = self.loaded_flank(a, b, modes.flank)?;
        let g = kin.geometry;
        let r_a = self.pair.wheel_a.base_radius + forcing.d_angle_a;
        let r_b = self.pair.kind.sign() * self.pair.wheel_b.base_radius + forcing.d_angle_b;
        let load_sign = load_sign(modes, normal_force);
        let state = MeshState {
            flank_force: normal_force,
            friction_load: load_sign * normal_force,
            load_sign,
            pitch_line_speed: kin.pitch_line_speed,
            sliding_speed: kin.sliding_speed,
            direction: match friction {
                FrictionMode::Forward => 1.0,
                FrictionMode::Backward => -1.0,
                _ if kin.sliding_speed < 0.0 => -1.0,
                _ => 1.0,
            },
            sum_velocity: kin.sum_velocity,
            speed_a: kin.rate_a,
            speed_b: kin.rate_b,
            pair: self.pair.constants,
            geometry: g,
        };
        let lever = g.friction_lever;
        let friction_moment = match friction {
            FrictionMode::EventFree if kin.sliding_speed == 0.0 => 0.0,
            FrictionMode::EventFree => {
                self.friction.sliding_force(&state) * kin.sliding_speed.signum() * lever
            }
            FrictionMode::Forward => self.friction.sliding_force(&state) * lever,
            FrictionMode::Backward => -self.friction.sliding_force(&state) * lever,
            FrictionMode::Stuck(moment) => moment,
        };
        let friction_force = friction_moment / lever;
        let (e, distance) = (kin.centre_line, g.centre_distance);
        let normal = Vector2::new(-e.y, e.x);
        let k = self.pair.kind.sign();
        let (sin_w, cos_w) = (g.sin_pressure_angle, g.cos_pressure_angle);
        // F_B = F (k cos α_w + (∂Δ₀/∂φ_A + ∂Δ₀/∂φ_B)/a) e⊥ + |F| k sin α_w e (docs/conventions.md).
        let d_sum = forcing.d_angle_a + forcing.d_angle_b;
        let force_b = normal * (normal_force * (k * cos_w + d_sum / distance))
            + e * (normal_force.abs() * k * sin_w);
        Ok(MeshEvaluation {
            forcing_distance: forcing.distance,
            clearance,
            normal_force,
            friction_force,
            mesh: state,
            wheel_a: Wrench {
                force: -force_b,
                torque: -normal_force * r_a - friction_moment,
            },
            wheel_b: Wrench {
                force: force_b,
                torque: -normal_force * r_b + friction_moment,
            },
            loss_power: friction_force * kin.sliding_speed,
            damping_power,
            kinematics: kin,
        })
    }
}

/// What a mesh's guards read ([`GearContact::guard_values`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GuardValues {
    /// ξ − h and ξ + h (m): their sign changes are the contact and separation events of a
    /// contact with clearance ([`GearContact::guards`]).
    pub clearance: [f64; 2],
    /// The load s·F (N) the friction sees (`mesh.friction_load` of an evaluation), where asked
    /// for.
    pub friction_load: Option<f64>,
}

/// A contact's kinematics (forcing error applied), clearance h (m), normal force F (N) and
/// damping power (W) at one instant: what [`GearContact::evaluate`] builds on.
struct LoadedFlank {
    kinematics: MeshKinematics,
    forcing: ForcingValue,
    clearance: f64,
    normal_force: f64,
    damping_power: f64,
}

/// The load direction s the friction sees the normal force F with. Event-free friction sees
/// the load |F| smoothed within ±F_s of a reversal (s = tanh(F/F_s), so s·F has no kink);
/// the state machine's modes see the load direction of `modes` (s·F, linear through a
/// reversal), tanh(F/F_u) while it is undecided.
fn load_sign(modes: MeshModes, normal_force: f64) -> f64 {
    match modes.friction {
        FrictionMode::EventFree => (normal_force / EVENT_FREE_LOAD_SMOOTHING).tanh(),
        _ if modes.load_sign == LOAD_DIRECTION_UNDECIDED => {
            (normal_force / UNDECIDED_LOAD_SCALE).tanh()
        }
        _ => modes.load_sign,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::laws::{Compression, ForcingValue, MeshState, StiffnessParts};
    use crate::wheel::WheelParameters;

    const MODES: MeshModes = MeshModes {
        flank: FlankMode::Drive,
        friction: FrictionMode::EventFree,
        load_sign: 1.0,
    };
    use approx::assert_relative_eq;
    use serde::{Deserialize, Serialize};

    #[derive(Debug, Clone, Serialize, Deserialize)]
    struct Spring(f64);
    #[typetag::serde(name = "test_spring")]
    impl StiffnessLaw for Spring {
        fn force(&self, c: &Compression) -> StiffnessParts {
            StiffnessParts {
                elastic: self.0 * c.deformation,
                damping: 0.0,
            }
        }
    }
    #[derive(Debug, Clone, Serialize, Deserialize)]
    struct Mu(f64);
    #[typetag::serde(name = "test_mu")]
    impl FrictionLaw for Mu {
        fn sliding_force(&self, m: &MeshState) -> f64 {
            self.0 * m.friction_load
        }
    }
    #[derive(Debug, Clone, Serialize, Deserialize)]
    struct Wobble;
    #[typetag::serde(name = "test_wobble")]
    impl ForcingError for Wobble {
        fn evaluate(&self, a: f64, _b: f64, _pair: &crate::pair::PairConstants) -> ForcingValue {
            ForcingValue {
                distance: 1e-5 * a.sin(),
                d_angle_a: 1e-5 * a.cos(),
                d_angle_b: 0.0,
            }
        }
    }

    #[derive(Debug, Clone, Serialize, Deserialize)]
    struct Perfect;
    #[typetag::serde(name = "test_perfect")]
    impl ForcingError for Perfect {
        fn evaluate(&self, _a: f64, _b: f64, _pair: &crate::pair::PairConstants) -> ForcingValue {
            ForcingValue::default()
        }
    }

    fn contact(internal: bool, mu: f64) -> GearContact<Mu, Spring, dyn ForcingError> {
        contact_with(internal, mu, Box::new(Wobble))
    }

    fn contact_with(
        internal: bool,
        mu: f64,
        forcing: Box<dyn ForcingError>,
    ) -> GearContact<Mu, Spring, dyn ForcingError> {
        let a = WheelParameters::external(18, 2e-3, 0.349, 0.02)
            .build("a")
            .unwrap();
        let b = if internal {
            WheelParameters::internal(60, 2e-3, 0.349, 0.02)
        } else {
            WheelParameters::external(40, 2e-3, 0.349, 0.02)
        }
        .build("b")
        .unwrap();
        GearContact::new(
            PairGeometry::new(a, b).unwrap(),
            Box::new(Mu(mu)),
            Box::new(Spring(1e8)),
            forcing,
        )
    }

    fn wheel(x: f64, y: f64, angle: f64, w: f64, v: [f64; 2]) -> WheelState {
        WheelState {
            position: Vector2::new(x, y),
            angle,
            velocity: Vector2::new(v[0], v[1]),
            angular_velocity: w,
        }
    }

    /// Placement of B relative to A at distance `a`, centre-line angle `theta`.
    fn placed(
        a: f64,
        theta: f64,
        phi_a: f64,
        phi_b: f64,
        internal: bool,
    ) -> (WheelState, WheelState) {
        let (s, c) = theta.sin_cos();
        let sign = if internal { -1.0 } else { 1.0 };
        (
            wheel(0.3, -0.2, phi_a, 3.0, [0.1, 0.2]),
            wheel(
                0.3 + sign * a * c,
                -0.2 + sign * a * s,
                phi_b,
                -1.0,
                [0.4, -0.1],
            ),
        )
    }

    #[test]
    fn forces_are_equal_opposite_and_conserve_angular_momentum() {
        for internal in [false, true] {
            let mut c = contact(internal, 0.05);
            let a0 = c.pair().nominal_centre_distance;
            let (ra, rb) = placed(a0, 0.0, 0.0, 0.0, internal);
            c.assemble_at(&ra, &rb).unwrap();
            let (wa, wb) = placed(a0, 2.5, 0.31, -0.12, internal);
            let e = c.evaluate(&wa, &wb, MODES).unwrap();
            assert!(e.normal_force.abs() > 0.0 && e.friction_force.abs() > 0.0);
            assert_relative_eq!(
                (e.wheel_a.force + e.wheel_b.force).norm(),
                0.0,
                epsilon = 1e-9
            );
            let cross = |p: Vector2<f64>, f: Vector2<f64>| p.x * f.y - p.y * f.x;
            let moment = cross(wa.position, e.wheel_a.force)
                + e.wheel_a.torque
                + cross(wb.position, e.wheel_b.force)
                + e.wheel_b.torque;
            assert!(
                moment.abs() < 1e-9 * e.normal_force.abs(),
                "internal {internal}: {moment}"
            );
        }
    }

    #[derive(Debug, Clone, Serialize, Deserialize)]
    struct Viscoelastic(f64, f64);
    #[typetag::serde(name = "test_viscoelastic")]
    impl StiffnessLaw for Viscoelastic {
        fn force(&self, c: &Compression) -> StiffnessParts {
            StiffnessParts {
                elastic: self.0 * c.deformation,
                damping: self.1 * c.rate,
            }
        }
    }

    /// What a guard reads — ξ ∓ h and s·F — and the wrenches alone are the evaluation's to
    /// the bit: with and without backlash, on either flank and apart, in every friction mode and load direction, with
    /// the wheels moving either way (the damping clip holds the force in some cases).
    #[test]
    fn the_guard_values_and_wrenches_are_the_evaluations_to_the_bit() {
        for internal in [false, true] {
            for backlash in [0.0, 1e-4] {
                let mut c = GearContact::new(
                    contact(internal, 0.05).pair().clone(),
                    Box::new(Mu(0.05)) as Box<dyn FrictionLaw>,
                    Box::new(Viscoelastic(1e8, 1e6)) as Box<dyn StiffnessLaw>,
                    Box::new(Wobble) as Box<dyn ForcingError>,
                );
                if backlash > 0.0 {
                    c = c.with_backlash(backlash).unwrap();
                }
                let a0 = c.pair().nominal_centre_distance;
                let (ra, rb) = placed(a0, 0.0, 0.0, 0.0, internal);
                c.assemble_at(&ra, &rb).unwrap();
                let mut loads = 0;
                for (phi_b, reverse) in [-0.02, -3e-3, -1e-6, 0.0, 1e-6, 3e-3, 0.02]
                    .into_iter()
                    .flat_map(|phi_b| [(phi_b, false), (phi_b, true)])
                {
                    let (mut wa, mut wb) = placed(a0, 0.4, 0.01, phi_b, internal);
                    if reverse {
                        for w in [&mut wa, &mut wb] {
                            w.velocity = -w.velocity;
                            w.angular_velocity = -w.angular_velocity;
                        }
                    }
                    for flank in [FlankMode::Drive, FlankMode::Coast, FlankMode::Separated] {
                        for friction in [
                            FrictionMode::EventFree,
                            FrictionMode::Forward,
                            FrictionMode::Backward,
                            FrictionMode::Stuck(0.3),
                        ] {
                            for load_sign in [1.0, -1.0, LOAD_DIRECTION_UNDECIDED] {
                                let modes = MeshModes {
                                    flank,
                                    friction,
                                    load_sign,
                                };
                                let e = c.evaluate(&wa, &wb, modes).unwrap();
                                let bits = |v: [f64; 2]| v.map(f64::to_bits);
                                for with_load in [false, true] {
                                    let v = c.guard_values(&wa, &wb, modes, with_load).unwrap();
                                    assert_eq!(bits(v.clearance), bits(c.guards(&e)));
                                    assert_eq!(
                                        v.friction_load.map(f64::to_bits),
                                        with_load.then_some(e.mesh.friction_load.to_bits())
                                    );
                                }
                                let wrench_bits =
                                    |w: Wrench| [w.force.x, w.force.y, w.torque].map(f64::to_bits);
                                let [on_a, on_b] = c.wrenches(&wa, &wb, modes).unwrap();
                                assert_eq!(wrench_bits(on_a), wrench_bits(e.wheel_a));
                                assert_eq!(wrench_bits(on_b), wrench_bits(e.wheel_b));
                                loads += usize::from(e.mesh.friction_load != 0.0);
                            }
                        }
                    }
                }
                assert!(
                    loads > 50,
                    "internal {internal}, backlash {backlash}: only {loads} loaded cases"
                );
            }
        }
    }

    /// The elastic wrenches are the negative gradient of V = ½ k ξ² (forcing error included).
    #[test]
    fn torques_and_forces_derive_from_the_mesh_potential() {
        for internal in [false, true] {
            let mut c = contact(internal, 0.0);
            let a0 = c.pair().nominal_centre_distance;
            let (ra, rb) = placed(a0, 0.0, 0.0, 0.0, internal);
            c.assemble_at(&ra, &rb).unwrap();
            let (wa, wb) = placed(a0, 0.7, 0.02, 0.01, internal);
            let energy = |a: &WheelState, b: &WheelState| {
                let e = c.evaluate(a, b, MODES).unwrap();
                0.5 * e.normal_force * e.normal_force / 1e8
            };
            let e = c.evaluate(&wa, &wb, MODES).unwrap();
            let h = 1e-9;
            let grad = |f: &dyn Fn(f64) -> f64| (f(h) - f(-h)) / (2.0 * h);
            let d_phi_a = grad(&|d| {
                energy(
                    &WheelState {
                        angle: wa.angle + d,
                        ..wa
                    },
                    &wb,
                )
            });
            let d_phi_b = grad(&|d| {
                energy(
                    &wa,
                    &WheelState {
                        angle: wb.angle + d,
                        ..wb
                    },
                )
            });
            let d_xb = grad(&|d| {
                energy(
                    &wa,
                    &WheelState {
                        position: wb.position + Vector2::new(d, 0.0),
                        ..wb
                    },
                )
            });
            let d_yb = grad(&|d| {
                energy(
                    &wa,
                    &WheelState {
                        position: wb.position + Vector2::new(0.0, d),
                        ..wb
                    },
                )
            });
            let scale = e.normal_force.abs();
            assert_relative_eq!(e.wheel_a.torque, -d_phi_a, epsilon = 1e-5 * scale);
            assert_relative_eq!(e.wheel_b.torque, -d_phi_b, epsilon = 1e-5 * scale);
            // Radial part: the potential of the backlash-free mesh ignores the clearance change.
            let tangential = Vector2::new(-e.kinematics.centre_line.y, e.kinematics.centre_line.x);
            assert_relative_eq!(
                e.wheel_b.force.dot(&tangential),
                -(Vector2::new(d_xb, d_yb)).dot(&tangential),
                epsilon = 1e-5 * scale
            );
        }
    }

    /// With the centre distance set apart from the nominal one, the line of action makes the
    /// working pressure angle α_w = acos((r_bB ± r_bA)/a) with the centre-line normal.
    #[test]
    fn line_of_action_follows_working_pressure_angle() {
        for internal in [false, true] {
            for stretch in [1.0, 1.004, 1.02] {
                let mut c = contact_with(internal, 0.0, Box::new(Perfect));
                let p = c.pair().clone();
                let a = stretch * p.nominal_centre_distance;
                let (ra, rb) = placed(p.nominal_centre_distance, 0.0, 0.0, 0.0, internal);
                c.assemble_at(&ra, &rb).unwrap();
                // Turn A well into B so the drive flank is loaded despite the opened gap.
                let (wa, wb) = placed(a, 0.0, 0.05, 0.0, internal);
                let e = c.evaluate(&wa, &wb, MODES).unwrap();
                let k = if internal { -1.0 } else { 1.0 };
                let expect = ((p.wheel_b.base_radius + k * p.wheel_a.base_radius) / a).acos();
                let line = e.line_of_action();
                let centre = e.kinematics.centre_line;
                let normal = Vector2::new(-centre.y, centre.x);
                let angle = (k * line.dot(&centre)).atan2(k * line.dot(&normal));
                assert!(
                    (angle - expect).abs() < 1e-9,
                    "internal {internal}, a/a0 {stretch}: {angle} vs {expect}"
                );
            }
        }
    }

    #[test]
    fn friction_dissipates() {
        let mut c = contact(false, 0.08);
        let a0 = c.pair().nominal_centre_distance;
        let (ra, rb) = placed(a0, 0.0, 0.0, 0.0, false);
        c.assemble_at(&ra, &rb).unwrap();
        let (wa, wb) = placed(a0, 0.0, 1e-4, 0.0, false);
        let e = c.evaluate(&wa, &wb, MODES).unwrap();
        let friction_power = -e.friction_force
            * e.kinematics.geometry.friction_lever
            * (wa.angular_velocity - wb.angular_velocity);
        assert!(friction_power < 0.0);
        assert_relative_eq!(-friction_power, e.loss_power, max_relative = 1e-12);
    }
}
