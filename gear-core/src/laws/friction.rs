//! Tooth friction of a mesh.

use std::fmt::Debug;

use dyn_clone::DynClone;

use crate::error::GearError;
use crate::pair::{MeshGeometry, PairConstants};

/// What a friction law may use: the mesh's loads, speeds and working geometry (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshState {
    /// Magnitude of the normal (line-of-action) force |F_n|, N.
    pub normal_force: f64,
    /// Pitch-line (rolling) speed v_w = r_wA (ω_A − θ̇), m/s, signed.
    pub pitch_line_speed: f64,
    /// Mean sliding speed v_g = (ω_A − ω_B) ḡ, m/s, signed (ḡ = `geometry.friction_lever`).
    pub sliding_speed: f64,
    /// Sum velocity at the pitch point v_ΣC = 2 |v_w| sin α_w, m/s.
    pub sum_velocity: f64,
    /// Power flowing from wheel A into the mesh, −τ_A,n (ω_A − θ̇), W (positive: A drives).
    pub power_from_a: f64,
    /// Speed of wheel A relative to the centre line, ω_A − θ̇, rad/s.
    pub speed_a: f64,
    /// Speed of wheel B relative to the centre line, ω_B − θ̇, rad/s.
    pub speed_b: f64,
    /// Teeth, base radii, base pitch, face width of the pair.
    pub pair: PairConstants,
    /// Working geometry at the current centre distance (H_V, ρ_redC, ε, …).
    pub geometry: MeshGeometry,
}

/// A tooth-friction law: the tangential friction force of the mesh while it slides.
///
/// The mesh-cycle averaged friction acts as equal and opposite moments ∓F_t ḡ on the two
/// wheels, opposing their relative rotation ω_A − ω_B (docs/conventions.md), so its loss power
/// is F_t |v_g| = F_t ḡ |ω_A − ω_B| and η = 1 − μ H_V at steady state for F_t = μ |F_n|.
#[typetag::serde(tag = "law")]
pub trait FrictionLaw: DynClone + Debug + Send + Sync {
    /// Magnitude of the friction force F_t ≥ 0 (N) while the mesh slides.
    fn sliding_force(&self, mesh: &MeshState) -> f64;

    /// Checks the parameters; errors name the field and the value.
    fn validate(&self) -> Result<(), GearError> {
        Ok(())
    }
}

dyn_clone::clone_trait_object!(FrictionLaw);
