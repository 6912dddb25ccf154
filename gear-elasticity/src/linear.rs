//! Linear mesh stiffness and damping per unit face width.

use gear_core::bounds::{DAMPING_PER_WIDTH, STIFFNESS_PER_WIDTH};
use gear_core::catalogue::StiffnessLawEntry;
use gear_core::{Compression, GearError, StiffnessLaw, StiffnessParts};
use serde::{Deserialize, Serialize};

/// Linear mesh stiffness and damping proportional to the face width b:
///
/// F_elastic = c_γ b δ,  F_damping = d b dδ/dt
///
/// with c_γ in N/m per metre of face width (N/m²) and d in N·s/m per metre (N·s/m²).
/// The paper (§3.3) uses 20e6 N/m and 20e3 N·s/m per **millimetre**, i.e.
/// c_γ = 2e10 N/m², d = 2e7 N·s/m² ([`Linear::per_mm`]). Source: van der Linden & Tobolář 2015.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Linear {
    /// Mesh stiffness per face width c_γ, N/m².
    pub stiffness_per_width: f64,
    /// Mesh damping per face width d, N·s/m².
    pub damping_per_width: f64,
}

impl Linear {
    /// Validated law from SI values (N/m², N·s/m²).
    pub fn new(stiffness_per_width: f64, damping_per_width: f64) -> Result<Self, GearError> {
        let law = Self {
            stiffness_per_width,
            damping_per_width,
        };
        law.validate()?;
        Ok(law)
    }

    /// Validated law from values per millimetre of face width (N/m/mm, N·s/m/mm).
    pub fn per_mm(stiffness_per_mm: f64, damping_per_mm: f64) -> Result<Self, GearError> {
        Self::new(stiffness_per_mm * 1e3, damping_per_mm * 1e3)
    }

    /// Mesh stiffness c_γ b (N/m) for face width b (m).
    pub fn stiffness(&self, face_width: f64) -> f64 {
        self.stiffness_per_width * face_width
    }

    /// Mesh damping d b (N·s/m) for face width b (m).
    pub fn damping(&self, face_width: f64) -> f64 {
        self.damping_per_width * face_width
    }
}

impl Default for Linear {
    /// The paper's mesh: 20e6 N/m and 20e3 N·s/m per mm of face width.
    fn default() -> Self {
        Self {
            stiffness_per_width: 2e10,
            damping_per_width: 2e7,
        }
    }
}

#[typetag::serde(name = "linear")]
impl StiffnessLaw for Linear {
    fn force(&self, c: &Compression) -> StiffnessParts {
        StiffnessParts {
            elastic: self.stiffness(c.pair.face_width) * c.deformation,
            damping: self.damping(c.pair.face_width) * c.rate,
        }
    }

    fn validate(&self) -> Result<(), GearError> {
        STIFFNESS_PER_WIDTH.check("stiffness_per_width", self.stiffness_per_width)?;
        DAMPING_PER_WIDTH.check("damping_per_width", self.damping_per_width)?;
        Ok(())
    }
}

gear_core::inventory::submit! {
    StiffnessLawEntry {
        name: "linear",
        summary: "linear mesh stiffness and damping per face width (paper: 20e6 N/m, 20e3 N·s/m per mm)",
        default: || Box::new(Linear::default()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_or_nan_values_are_rejected_by_name() {
        let e = Linear::new(-1.0, 0.0).unwrap_err().to_string();
        assert!(e.contains("stiffness_per_width") && e.contains("-1"), "{e}");
        let e = Linear::new(1.0, f64::NAN).unwrap_err().to_string();
        assert!(e.contains("damping_per_width") && e.contains("NaN"), "{e}");
    }

    #[test]
    fn paper_values_per_mm() {
        let l = Linear::per_mm(20e6, 20e3).unwrap();
        assert_eq!(l, Linear::default());
        assert_eq!(l.damping(0.02), 4e5);
    }
}
