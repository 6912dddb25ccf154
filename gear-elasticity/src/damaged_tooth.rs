//! A damaged (cracked, worn) tooth: any stiffness law, reduced while that tooth is in mesh.

use std::f64::consts::TAU;

use gear_core::catalogue::StiffnessLawEntry;
use gear_core::{
    require, Compression, GearError, PairConstants, StiffnessLaw, StiffnessParts, WheelSide,
};
use serde::{Deserialize, Serialize};

use crate::Linear;

/// A healthy stiffness law whose elastic and damping parts are multiplied by `factor` while
/// the damaged tooth of the chosen wheel is in mesh:
///
/// ```text
/// n_w = z_w φ_w / 2π                                 teeth of wheel w past the pitch point
/// tooth at the pitch point = floor(n_w + 1/2) mod z_w   (rem_euclid)
/// in mesh ⇔ |n_w − k| ≤ ε_α/2 (mod z_w),   F = factor · F_healthy, else F = F_healthy
/// ```
///
/// φ_w = φ_w,world − θ is the wheel's angle relative to the centre line (`Compression::angle_a`
/// or `angle_b`) and z_w its number of teeth. Tooth 0 is at the pitch point in the reference
/// configuration; tooth k is the one there after the wheel has turned k pitches forward
/// (counter-clockwise). Wheel B of an external pair turns backwards while A turns forwards,
/// so its teeth pass in the order 0, z_B − 1, z_B − 2, …; the modulo is Euclidean. A `tooth`
/// index ≥ z_w is an error when the contact is validated (`validate_for`: the teeth are not
/// known before the law meets its pair).
///
/// The whole mesh stiffness is reduced while the tooth is within ±ε_α/2 base pitches of the
/// pitch point (ε_α the transverse contact ratio), so the added ripple repeats once per
/// revolution of the damaged wheel.
///
/// Source: the fault model of Chaari et al. (2012) as implemented in `tvms.py`
/// (`k_gm_with_fault`): the mesh stiffness times a crack/wear factor (0.9 ⇒ 10 %, 0.6 ⇒ 40 %
/// reduction) while the faulty tooth is in mesh. Default: the linear paper mesh, tooth 0 of
/// wheel A, factor 0.6.
///
/// In files the healthy law is the field `healthy` (the key `law` is the type tag):
/// `{"law": "damaged_tooth", "healthy": {"law": "linear", …}, "wheel": "a", "tooth": 3,
/// "factor": 0.6}`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DamagedTooth {
    /// The law of the healthy mesh (serialised as `healthy`).
    #[serde(rename = "healthy")]
    pub law: Box<dyn StiffnessLaw>,
    /// The wheel with the damaged tooth.
    pub wheel: WheelSide,
    /// Index of the damaged tooth, 0 ≤ tooth < z_w.
    pub tooth: u32,
    /// Factor on the elastic and damping parts while the tooth is in mesh, in [0, 1].
    pub factor: f64,
}

impl DamagedTooth {
    /// Validated law: `law` reduced by `factor` while `tooth` of `wheel` is in mesh.
    pub fn new(
        law: Box<dyn StiffnessLaw>,
        wheel: WheelSide,
        tooth: u32,
        factor: f64,
    ) -> Result<Self, GearError> {
        let damaged = Self {
            law,
            wheel,
            tooth,
            factor,
        };
        damaged.validate()?;
        Ok(damaged)
    }

    /// Teeth z_w of the chosen wheel and the number of its teeth past the pitch point,
    /// n_w = z_w φ_w / 2π.
    fn position(&self, c: &Compression) -> (f64, f64) {
        let (teeth, angle) = match self.wheel {
            WheelSide::A => (c.pair.teeth_a, c.angle_a),
            WheelSide::B => (c.pair.teeth_b, c.angle_b),
        };
        (teeth, teeth * angle / TAU)
    }

    /// Index of the chosen wheel's tooth nearest to the pitch point, floor(n_w + ½) mod z_w.
    pub fn tooth_at_pitch_point(&self, c: &Compression) -> u32 {
        let (teeth, passed) = self.position(c);
        (passed + 0.5).floor().rem_euclid(teeth.max(1.0)) as u32
    }

