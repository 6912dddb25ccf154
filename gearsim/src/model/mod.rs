//! The model file: any model from components, with no Rust (docs/scenarios.md).
//!
//! ```json
//! {
//!   "description": "a spur pair",
//!   "bodies": [ {"name": "pinion", "mass": 0.2, "inertia": 4e-5, "parent": "housing",
//!                "joint": {"joint": "revolute", "offset": [0.0, 0.0]}}, ... ],
//!   "elements": [ {"element": "gear_mesh", "name": "mesh", "wheel_a": {...}, ...}, ... ],
//!   "components": [ {"component": "tvd", "configuration": {...}} ],
//!   "simulation": {"end_time": 1.0, "rtol": 1e-6},
//!   "output": {"channels": ["pinion.w", "mesh.force"]}
//! }
//! ```
//!
//! [`ModelFile`] is the serde type (JSON and TOML alike); [`LoadedModel`] keeps it with its
//! source text so that every error found while building names the file, line, column and
//! field; [`LoadedModel::run`] simulates it.

mod check;
pub mod component;
pub mod element;
pub mod fmu;
pub mod gear;
pub mod simulation;

use std::path::Path;

use planar_mech::{
    simulate_recording, BodySpec, Control, Model, ModelBuilder, ModelError, Run, SimulationError,
};
use serde::{Deserialize, Serialize};

pub use component::ComponentSpec;
pub use element::ElementSpec;
pub use fmu::{FmuParameter, FmuSpec};
pub use simulation::SimulationSpec;

use crate::error::GearsimError;
use crate::source::{FieldPath, Format, Source};

/// The largest result a run may record, values (time and channels over all rows: 2 GB of
/// f64).
pub const MAX_RESULT_VALUES: usize = 1 << 28;

/// Which channels a run keeps.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// The channels, in this order; empty (the default) keeps every channel of the model.
    #[serde(default)]
    pub channels: Vec<String>,
}

/// A model file: bodies, elements and components, the simulation and the output.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelFile {
    /// What the model is (free text).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// Gravitational acceleration in the plane, m/s² (default none).
    #[serde(default)]
    pub gravity: [f64; 2],
    /// Rigid bodies on the kinematic tree (`planar_mech::BodySpec`).
    #[serde(default)]
    pub bodies: Vec<BodySpec>,
    /// Force elements between bodies.
    #[serde(default)]
    pub elements: Vec<ElementSpec>,
    /// Composite components (drive, vehicle, the paper's car) expanding to bodies and
    /// elements.
    #[serde(default)]
    pub components: Vec<ComponentSpec>,
    /// End time and solver options.
    pub simulation: SimulationSpec,
    /// Output selection.
    #[serde(default)]
    pub output: OutputSpec,
    /// The interface of an exported FMU (`gearsim fmu`, docs/fmu.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fmu: Option<FmuSpec>,
}

/// A model file with the text it was read from.
#[derive(Debug, Clone)]
pub struct LoadedModel {
    /// The source (errors are placed in it).
    pub source: Source,
    /// The parsed model.
    pub model: ModelFile,
}

impl LoadedModel {
    /// Reads and parses a model file (`.json` or `.toml`).
    pub fn read(path: &Path) -> Result<Self, GearsimError> {
        Self::parse(Source::read(path)?)
    }

    /// Parses a model from text; `name` is the file name errors give.
    pub fn from_text(name: &str, text: &str, format: Format) -> Result<Self, GearsimError> {
        Self::parse(Source::new(name, text, format))
    }

    /// Parses `source`.
    pub fn parse(source: Source) -> Result<Self, GearsimError> {
        let model = source.parse()?;
        Ok(Self { source, model })
    }

    /// An error at `path` of the file.
    pub(crate) fn error(&self, path: &FieldPath, message: impl Into<String>) -> GearsimError {
        GearsimError::File(self.source.error_at(path, message))
    }

    /// The model with every default written out (the complete drive parameters, all solver
    /// options): running it gives the same result as running this one.
    pub fn resolved(&self) -> Result<ModelFile, GearsimError> {
        let mut model = self.model.clone();
        for (i, c) in model.components.iter_mut().enumerate() {
            c.resolve().map_err(|e| {
                self.error(
                    &FieldPath::root().key("components").index(i).join(&e.field),
                    e.message,
                )
            })?;
        }
        model.simulation = SimulationSpec::from_options(&model.simulation.resolve());
        Ok(model)
    }

