//! The lubricant factor X_L of ISO/TR 13989-2 (DIN 3990-4).

use serde::{Deserialize, Serialize};

/// Lubricant type and its factor X_L (ISO/TR 13989-2 clause 5.1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Lubricant {
    /// Mineral oil, X_L = 1.0.
    #[default]
    Mineral,
    /// Polyalphaolefin, X_L = 0.8.
    Polyalphaolefin,
    /// Non-water-soluble polyglycol, X_L = 0.7.
    PolyglycolNonWaterSoluble,
    /// Water-soluble polyglycol, X_L = 0.6.
    PolyglycolWaterSoluble,
    /// Traction fluid, X_L = 1.5.
    TractionFluid,
    /// Phosphate ester, X_L = 1.3.
    PhosphateEster,
    /// Any other lubricant with its factor (> 0).
    Factor(f64),
}

impl Lubricant {
    /// The factor X_L.
    pub fn factor(self) -> f64 {
        match self {
            Lubricant::Mineral => 1.0,
            Lubricant::Polyalphaolefin => 0.8,
            Lubricant::PolyglycolNonWaterSoluble => 0.7,
            Lubricant::PolyglycolWaterSoluble => 0.6,
            Lubricant::TractionFluid => 1.5,
            Lubricant::PhosphateEster => 1.3,
            Lubricant::Factor(x) => x,
        }
    }
}
