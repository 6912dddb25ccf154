//! Load-dependent (stiffening) mesh stiffness: a power law below a knee, linear above it.

use gear_core::bounds::{DAMPING_PER_WIDTH, STIFFNESS_PER_WIDTH};
use gear_core::catalogue::StiffnessLawEntry;
use gear_core::{
    require, require_non_negative, Compression, GearError, StiffnessLaw, StiffnessParts,
};
use serde::{Deserialize, Serialize};

/// Load-dependent mesh stiffness, continuous and C¹, per unit face width b:
///
/// ```text
/// F_elastic =  b (c₁ δ + c₃ δ³)                     for δ < δ_r (only 1 < p < 2)
/// F_elastic = (c_γ b δ_k / p) (δ/δ_k)^p           for δ < δ_k
/// F_elastic =  c_γ b (δ − δ_k) + c_γ b δ_k / p      for δ ≥ δ_k
/// F_damping =  d b dδ/dt
/// ```
///
/// c_γ (N/m², `stiffness_per_width`) is the slope per face width above the knee, reached
/// continuously at δ = δ_k (`knee`, m); the tangent stiffness below the knee is
/// c_γ b (δ/δ_k)^(p−1). d is the damping per face width (N·s/m²), p ≥ 1 the `exponent`
/// (p = 1 is the linear law; δ_k = 0 too).
///
/// Below the resolution δ_r = min([`DEFORMATION_RESOLUTION`], δ_k) (10 nm) the power law is
/// replaced by the odd cubic with its force f_r and stiffness p f_r/δ_r at δ_r:
/// c₁ = (3 − p) f_r / (2 δ_r), c₃ = (p − 1) f_r / (2 δ_r³) (per width). For 1 < p < 2 the
/// power law's curvature p (p − 1) f_r δ^(p−2)/δ_r^p grows without bound as δ → 0, so its
/// tangent stiffness is not Lipschitz there; a backlash-free (double-flank) mesh that carries
/// no load sits at δ ≈ 0, where the stiff solver's Newton iteration then fails step after
/// step (docs/decisions.md §29). The cubic is C¹ at δ_r, has bounded curvature, a positive
/// stiffness c₁ at zero ((3 − p)/(2p) of that at δ_r) and, odd, a smooth force through zero in a
/// double-flank mesh; it differs from the power law by at most 5.4 % of f_r (p = 4/3), and
/// f_r is 19 mN per mm of face width at the defaults. For p = 1 and p ≥ 2 the law is used
/// as it is (its curvature is bounded).
///
/// Source: ISO 6336-1 low-load correction c' ∝ (F_t/b)^0.25 below 100 N/mm, so δ ∝ w^0.75
/// and w ∝ δ^(4/3). With c_γ = 20 N/(mm·µm) the line load of 100 N/mm is reached at
/// δ ≈ 5 µm, the default knee. Defaults: the paper's c_γ = 2e10 N/m², d = 2e7 N·s/m²
/// (van der Linden & Tobolář 2015), δ_k = 5 µm, p = 4/3.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Nonlinear {
    /// Mesh stiffness per face width above the knee c_γ, N/m².
    pub stiffness_per_width: f64,
    /// Mesh damping per face width d, N·s/m².
    pub damping_per_width: f64,
    /// Knee deformation δ_k, m (≥ 0), where the power law joins the linear branch.
    pub knee: f64,
    /// Exponent p of the power law below the knee (≥ 1; 4/3 after ISO 6336).
    pub exponent: f64,
}

impl Nonlinear {
    /// Validated law from SI values (N/m², N·s/m², m, 1).
    pub fn new(
        stiffness_per_width: f64,
        damping_per_width: f64,
        knee: f64,
        exponent: f64,
    ) -> Result<Self, GearError> {
        let law = Self {
            stiffness_per_width,
            damping_per_width,
            knee,
            exponent,
        };
        law.validate()?;
        Ok(law)
    }

    /// Elastic force per metre of face width at deformation δ (m), N/m.
    pub fn force_per_width(&self, deformation: f64) -> f64 {
        let (k, knee, p) = (self.stiffness_per_width, self.knee, self.exponent);
        let d = deformation.max(0.0);
        if let Some((c1, c3, _)) = self.cubic().filter(|c| d < c.2) {
            c1 * d + c3 * d * d * d
        } else if d < knee {
            k * knee / p * (d / knee).powf(p)
        } else {
            k * (d - knee) + k * knee / p
        }
    }

    /// Tangent stiffness per metre of face width dF/dδ at deformation δ (m), N/m².
    pub fn tangent_stiffness_per_width(&self, deformation: f64) -> f64 {
        let d = deformation.max(0.0);
        if let Some((c1, c3, _)) = self.cubic().filter(|c| d < c.2) {
            c1 + 3.0 * c3 * d * d
        } else if d < self.knee {
            self.stiffness_per_width * (d / self.knee).powf(self.exponent - 1.0)
        } else {
            self.stiffness_per_width
        }
    }

