//! Several forcing errors acting together.

use gear_core::catalogue::ForcingErrorEntry;
use gear_core::{ForcingError, ForcingValue, GearError, PairConstants, WheelSide};
use serde::{Deserialize, Serialize};

use crate::Eccentricity;

/// The sum of forcing errors: Δ_AB,0 = Σ_i Δ_i(φ_A, φ_B), derivatives summed — e.g. the
/// eccentricities of both wheels of a stage (paper §5.3). Units as the terms (m, m/rad).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sum {
    /// The summed forcing errors.
    pub terms: Vec<Box<dyn ForcingError>>,
}

impl Sum {
    /// Validated sum of `terms`.
    pub fn new(terms: Vec<Box<dyn ForcingError>>) -> Result<Self, GearError> {
        let law = Self { terms };
        law.validate()?;
        Ok(law)
    }
}

impl Default for Sum {
    /// 10 µm eccentricity on both wheels (the paper's §5.3).
    fn default() -> Self {
        let eccentric = |wheel| -> Box<dyn ForcingError> {
            Box::new(Eccentricity {
                wheel,
                ..Eccentricity::default()
            })
        };
        Self {
            terms: vec![eccentric(WheelSide::A), eccentric(WheelSide::B)],
        }
    }
}

#[typetag::serde(name = "sum")]
impl ForcingError for Sum {
    fn evaluate(&self, angle_a: f64, angle_b: f64, pair: &PairConstants) -> ForcingValue {
        self.terms.iter().fold(ForcingValue::default(), |acc, t| {
            let v = t.evaluate(angle_a, angle_b, pair);
            ForcingValue {
                distance: acc.distance + v.distance,
                d_angle_a: acc.d_angle_a + v.d_angle_a,
                d_angle_b: acc.d_angle_b + v.d_angle_b,
            }
        })
    }

    fn validate(&self) -> Result<(), GearError> {
        for (i, t) in self.terms.iter().enumerate() {
            t.validate()
                .map_err(|e| e.prefixed(&format!("terms[{i}]")))?;
        }
        Ok(())
    }
}

gear_core::inventory::submit! {
    ForcingErrorEntry {
        name: "sum",
        summary: "sum of forcing errors, e.g. eccentricities of both wheels (default: 10 µm on A and B)",
        default: || Box::new(Sum::default()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_values_and_derivatives_and_names_bad_terms() {
        let pair = crate::test_support::pair();
        let s = Sum::default();
        let (a, b) = (0.3, -1.1);
        let v = s.evaluate(a, b, &pair);
        let (ea, eb) = (
            Eccentricity {
                wheel: WheelSide::A,
                ..Eccentricity::default()
            }
            .evaluate(a, b, &pair),
            Eccentricity {
                wheel: WheelSide::B,
                ..Eccentricity::default()
            }
            .evaluate(a, b, &pair),
        );
        assert!((v.distance - ea.distance - eb.distance).abs() < 1e-18);
        assert!(
            (v.d_angle_a - ea.d_angle_a).abs() < 1e-18
                && (v.d_angle_b - eb.d_angle_b).abs() < 1e-18
        );
        let bad: Box<dyn ForcingError> = Box::new(Eccentricity {
            eccentricity: -1.0,
            ..Eccentricity::default()
        });
        let e = Sum::new(vec![Box::new(crate::NoError), bad])
            .unwrap_err()
            .to_string();
        assert!(e.contains("terms[1].eccentricity"), "{e}");
    }
}
