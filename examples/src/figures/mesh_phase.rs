//! Tooth phases that make drawn wheels mesh in the reference configuration.
//!
//! Our meshes are assembled (ξ = 0, no deformation) in the reference configuration, where every
//! joint coordinate is zero (docs/conventions.md). A drawing therefore has to place the teeth
//! so that, at zero angles, a tooth of A sits in a tooth space of B at the pitch point P. The
//! mesh then stays right at every later instant: ξ = r_bA(φ_A − θ) ± r_bB(φ_B − θ) − ξ_assembly
//! is exactly the involute rolling condition, and the simulation keeps ξ at the elastic
//! deformation (micrometres).
//!
//! A wheel's phase ψ is the angle (in its body frame) of the centre line of its tooth 0; its
//! teeth lie at ψ + 2πk/z. With θ the angle of the centre line from A to B and arcs measured
//! on the reference circles along the common tangent at P:
//! - external pair (P at θ from A, at θ + π from B; the tangents run opposite):
//!   B's tooth-space centre γ_B ≡ θ + π − (r_A / r_B)(ψ_A − θ)  (mod 2π/z_B);
//! - internal pair, B the ring (P at θ + π from both centres; the tangents run alike):
//!   γ_B ≡ θ + π + (r_A / r_B)(ψ_A − θ − π)  (mod 2π/z_B);
//!
//! and B's tooth 0 at ψ_B = γ_B + π/z_B (half a pitch from the space).
//!
//! For the epicyclic set (sun 24 at the origin, planet 18 at (a, 0), ring 60) with the sun's
//! tooth 0 on the +x axis (ψ_S = 0, pointing at the planet): the planet's space faces the sun
//! at γ_P = π, so ψ_P = π + π/18 ≡ π/18 = 10° — the planet is turned by half a pitch; for the
//! planet–ring pair θ = π, γ_R ≡ π/60, so ψ_R ≡ 0: a ring tooth on the +x axis, facing the
//! planet's tooth space at 0 (between its teeth at ±10°).

use std::f64::consts::PI;

use gear_core::{Toothing, Wheel};

/// `angle` reduced to [0, period).
fn wrap(angle: f64, period: f64) -> f64 {
    angle.rem_euclid(period)
}

/// The phase ψ_B (rad, in [0, 2π/z_B)) of wheel `b` that meshes with wheel `a` of phase `psi_a`
/// in the reference configuration, the centre line from A to B at angle `theta`. A must be
/// external; B is external or a ring (internal pair).
pub fn meshing_phase(a: &Wheel, psi_a: f64, b: &Wheel, theta: f64) -> Result<f64, String> {
    if a.toothing() == Toothing::Internal {
        return Err("wheel A of a pair must be external (the pinion)".into());
    }
    let ratio = a.reference_radius / b.reference_radius;
    let space = match b.toothing() {
        Toothing::External => theta + PI - ratio * (psi_a - theta),
        Toothing::Internal => theta + PI + ratio * (psi_a - theta - PI),
    };
    let pitch = 2.0 * PI / b.teeth();
    Ok(wrap(space + 0.5 * pitch, pitch))
}

#[cfg(test)]
mod tests {
    use super::*;
    use gear_core::WheelParameters;

    #[test]
    fn epicyclic_phases_are_the_documented_ones() {
        let deg20 = 20f64.to_radians();
        let sun = WheelParameters::external(24, 2e-3, deg20, 0.02)
            .build("sun")
            .unwrap();
        let planet = WheelParameters::external(18, 2e-3, deg20, 0.02)
            .build("planet")
            .unwrap();
        let ring = WheelParameters::internal(60, 2e-3, deg20, 0.02)
            .build("ring")
            .unwrap();
        let psi_p = meshing_phase(&sun, 0.0, &planet, 0.0).unwrap();
        assert!((psi_p - PI / 18.0).abs() < 1e-12, "{psi_p}");
        let psi_r = meshing_phase(&planet, psi_p, &ring, PI).unwrap();
        let pitch = 2.0 * PI / 60.0;
        assert!(psi_r.min(pitch - psi_r) < 1e-12, "{psi_r}");
        assert!(meshing_phase(&ring, 0.0, &planet, 0.0).is_err());
    }
}