    /// The cubic below the resolution, (c₁ in N/m², c₃ in N/m⁴, δ_r in m), for 1 < p < 2
    /// and a knee > 0; `None` where the power law is used down to zero.
    fn cubic(&self) -> Option<(f64, f64, f64)> {
        let (k, knee, p) = (self.stiffness_per_width, self.knee, self.exponent);
        let resolution = DEFORMATION_RESOLUTION.min(knee);
        if !(p > 1.0 && p < 2.0 && resolution > 0.0) {
            return None;
        }
        let force = k * knee / p * (resolution / knee).powf(p);
        Some((
            (3.0 - p) * force / (2.0 * resolution),
            (p - 1.0) * force / (2.0 * resolution.powi(3)),
            resolution,
        ))
    }
}

/// The deformation below which [`Nonlinear`]'s power law (1 < p < 2) is replaced by a cubic
/// with bounded curvature, m: 10 nm, a hundredth of the backlash resolution
/// ([`gear_core::BACKLASH_RESOLUTION`]) and a five-hundredth of the default knee (5 µm); the
/// law's force there is 19 mN per mm of face width at the defaults, the cubic's departure
/// from it at most 1 mN per mm — loads no drive model resolves.
pub const DEFORMATION_RESOLUTION: f64 = 1e-8;

impl Default for Nonlinear {
    /// The paper's 2e10 N/m² and 2e7 N·s/m², knee 5 µm, exponent 4/3.
    fn default() -> Self {
        Self {
            stiffness_per_width: 2e10,
            damping_per_width: 2e7,
            knee: 5e-6,
            exponent: 4.0 / 3.0,
        }
    }
}

#[typetag::serde(name = "nonlinear")]
impl StiffnessLaw for Nonlinear {
    fn force(&self, c: &Compression) -> StiffnessParts {
        let b = c.pair.face_width;
        StiffnessParts {
            elastic: b * self.force_per_width(c.deformation),
            damping: b * self.damping_per_width * c.rate,
        }
    }

    fn validate(&self) -> Result<(), GearError> {
        STIFFNESS_PER_WIDTH.check("stiffness_per_width", self.stiffness_per_width)?;
        DAMPING_PER_WIDTH.check("damping_per_width", self.damping_per_width)?;
        require_non_negative("knee", self.knee)?;
        let exponent = self.exponent;
        let ok = exponent.is_finite() && exponent >= 1.0;
        require("exponent", exponent, ok, "finite and >= 1")?;
        Ok(())
    }
}

