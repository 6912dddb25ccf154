//! Which wheel of the pair a forcing error follows.

use gear_core::{ForcingValue, PairConstants};
use serde::{Deserialize, Serialize};

/// The wheel whose angle relative to the centre line, φ_w = φ − θ, drives a forcing error.
///
/// Serialised as `"a"` or `"b"`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Wheel {
    /// Wheel A (the pinion of an internal pair).
    #[default]
    A,
    /// Wheel B (the ring of an internal pair).
    B,
}

impl Wheel {
    /// The chosen wheel's angle φ_w from the two angles passed to `ForcingError::evaluate`, rad.
    pub fn angle(self, angle_a: f64, angle_b: f64) -> f64 {
        match self {
            Wheel::A => angle_a,
            Wheel::B => angle_b,
        }
    }

    /// The chosen wheel's number of teeth z_w.
    pub fn teeth(self, pair: &PairConstants) -> f64 {
        match self {
            Wheel::A => pair.teeth_a,
            Wheel::B => pair.teeth_b,
        }
    }

    /// A forcing value Δ₀ that depends on this wheel's angle only, with its derivative
    /// dΔ₀/dφ_w (m/rad) in this wheel's slot and zero in the other.
    pub fn value(self, distance: f64, derivative: f64) -> ForcingValue {
        match self {
            Wheel::A => ForcingValue {
                distance,
                d_angle_a: derivative,
                d_angle_b: 0.0,
            },
            Wheel::B => ForcingValue {
                distance,
                d_angle_a: 0.0,
                d_angle_b: derivative,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn serialises_as_lower_case_letters() {
        assert_eq!(serde_json::to_string(&Wheel::A).unwrap(), "\"a\"");
        assert_eq!(serde_json::to_string(&Wheel::B).unwrap(), "\"b\"");
        let b: Wheel = serde_json::from_str("\"b\"").unwrap();
        assert_eq!(b, Wheel::B);
        assert!(serde_json::from_str::<Wheel>("\"A\"").is_err());
    }

    #[test]
    fn picks_the_angle_and_the_derivative_slot() {
        assert_eq!(Wheel::A.angle(1.0, 2.0), 1.0);
        assert_eq!(Wheel::B.angle(1.0, 2.0), 2.0);
        let v = Wheel::B.value(3.0, 4.0);
        assert_eq!((v.distance, v.d_angle_a, v.d_angle_b), (3.0, 0.0, 4.0));
        let v = Wheel::A.value(3.0, 4.0);
        assert_eq!((v.distance, v.d_angle_a, v.d_angle_b), (3.0, 4.0, 0.0));
    }
}
