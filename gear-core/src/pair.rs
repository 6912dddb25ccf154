//! Geometry of a meshing pair: nominal values from the parameters, and the working values at
//! the *current* centre distance (it moves for planets and under bearing compliance).
//!
//! Formulas: involute geometry and contact ratios after ISO 21771, the loss factor H_V after
//! Ohlendorf (as in Niemann & Winter, Maschinenelemente II), ρ_redC after ISO/TR 13989-2; for
//! the internal pair the signed ISO 21771 convention (z₂ < 0) is written out with `k = −1`.

use crate::error::GearError;
use crate::parameter::InvalidParameter;
use crate::wheel::{Toothing, Wheel};

/// Involute function inv α = tan α − α.
pub fn involute(alpha: f64) -> f64 {
    alpha.tan() - alpha
}

/// Inverse of the involute function on [0, π/2), by Newton iteration (|error| < 1e-15 rad).
pub fn inverse_involute(value: f64) -> f64 {
    // Start from the series inversion α ≈ (3 inv)^(1/3), good for small angles.
    let mut alpha = (3.0 * value.max(0.0)).cbrt().min(1.5);
    for _ in 0..50 {
        let f = involute(alpha) - value;
        let df = alpha.tan().powi(2);
        if df == 0.0 {
            break;
        }
        let step = f / df;
        alpha = (alpha - step).clamp(1e-12, 1.56);
        if step.abs() < 1e-16 {
            break;
        }
    }
    alpha
}

/// Whether the pair is external–external or external pinion in an internal ring.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PairKind {
    /// Two external wheels: they turn in opposite directions.
    External,
    /// Wheel A (external) inside ring B (internal): same direction of rotation.
    Internal,
}

impl PairKind {
    /// +1 for an external pair, −1 for an internal pair (the sign of z_B in ISO 21771).
    pub fn sign(self) -> f64 {
        match self {
            PairKind::External => 1.0,
            PairKind::Internal => -1.0,
        }
    }
}

/// The pair's parameter-only numbers that laws need, in one small copyable value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairConstants {
    /// Teeth of wheel A, z_A.
    pub teeth_a: f64,
    /// Teeth of wheel B, z_B (positive, also for a ring).
    pub teeth_b: f64,
    /// Base radius of wheel A, r_bA, m.
    pub base_radius_a: f64,
    /// Base radius of wheel B, r_bB, m.
    pub base_radius_b: f64,
    /// Transverse base pitch p_b, m.
    pub base_pitch: f64,
    /// Effective face width b = min(b_A, b_B), m.
    pub face_width: f64,
    /// +1 external pair, −1 internal pair.
    pub kind_sign: f64,
    /// Nominal (reference) pressure angle α, rad.
    pub pressure_angle: f64,
}

impl PairConstants {
    /// Ratio u = z_B / z_A.
    pub fn ratio(&self) -> f64 {
        self.teeth_b / self.teeth_a
    }
}

/// Parameter-only geometry of a pair: everything that does not depend on the centre distance.
#[derive(Debug, Clone, PartialEq)]
pub struct PairGeometry {
    /// Wheel A (the pinion of an internal pair).
    pub wheel_a: Wheel,
    /// Wheel B (the ring of an internal pair).
    pub wheel_b: Wheel,
    /// External or internal pair.
    pub kind: PairKind,
    /// Base-radius sum r_bB ± r_bA (+ external, − internal), m; cos α_w = this / a.
    pub base_radius_sum: f64,
    /// Common transverse base pitch p_b, m.
    pub base_pitch: f64,
    /// Working pressure angle at the nominal (backlash-free) centre distance, rad.
    pub nominal_pressure_angle: f64,
    /// Nominal (backlash-free) centre distance a₀ from the profile shifts, m.
    pub nominal_centre_distance: f64,
    /// The numbers laws need (teeth, base radii, base pitch, face width, kind).
    pub constants: PairConstants,
}

