//! The examples' model files (`examples/models/`): every example builds its model from one,
//! so an example — or a figure — can be re-run with a changed parameter by editing its file.

use std::path::{Path, PathBuf};

use gearsim::model::LoadedModel;
use gearsim::GearsimError;
use planar_mech::Model;

/// The folder of the shipped model files, `examples/models`.
pub fn models_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("models")
}

/// Reads and parses `examples/models/<name>` (e.g. `backlash.json`).
pub fn load(name: &str) -> Result<LoadedModel, GearsimError> {
    LoadedModel::read(&models_dir().join(name))
}

/// Builds the planar-mech model of `examples/models/<name>`.
pub fn model(name: &str) -> Result<Model, GearsimError> {
    load(name)?.build()
}
