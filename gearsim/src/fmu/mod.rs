//! FMU export (FMI 2.0 Co-Simulation, docs/fmu.md): a model file's `fmu` section resolved to
//! FMI variables ([`Interface`]), parameter values applied by rebuilding the model
//! ([`with_parameters`]), the `modelDescription.xml` ([`model_description`]) and the archive
//! ([`package`]). The binary behind it is the `gearsim-fmu` cdylib, which reads the same
//! model file from the FMU's resources and resolves the same interface.

mod description;
mod interface;
mod package;
mod parameters;

pub use description::model_description;
pub use interface::{Interface, Variable, VariableKind};
pub use package::{guid, package, MODEL_RESOURCE};
pub use parameters::{file_value, with_parameters};