    /// Whether the damaged tooth is within ±ε_α/2 base pitches of the pitch point.
    pub fn in_mesh(&self, c: &Compression) -> bool {
        let (teeth, passed) = self.position(c);
        if teeth.is_nan() || teeth < 1.0 {
            return false;
        }
        let tooth = f64::from(self.tooth);
        let offset = (passed - tooth + 0.5 * teeth).rem_euclid(teeth) - 0.5 * teeth;
        offset.abs() <= 0.5 * c.geometry.transverse_contact_ratio
    }
}

impl Default for DamagedTooth {
    /// The paper's linear mesh with tooth 0 of wheel A at factor 0.6 (40 % reduction).
    fn default() -> Self {
        Self {
            law: Box::new(Linear::default()),
            wheel: WheelSide::A,
            tooth: 0,
            factor: 0.6,
        }
    }
}

#[typetag::serde(name = "damaged_tooth")]
impl StiffnessLaw for DamagedTooth {
    fn force(&self, c: &Compression) -> StiffnessParts {
        let parts = self.law.force(c);
        if self.in_mesh(c) {
            StiffnessParts {
                elastic: self.factor * parts.elastic,
                damping: self.factor * parts.damping,
            }
        } else {
            parts
        }
    }

    fn validate(&self) -> Result<(), GearError> {
        let factor = self.factor;
        require("factor", factor, (0.0..=1.0).contains(&factor), "in [0, 1]")?;
        self.law.validate().map_err(|e| e.prefixed("healthy"))
    }

    fn validate_for(&self, pair: &PairConstants) -> Result<(), GearError> {
        let teeth = self.wheel.teeth(pair);
        let tooth = f64::from(self.tooth);
        require(
            "tooth",
            tooth,
            tooth < teeth,
            "a tooth of the chosen wheel: 0 ≤ tooth < its number of teeth",
        )?;
        self.law
            .validate_for(pair)
            .map_err(|e| e.prefixed("healthy"))
    }
}

