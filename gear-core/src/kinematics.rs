//! Mesh kinematics from the planar motion of the two wheel centres and their rotations.

use nalgebra::Vector2;

use crate::error::GearError;
use crate::pair::{MeshGeometry, PairGeometry};

/// Planar position, angle and velocities of one wheel's centre (world frame, SI units).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelState {
    /// Centre position, m.
    pub position: Vector2<f64>,
    /// Rotation angle φ, rad (counter-clockwise positive).
    pub angle: f64,
    /// Centre velocity, m/s.
    pub velocity: Vector2<f64>,
    /// Angular velocity ω, rad/s.
    pub angular_velocity: f64,
}

impl WheelState {
    /// World position (m) and velocity (m/s) of the point at `local` (m) in this frame:
    /// p = r + R(φ) local, v = ṙ + ω × R(φ) local.
    pub fn point(&self, local: Vector2<f64>) -> (Vector2<f64>, Vector2<f64>) {
        let arm = nalgebra::Rotation2::new(self.angle) * local;
        (
            self.position + arm,
            self.velocity + Vector2::new(-arm.y, arm.x) * self.angular_velocity,
        )
    }
}

/// Kinematic quantities of a mesh at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshKinematics {
    /// Unit vector e from centre A to centre B.
    pub centre_line: Vector2<f64>,
    /// Centre-line angle θ = atan2(e_y, e_x), rad, in (−π, π].
    pub centre_line_angle: f64,
    /// dθ/dt, rad/s (the carrier speed for a planet pair).
    pub centre_line_rate: f64,
    /// da/dt, m/s.
    pub centre_distance_rate: f64,
    /// Transmission coordinate ξ = r_bA(φ_A − θ) ± r_bB(φ_B − θ) − ξ_assembly, reduced to
    /// (−p_b/2, p_b/2], m. Zero in the assembled configuration; positive when A has turned
    /// into B (the drive flank is compressed).
    pub transmission: f64,
    /// dξ/dt, m/s.
    pub transmission_rate: f64,
    /// Wheel A's angle relative to the centre line, φ_A − θ, rad.
    pub angle_a: f64,
    /// Wheel B's angle relative to the centre line, φ_B − θ, rad.
    pub angle_b: f64,
    /// Wheel A's speed relative to the centre line, ω_A − θ̇, rad/s.
    pub rate_a: f64,
    /// Wheel B's speed relative to the centre line, ω_B − θ̇, rad/s.
    pub rate_b: f64,
    /// Pitch-line (rolling) speed v_w = r_wA (ω_A − θ̇), m/s.
    pub pitch_line_speed: f64,
    /// Mean sliding speed v_g = (ω_A − ω_B) ḡ, m/s.
    pub sliding_speed: f64,
    /// Sum velocity at the pitch point v_ΣC = 2 |v_w| sin α_w, m/s.
    pub sum_velocity: f64,
    /// Working geometry at the current centre distance.
    pub geometry: MeshGeometry,
}

/// Where a mesh was assembled: its centre vector B − A, centre line, centre-line angle and
/// working geometry there, which [`MeshKinematics::with_known_placement`] reuses while the
/// wheels keep that placement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AssembledPlacement {
    /// Centre vector B − A, m.
    pub centre: Vector2<f64>,
    /// Unit vector e = (B − A)/|B − A|.
    pub centre_line: Vector2<f64>,
    /// Centre-line angle θ = atan2(e_y, e_x), rad.
    pub centre_line_angle: f64,
    /// Working geometry at the centre distance |B − A|.
    pub geometry: MeshGeometry,
}

impl AssembledPlacement {
    /// The placement of centre vector `centre` (m), whose working geometry is `geometry`.
    pub fn new(centre: Vector2<f64>, geometry: MeshGeometry) -> Self {
        let centre_line = centre / geometry.centre_distance;
        Self {
            centre,
            centre_line,
            centre_line_angle: centre_line.y.atan2(centre_line.x),
            geometry,
        }
    }

