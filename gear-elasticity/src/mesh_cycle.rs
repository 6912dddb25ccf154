//! Time-varying mesh stiffness: single- and double-contact zones over each base pitch.

use std::f64::consts::TAU;

use gear_core::bounds::{DAMPING_PER_WIDTH, STIFFNESS_PER_WIDTH};
use gear_core::catalogue::StiffnessLawEntry;
use gear_core::{
    require_finite, require_non_negative, require_positive, Compression, GearError, MeshGeometry,
    StiffnessLaw, StiffnessParts,
};
use serde::{Deserialize, Serialize};

/// Mesh stiffness that varies with the roll position over each mesh period (one base pitch):
///
/// ```text
/// x = frac(z_A (φ_A − θ)/2π + phase)            roll fraction of the mesh period
/// c(x) = c_single + (c_double − c_single) w(x)   per face width, N/m²
/// F_elastic = c(x) b δ,   F_damping = d b dδ/dt
/// ```
///
/// w(x) = 1 where two tooth pairs are in contact, a share ε_α − 1 of the period (ε_α the
/// transverse contact ratio at the current centre distance, clamped to [1, 2]), and 0 where
/// one pair carries the load; c_single = `single_to_double` · c_double. c_double is chosen so
/// that the mean over a mesh period equals the configured mean mesh stiffness c_γα:
///
/// ```text
/// c_double = c_γα / ((ε_α − 1) + r (2 − ε_α)),   r = c_single / c_double
/// ```
///
/// Placement: with `phase` = 0 a tooth pair is at the pitch point at x = 0 (the reference
/// configuration) and moves along the path of contact as x grows; the second pair is in
/// contact while frac(x + ε_B) < ε_α − 1 (ε_B the share of the path on wheel B's addendum),
/// so for usual gears the pitch point lies in the single-contact zone. Both flanks use this
/// drive-flank placement.
///
/// `smoothing` s (fraction of the period, ≥ 0) replaces each switch by the C¹ cubic
/// 3t² − 2t³ over a width s centred on the switch (at most the shorter zone's length); the
/// blend is point-symmetric about the switch, so the mean stays exactly c_γα. s = 0 switches
/// sharply (a rectangular wave); s > 0 spares the integrator the jumps.
///
/// Sources: ISO 6336-1 (method B) mean mesh stiffness c_γα; rectangular-wave time-varying
/// mesh stiffness with single/double-contact durations (2 − ε_α) T_m and (ε_α − 1) T_m
/// (Chaari et al. 2012; the ROSS rotordynamics library, `ross/gear_mesh_TVMS.py`). A ratio
/// r = 1/1.75 ≈ 0.571 reproduces ISO's c_γα = c'(0.75 ε_α + 0.25) with c_single = c'.
/// Defaults: c_γα = 2e10 N/m², r = 0.7, d = 2e7 N·s/m², sharp switch, phase 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshCycle {
    /// Mean mesh stiffness per face width over a mesh period c_γα, N/m².
    pub mean_stiffness_per_width: f64,
    /// Ratio r = c_single / c_double of single- to double-contact stiffness (> 0).
    pub single_to_double: f64,
    /// Mesh damping per face width d, N·s/m².
    pub damping_per_width: f64,
    /// Width of each C¹ blend between the zones, fraction of the mesh period (≥ 0; 0 sharp).
    pub smoothing: f64,
    /// Offset of the roll fraction, fraction of the mesh period.
    pub phase: f64,
}

impl MeshCycle {
    /// Validated law from c_γα (N/m²), r = c_single/c_double, d (N·s/m²) and the smoothing
    /// width (fraction of the period); phase 0.
    pub fn new(
        mean_stiffness_per_width: f64,
        single_to_double: f64,
        damping_per_width: f64,
        smoothing: f64,
    ) -> Result<Self, GearError> {
        let law = Self {
            mean_stiffness_per_width,
            single_to_double,
            damping_per_width,
            smoothing,
            phase: 0.0,
        };
        law.validate()?;
        Ok(law)
    }

