//! Turning efficiencies (and no-load torques) into the mesh friction force.

use gear_core::{MeshState, WheelSide};

/// Losses of one mesh by power-flow direction, as in MSL `LossyGear`: mesh efficiencies for
/// A driving (η_mf1) and B driving (η_mf2), and no-load (bearing) torques referred to wheel A.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshLosses {
    /// Efficiency η_mf1 when wheel A drives, in (0, 1].
    pub a_to_b: f64,
    /// Efficiency η_mf2 when wheel B drives, in (0, 1].
    pub b_to_a: f64,
    /// No-load torque τ_bf1 when A drives, N·m, referred to A.
    pub no_load_a_drives: f64,
    /// No-load torque τ_bf2 when B drives, N·m, referred to A.
    pub no_load_b_drives: f64,
}

impl MeshLosses {
    /// The same efficiency in both directions, no no-load torque.
    pub fn symmetric(efficiency: f64) -> Self {
        Self {
            a_to_b: efficiency,
            b_to_a: efficiency,
            no_load_a_drives: 0.0,
            no_load_b_drives: 0.0,
        }
    }

    /// The losses of a mesh with tooth friction coefficient μ: η = 1 − μ H_V both ways
    /// (H_V = `mesh.geometry.loss_factor`; P_VZP = P_in μ H_V after Niemann & Winter), held
    /// at ≥ 1e-6; the conversion every μ-law (`coulomb`, `din3990`, …) uses.
    pub fn of_coefficient(mu: f64, mesh: &MeshState) -> Self {
        Self::symmetric((1.0 - mu * mesh.geometry.loss_factor).max(1e-6))
    }

    /// The friction force F_t (N) whose mesh-cycle averaged moment M = F_t ḡ makes the mesh
    /// transmit with these losses for relative motion in `direction` (docs/friction.md):
    ///
    /// - A drives: M = ((1 − η_mf1) T + τ_bf1) / (η_mf1 + k/i)
    /// - B drives: M = ((1 − η_mf2) T + η_mf2 τ_bf2) / (1 + k η_mf2 / i)
    ///
    /// with T = |F_n| r_bA the mesh torque on A, i = r_bB / r_bA, k = +1 external, −1 internal.
    /// At steady state P_out = η P_in − (no-load loss) exactly, as in MSL LossyGear. For an
    /// internal pair A driving needs η_mf1 > 1/i; lower values are held at that bound + 1e-3.
    pub fn friction_force(&self, mesh: &MeshState, direction: f64) -> f64 {
        let p = &mesh.pair;
        let (k, i) = (p.kind_sign, p.base_radius_b / p.base_radius_a);
        let torque = mesh.friction_load * p.base_radius_a;
        let moment = match mesh.driving_wheel(direction) {
            WheelSide::A => {
                let eta = self.a_to_b;
                ((1.0 - eta) * torque + self.no_load_a_drives) / (eta + k / i).max(1e-3)
            }
            WheelSide::B => {
                let eta = self.b_to_a;
                ((1.0 - eta) * torque + eta * self.no_load_b_drives) / (1.0 + k * eta / i).max(1e-3)
            }
        };
        moment / mesh.geometry.friction_lever
    }
}