gear_core::inventory::submit! {
    StiffnessLawEntry {
        name: "damaged_tooth",
        summary: "any stiffness law times a factor while one damaged tooth is in mesh (linear paper mesh, tooth 0 of A, factor 0.6)",
        default: || Box::new(DamagedTooth::default()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{compression, geometry};
    use crate::MeshCycle;
    use approx::assert_relative_eq;

    fn damaged(wheel: WheelSide, tooth: u32) -> DamagedTooth {
        DamagedTooth::new(Box::new(Linear::default()), wheel, tooth, 0.6).unwrap()
    }

    #[test]
    fn tooth_at_the_pitch_point_for_both_wheels() {
        let law = damaged(WheelSide::A, 0);
        let pitch_a = TAU / 20.0;
        for (angle, tooth) in [(0.0, 0), (0.4, 0), (0.6, 1), (3.0, 3), (19.6, 0), (-0.4, 0)] {
            let c = compression(1e-6, 0.0, angle * pitch_a, 0.0);
            assert_eq!(law.tooth_at_pitch_point(&c), tooth, "A at {angle} pitches");
        }
        // Wheel B of the external 20/40 pair turns backwards: teeth 0, 39, 38, …
        let law = damaged(WheelSide::B, 0);
        let pitch_b = TAU / 40.0;
        for (angle, tooth) in [(0.0, 0), (-0.6, 39), (-1.0, 39), (-2.2, 38), (-39.7, 0)] {
            let c = compression(1e-6, 0.0, 0.0, angle * pitch_b);
            assert_eq!(law.tooth_at_pitch_point(&c), tooth, "B at {angle} pitches");
        }
    }

    #[test]
    fn reduced_while_the_tooth_is_in_mesh() {
        let eps = geometry().transverse_contact_ratio;
        let law = damaged(WheelSide::B, 38);
        let healthy = Linear::default().force(&compression(1e-6, 1e-3, 0.0, 0.0));
        let pitch_b = TAU / 40.0;
        // Tooth 38 is at the pitch point at −2 pitches (and at 38 = −2 mod 40).
        for (n, reduced) in [
            (-2.0, true),
            (38.0, true),
            (-2.0 + 0.49 * eps, true),
            (-2.0 - 0.49 * eps, true),
            (-2.0 + 0.51 * eps, false),
            (-2.0 - 0.51 * eps, false),
            (0.0, false),
            (-20.0, false),
        ] {
            let c = compression(1e-6, 1e-3, 0.0, n * pitch_b);
            assert_eq!(law.in_mesh(&c), reduced, "at {n} pitches");
            let f = law.force(&c);
            let k = if reduced { 0.6 } else { 1.0 };
            assert_relative_eq!(f.elastic, k * healthy.elastic, max_relative = 1e-14);
            assert_relative_eq!(f.damping, k * healthy.damping, max_relative = 1e-14);
        }
        // Wheel A: in mesh for one ε_α-wide window per revolution.
        let law = damaged(WheelSide::A, 5);
        let n = 200_000;
        let pitch_a = TAU / 20.0;
        let inside = (0..n)
            .filter(|i| {
                let angle = (*i as f64 / n as f64) * TAU - 3.0 * TAU;
                law.in_mesh(&compression(1e-6, 0.0, angle, 0.0))
            })
            .count();
        assert_relative_eq!(inside as f64 / n as f64, eps / 20.0, max_relative = 1e-3);
        assert!(law.in_mesh(&compression(1e-6, 0.0, 5.0 * pitch_a, 0.0)));
    }

    #[test]
    fn a_tooth_beyond_the_wheel_is_an_error_naming_the_teeth() {
        let pair = compression(0.0, 0.0, 0.0, 0.0).pair;
        assert_eq!(pair.teeth_a, 20.0);
        assert!(damaged(WheelSide::A, 19).validate_for(&pair).is_ok());
        let e = damaged(WheelSide::A, 999).validate_for(&pair).unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("`tooth` = 999") && text.contains("teeth"),
            "{text}"
        );
        let healthy = DamagedTooth::new(Box::new(damaged(WheelSide::B, 999)), WheelSide::A, 0, 0.6);
        let e = healthy
            .unwrap()
            .validate_for(&pair)
            .unwrap_err()
            .to_string();
        assert!(e.contains("`healthy.tooth` = 999"), "{e}");
    }

    #[test]
    fn wraps_any_law_and_validates_it() {
        let law = DamagedTooth::new(Box::new(MeshCycle::default()), WheelSide::A, 0, 0.0).unwrap();
        let f = law.force(&compression(1e-6, 1e-3, 0.0, 0.0));
        assert_eq!((f.elastic, f.damping), (0.0, 0.0));
        let e = DamagedTooth::new(Box::new(Linear::default()), WheelSide::A, 0, 1.5)
            .unwrap_err()
            .to_string();
        assert!(e.contains("factor") && e.contains("1.5"), "{e}");
        let e = DamagedTooth::new(Box::new(Linear::default()), WheelSide::A, 0, f64::NAN)
            .unwrap_err()
            .to_string();
        assert!(e.contains("factor") && e.contains("NaN"), "{e}");
        let bad = Linear {
            stiffness_per_width: -2.0,
            damping_per_width: 0.0,
        };
        let e = DamagedTooth::new(Box::new(bad), WheelSide::B, 0, 0.5)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("healthy.stiffness_per_width") && e.contains("-2"),
            "{e}"
        );
    }

    #[test]
    fn nested_law_round_trips_through_json() {
        let law = DamagedTooth::new(Box::new(MeshCycle::default()), WheelSide::B, 7, 0.8).unwrap();
        let json = serde_json::to_value(&law as &dyn StiffnessLaw).unwrap();
        assert_eq!(json["law"], "damaged_tooth");
        assert_eq!(json["healthy"]["law"], "mesh_cycle");
        assert_eq!(json["wheel"], "b");
        let back: Box<dyn StiffnessLaw> = serde_json::from_value(json.clone()).unwrap();
        assert_eq!(serde_json::to_value(&back).unwrap(), json);
    }
}
