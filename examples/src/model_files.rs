//! The examples' model files (`examples/models/`): every example builds its model from one,
//! so an example — or a figure — can be re-run with a changed parameter by editing its file.

use std::path::{Path, PathBuf};

use gearsim::model::LoadedModel;
use gearsim::GearsimError;
use planar_mech::{Model, Run};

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

/// Simulates `examples/models/<name>` with the options of its `simulation` section, the end
/// time replaced by `end_time` when given (an example's `--quick`); the run keeps every
/// channel of the model.
pub fn simulate(name: &str, end_time: Option<f64>) -> Result<Run, Box<dyn std::error::Error>> {
    let file = load(name)?;
    let mut options = file.model.simulation.resolve();
    if let Some(end) = end_time {
        options.end_time = end;
    }
    Ok(planar_mech::simulate(file.build()?, &options)?)
}
