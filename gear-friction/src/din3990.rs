//! Mean coefficient of friction after DIN 3990-4 / ISO/TR 13989-2.

use gear_core::bounds::HOLD_SUM_VELOCITY;
use gear_core::catalogue::FrictionLawEntry;
use gear_core::{require_positive, FrictionLaw, GearError, MeshState};
use serde::{Deserialize, Serialize};

use crate::lubricant::Lubricant;
use crate::MeshLosses;

/// DIN 3990-4 / ISO/TR 13989-2 mean coefficient of friction at the pitch point:
///
/// μ_mC = 0.045 (w_Bt K_Bγ / (v_ΣC ρ_redC))^0.2 η_oil^−0.05 X_R X_L,  X_R = 2.2 (R_a/ρ_redC)^0.25
///
/// in the standard's units: w_Bt = K F_t / b in N/mm (F_t = |F_n| cos α at the reference
/// circle, K = K_A K_V K_Hβ K_Hα), v_ΣC in m/s, ρ_redC in mm, η_oil in mPa·s, R_a in µm.
/// K_Bγ = 1 (spur gears, ε_γ ≤ 2). Clamps of clause 5.1: w_Bt ≥ 150 N/mm, reference-circle
/// speed ≤ 50 m/s. The formula grows without bound as v_ΣC → 0: below `minimum_sum_velocity`
/// μ is held at its value there (the standard's validity limit is 1 m/s at the reference
/// circle; below it the standard only says the real μ is higher). The static limit of the
/// stuck mode is the formula evaluated at `static_sum_velocity` — by default the hold
/// velocity, so static and low-speed sliding friction agree; a lower value is an *assumption
/// beyond the standard* (the paper's "low speeds lead to high friction"): the implied static
/// μ_s = μ(v_static) = μ(v_hold) (v_hold / v_static)^0.2 ([`Din3990::static_coefficient`]);
/// above μ_s ≈ 0.15 it exceeds what lubricated boundary friction of steel gears gives. The mesh
/// loses μ H_V of the transmitted power (η = 1 − μ H_V). Parameters in SI (Pa·s, m, m/s); the
/// conversion to the standard's units is in [`Din3990::coefficient`]. Source: DIN 3990-4 and
/// ISO/TR 13989-2:2000 (integral temperature method), formulas (1)–(7) and clause 5.1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Din3990 {
    /// Dynamic viscosity of the oil at its inlet temperature η_oil, Pa·s.
    pub viscosity: f64,
    /// Mean arithmetic roughness of both flanks R_a, m.
    pub roughness: f64,
    /// Lubricant type (X_L).
    #[serde(default)]
    pub lubricant: Lubricant,
    /// Load factor K_A K_V K_Hβ K_Hα (dimensionless).
    #[serde(default = "one")]
    pub load_factor: f64,
    /// Sum velocity below which μ is held, m/s (default 2 sin 20° ≈ 0.684: 1 m/s at the pitch line).
    #[serde(default = "default_minimum_sum_velocity")]
    pub minimum_sum_velocity: f64,
    /// Sum velocity at which the static (stuck) limit is evaluated, m/s (default: the hold
    /// velocity `minimum_sum_velocity`; `null` in a file is the default).
    #[serde(default)]
    pub static_sum_velocity: Option<f64>,
}

fn one() -> f64 {
    1.0
}

fn default_minimum_sum_velocity() -> f64 {
    2.0 * 20f64.to_radians().sin()
}

impl Default for Din3990 {
    /// 10 mPa·s mineral oil, R_a = 0.5 µm (the worked example of docs/friction.md).
    fn default() -> Self {
        Self {
            viscosity: 0.010,
            roughness: 0.5e-6,
            lubricant: Lubricant::Mineral,
            load_factor: 1.0,
            minimum_sum_velocity: default_minimum_sum_velocity(),
            static_sum_velocity: None,
        }
    }
}

impl Din3990 {
    /// Validated law.
    pub fn new(viscosity: f64, roughness: f64, lubricant: Lubricant) -> Result<Self, GearError> {
        let law = Self {
            viscosity,
            roughness,
            lubricant,
            ..Self::default()
        };
        law.validate()?;
        Ok(law)
    }

    /// μ_mC at sum velocity `sum_velocity` (m/s, held at `minimum_sum_velocity` below it) and
    /// the mesh's load and geometry.
    pub fn coefficient_at(&self, mesh: &MeshState, sum_velocity: f64) -> f64 {
        self.coefficient_held_at(mesh, sum_velocity, self.minimum_sum_velocity)
    }

    /// The static coefficient μ_s: the formula at `static_sum_velocity` (the hold velocity by
    /// default).
    pub fn static_coefficient(&self, mesh: &MeshState) -> f64 {
        let v = self
            .static_sum_velocity
            .unwrap_or(self.minimum_sum_velocity);
        self.coefficient_held_at(mesh, v, v.min(self.minimum_sum_velocity))
    }

    /// μ_mC at `sum_velocity`, held below `hold`.
    fn coefficient_held_at(&self, mesh: &MeshState, sum_velocity: f64, hold: f64) -> f64 {
        let g = &mesh.geometry;
        let b_mm = mesh.pair.face_width * 1e3;
        let tangential = mesh.friction_load * mesh.pair.pressure_angle.cos();
        let w_bt = (self.load_factor * tangential / b_mm).max(150.0);
        // v = v_ΣC / (2 tan α_w cos α) is the reference-circle speed; clamp it at 50 m/s.
        let v_max = 100.0 * g.pressure_angle.tan() * mesh.pair.pressure_angle.cos();
        let v_sum = sum_velocity.clamp(hold, v_max.max(hold));
        let rho_mm = g.reduced_radius * 1e3;
        let x_r = 2.2 * (self.roughness * 1e6 / rho_mm).powf(0.25);
        0.045
            * (w_bt / (v_sum * rho_mm)).powf(0.2)
            * (self.viscosity * 1e3).powf(-0.05)
            * x_r
            * self.lubricant.factor()
    }

    /// μ_mC at the mesh's current sum velocity.
    pub fn coefficient(&self, mesh: &MeshState) -> f64 {
        self.coefficient_at(mesh, mesh.sum_velocity)
    }
}

#[typetag::serde(name = "din3990")]
impl FrictionLaw for Din3990 {
    fn sliding_force(&self, mesh: &MeshState) -> f64 {
        MeshLosses::of_coefficient(self.coefficient(mesh), mesh)
            .friction_force(mesh, mesh.direction)
    }

    fn static_force(&self, mesh: &MeshState, direction: f64) -> Option<f64> {
        let mu = self.static_coefficient(mesh);
        Some(MeshLosses::of_coefficient(mu, mesh).friction_force(mesh, direction))
    }

    fn validate(&self) -> Result<(), GearError> {
        require_positive("viscosity", self.viscosity)?;
        require_positive("roughness", self.roughness)?;
        require_positive("lubricant", self.lubricant.factor())?;
        require_positive("load_factor", self.load_factor)?;
        HOLD_SUM_VELOCITY.check("minimum_sum_velocity", self.minimum_sum_velocity)?;
        if let Some(v) = self.static_sum_velocity {
            HOLD_SUM_VELOCITY.check("static_sum_velocity", v)?;
        }
        Ok(())
    }
}

gear_core::inventory::submit! {
    FrictionLawEntry {
        name: "din3990",
        summary: "DIN 3990-4 / ISO/TR 13989-2 mean friction coefficient (η = 1 − μ H_V), held below a minimum sum velocity, with stiction",
        default: || Box::new(Din3990::default()),
    }
}