impl PairGeometry {
    /// Builds the pair geometry; both wheels must share module and pressure angle, and for an
    /// internal pair wheel B must be the ring.
    pub fn new(wheel_a: Wheel, wheel_b: Wheel) -> Result<Self, GearError> {
        let (pa, pb) = (&wheel_a.parameters, &wheel_b.parameters);
        if (pa.module - pb.module).abs() > 1e-12 * pa.module {
            return Err(GearError::Incompatible {
                reason: format!("modules differ: {} m and {} m", pa.module, pb.module),
            });
        }
        if (pa.pressure_angle - pb.pressure_angle).abs() > 1e-12 {
            return Err(GearError::Incompatible {
                reason: format!(
                    "pressure angles differ: {} rad and {} rad",
                    pa.pressure_angle, pb.pressure_angle
                ),
            });
        }
        let kind = match (pa.toothing, pb.toothing) {
            (Toothing::External, Toothing::External) => PairKind::External,
            (Toothing::External, Toothing::Internal) => PairKind::Internal,
            (Toothing::Internal, _) => {
                return Err(GearError::Incompatible {
                    reason: "wheel A is internal: put the ring as wheel B".into(),
                })
            }
        };
        let k = kind.sign();
        if kind == PairKind::Internal && pb.teeth <= pa.teeth {
            return Err(GearError::Incompatible {
                reason: format!(
                    "ring has {} teeth, not more than the pinion's {}",
                    pb.teeth, pa.teeth
                ),
            });
        }
        let alpha = pa.pressure_angle;
        // inv α_w0 = inv α + 2 tan α (x_A + x_B)/(z_A + z_B), with z_B, x_B signed (ISO 21771).
        let z_sum = wheel_a.teeth() + k * wheel_b.teeth();
        let x_sum = pa.profile_shift + k * pb.profile_shift;
        let inv_w0 = involute(alpha) + 2.0 * alpha.tan() * x_sum / z_sum;
        if inv_w0.is_nan() || inv_w0 <= 0.0 {
            return Err(InvalidParameter::new(
                "profile_shift",
                x_sum,
                "such that the working pressure angle stays positive",
            )
            .into());
        }
        let nominal_pressure_angle = inverse_involute(inv_w0);
        let base_radius_sum = wheel_b.base_radius + k * wheel_a.base_radius;
        let nominal_centre_distance = base_radius_sum / nominal_pressure_angle.cos();
        let constants = PairConstants {
            teeth_a: wheel_a.teeth(),
            teeth_b: wheel_b.teeth(),
            base_radius_a: wheel_a.base_radius,
            base_radius_b: wheel_b.base_radius,
            base_pitch: wheel_a.base_pitch,
            face_width: wheel_a.face_width().min(wheel_b.face_width()),
            kind_sign: k,
            pressure_angle: alpha,
        };
        Ok(Self {
            base_pitch: wheel_a.base_pitch,
            constants,
            wheel_a,
            wheel_b,
            kind,
            base_radius_sum,
            nominal_pressure_angle,
            nominal_centre_distance,
        })
    }

    /// Transmission ratio u = z_B / z_A (positive).
    pub fn ratio(&self) -> f64 {
        self.wheel_b.teeth() / self.wheel_a.teeth()
    }

    /// Working geometry at centre distance `a` (m). Fails when a ≤ r_bB ± r_bA.
    pub fn at_centre_distance(&self, a: f64) -> Result<MeshGeometry, GearError> {
        if !a.is_finite() || a <= self.base_radius_sum {
            return Err(GearError::CentreDistance {
                distance: a,
                limit: self.base_radius_sum,
            });
        }
        let k = self.kind.sign();
        let cos_w = self.base_radius_sum / a;
        let alpha_w = cos_w.acos();
        let sin_w = (1.0 - cos_w * cos_w).sqrt();
        let tan_w = sin_w / cos_w;
        let (ra, rb) = (&self.wheel_a, &self.wheel_b);
        let p_b = self.base_pitch;
        // Lengths of approach/recess on the line of action over p_b (ISO 21771).
        let tip_a = (ra.tip_radius.powi(2) - ra.base_radius.powi(2))
            .max(0.0)
            .sqrt();
        let tip_b = (rb.tip_radius.powi(2) - rb.base_radius.powi(2))
            .max(0.0)
            .sqrt();
        let eps_a = (tip_a - ra.base_radius * tan_w) / p_b;
        let eps_b = k * (tip_b - rb.base_radius * tan_w) / p_b;
        let eps_alpha = eps_a + eps_b;
        let inv_z = 1.0 / ra.teeth() + k / rb.teeth();
        // Ohlendorf loss factor H_V (ε_α < 2), ISO/TR 15144-1 form for ε_α ≥ 2.
        let shape = if eps_alpha < 2.0 {
            1.0 - eps_alpha + eps_a * eps_a + eps_b * eps_b
        } else {
            0.5 * eps_alpha
        };
        let loss_factor = std::f64::consts::PI * inv_z * shape;
        let u = self.ratio();
        let reduced_radius = u / (1.0 + k * u).powi(2) * a * sin_w;
        let clearance =
            k * self.base_radius_sum * ((tan_w - alpha_w) - involute(self.nominal_pressure_angle));
        let (sin_pressure_angle, cos_pressure_angle) = alpha_w.sin_cos();
        Ok(MeshGeometry {
            centre_distance: a,
            pressure_angle: alpha_w,
            sin_pressure_angle,
            cos_pressure_angle,
            transverse_contact_ratio: eps_alpha,
            contact_ratio_a: eps_a,
            contact_ratio_b: eps_b,
            loss_factor,
            reduced_radius,
            friction_lever: 0.5 * p_b * shape,
            working_radius_a: ra.base_radius / cos_w,
            geometric_clearance: clearance,
            clearance_slope: k * sin_w,
        })
    }
}

