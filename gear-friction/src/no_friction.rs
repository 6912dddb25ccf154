//! The frictionless mesh.

use gear_core::catalogue::FrictionLawEntry;
use gear_core::{FrictionLaw, MeshState};
use serde::{Deserialize, Serialize};

/// No tooth friction: F_t = 0 (a lossless mesh, η = 1).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct NoFriction;

#[typetag::serde(name = "none")]
impl FrictionLaw for NoFriction {
    fn sliding_force(&self, _mesh: &MeshState) -> f64 {
        0.0
    }
}

gear_core::inventory::submit! {
    FrictionLawEntry {
        name: "none",
        summary: "no tooth friction: F_t = 0, lossless mesh",
        default: || Box::new(NoFriction),
    }
}
