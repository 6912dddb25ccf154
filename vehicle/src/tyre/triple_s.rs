//! The S-shaped transition and the point-symmetric triple-S friction curve of PlanarMechanics
//! (`Utilities.Functions.limitBySform`, `limitByStriple` of PlanarMechanics 2.0).

use gear_core::{require_non_negative, require_positive};

/// S-shaped transition from (x₀, y₀) to (x₁, y₁): with ξ = (x − (x₀ + x₁)/2)·2/(x₁ − x₀),
/// s = −½ξ³ + 3/2 ξ on [−1, 1] (±1 outside) and y = s (y₁ − y₀)/2 + (y₁ + y₀)/2. C¹, with
/// zero slope at both ends. Requires x₀ ≠ x₁.
pub fn s_form(x0: f64, x1: f64, y0: f64, y1: f64, x: f64) -> f64 {
    let xi = (x - 0.5 * (x0 + x1)) * 2.0 / (x1 - x0);
    let s = if xi > 1.0 {
        1.0
    } else if xi < -1.0 {
        -1.0
    } else {
        -0.5 * xi * xi * xi + 1.5 * xi
    };
    s * 0.5 * (y1 - y0) + 0.5 * (y1 + y0)
}

/// Triple-S curve: rises from −y_max at −x_max through the origin to y_max at x_max (initial
/// slope 1.5 y_max/x_max), then moves to y_sat at x_sat and holds it; point-symmetric.
/// Requires 0 < x_max < x_sat.
pub fn triple_s(x_max: f64, x_sat: f64, y_max: f64, y_sat: f64, x: f64) -> f64 {
    if x > x_max {
        s_form(x_max, x_sat, y_max, y_sat, x)
    } else if x < -x_max {
        s_form(-x_max, -x_sat, -y_max, -y_sat, x)
    } else {
        s_form(-x_max, x_max, -y_max, y_max, x)
    }
}

/// The PlanarMechanics wheel-joint force: F = F_N·S3(v_Adh, v_Sl, μ_A, μ_S, v_slip) along the
/// slip velocity, v_slip = √(v_sx² + v_sy²) + 10⁻⁴; F_long = −F v_sx/v_slip, F_lat = −F v_sy/v_slip.
pub(crate) fn slip_force(
    input: &super::TyreInput,
    v_adhesion: f64,
    v_slide: f64,
    mu_adhesion: f64,
    mu_slide: f64,
) -> super::TyreForce {
    let v_slip = input.slip_speed() + super::SLIP_REGULARISATION;
    let f =
        input.normal_load.max(0.0) * triple_s(v_adhesion, v_slide, mu_adhesion, mu_slide, v_slip);
    super::TyreForce {
        longitudinal: -f * input.slip_long / v_slip,
        lateral: -f * input.slip_lat / v_slip,
    }
}

/// Checks μ_A > 0, 0 ≤ μ_S ≤ μ_A (the curve peaks at adhesion), all finite.
pub(crate) fn check_friction(
    mu_adhesion: f64,
    mu_slide: f64,
) -> Result<(), crate::error::VehicleError> {
    require_positive("mu_adhesion", mu_adhesion)?;
    require_non_negative("mu_slide", mu_slide)?;
    if mu_slide > mu_adhesion {
        return Err(gear_core::InvalidParameter::new(
            "mu_slide",
            mu_slide,
            "<= mu_adhesion (the triple-S curve peaks at adhesion)",
        )
        .into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shape_points_and_slopes() {
        let f = |x| triple_s(0.1, 0.3, 0.8, 0.4, x);
        assert_eq!(f(0.0), 0.0);
        assert!((f(0.1) - 0.8).abs() < 1e-15);
        assert!((f(0.3) - 0.4).abs() < 1e-15);
        assert!((f(5.0) - 0.4).abs() < 1e-15);
        assert_eq!(f(-0.2), -f(0.2));
        let h = 1e-7;
        assert!(((f(h) - f(-h)) / (2.0 * h) - 1.5 * 0.8 / 0.1).abs() < 1e-6);
        // Zero slope at the peak, from both sides (C¹): one-sided differences over 1e-9
        // (the curvature −240 gives 2.4e-7 there).
        let h = 1e-9;
        assert!(((f(0.1) - f(0.1 - h)) / h).abs() < 1e-5);
        assert!(((f(0.1 + h) - f(0.1)) / h).abs() < 1e-5);
    }
}