    /// Builds the planar-mech model; every error names its place in the file.
    pub fn build(&self) -> Result<Model, GearsimError> {
        let m = &self.model;
        let mut builder = ModelBuilder::new();
        builder.gravity(m.gravity);
        for (i, c) in m.components.iter().enumerate() {
            c.add_to(&mut builder).map_err(|e| {
                self.error(
                    &FieldPath::root().key("components").index(i).join(&e.field),
                    e.message,
                )
            })?;
        }
        check::names(m, &builder).map_err(|(path, message)| self.error(&path, message))?;
        for body in &m.bodies {
            builder.body(body.clone());
        }
        for (i, e) in m.elements.iter().enumerate() {
            let element = e.build().map_err(|err| {
                self.error(
                    &FieldPath::root().key("elements").index(i).join(&err.field),
                    err.message,
                )
            })?;
            builder.boxed_element(element);
        }
        builder.build().map_err(|e| self.model_error(&e))
    }

    /// A planar-mech build error, placed at the body or element it names.
    fn model_error(&self, e: &ModelError) -> GearsimError {
        let owner = match e {
            ModelError::InvalidParameter(p) => p.field.as_str(),
            ModelError::DuplicateBody(name) | ModelError::DuplicateElement(name) => name.as_str(),
            ModelError::UnknownBody { owner, .. } => owner.as_str(),
            ModelError::Cycle(bodies) => bodies.first().map_or("", String::as_str),
            ModelError::Gear { element, .. } | ModelError::InvalidElement { element, .. } => {
                element.as_str()
            }
        };
        self.error(&check::place_of(&self.model, owner), e.to_string())
    }

    /// Builds and simulates the model; the run keeps the channels `output.channels` names
    /// (all when empty). A result larger than [`MAX_RESULT_VALUES`] values is refused before
    /// the run starts.
    pub fn run(&self) -> Result<Run, GearsimError> {
        self.run_with(&mut |_| Control::Continue)
    }

    /// [`LoadedModel::run`] with a monitor called after every accepted step with the time
    /// reached (progress, a wall-clock limit, an interrupt: see [`planar_mech::simulate_with`]; only `output.channels` are recorded: [`planar_mech::simulate_recording`]).
    pub fn run_with(&self, monitor: &mut dyn FnMut(f64) -> Control) -> Result<Run, GearsimError> {
        let model = self.build()?;
        let channels = &self.model.output.channels;
        let known: Vec<String> = model.channels().into_iter().map(|(n, _)| n).collect();
        let options = self.model.simulation.resolve();
        options.validate().map_err(|e| match &e {
            SimulationError::InvalidOption { field, .. } => self.error(
                &FieldPath::root().key("simulation").key(field),
                e.to_string(),
            ),
            _ => GearsimError::Simulation(e.to_string()),
        })?;
        let rows = options.end_time / options.output_interval + 1.0;
        let columns = if channels.is_empty() {
            known.len()
        } else {
            channels.len()
        };
        let values = rows * (columns + 1) as f64;
        if values > MAX_RESULT_VALUES as f64 {
            let path = FieldPath::root().key("simulation").key("output_interval");
            return Err(self.error(
                &path,
                format!(
                    "the output grid of {rows:.3e} rows × {} columns ({:.1} GB) exceeds the budget \
                     of {MAX_RESULT_VALUES} values ({:.1} GB): raise `output_interval`, shorten \
                     `end_time` or select `output.channels`",
                    columns + 1,
                    values * 8e-9,
                    MAX_RESULT_VALUES as f64 * 8e-9
                ),
            ));
        }
        for (i, c) in channels.iter().enumerate() {
            if !known.contains(c) {
                let path = FieldPath::root().key("output").key("channels").index(i);
                return Err(self.error(&path, format!("the model has no channel `{c}`")));
            }
        }
        // Only the selected channels are recorded: the budget above is the run's memory.
        simulate_recording(model, &options, channels, monitor)
            .map_err(|e| GearsimError::Simulation(e.to_string()))
    }
}
