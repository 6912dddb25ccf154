//! Mean coefficient of friction after Niemann & Winter (Schlenk).

use gear_core::catalogue::FrictionLawEntry;
use gear_core::{require_positive, FrictionLaw, GearError, MeshState};
use serde::{Deserialize, Serialize};

use crate::MeshLosses;

/// Niemann & Winter (Maschinenelemente II) mean coefficient of friction after Schlenk (FZG):
///
/// μ_mz = 0.048 ((F_bt / b) / (v_ΣC ρ_C))^0.2 η_oil^−0.05 R_a^0.25 X_L
///
/// in its units: F_bt = |F_n| the transverse force in the plane of action in N, b in mm, v_ΣC
/// in m/s, ρ_C (= ρ_redC) in mm, η_oil in mPa·s, R_a in µm. No load or speed clamps, but
/// below `minimum_sum_velocity` μ is held, and that value sets the static limit of the stuck
/// mode. The mesh loses μ H_V of the transmitted power. Parameters in SI (Pa·s, m, m/s).
/// Source: Niemann & Winter, Maschinenelemente II, after Schlenk (FZG), as implemented in
/// GEARpie (`CLASSES/CONTACT.py`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NiemannWinter {
    /// Dynamic viscosity at operating temperature η_oil, Pa·s.
    pub viscosity: f64,
    /// Mean arithmetic roughness of both flanks R_a, m.
    pub roughness: f64,
    /// Lubricant factor X_L (mineral oil 0.846 in GEARpie; 1.0 reproduces the worked example).
    #[serde(default = "one")]
    pub lubricant_factor: f64,
    /// Sum velocity below which μ is held, m/s.
    #[serde(default = "default_minimum_sum_velocity")]
    pub minimum_sum_velocity: f64,
}

fn one() -> f64 {
    1.0
}

fn default_minimum_sum_velocity() -> f64 {
    2.0 * 20f64.to_radians().sin()
}

impl Default for NiemannWinter {
    /// 10 mPa·s, R_a = 0.5 µm, X_L = 1 (the worked example of docs/friction.md).
    fn default() -> Self {
        Self {
            viscosity: 0.010,
            roughness: 0.5e-6,
            lubricant_factor: 1.0,
            minimum_sum_velocity: default_minimum_sum_velocity(),
        }
    }
}

impl NiemannWinter {
    /// Validated law.
    pub fn new(viscosity: f64, roughness: f64, lubricant_factor: f64) -> Result<Self, GearError> {
        let law = Self {
            viscosity,
            roughness,
            lubricant_factor,
            ..Self::default()
        };
        law.validate()?;
        Ok(law)
    }

    /// μ_mz at sum velocity `sum_velocity` (m/s).
    pub fn coefficient_at(&self, mesh: &MeshState, sum_velocity: f64) -> f64 {
        let line_load = mesh.friction_load.max(0.0) / (mesh.pair.face_width * 1e3);
        let v_sum = sum_velocity.max(self.minimum_sum_velocity);
        let rho_mm = mesh.geometry.reduced_radius * 1e3;
        0.048
            * (line_load / (v_sum * rho_mm)).powf(0.2)
            * (self.viscosity * 1e3).powf(-0.05)
            * (self.roughness * 1e6).powf(0.25)
            * self.lubricant_factor
    }

    /// μ_mz at the mesh's current sum velocity.
    pub fn coefficient(&self, mesh: &MeshState) -> f64 {
        self.coefficient_at(mesh, mesh.sum_velocity)
    }
}

#[typetag::serde(name = "niemann_winter")]
impl FrictionLaw for NiemannWinter {
    fn sliding_force(&self, mesh: &MeshState) -> f64 {
        MeshLosses::of_coefficient(self.coefficient(mesh), mesh)
            .friction_force(mesh, mesh.direction)
    }

    fn static_force(&self, mesh: &MeshState, direction: f64) -> Option<f64> {
        let mu = self.coefficient_at(mesh, self.minimum_sum_velocity);
        Some(MeshLosses::of_coefficient(mu, mesh).friction_force(mesh, direction))
    }

    fn validate(&self) -> Result<(), GearError> {
        require_positive("viscosity", self.viscosity)?;
        require_positive("roughness", self.roughness)?;
        require_positive("lubricant_factor", self.lubricant_factor)?;
        gear_core::bounds::HOLD_SUM_VELOCITY
            .check("minimum_sum_velocity", self.minimum_sum_velocity)?;
        Ok(())
    }
}

gear_core::inventory::submit! {
    FrictionLawEntry {
        name: "niemann_winter",
        summary: "Niemann–Winter (Schlenk) mean friction coefficient (η = 1 − μ H_V), with stiction",
        default: || Box::new(NiemannWinter::default()),
    }
}