    /// Whether `centre` is exactly (to the bit) this placement's centre vector.
    fn is_at(&self, centre: &Vector2<f64>) -> bool {
        self.centre.x.to_bits() == centre.x.to_bits()
            && self.centre.y.to_bits() == centre.y.to_bits()
    }
}

impl MeshKinematics {
    /// Raw transmission coordinate r_bA(φ_A − θ) ± r_bB(φ_B − θ), m, before the assembly offset
    /// and the reduction to one base pitch. Used to capture the assembled configuration.
    pub fn raw_transmission(pair: &PairGeometry, a: &WheelState, b: &WheelState) -> f64 {
        let d = b.position - a.position;
        let theta = d.y.atan2(d.x);
        pair.wheel_a.base_radius * (a.angle - theta)
            + pair.kind.sign() * pair.wheel_b.base_radius * (b.angle - theta)
    }

    /// Computes the mesh kinematics; `assembly_offset` is ξ_raw in the assembled configuration.
    pub fn new(
        pair: &PairGeometry,
        a: &WheelState,
        b: &WheelState,
        assembly_offset: f64,
    ) -> Result<Self, GearError> {
        Self::with_known_placement(pair, a, b, assembly_offset, None)
    }

    /// [`MeshKinematics::new`], taking from `known` what the mesh had where it was assembled:
    /// the working geometry where the centre distance is exactly `known`'s (the same bits: the
    /// geometry is a function of the distance alone), and the centre line and its angle where
    /// the centre vector B − A is exactly `known`'s (wheels on fixed axes) — the same results
    /// as computing them again.
    #[inline]
    pub fn with_known_placement(
        pair: &PairGeometry,
        a: &WheelState,
        b: &WheelState,
        assembly_offset: f64,
        known: Option<&AssembledPlacement>,
    ) -> Result<Self, GearError> {
        let d = b.position - a.position;
        let (distance, e, theta, geometry) = match known {
            Some(k) if k.is_at(&d) => (
                k.geometry.centre_distance,
                k.centre_line,
                k.centre_line_angle,
                k.geometry,
            ),
            _ => {
                let distance = d.norm();
                let geometry = match known {
                    Some(k) if k.geometry.centre_distance.to_bits() == distance.to_bits() => {
                        k.geometry
                    }
                    _ => pair.at_centre_distance(distance)?,
                };
                let e = d / distance;
                (distance, e, e.y.atan2(e.x), geometry)
            }
        };
        let normal = Vector2::new(-e.y, e.x);
        let dv = b.velocity - a.velocity;
        let theta_rate = normal.dot(&dv) / distance;
        let k = pair.kind.sign();
        let (r_a, r_b) = (pair.wheel_a.base_radius, pair.wheel_b.base_radius);
        let (angle_a, angle_b) = (a.angle - theta, b.angle - theta);
        let (rate_a, rate_b) = (
            a.angular_velocity - theta_rate,
            b.angular_velocity - theta_rate,
        );
        let raw = r_a * angle_a + k * r_b * angle_b - assembly_offset;
        let p_b = pair.base_pitch;
        let transmission = raw - p_b * (raw / p_b).round();
        let pitch_line_speed = geometry.working_radius_a * rate_a;
        Ok(Self {
            centre_line: e,
            centre_line_angle: theta,
            centre_line_rate: theta_rate,
            centre_distance_rate: e.dot(&dv),
            transmission,
            transmission_rate: r_a * rate_a + k * r_b * rate_b,
            angle_a,
            angle_b,
            rate_a,
            rate_b,
            pitch_line_speed,
            sliding_speed: (a.angular_velocity - b.angular_velocity) * geometry.friction_lever,
            sum_velocity: 2.0 * pitch_line_speed.abs() * geometry.sin_pressure_angle,
            geometry,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wheel::WheelParameters;
    use approx::assert_relative_eq;

    fn pair() -> PairGeometry {
        let a = WheelParameters::external(20, 2e-3, 0.349, 0.02)
            .build("a")
            .unwrap();
        let b = WheelParameters::external(40, 2e-3, 0.349, 0.02)
            .build("b")
            .unwrap();
        PairGeometry::new(a, b).unwrap()
    }

    fn state(x: f64, y: f64, angle: f64) -> WheelState {
        WheelState {
            position: Vector2::new(x, y),
            angle,
            ..Default::default()
        }
    }

    #[test]
    fn rigid_rotation_of_the_pair_does_not_deform() {
        let p = pair();
        let a = p.nominal_centre_distance;
        let a0 = state(0.0, 0.0, 0.0);
        let b0 = state(a, 0.0, 0.0);
        let off = MeshKinematics::raw_transmission(&p, &a0, &b0);
        // Rotate the whole pair about A's centre by almost π and beyond (wrap of atan2).
        for rot in [0.5, 3.1, 3.2, -3.2, 10.0] {
            let b = state(a * f64::cos(rot), a * f64::sin(rot), rot);
            let k = MeshKinematics::new(&p, &state(0.0, 0.0, rot), &b, off).unwrap();
            assert!(
                k.transmission.abs() < 1e-14,
                "rot {rot}: {}",
                k.transmission
            );
        }
    }

    /// A known placement's centre line is taken only at exactly its centre vector and its
    /// geometry only at exactly its centre distance, and then give what computing them gives;
    /// elsewhere both are computed.
    #[test]
    fn a_known_placement_serves_its_own_centre_vector_and_distance_only() {
        let p = pair();
        let a = p.nominal_centre_distance;
        let (wa, wb) = (state(0.0, 0.0, 0.1), state(a * 0.6, a * 0.8, -0.05));
        let known = AssembledPlacement::new(
            wb.position - wa.position,
            p.at_centre_distance((wb.position - wa.position).norm())
                .unwrap(),
        );
        let computed = MeshKinematics::new(&p, &wa, &wb, 0.0).unwrap();
        let reused = MeshKinematics::with_known_placement(&p, &wa, &wb, 0.0, Some(&known)).unwrap();
        assert_eq!(computed, reused);
        // The same distance in another direction (a planet moved on by its carrier).
        let turned = state(a * 0.8, a * 0.6, -0.05);
        let k = MeshKinematics::with_known_placement(&p, &wa, &turned, 0.0, Some(&known)).unwrap();
        assert_eq!(k, MeshKinematics::new(&p, &wa, &turned, 0.0).unwrap());
        let opened = state(a + 1e-4, 0.0, -0.05);
        let k = MeshKinematics::with_known_placement(&p, &wa, &opened, 0.0, Some(&known)).unwrap();
        assert_eq!(k.geometry, p.at_centre_distance(a + 1e-4).unwrap());
        assert!(k.geometry.pressure_angle > known.geometry.pressure_angle);
    }

    #[test]
    fn rolling_without_deformation_follows_the_ratio() {
        let p = pair();
        let a = p.nominal_centre_distance;
        let off = MeshKinematics::raw_transmission(&p, &state(0.0, 0.0, 0.0), &state(a, 0.0, 0.0));
        let phi = 0.3;
        let k = MeshKinematics::new(&p, &state(0.0, 0.0, phi), &state(a, 0.0, -phi / 2.0), off)
            .unwrap();
        assert!(k.transmission.abs() < 1e-15);
        let mut wa = state(0.0, 0.0, 0.0);
        wa.angular_velocity = 10.0;
        let mut wb = state(a, 0.0, 0.0);
        wb.angular_velocity = -5.0;
        let k = MeshKinematics::new(&p, &wa, &wb, off).unwrap();
        assert!(k.transmission_rate.abs() < 1e-14);
        assert_relative_eq!(k.pitch_line_speed, 10.0 * 0.020, epsilon = 1e-14);
        assert_relative_eq!(
            k.sliding_speed,
            15.0 * k.geometry.friction_lever,
            epsilon = 1e-14
        );
    }
}
