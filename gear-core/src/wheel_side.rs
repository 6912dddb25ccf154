//! Which wheel of a pair a quantity belongs to: A or B.

use serde::{Deserialize, Serialize};

use crate::pair::PairConstants;

/// One wheel of a pair: A or B (docs/conventions.md says which is which). A forcing error or
/// a damaged tooth follows one of them, and one of them drives the mesh.
///
/// Serialised as `"a"` or `"b"`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WheelSide {
    /// Wheel A (the pinion of an internal pair).
    #[default]
    A,
    /// Wheel B (the ring of an internal pair).
    B,
}

impl WheelSide {
    /// Of a pair of values `(a, b)` belonging to wheels A and B, this wheel's.
    pub fn pick<T>(self, a: T, b: T) -> T {
        match self {
            WheelSide::A => a,
            WheelSide::B => b,
        }
    }

    /// This wheel's number of teeth z.
    pub fn teeth(self, pair: &PairConstants) -> f64 {
        self.pick(pair.teeth_a, pair.teeth_b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn serialises_as_lower_case_letters() {
        assert_eq!(serde_json::to_string(&WheelSide::A).unwrap(), "\"a\"");
        assert_eq!(serde_json::to_string(&WheelSide::B).unwrap(), "\"b\"");
        let b: WheelSide = serde_json::from_str("\"b\"").unwrap();
        assert_eq!(b, WheelSide::B);
        assert!(serde_json::from_str::<WheelSide>("\"A\"").is_err());
    }

    #[test]
    fn picks_this_wheels_value() {
        assert_eq!(WheelSide::A.pick(1.0, 2.0), 1.0);
        assert_eq!(WheelSide::B.pick(1.0, 2.0), 2.0);
    }
}
