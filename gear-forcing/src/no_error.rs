//! The perfect mesh without forcing error.

use gear_core::catalogue::ForcingErrorEntry;
use gear_core::{ForcingError, ForcingValue, PairConstants};
use serde::{Deserialize, Serialize};

/// No forcing error: Δ_AB,0 = 0 and both partial derivatives zero.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct NoError;

#[typetag::serde(name = "none")]
impl ForcingError for NoError {
    fn evaluate(&self, _angle_a: f64, _angle_b: f64, _pair: &PairConstants) -> ForcingValue {
        ForcingValue::default()
    }
}

gear_core::inventory::submit! {
    ForcingErrorEntry {
        name: "none",
        summary: "no forcing error: Δ_AB,0 = 0",
        default: || Box::new(NoError),
    }
}