    /// The same law with the roll fraction offset by `phase` (fraction of the period).
    pub fn with_phase(self, phase: f64) -> Result<Self, GearError> {
        let law = Self { phase, ..self };
        law.validate()?;
        Ok(law)
    }

    /// Roll fraction x = frac(z_A (φ_A − θ)/2π + phase) ∈ [0, 1) of the current mesh period.
    pub fn roll_fraction(&self, c: &Compression) -> f64 {
        (c.pair.teeth_a * c.angle_a / TAU + self.phase).rem_euclid(1.0)
    }

    /// Double-contact stiffness per face width c_double (N/m²) for contact ratio ε_α.
    pub fn double_contact_stiffness_per_width(&self, contact_ratio: f64) -> f64 {
        let e = double_share(contact_ratio);
        self.mean_stiffness_per_width / (e + self.single_to_double * (1.0 - e))
    }

    /// Stiffness per face width c(x) (N/m²) at roll fraction `roll` for the working geometry.
    pub fn stiffness_per_width_at(&self, roll: f64, geometry: &MeshGeometry) -> f64 {
        let e = double_share(geometry.transverse_contact_ratio);
        let double = self.double_contact_stiffness_per_width(geometry.transverse_contact_ratio);
        let single = self.single_to_double * double;
        let u = (roll + geometry.contact_ratio_b).rem_euclid(1.0);
        single + (double - single) * double_weight(u, e, self.smoothing)
    }
}

impl Default for MeshCycle {
    /// c_γα = 2e10 N/m², c_single/c_double = 0.7, d = 2e7 N·s/m², sharp switch, phase 0.
    fn default() -> Self {
        Self {
            mean_stiffness_per_width: 2e10,
            single_to_double: 0.7,
            damping_per_width: 2e7,
            smoothing: 0.0,
            phase: 0.0,
        }
    }
}

/// Share of the mesh period with two pairs in contact, ε_α − 1 with ε_α clamped to [1, 2].
fn double_share(contact_ratio: f64) -> f64 {
    if contact_ratio.is_nan() {
        return 0.0;
    }
    contact_ratio.clamp(1.0, 2.0) - 1.0
}

/// Weight of the double-contact zone [0, e) on the unit circle at u ∈ [0, 1), each switch
/// blended by the cubic 3t² − 2t³ over a width `smoothing` (limited to the shorter zone).
fn double_weight(u: f64, e: f64, smoothing: f64) -> f64 {
    let half = (0.5 * smoothing).min(0.5 * e).min(0.5 * (1.0 - e));
    if half > 0.0 {
        // Signed distance from a switch point, wrapped to [−1/2, 1/2).
        let offset = |at: f64| (u - at + 0.5).rem_euclid(1.0) - 0.5;
        let ramp = |s: f64| {
            let t = 0.5 * (s / half + 1.0);
            t * t * (3.0 - 2.0 * t)
        };
        let (rise, fall) = (offset(0.0), offset(e));
        if rise.abs() < half {
            return ramp(rise);
        }
        if fall.abs() < half {
            return 1.0 - ramp(fall);
        }
    }
    if u < e {
        1.0
    } else {
        0.0
    }
}

#[typetag::serde(name = "mesh_cycle")]
impl StiffnessLaw for MeshCycle {
    fn force(&self, c: &Compression) -> StiffnessParts {
        let b = c.pair.face_width;
        let stiffness = self.stiffness_per_width_at(self.roll_fraction(c), &c.geometry);
        StiffnessParts {
            elastic: stiffness * b * c.deformation,
            damping: self.damping_per_width * b * c.rate,
        }
    }

    fn validate(&self) -> Result<(), GearError> {
        STIFFNESS_PER_WIDTH.check("mean_stiffness_per_width", self.mean_stiffness_per_width)?;
        require_positive("single_to_double", self.single_to_double)?;
        DAMPING_PER_WIDTH.check("damping_per_width", self.damping_per_width)?;
        require_non_negative("smoothing", self.smoothing)?;
        require_finite("phase", self.phase)?;
        Ok(())
    }
}

