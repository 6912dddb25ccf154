//! The planar gear contact: forces and torques on both wheels (F_xA, F_yA, τ_A, F_xB, F_yB,
//! τ_B) from the stiffness, friction and forcing-error laws (paper Fig. 2).
//!
//! Generic over its three laws: `GearContact<Din3990, Linear, NoError>` dispatches statically,
//! `GearContact` (the defaults, `dyn` laws) is what a scenario file builds. Both run the same code.

use nalgebra::Vector2;

use crate::error::{require_non_negative, GearError};
use crate::kinematics::{MeshKinematics, WheelState};
use crate::laws::{Compression, ForcingError, FrictionLaw, MeshState, StiffnessLaw};
use crate::pair::PairGeometry;

/// Force and torque on one wheel centre, world frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Wrench {
    /// Force on the wheel centre, N.
    pub force: Vector2<f64>,
    /// Torque about the wheel centre, N·m.
    pub torque: f64,
}

/// Which flank pair carries the load, for a contact with clearance (backlash).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FlankMode {
    /// No flank in contact: ξ inside the clearance, the wheels move freely.
    #[default]
    Separated,
    /// Drive flank in contact (ξ above the clearance, A pushes B forwards).
    Drive,
    /// Coast flank in contact (ξ below minus the clearance).
    Coast,
}

impl FlankMode {
    /// −1 coast, 0 separated, +1 drive (for the recorder).
    pub fn as_number(self) -> f64 {
        match self {
            FlankMode::Separated => 0.0,
            FlankMode::Drive => 1.0,
            FlankMode::Coast => -1.0,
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
    /// Signed friction force F_t, N, with the sign of the sliding speed.
    pub friction_force: f64,
    /// Force and torque on wheel A.
    pub wheel_a: Wrench,
    /// Force and torque on wheel B.
    pub wheel_b: Wrench,
    /// Friction loss power F_t v_g ≥ 0, W.
    pub loss_power: f64,
}

impl MeshEvaluation {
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
#[derive(Debug, Clone)]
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
        }
    }

    /// Sets the total backlash along the line of action (m, ≥ 0), split equally over the flanks.
    pub fn with_backlash(mut self, backlash: f64) -> Result<Self, GearError> {
        self.backlash = require_non_negative("backlash", backlash)?;
        Ok(self)
    }

    /// Declares the configuration in which the mesh is assembled without deformation.
    pub fn assemble_at(&mut self, a: &WheelState, b: &WheelState) -> Result<(), GearError> {
        let d = (b.position - a.position).norm();
        self.pair.at_centre_distance(d)?;
        self.assembly_offset = MeshKinematics::raw_transmission(&self.pair, a, b);
        Ok(())
    }

    /// The pair geometry.
    pub fn pair(&self) -> &PairGeometry {
        &self.pair
    }

    /// Total backlash, m.
    pub fn backlash(&self) -> f64 {
        self.backlash
    }

    /// Whether the flanks can separate (backlash, or a centre distance opened past a₀), so
    /// the contact has flank modes and events.
    pub fn has_clearance(&self, geometric_clearance: f64) -> bool {
        self.backlash > 0.0 || geometric_clearance > 1e-15
    }

    /// The flank mode implied by the current state (used after located events).
    pub fn flank_mode(&self, a: &WheelState, b: &WheelState) -> Result<FlankMode, GearError> {
        let (kin, forcing) = self.kinematics(a, b)?;
        let xi = kin.transmission + forcing;
        let h = self.clearance_of(&kin);
        Ok(if xi > h || (xi == h && kin.transmission_rate > 0.0) {
            FlankMode::Drive
        } else if xi < -h || (xi == -h && kin.transmission_rate < 0.0) {
            FlankMode::Coast
        } else {
            FlankMode::Separated
        })
    }

    /// Guard functions whose sign changes are the contact/separation events: ξ − h and ξ + h.
    pub fn guards(&self, eval: &MeshEvaluation) -> [f64; 2] {
        let xi = eval.kinematics.transmission;
        [xi - eval.clearance, xi + eval.clearance]
    }

    fn clearance_of(&self, kin: &MeshKinematics) -> f64 {
        0.5 * self.backlash + kin.geometry.geometric_clearance
    }