/// Working geometry of a pair at its current centre distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshGeometry {
    /// Current centre distance a, m.
    pub centre_distance: f64,
    /// Working pressure angle α_w = acos((r_bB ± r_bA)/a), rad.
    pub pressure_angle: f64,
    /// sin α_w, computed once with the geometry (every contact evaluation needs it).
    pub sin_pressure_angle: f64,
    /// cos α_w, computed once with the geometry.
    pub cos_pressure_angle: f64,
    /// Transverse contact ratio ε_α = ε_A + ε_B.
    pub transverse_contact_ratio: f64,
    /// Share ε_A of the contact ratio on wheel A's addendum.
    pub contact_ratio_a: f64,
    /// Share ε_B of the contact ratio on wheel B's addendum.
    pub contact_ratio_b: f64,
    /// Ohlendorf loss factor H_V = π (1/z_A ± 1/z_B)(1 − ε_α + ε_A² + ε_B²).
    pub loss_factor: f64,
    /// Reduced radius of curvature at the pitch point ρ_redC = u/(1 ± u)² a sin α_w, m.
    pub reduced_radius: f64,
    /// Mesh-cycle mean distance of the contact from the pitch point, weighted by load sharing:
    /// ḡ = p_b/2 (1 − ε_α + ε_A² + ε_B²), m. Mean sliding speed = |ω_A − ω_B| ḡ; by
    /// construction ḡ |ω_A − ω_B| = H_V |v_b| (v_b the base-circle speed).
    pub friction_lever: f64,
    /// Working pitch radius of wheel A, r_wA = r_bA / cos α_w, m.
    pub working_radius_a: f64,
    /// Half clearance per flank from the centre distance, ± (r_bB ± r_bA)(inv α_w − inv α_w0), m.
    pub geometric_clearance: f64,
    /// d(clearance)/da = ± sin α_w (+ external: opening the centre distance opens the gap).
    pub clearance_slope: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wheel::WheelParameters;
    use approx::assert_relative_eq;

    fn deg(x: f64) -> f64 {
        x.to_radians()
    }

    /// The worked example of docs/friction.md: z 20/40, m 2 mm, 20°, b 20 mm.
    fn worked_pair() -> PairGeometry {
        let a = WheelParameters::external(20, 2e-3, deg(20.0), 0.02)
            .build("a")
            .unwrap();
        let b = WheelParameters::external(40, 2e-3, deg(20.0), 0.02)
            .build("b")
            .unwrap();
        PairGeometry::new(a, b).unwrap()
    }

    #[test]
    fn worked_example_contact_ratios_and_loss_factor() {
        let p = worked_pair();
        assert_relative_eq!(p.nominal_centre_distance, 0.060, epsilon = 1e-14);
        let g = p.at_centre_distance(0.060).unwrap();
        assert_relative_eq!(g.contact_ratio_a, 0.7784, epsilon = 1e-4);
        assert_relative_eq!(g.contact_ratio_b, 0.8568, epsilon = 1e-4);
        assert_relative_eq!(g.transverse_contact_ratio, 1.6352, epsilon = 1e-4);
        assert_relative_eq!(g.loss_factor, 0.16606, epsilon = 1e-5);
        assert_relative_eq!(g.reduced_radius, 4.5603e-3, epsilon = 1e-7);
        assert_relative_eq!(g.geometric_clearance, 0.0, epsilon = 1e-15);
    }

    #[test]
    fn friction_lever_reproduces_loss_factor() {
        let p = worked_pair();
        let g = p.at_centre_distance(0.060).unwrap();
        let (w_a, w_b) = (1.0, -0.5); // rigid external mesh, ratio 2
        let base_speed = w_a * p.wheel_a.base_radius;
        assert_relative_eq!(
            g.friction_lever * (w_a - w_b),
            g.loss_factor * base_speed,
            epsilon = 1e-15
        );
    }

    #[test]
    fn working_pressure_angle_and_clearance_follow_the_centre_distance() {
        let p = worked_pair();
        let a = 0.0605;
        let g = p.at_centre_distance(a).unwrap();
        let expect = ((p.wheel_a.base_radius + p.wheel_b.base_radius) / a).acos();
        assert_relative_eq!(g.pressure_angle, expect, epsilon = 1e-15);
        // For small moves the flank clearance grows by sin α_w per metre of centre distance.
        let up = p.at_centre_distance(a + 1e-7).unwrap();
        let down = p.at_centre_distance(a - 1e-7).unwrap();
        assert_relative_eq!(
            (up.geometric_clearance - down.geometric_clearance) / 2e-7,
            g.clearance_slope,
            max_relative = 1e-7
        );
        assert!(g.geometric_clearance > 0.0);
    }

    #[test]
    fn internal_pair_has_lower_loss_factor() {
        let planet = WheelParameters::external(18, 2e-3, deg(20.0), 0.02)
            .build("p")
            .unwrap();
        let ring = WheelParameters::internal(60, 2e-3, deg(20.0), 0.02)
            .build("r")
            .unwrap();
        let sun = WheelParameters::external(24, 2e-3, deg(20.0), 0.02)
            .build("s")
            .unwrap();
        let internal = PairGeometry::new(planet.clone(), ring).unwrap();
        assert_relative_eq!(internal.nominal_centre_distance, 0.042, epsilon = 1e-14);
        let gi = internal.at_centre_distance(0.042).unwrap();
        let external = PairGeometry::new(sun, planet).unwrap();
        let ge = external.at_centre_distance(0.042).unwrap();
        assert!(gi.transverse_contact_ratio > 1.0 && gi.transverse_contact_ratio < 2.5);
        assert!(gi.loss_factor > 0.0 && gi.loss_factor < ge.loss_factor);
        // Opening an internal pair closes the gap.
        let g2 = internal.at_centre_distance(0.0421).unwrap();
        assert!(g2.geometric_clearance < 0.0);
    }

    #[test]
    fn too_small_centre_distance_is_an_error() {
        let p = worked_pair();
        let limit = p.wheel_a.base_radius + p.wheel_b.base_radius;
        let e = p.at_centre_distance(0.9 * limit).unwrap_err();
        assert!(matches!(e, GearError::CentreDistance { .. }), "{e}");
        assert!(p.at_centre_distance(f64::NAN).is_err());
    }

    #[test]
    fn incompatible_wheels() {
        let a = WheelParameters::external(20, 2e-3, deg(20.0), 0.02)
            .build("a")
            .unwrap();
        let b = WheelParameters::external(40, 3e-3, deg(20.0), 0.02)
            .build("b")
            .unwrap();
        assert!(PairGeometry::new(a.clone(), b).is_err());
        let r = WheelParameters::internal(60, 2e-3, deg(20.0), 0.02)
            .build("r")
            .unwrap();
        assert!(PairGeometry::new(r, a).is_err());
    }

    #[test]
    fn inverse_involute_round_trips() {
        for d in [5.0, 14.5, 20.0, 25.0, 35.0, 60.0] {
            let a = deg(d);
            assert_relative_eq!(inverse_involute(involute(a)), a, epsilon = 1e-13);
        }
    }
}