gear_core::inventory::submit! {
    StiffnessLawEntry {
        name: "mesh_cycle",
        summary: "time-varying mesh stiffness: single/double contact zones per base pitch, mean c_γα exact (2e10 N/m², ratio 0.7, 2e7 N·s/m²)",
        default: || Box::new(MeshCycle::default()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{compression, geometry};
    use approx::assert_relative_eq;

    /// Mean of c(x) by dense midpoint sampling over one period, on pieces between the switch
    /// and blend points (so sampling a jump costs no accuracy).
    fn sampled_mean(law: &MeshCycle, g: &MeshGeometry) -> f64 {
        let e = g.transverse_contact_ratio - 1.0;
        let half = (0.5 * law.smoothing).min(0.5 * e).min(0.5 * (1.0 - e));
        let mut cuts = vec![0.0, 1.0];
        for switch in [0.0, e] {
            for d in [-half, 0.0, half] {
                cuts.push((switch + d - g.contact_ratio_b).rem_euclid(1.0));
            }
        }
        cuts.sort_by(f64::total_cmp);
        let n = 1_000_000;
        let mut sum = 0.0;
        for w in cuts.windows(2) {
            let (x0, len) = (w[0], w[1] - w[0]);
            let m = ((n as f64 * len).ceil() as usize).max(1);
            let h = len / m as f64;
            sum += (0..m)
                .map(|i| law.stiffness_per_width_at(x0 + (i as f64 + 0.5) * h, g) * h)
                .sum::<f64>();
        }
        sum
    }

    #[test]
    fn zone_values_and_placement() {
        let law = MeshCycle::default();
        let g = geometry();
        let eps = g.transverse_contact_ratio;
        let e = eps - 1.0;
        let double = 2e10 / (e + 0.7 * (1.0 - e));
        assert_relative_eq!(law.double_contact_stiffness_per_width(eps), double);
        // Pitch point (x = 0): single contact for the 20/40 pair (ε_A, ε_B > ε_α − 1).
        assert_relative_eq!(law.stiffness_per_width_at(0.0, &g), 0.7 * double);
        // The second pair enters at x = −ε_B and leaves at x = ε_α − 1 − ε_B (mod 1).
        let enter = (-g.contact_ratio_b).rem_euclid(1.0);
        let leave = (e - g.contact_ratio_b).rem_euclid(1.0);
        assert_relative_eq!(law.stiffness_per_width_at(enter + 1e-9, &g), double);
        assert_relative_eq!(law.stiffness_per_width_at(enter - 1e-9, &g), 0.7 * double);
        assert_relative_eq!(law.stiffness_per_width_at(leave - 1e-9, &g), double);
        assert_relative_eq!(law.stiffness_per_width_at(leave + 1e-9, &g), 0.7 * double);
        // Through force(): one pitch of A later the same value; c(x) b δ.
        let pitch = TAU / 20.0;
        for angle in [0.3 * pitch, 0.7 * pitch] {
            let f0 = law.force(&compression(1e-6, 0.0, angle, 0.0));
            let f1 = law.force(&compression(1e-6, 0.0, angle - 3.0 * pitch, 0.0));
            assert_relative_eq!(f0.elastic, f1.elastic, max_relative = 1e-9);
            let x = (angle / pitch).rem_euclid(1.0);
            assert_relative_eq!(
                f0.elastic,
                law.stiffness_per_width_at(x, &g) * 0.02 * 1e-6,
                max_relative = 1e-12
            );
        }
        let f = law.force(&compression(0.0, 2.0, 0.0, 0.0));
        assert_relative_eq!(f.damping, 2e7 * 0.02 * 2.0);
    }

    #[test]
    fn mean_over_a_period_is_exact() {
        let g = geometry();
        for smoothing in [0.0, 0.05, 0.2, 0.5, 3.0] {
            for ratio in [0.3, 0.7, 1.0] {
                let law = MeshCycle::new(2e10, ratio, 0.0, smoothing).unwrap();
                let mean = sampled_mean(&law, &g);
                assert!(
                    (mean / 2e10 - 1.0).abs() < 1e-9,
                    "smoothing {smoothing}, ratio {ratio}: {mean}"
                );
            }
        }
        // Contact ratio outside [1, 2] is clamped: constant stiffness c_γα.
        for eps in [0.8, 1.0, 2.0, 2.4] {
            let g = MeshGeometry {
                transverse_contact_ratio: eps,
                ..geometry()
            };
            let law = MeshCycle::new(2e10, 0.7, 0.0, 0.1).unwrap();
            for x in [0.0, 0.3, 0.9] {
                assert_relative_eq!(
                    law.stiffness_per_width_at(x, &g),
                    2e10,
                    max_relative = 1e-15
                );
            }
        }
    }

    #[test]
    fn smoothed_switches_are_continuous_and_c1() {
        let g = geometry();
        let law = MeshCycle::new(2e10, 0.7, 0.0, 0.1).unwrap();
        let c = |x: f64| law.stiffness_per_width_at(x, &g);
        let double = law.double_contact_stiffness_per_width(g.transverse_contact_ratio);
        let jump = 0.3 * double;
        let h = 1e-7;
        let mut worst_step: f64 = 0.0;
        let mut worst_kink: f64 = 0.0;
        for i in 0..100_000 {
            let x = i as f64 / 100_000.0;
            worst_step = worst_step.max((c(x + h) - c(x)).abs());
            let kink = (c(x + h) - 2.0 * c(x) + c(x - h)).abs();
            worst_kink = worst_kink.max(kink);
        }
        // Slope ≤ 1.5 jump / width; no jump; second difference O(h²) (C¹).
        assert!(worst_step <= 1.5 * jump / 0.1 * h * 1.01, "{worst_step}");
        assert!(
            worst_kink <= 6.0 * jump / 0.01 * h * h * 1.01,
            "{worst_kink}"
        );
        // The sharp law does jump by c_double − c_single.
        let sharp = MeshCycle::default();
        let enter = (-g.contact_ratio_b).rem_euclid(1.0);
        let step = sharp.stiffness_per_width_at(enter + 1e-12, &g)
            - sharp.stiffness_per_width_at(enter - 1e-12, &g);
        assert_relative_eq!(step, jump, max_relative = 1e-12);
    }

    #[test]
    fn phase_shifts_the_roll_fraction() {
        let law = MeshCycle::default().with_phase(0.25).unwrap();
        let c = compression(1e-6, 0.0, 0.0, 0.0);
        assert_relative_eq!(law.roll_fraction(&c), 0.25);
        let c = compression(1e-6, 0.0, -TAU / 20.0 * 0.5, 0.0);
        assert_relative_eq!(law.roll_fraction(&c), 0.75, epsilon = 1e-12);
    }

    #[test]
    fn invalid_parameters_are_rejected_by_name() {
        let cases = [
            (
                MeshCycle::new(-1.0, 0.7, 0.0, 0.0),
                "mean_stiffness_per_width",
                "-1",
            ),
            (MeshCycle::new(1.0, 0.0, 0.0, 0.0), "single_to_double", "0"),
            (
                MeshCycle::new(1.0, f64::NAN, 0.0, 0.0),
                "single_to_double",
                "NaN",
            ),
            (
                MeshCycle::new(1.0, 0.7, -3.0, 0.0),
                "damping_per_width",
                "-3",
            ),
            (MeshCycle::new(1.0, 0.7, 0.0, -0.1), "smoothing", "-0.1"),
            (MeshCycle::default().with_phase(f64::NAN), "phase", "NaN"),
        ];
        for (result, field, value) in cases {
            let e = result.unwrap_err().to_string();
            assert!(e.contains(field) && e.contains(value), "{e}");
        }
    }
}