gear_core::inventory::submit! {
    StiffnessLawEntry {
        name: "nonlinear",
        summary: "stiffening mesh: power law δ^p below a knee, linear above, C¹ (2e10 N/m², 2e7 N·s/m², knee 5 µm, p 4/3)",
        default: || Box::new(Nonlinear::default()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::compression;
    use approx::assert_relative_eq;

    #[test]
    fn values_at_known_points() {
        let law = Nonlinear::default();
        let (k, knee, p) = (2e10, 5e-6, 4.0 / 3.0);
        assert_eq!(law.force_per_width(0.0), 0.0);
        assert_relative_eq!(
            law.force_per_width(knee),
            k * knee / p,
            max_relative = 1e-14
        );
        // Half the knee: (1/2)^(4/3) of the knee force.
        assert_relative_eq!(
            law.force_per_width(0.5 * knee),
            k * knee / p * 0.5f64.powf(p),
            max_relative = 1e-14
        );
        // 20 µm: linear branch.
        assert_relative_eq!(
            law.force_per_width(20e-6),
            k * 15e-6 + k * knee / p,
            max_relative = 1e-14
        );
        // Force on a 20 mm face with rate: b times the per-width values.
        let f = law.force(&compression(20e-6, 1e-3, 0.0, 0.0));
        assert_relative_eq!(
            f.elastic,
            0.02 * law.force_per_width(20e-6),
            max_relative = 1e-14
        );
        assert_relative_eq!(f.damping, 0.02 * 2e7 * 1e-3, max_relative = 1e-14);
    }

    #[test]
    fn continuous_and_c1_at_the_knee() {
        for p in [1.0, 4.0 / 3.0, 1.5, 3.0] {
            let law = Nonlinear::new(2e10, 0.0, 5e-6, p).unwrap();
            let h = 1e-12;
            let (below, above) = (law.force_per_width(5e-6 - h), law.force_per_width(5e-6 + h));
            assert!(
                (above - below).abs() <= 2.0 * 2e10 * h * (1.0 + 1e-6),
                "p {p}"
            );
            assert_relative_eq!(
                law.tangent_stiffness_per_width(5e-6 - 1e-15),
                2e10,
                max_relative = 1e-6
            );
            assert_eq!(law.tangent_stiffness_per_width(5e-6), 2e10);
            // Finite-difference slope on both sides of the knee equals c_γ.
            let d = 1e-10;
            let left = (law.force_per_width(5e-6) - law.force_per_width(5e-6 - d)) / d;
            let right = (law.force_per_width(5e-6 + d) - law.force_per_width(5e-6)) / d;
            assert_relative_eq!(left, 2e10, max_relative = 1e-4);
            assert_relative_eq!(right, 2e10, max_relative = 1e-4);
        }
    }

    #[test]
    fn below_the_resolution_a_cubic_with_bounded_curvature_joins_the_power_law() {
        let law = Nonlinear::default();
        let (k, knee, p, r) = (2e10, 5e-6, 4.0 / 3.0, DEFORMATION_RESOLUTION);
        let power = |d: f64| k * knee / p * (d / knee).powf(p);
        let f_r = power(r);
        // 19 mN per mm of face width at 10 nm.
        assert_relative_eq!(f_r * 1e-3, 1.890e-2, max_relative = 1e-3);
        // C¹ at δ_r: force and stiffness of the power law there, from either side.
        let h = 1e-6 * r;
        assert_relative_eq!(
            law.force_per_width(r - h),
            power(r - h),
            max_relative = 1e-9
        );
        assert_relative_eq!(
            law.tangent_stiffness_per_width(r * (1.0 - 1e-12)),
            p * f_r / r,
            max_relative = 1e-9
        );
        assert_relative_eq!(
            law.tangent_stiffness_per_width(r),
            p * f_r / r,
            max_relative = 1e-12
        );
        // Positive stiffness at zero: (3 − p)/(2p) of the stiffness at δ_r.
        assert_relative_eq!(
            law.tangent_stiffness_per_width(0.0),
            (3.0 - p) / (2.0 * p) * p * f_r / r,
            max_relative = 1e-12
        );
        // Within 5.4 % of f_r of the power law, monotone, and of bounded curvature: the
        // second difference never exceeds the cubic's 3 (p − 1) f_r / δ_r², where the power
        // law's grows as δ^(p−2).
        let n = 1000;
        let bound = 3.0 * (p - 1.0) * f_r / (r * r);
        let step = r / n as f64;
        for i in 1..n {
            let d = i as f64 * step;
            let f = law.force_per_width(d);
            assert!(
                (f - power(d)).abs() <= 0.054 * f_r,
                "{d}: {f} vs {}",
                power(d)
            );
            assert!(f > law.force_per_width(d - step));
            let curvature = (law.force_per_width(d + step) - 2.0 * f
                + law.force_per_width(d - step))
                / (step * step);
            assert!(curvature.abs() <= bound * (1.0 + 1e-3), "{d}: {curvature}");
        }
        let tiny = 1e-6 * r;
        assert!(p * (p - 1.0) * power(tiny) / (tiny * tiny) > 1e3 * bound);
        // p ≥ 2 (bounded curvature) and p = 1 keep the power law down to zero.
        for p in [1.0, 2.0, 3.0] {
            let law = Nonlinear::new(k, 0.0, knee, p).unwrap();
            let d = 0.5 * r;
            assert_relative_eq!(
                law.force_per_width(d),
                k * knee / p * (d / knee).powf(p),
                max_relative = 1e-12
            );
        }
    }

    #[test]
    fn exponent_one_or_zero_knee_is_linear() {
        for law in [
            Nonlinear::new(2e10, 0.0, 5e-6, 1.0).unwrap(),
            Nonlinear::new(2e10, 0.0, 0.0, 4.0 / 3.0).unwrap(),
        ] {
            for d in [0.0, 1e-6, 5e-6, 3e-5] {
                assert_relative_eq!(law.force_per_width(d), 2e10 * d, max_relative = 1e-14);
            }
        }
    }

    #[test]
    fn invalid_parameters_are_rejected_by_name() {
        let cases = [
            (
                Nonlinear::new(-1.0, 0.0, 5e-6, 1.5),
                "stiffness_per_width",
                "-1",
            ),
            (
                Nonlinear::new(1.0, -2.0, 5e-6, 1.5),
                "damping_per_width",
                "-2",
            ),
            (Nonlinear::new(1.0, 0.0, f64::NAN, 1.5), "knee", "NaN"),
            (Nonlinear::new(1.0, 0.0, 5e-6, 0.5), "exponent", "0.5"),
            (Nonlinear::new(1.0, 0.0, 5e-6, f64::NAN), "exponent", "NaN"),
        ];
        for (result, field, value) in cases {
            let e = result.unwrap_err().to_string();
            assert!(e.contains(field) && e.contains(value), "{e}");
        }
    }
}
