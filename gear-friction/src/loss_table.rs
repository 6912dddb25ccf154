//! The MSL LossyGear loss table.

use gear_core::catalogue::FrictionLawEntry;
use gear_core::{
    require, require_efficiency, require_non_negative, FrictionLaw, GearError, InvalidParameter,
    MeshState,
};
use serde::{Deserialize, Serialize};

use crate::efficiency::MeshLosses;

/// MSL `Rotational.Components.LossyGear` loss table, so Modelica gearboxes port unchanged:
/// rows `[|ω_A|, η_mf1, η_mf2, τ_bf1, τ_bf2]` — speed of wheel A relative to the carrier
/// (rad/s), mesh efficiency when A drives and when B drives, no-load (bearing) friction torque
/// referred to A for each direction (N·m). Linear interpolation in |ω_A|, linear extrapolation
/// from the last two rows (one row: constant). LossyGear's four quadrant rules follow from
/// [`MeshLosses::friction_force`]; at rest the table's first-row values set the static limit
/// of the stuck mode (the gear can lock). Source: Pelchen, Schweiger & Otter 2002 (MSL
/// `LossyGear`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LossTable {
    /// Rows [|ω_A| rad/s, η_mf1, η_mf2, τ_bf1 N·m, τ_bf2 N·m], |ω_A| strictly increasing.
    pub rows: Vec<[f64; 5]>,
}

impl LossTable {
    /// Validated table.
    pub fn new(rows: Vec<[f64; 5]>) -> Result<Self, GearError> {
        let law = Self { rows };
        law.validate()?;
        Ok(law)
    }

    /// The interpolated losses at |ω_A| = `speed`.
    pub fn losses_at(&self, speed: f64) -> MeshLosses {
        let row = |r: &[f64; 5]| MeshLosses {
            a_to_b: r[1],
            b_to_a: r[2],
            no_load_a_drives: r[3],
            no_load_b_drives: r[4],
        };
        if self.rows.len() < 2 {
            return self
                .rows
                .first()
                .map(row)
                .unwrap_or(MeshLosses::symmetric(1.0));
        }
        let i = self
            .rows
            .partition_point(|r| r[0] <= speed)
            .clamp(1, self.rows.len() - 1);
        let (r0, r1) = (&self.rows[i - 1], &self.rows[i]);
        let w = (speed - r0[0]) / (r1[0] - r0[0]);
        let lerp = |k: usize| r0[k] + w * (r1[k] - r0[k]);
        MeshLosses {
            a_to_b: lerp(1).clamp(1e-6, 1.0),
            b_to_a: lerp(2).clamp(1e-6, 1.0),
            no_load_a_drives: lerp(3).max(0.0),
            no_load_b_drives: lerp(4).max(0.0),
        }
    }
}

impl Default for LossTable {
    /// MSL LossyGearDemo1: 50 % efficiency both ways, no bearing friction.
    fn default() -> Self {
        Self {
            rows: vec![[0.0, 0.5, 0.5, 0.0, 0.0]],
        }
    }
}

#[typetag::serde(name = "loss_table")]
impl FrictionLaw for LossTable {
    fn sliding_force(&self, mesh: &MeshState) -> f64 {
        self.losses_at(mesh.speed_a.abs())
            .friction_force(mesh, mesh.direction)
    }

    fn static_force(&self, mesh: &MeshState, direction: f64) -> Option<f64> {
        Some(self.losses_at(0.0).friction_force(mesh, direction))
    }

    fn validate(&self) -> Result<(), GearError> {
        if self.rows.is_empty() {
            return Err(InvalidParameter::new("rows", 0.0, "at least one row").into());
        }
        for (i, r) in self.rows.iter().enumerate() {
            let field = |c: &str| format!("rows[{i}].{c}");
            let increasing = i == 0 || r[0] > self.rows[i - 1][0];
            let speed_ok = r[0].is_finite() && r[0] >= 0.0 && increasing;
            require(
                field("speed"),
                r[0],
                speed_ok,
                "finite, >= 0 and strictly increasing",
            )?;
            require_efficiency(field("eta_mf1"), r[1])?;
            require_efficiency(field("eta_mf2"), r[2])?;
            require_non_negative(field("tau_bf1"), r[3])?;
            require_non_negative(field("tau_bf2"), r[4])?;
        }
        Ok(())
    }
}

gear_core::inventory::submit! {
    FrictionLawEntry {
        name: "loss_table",
        summary: "MSL LossyGear loss table [|ω|, η_mf1, η_mf2, τ_bf1, τ_bf2], with stiction",
        default: || Box::new(LossTable::default()),
    }
}
