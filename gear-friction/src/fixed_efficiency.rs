//! A constant mesh efficiency by power-flow direction.

use gear_core::catalogue::FrictionLawEntry;
use gear_core::{FrictionLaw, GearError, MeshState};
use serde::{Deserialize, Serialize};

use crate::efficiency::MeshLosses;
use gear_core::require_efficiency;

/// Fixed mesh efficiency: P_out = η P_in at steady state, η = `efficiency_a_to_b` when wheel A
/// drives and `efficiency_b_to_a` when B drives (the paper's 97 % per stage). The friction
/// force follows from [`MeshLosses::friction_force`]; the stuck mesh holds the same force
/// (stiction at the sliding value). Source: van der Linden & Tobolář 2015, §2.1, §3.3.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FixedEfficiency {
    /// η when A drives, in (0, 1].
    pub efficiency_a_to_b: f64,
    /// η when B drives, in (0, 1].
    pub efficiency_b_to_a: f64,
}

impl FixedEfficiency {
    /// Validated law.
    pub fn new(efficiency_a_to_b: f64, efficiency_b_to_a: f64) -> Result<Self, GearError> {
        let law = Self {
            efficiency_a_to_b,
            efficiency_b_to_a,
        };
        law.validate()?;
        Ok(law)
    }

    fn losses(&self) -> MeshLosses {
        MeshLosses {
            a_to_b: self.efficiency_a_to_b,
            b_to_a: self.efficiency_b_to_a,
            no_load_a_drives: 0.0,
            no_load_b_drives: 0.0,
        }
    }
}

impl Default for FixedEfficiency {
    /// The paper's 97 % in both directions.
    fn default() -> Self {
        Self {
            efficiency_a_to_b: 0.97,
            efficiency_b_to_a: 0.97,
        }
    }
}

#[typetag::serde(name = "fixed_efficiency")]
impl FrictionLaw for FixedEfficiency {
    fn sliding_force(&self, mesh: &MeshState) -> f64 {
        self.losses().friction_force(mesh, mesh.direction)
    }

    fn static_force(&self, mesh: &MeshState, direction: f64) -> Option<f64> {
        Some(self.losses().friction_force(mesh, direction))
    }

    fn validate(&self) -> Result<(), GearError> {
        require_efficiency("efficiency_a_to_b", self.efficiency_a_to_b)?;
        require_efficiency("efficiency_b_to_a", self.efficiency_b_to_a)?;
        Ok(())
    }
}

gear_core::inventory::submit! {
    FrictionLawEntry {
        name: "fixed_efficiency",
        summary: "constant mesh efficiency by power-flow direction (paper: 97 % per stage), with stiction",
        default: || Box::new(FixedEfficiency::default()),
    }
}
