//! Tooth friction of a mesh.

use std::fmt::Debug;

use dyn_clone::DynClone;

use crate::error::GearError;
use crate::pair::{MeshGeometry, PairConstants};
use crate::wheel_side::WheelSide;

/// What a friction law may use: the mesh's loads, speeds and working geometry (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshState {
    /// Signed normal force F, N: positive on the drive flank (A pushes B forwards).
    pub flank_force: f64,
    /// The load the friction acts with, s·F, N, where s = `load_sign` is the mesh's load
    /// direction — a mode that flips only when s·F falls below −F_hys (hysteresis, 0.1 N by
    /// default). It equals |F| except inside the band |F| < F_hys around a load reversal, where it passes linearly
    /// through zero (so friction ∝ load has no kink there).
    pub friction_load: f64,
    /// The mesh's load direction s: ±1 in the stick-slip modes; for event-free laws the soft
    /// sign tanh(F/F_s) (F_s = `EVENT_FREE_LOAD_SMOOTHING`, 100 N), so s·F ≈ |F| without a kink.
    pub load_sign: f64,
    /// Pitch-line (rolling) speed v_w = r_wA (ω_A − θ̇), m/s, signed.
    pub pitch_line_speed: f64,
    /// Mean sliding speed v_g = (ω_A − ω_B) ḡ, m/s, signed (ḡ = `geometry.friction_lever`).
    pub sliding_speed: f64,
    /// Direction of sliding the friction opposes (±1): the sliding mode's, else sign(v_g).
    pub direction: f64,
    /// Sum velocity at the pitch point v_ΣC = 2 |v_w| sin α_w, m/s.
    pub sum_velocity: f64,
    /// Speed of wheel A relative to the centre line, ω_A − θ̇, rad/s.
    pub speed_a: f64,
    /// Speed of wheel B relative to the centre line, ω_B − θ̇, rad/s.
    pub speed_b: f64,
    /// Teeth, base radii, base pitch, face width of the pair.
    pub pair: PairConstants,
    /// Working geometry at the current centre distance (H_V, ρ_redC, ε, …).
    pub geometry: MeshGeometry,
}

impl MeshState {
    /// The wheel that delivers power into the mesh for relative motion in `direction` (sign
    /// of ω_A − ω_B): A (power flows A → B) when the load direction and the motion have the
    /// same sign (A's power F r_bA (ω_A − θ̇) > 0), else B.
    pub fn driving_wheel(&self, direction: f64) -> WheelSide {
        if self.load_sign * direction >= 0.0 {
            WheelSide::A
        } else {
            WheelSide::B
        }
    }
}

/// A tooth-friction law: the tangential friction force of the mesh while it slides, and —
/// for laws with stiction — the largest force it holds while stuck.
///
/// The mesh-cycle averaged friction acts as equal and opposite moments ∓F_t ḡ on the two
/// wheels, opposing their relative rotation ω_A − ω_B (docs/friction.md), so its loss power
/// is F_t |v_g| = F_t ḡ |ω_A − ω_B|.
///
/// Laws whose [`static_force`](FrictionLaw::static_force) is `None` are event-free: the
/// contact uses `sliding_force` with the sign of the sliding speed, and it must vanish
/// continuously at zero speed. Laws with stiction run the Forward / Stuck / Backward state
/// machine of the mesh element.
#[typetag::serde(tag = "law")]
pub trait FrictionLaw: DynClone + Debug + Send + Sync {
    /// Magnitude of the friction force F_t ≥ 0 (N) while the mesh slides in `mesh.direction`.
    fn sliding_force(&self, mesh: &MeshState) -> f64;

    /// The largest friction force (N) the stuck mesh holds against relative motion in
    /// `direction` (±1); `None` for laws without stiction (they never stick).
    fn static_force(&self, _mesh: &MeshState, _direction: f64) -> Option<f64> {
        None
    }

    /// Checks the parameters; errors name the field and the value.
    fn validate(&self) -> Result<(), GearError> {
        Ok(())
    }
}

dyn_clone::clone_trait_object!(FrictionLaw);
