//! The three replaceable functions of a gear contact (the paper's "replaceable functions"),
//! as object-safe, cloneable traits serialised by name (`{"law": "linear", ...}`).

mod forcing;
mod friction;
mod stiffness;

pub use forcing::{ForcingError, ForcingValue};
pub use friction::{FrictionLaw, MeshState};
pub use stiffness::{Compression, StiffnessLaw, StiffnessParts};
