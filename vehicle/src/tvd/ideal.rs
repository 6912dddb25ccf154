//! Ideal (lossless, rigid) relations of the drive, for design and for tests.

use super::parameters::TvdParameters;

/// Overall spur-train ratio i = (z2/z1)(z4/z3) (motor speed / differential ring speed).
pub fn spur_ratio(p: &TvdParameters) -> f64 {
    let [z1, z2, z3, z4] = p.spur_train.teeth.map(f64::from);
    z2 / z1 * z4 / z3
}

/// a = z_R / z_SL of the Ravigneaux set.
pub fn large_sun_ratio(p: &TvdParameters) -> f64 {
    f64::from(p.ravigneaux.ring) / f64::from(p.ravigneaux.large_sun)
}

/// b = z_R / z_SS of the Ravigneaux set.
pub fn small_sun_ratio(p: &TvdParameters) -> f64 {
    f64::from(p.ravigneaux.ring) / f64::from(p.ravigneaux.small_sun)
}

/// k = z_X / z_S of the superimposing sets.
pub fn superimposing_ratio(p: &TvdParameters) -> f64 {
    f64::from(p.superimposing.ring) / f64::from(p.superimposing.sun)
}

/// Torque-vectoring amplification k_TV = (1 + k)/(1 + a): |ΔT| = k_TV |T_motor|.
pub fn amplification(p: &TvdParameters) -> f64 {
    (1.0 + superimposing_ratio(p)) / (1.0 + large_sun_ratio(p))
}

/// Ideal speeds (ring, carrier, differential motor, superimposing ring X) for given wheel
/// speeds (left = large sun, right = small sun), rad/s.
pub fn speeds(p: &TvdParameters, left: f64, right: f64) -> IdealSpeeds {
    let (a, k) = (large_sun_ratio(p), superimposing_ratio(p));
    let ring = 0.5 * (left + right);
    let carrier = ring + (left - right) / (2.0 * (1.0 + a));
    IdealSpeeds {
        ring,
        carrier,
        diff_motor: (1.0 + k) * (ring - carrier),
        superimposing_ring: carrier * (1.0 + k) / k,
        main_motor: spur_ratio(p) * ring,
    }
}

/// Member speeds of the ideal drive, rad/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IdealSpeeds {
    /// Ravigneaux ring (differential input).
    pub ring: f64,
    /// Ravigneaux carrier.
    pub carrier: f64,
    /// Differential motor.
    pub diff_motor: f64,
    /// Shared ring X of the superimposing gear.
    pub superimposing_ring: f64,
    /// Main motor (spur-train input).
    pub main_motor: f64,
}
