//! Elasticity of the tooth contact.

use std::fmt::Debug;

use dyn_clone::DynClone;

use crate::error::GearError;
use crate::pair::{MeshGeometry, PairConstants};

/// The compression of the loaded flank pair and where the wheels are in the mesh cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compression {
    /// Compression δ along the line of action, m (positive: flanks pressed together).
    pub deformation: f64,
    /// Its rate dδ/dt, m/s.
    pub rate: f64,
    /// Angle of wheel A relative to the centre line, φ_A − θ, rad (position in the mesh
    /// cycle: z_A (φ_A − θ)/2π teeth have passed since assembly).
    pub angle_a: f64,
    /// Angle of wheel B relative to the centre line, φ_B − θ, rad.
    pub angle_b: f64,
    /// Teeth, base radii, base pitch, face width of the pair.
    pub pair: PairConstants,
    /// Working geometry at the current centre distance.
    pub geometry: MeshGeometry,
}

/// The two parts of the normal force: elastic (depends on δ) and damping (depends on dδ/dt).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffnessParts {
    /// Elastic part, N (≥ 0 for δ ≥ 0).
    pub elastic: f64,
    /// Damping part, N (any sign).
    pub damping: f64,
}

/// A mesh stiffness law: the normal force of the loaded flank from its compression.
///
/// The gear contact combines the parts: without backlash both flanks are in contact and the
/// force is `elastic + damping` (a spring-damper through zero); with clearance it is
/// `max(0, elastic + min(elastic, damping))` so the contact never pulls (MSL ElastoBacklash).
#[typetag::serde(tag = "law")]
pub trait StiffnessLaw: DynClone + Debug + Send + Sync {
    /// Elastic and damping parts of the normal force at compression `c.deformation` ≥ 0.
    fn force(&self, c: &Compression) -> StiffnessParts;

    /// Checks the parameters (a law read from a file has not been through a constructor);
    /// errors name the field and the value.
    fn validate(&self) -> Result<(), GearError> {
        Ok(())
    }

    /// Checks the parameters against the pair the law acts in (a tooth number against the
    /// wheel's teeth); the contact calls it when it is validated. Errors name the field and
    /// the value.
    fn validate_for(&self, _pair: &PairConstants) -> Result<(), GearError> {
        Ok(())
    }
}

dyn_clone::clone_trait_object!(StiffnessLaw);
