//! What produced a result: the fully resolved model file, the crate versions, the solver
//! options (in the model's `simulation`) and the run's statistics — written beside every CSV
//! (`<stem>.provenance.json`) and into every MAT file (text matrix `provenance`).

use std::collections::BTreeMap;

use planar_mech::{Run, Statistics};
use serde::{Deserialize, Serialize};

use crate::model::ModelFile;

/// The provenance record of one result.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Provenance {
    /// The program that wrote the result, e.g. `gearsim 0.1.0`.
    pub producer: String,
    /// The versions of the crates that computed it, by package name.
    pub crates: BTreeMap<String, String>,
    /// The model file as it was given (its name).
    pub source: String,
    /// The model with every default written out: running it reproduces the result.
    pub model: ModelFile,
    /// Rows of the result.
    pub rows: usize,
    /// Located events.
    pub events: usize,
    /// Solver statistics.
    pub statistics: Statistics,
    /// Wall-clock time of the simulation, s (the only field that varies between reruns).
    pub wall_time: f64,
}

/// The versions of the library crates linked into this program.
pub fn crate_versions() -> BTreeMap<String, String> {
    [
        ("geardyn-core", gear_core::VERSION),
        ("geardyn-friction", gear_friction::VERSION),
        ("geardyn-elasticity", gear_elasticity::VERSION),
        ("geardyn-forcing", gear_forcing::VERSION),
        ("geardyn-planar", planar_mech::VERSION),
        ("geardyn-vehicle", vehicle::VERSION),
        ("gearsim", env!("CARGO_PKG_VERSION")),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v.to_string()))
    .collect()
}

impl Provenance {
    /// The record of `run`, computed from the resolved `model` read from `source`.
    pub fn of(source: &str, model: ModelFile, run: &Run, wall_time: f64) -> Self {
        Self {
            producer: format!("gearsim {}", env!("CARGO_PKG_VERSION")),
            crates: crate_versions(),
            source: source.to_string(),
            model,
            rows: run.time.len(),
            events: run.events.len(),
            statistics: run.statistics.clone(),
            wall_time,
        }
    }
}