    fn kinematics(&self, a: &WheelState, b: &WheelState) -> Result<(MeshKinematics, f64), GearError> {
        let kin = MeshKinematics::new(&self.pair, a, b, self.assembly_offset)?;
        let f = self.forcing.evaluate(kin.angle_a, kin.angle_b);
        Ok((kin, f.distance))
    }

    /// Forces, torques and mesh quantities at one instant; `mode` is the flank mode of a
    /// contact with clearance (ignored without clearance).
    pub fn evaluate(
        &self,
        a: &WheelState,
        b: &WheelState,
        mode: FlankMode,
    ) -> Result<MeshEvaluation, GearError> {
        let mut kin = MeshKinematics::new(&self.pair, a, b, self.assembly_offset)?;
        let g = kin.geometry;
        let forcing = self.forcing.evaluate(kin.angle_a, kin.angle_b);
        kin.transmission += forcing.distance;
        kin.transmission_rate += forcing.d_angle_a * kin.rate_a + forcing.d_angle_b * kin.rate_b;
        let (xi, xi_rate) = (kin.transmission, kin.transmission_rate);
        let clearance = self.clearance_of(&kin);
        let compression = |deformation: f64, rate: f64| Compression {
            deformation,
            rate,
            face_width: self.pair.wheel_a.face_width().min(self.pair.wheel_b.face_width()),
            angle_a: kin.angle_a,
            angle_b: kin.angle_b,
            base_pitch: self.pair.base_pitch,
            geometry: g,
        };
        let normal_force = if self.has_clearance(g.geometric_clearance) {
            // Dead zone ±h in front of the law; damping never pulls (MSL ElastoBacklash).
            let sign = match mode {
                FlankMode::Separated => 0.0,
                FlankMode::Drive => 1.0,
                FlankMode::Coast => -1.0,
            };
            let delta = sign * xi - clearance;
            if sign == 0.0 || delta <= 0.0 {
                0.0
            } else {
                let rate = sign * xi_rate - g.clearance_slope * kin.centre_distance_rate;
                let parts = self.stiffness.force(&compression(delta, rate));
                sign * (parts.elastic + parts.damping.min(parts.elastic)).max(0.0)
            }
        } else {
            // Both flanks in contact: a spring-damper through zero along the loaded flank.
            let sign = if xi >= 0.0 { 1.0 } else { -1.0 };
            let parts = self.stiffness.force(&compression(xi.abs(), sign * xi_rate));
            sign * (parts.elastic + parts.damping)
        };
        let r_a = self.pair.wheel_a.base_radius + forcing.d_angle_a;
        let r_b = self.pair.kind.sign() * self.pair.wheel_b.base_radius + forcing.d_angle_b;
        let state = MeshState {
            normal_force: normal_force.abs(),
            pitch_line_speed: kin.pitch_line_speed,
            sliding_speed: kin.sliding_speed,
            sum_velocity: kin.sum_velocity,
            power_from_a: normal_force * r_a * kin.rate_a,
            face_width: self.pair.wheel_a.face_width().min(self.pair.wheel_b.face_width()),
            ratio: self.pair.ratio(),
            geometry: g,
        };
        let friction_force = if kin.sliding_speed == 0.0 {
            0.0
        } else {
            self.friction.sliding_force(&state) * kin.sliding_speed.signum()
        };
        let (e, distance) = (kin.centre_line, g.centre_distance);
        let normal = Vector2::new(-e.y, e.x);
        let k = self.pair.kind.sign();
        let (sin_w, cos_w) = g.pressure_angle.sin_cos();
        // F_B = F (k cos α_w + (∂Δ₀/∂φ_A + ∂Δ₀/∂φ_B)/a) e⊥ + |F| k sin α_w e (docs/conventions.md).
        let d_sum = forcing.d_angle_a + forcing.d_angle_b;
        let force_b = normal * (normal_force * (k * cos_w + d_sum / distance))
            + e * (normal_force.abs() * k * sin_w);
        let friction_moment = friction_force * g.friction_lever;
        Ok(MeshEvaluation {
            forcing_distance: forcing.distance,
            clearance,
            normal_force,
            friction_force,
            wheel_a: Wrench {
                force: -force_b,
                torque: -normal_force * r_a - friction_moment,
            },
            wheel_b: Wrench {
                force: force_b,
                torque: -normal_force * r_b + friction_moment,
            },
            loss_power: friction_force * kin.sliding_speed,
            kinematics: kin,
        })
    }
}
