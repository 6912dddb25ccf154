//! Backlash: a dead zone of the clearance in front of a stiffness law, on both flanks, with
//! damping that never pulls (the semantics of MSL 4.1.0
//! `Modelica.Mechanics.Rotational.Components.ElastoBacklash`).
//! Shared by the gear contact and the rotational elasto-backlash coupling.

use crate::laws::StiffnessParts;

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
    /// −1 coast, 0 separated, +1 drive: the sign of the loaded flank's deflection.
    pub fn as_number(self) -> f64 {
        match self {
            FlankMode::Separated => 0.0,
            FlankMode::Drive => 1.0,
            FlankMode::Coast => -1.0,
        }
    }
}

/// The flank mode implied by deflection ξ, its rate (deciding exactly at a boundary) and the
/// half clearance h ≥ 0.
pub fn flank_mode(deflection: f64, rate: f64, half_clearance: f64) -> FlankMode {
    let (xi, h) = (deflection, half_clearance);
    if xi > h || (xi == h && rate > 0.0) {
        FlankMode::Drive
    } else if xi < -h || (xi == -h && rate < 0.0) {
        FlankMode::Coast
    } else {
        FlankMode::Separated
    }
}

/// Guard functions of the contact/separation events: ξ − h and ξ + h.
pub fn guards(deflection: f64, half_clearance: f64) -> [f64; 2] {
    [deflection - half_clearance, deflection + half_clearance]
}

/// Force through a dead zone ±h: on the loaded flank (sign s of the mode) the compression is
/// δ = s ξ − h with rate s ξ̇ − ḣ, the law gives its elastic part F_e and damping part F_d, and
/// the transmitted force is s · max(0, F_e + min(F_e, F_d)) — continuous (zero) at first
/// contact, never pulling. Returns (signed force, dissipated power (F_n − F_e) δ̇).
pub fn dead_zone_force(
    mode: FlankMode,
    deflection: f64,
    rate: f64,
    half_clearance: f64,
    half_clearance_rate: f64,
    law: impl FnOnce(f64, f64) -> StiffnessParts,
) -> (f64, f64) {
    let sign = mode.as_number();
    let delta = sign * deflection - half_clearance;
    if sign == 0.0 || delta <= 0.0 {
        return (0.0, 0.0);
    }
    let delta_rate = sign * rate - half_clearance_rate;
    let parts = law(delta, delta_rate);
    let force = (parts.elastic + parts.damping.min(parts.elastic)).max(0.0);
    (sign * force, (force - parts.elastic) * delta_rate)
}

/// Force of a backlash-free contact (both flanks in contact): a spring-damper through zero,
/// s (F_e(|ξ|) + F_d(s ξ̇)) with s = sign ξ. Returns (signed force, dissipated power).
pub fn bilateral_force(
    deflection: f64,
    rate: f64,
    law: impl FnOnce(f64, f64) -> StiffnessParts,
) -> (f64, f64) {
    let sign = if deflection >= 0.0 { 1.0 } else { -1.0 };
    let delta_rate = sign * rate;
    let parts = law(deflection.abs(), delta_rate);
    (
        sign * (parts.elastic + parts.damping),
        parts.damping * delta_rate,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn linear(k: f64, d: f64) -> impl FnOnce(f64, f64) -> StiffnessParts {
        move |x, v| StiffnessParts {
            elastic: k * x,
            damping: d * v,
        }
    }

    #[test]
    fn dead_zone_is_free_inside_and_never_pulls() {
        let h = 1e-3;
        assert_eq!(flank_mode(0.5e-3, 1.0, h), FlankMode::Separated);
        assert_eq!(flank_mode(h, 1.0, h), FlankMode::Drive);
        assert_eq!(
            dead_zone_force(FlankMode::Separated, 0.0, 1.0, h, 0.0, linear(1e6, 1e3)),
            (0.0, 0.0)
        );
        // Just in contact, separating fast: damping would pull, so the force is zero.
        let (f, _) = dead_zone_force(FlankMode::Drive, h + 1e-6, -10.0, h, 0.0, linear(1e6, 1e3));
        assert_eq!(f, 0.0);
        // Approaching: the damping part is limited to the elastic part.
        let (f, p) = dead_zone_force(
            FlankMode::Coast,
            -(h + 1e-6),
            -10.0,
            h,
            0.0,
            linear(1e6, 1e3),
        );
        assert!((f + 2.0).abs() < 1e-12 && p > 0.0, "{f} {p}");
        assert_eq!(guards(0.0, h), [-h, h]);
    }

    proptest::proptest! {
        /// The contact never pulls, for any deflection, rate and clearance.
        #[test]
        fn never_pulls(xi in -1e-3f64..1e-3, rate in -10.0f64..10.0, h in 0.0f64..5e-4) {
            let mode = flank_mode(xi, rate, h);
            let (f, _) = dead_zone_force(mode, xi, rate, h, 0.0, linear(1e8, 1e5));
            proptest::prop_assert!(f * mode.as_number() >= 0.0);
            proptest::prop_assert!(f * xi >= 0.0, "force {} at deflection {}", f, xi);
        }
    }

    #[test]
    fn bilateral_is_a_spring_damper_through_zero() {
        let (f, p) = bilateral_force(-1e-6, 2.0, linear(1e6, 1e3));
        assert!((f - (-1.0 + 2000.0)).abs() < 1e-9 && (p - 1e3 * 4.0).abs() < 1e-9);
    }
}
