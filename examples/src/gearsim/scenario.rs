//! Scenario files: which model to run, its parameters and laws, the end time and simulation
//! options, as JSON (docs/scenarios.md):
//!
//! ```json
//! {
//!   "model": "tvd_rig",
//!   "configuration": { "name": "Fixed eta", "friction": { "law": "fixed_efficiency", ... }, ... },
//!   "end_time": 0.2,
//!   "options": { "output_interval": 1e-3 }
//! }
//! ```
//!
//! `model` is a tag ([`ModelKind`]) and must be the first field; the other fields are those
//! of the model's struct ([`TvdRigScenario`], [`SpurPairScenario`]), which deny unknown
//! fields. Errors name the file, the line and column and the dotted path of the field
//! ([`ScenarioError`]).
//!
//! Why not `#[serde(tag = "model")]` on an enum: serde reads an internally tagged enum into a
//! buffer before it knows the variant, and errors found in the buffer carry no position
//! (serde_json then reports the end of the object). Reading the tag first and handing the rest
//! of the object to the variant's struct keeps serde_json's positions exact — the same reason
//! law objects put `"law"` first.

use std::fmt;
use std::path::Path;

use planar_mech::{Run, SimulationOptions};
use serde::de::value::MapAccessDeserializer;
use serde::de::{Error as _, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};

use super::error::{GearsimError, ScenarioError};
use super::spur_pair::SpurPairScenario;
use super::tvd_car::TvdCarScenario;
use super::tvd_rig::TvdRigScenario;

/// The tag field of a scenario.
pub const MODEL: &str = "model";

/// The models a scenario can run (the `model` tag).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModelKind {
    /// The torque vectoring drive on its test rig ([`TvdRigScenario`]).
    TvdRig,
    /// A spur pair on fixed bearings ([`SpurPairScenario`]).
    SpurPair,
    /// The paper's full car: vehicle, TVD, driveshafts, motors ([`TvdCarScenario`]).
    TvdCar,
}

impl ModelKind {
    /// The tag as written in scenario files.
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::TvdRig => "tvd_rig",
            ModelKind::SpurPair => "spur_pair",
            ModelKind::TvdCar => "tvd_car",
        }
    }
}

/// A parsed scenario.
#[derive(Debug, Clone)]
pub enum Scenario {
    /// `"model": "tvd_rig"`.
    TvdRig(TvdRigScenario),
    /// `"model": "spur_pair"`.
    SpurPair(SpurPairScenario),
    /// `"model": "tvd_car"`.
    TvdCar(TvdCarScenario),
}

impl<'de> Deserialize<'de> for Scenario {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(ScenarioVisitor)
    }
}

/// Reads the `model` tag, then the rest of the object as that model's struct.
struct ScenarioVisitor;

impl<'de> Visitor<'de> for ScenarioVisitor {
    type Value = Scenario;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(
            "a scenario object, {\"model\": \"tvd_rig\" | \"spur_pair\" | \"tvd_car\", ...}",
        )
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Scenario, A::Error> {
        match map.next_key::<String>()? {
            Some(key) if key == MODEL => {}
            Some(key) => {
                return Err(A::Error::custom(format!(
                    "the first field of a scenario must be `model` (`tvd_rig`, `spur_pair` or \
                     `tvd_car`), found `{key}`"
                )))
            }
            None => return Err(A::Error::missing_field(MODEL)),
        }
        let kind: ModelKind = map.next_value()?;
        let rest = MapAccessDeserializer::new(map);
        Ok(match kind {
            ModelKind::TvdRig => Scenario::TvdRig(TvdRigScenario::deserialize(rest)?),
            ModelKind::SpurPair => Scenario::SpurPair(SpurPairScenario::deserialize(rest)?),
            ModelKind::TvdCar => Scenario::TvdCar(TvdCarScenario::deserialize(rest)?),
        })
    }
}

impl Scenario {
    /// Parses the scenario text of `file` (the name used in errors) and checks the names it
    /// refers to (the meshes of `configuration.forcing`).
    pub fn from_json(file: &str, text: &str) -> Result<Self, ScenarioError> {
        let mut de = serde_json::Deserializer::from_str(text);
        let scenario: Scenario = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let field = e.path().to_string();
            parse_error(file, field, &e.into_inner())
        })?;
        de.end().map_err(|e| parse_error(file, String::new(), &e))?;
        scenario.check_names(file, text)?;
        Ok(scenario)
    }

    /// Reads and parses a scenario file.
    pub fn read(path: &Path) -> Result<Self, GearsimError> {
        let text = std::fs::read_to_string(path).map_err(|source| GearsimError::Read {
            file: path.to_path_buf(),
            source,
        })?;
        Ok(Self::from_json(&path.display().to_string(), &text)?)
    }

    /// The model.
    pub fn kind(&self) -> ModelKind {
        match self {
            Scenario::TvdRig(_) => ModelKind::TvdRig,
            Scenario::SpurPair(_) => ModelKind::SpurPair,
            Scenario::TvdCar(_) => ModelKind::TvdCar,
        }
    }

    /// Simulated time, s.
    pub fn end_time(&self) -> f64 {
        match self {
            Scenario::TvdRig(s) => s.end_time,
            Scenario::SpurPair(s) => s.end_time,
            Scenario::TvdCar(s) => s.end_time,
        }
    }

    /// The simulation options (defaults with the scenario's overrides).
    pub fn simulation_options(&self) -> SimulationOptions {
        match self {
            Scenario::TvdRig(s) => s.options.resolve(s.end_time),
            Scenario::SpurPair(s) => s.options.resolve(s.end_time),
            Scenario::TvdCar(s) => s.options.resolve(s.end_time),
        }
    }

    /// Builds and simulates the model; the run holds the model's output channels.
    pub fn run(&self) -> Result<Run, GearsimError> {
        match self {
            Scenario::TvdRig(s) => s.run(),
            Scenario::SpurPair(s) => s.run(),
            Scenario::TvdCar(s) => s.run(),
        }
    }

    /// Names that serde cannot check: the keys of a drive's `configuration.forcing` must be
    /// meshes of the drive.
    fn check_names(&self, file: &str, text: &str) -> Result<(), ScenarioError> {
        let (configuration, field) = match self {
            Scenario::TvdRig(rig) => (&rig.configuration, "configuration"),
            Scenario::TvdCar(car) => (&car.run.configuration, "run.configuration"),
            Scenario::SpurPair(_) => return Ok(()),
        };
        if configuration.forcing.is_empty() {
            return Ok(());
        }
        let Some(meshes) = TvdRigScenario::drive_meshes(configuration) else {
            return Ok(());
        };
        for key in configuration.forcing.keys() {
            if !meshes.contains(key) {
                let (line, column) = locate_key(text, key)
                    .or_else(|| locate_key(text, "forcing"))
                    .unwrap_or((1, 1));
                return Err(ScenarioError {
                    file: file.to_string(),
                    line,
                    column,
                    field: format!("{field}.forcing.{key}"),
                    message: format!(
                        "unknown mesh `{key}`, expected one of {}",
                        meshes
                            .iter()
                            .map(|m| format!("`{m}`"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                });
            }
        }
        Ok(())
    }
}

/// A serde_json error at `field` as a [`ScenarioError`] (the message without serde_json's
/// ` at line L column C`, which the error states separately).
fn parse_error(file: &str, field: String, e: &serde_json::Error) -> ScenarioError {
    let message = e.to_string();
    let suffix = format!(" at line {} column {}", e.line(), e.column());
    let message = message
        .strip_suffix(&suffix)
        .map(str::to_string)
        .unwrap_or(message);
    // serde_path_to_error writes `.` for the top level and `?` for a key it did not read.
    let field = match field.as_str() {
        "." | "?" => String::new(),
        f => f.strip_suffix(".?").unwrap_or(f).to_string(),
    };
    ScenarioError {
        file: file.to_string(),
        line: e.line().max(1),
        column: e.column().max(1),
        field,
        message,
    }
}

/// Line and column (1-based, columns in bytes as serde_json counts them) of the first
/// object key `key` in `text` (the quoted string followed by `:`).
pub fn locate_key(text: &str, key: &str) -> Option<(usize, usize)> {
    let quoted = serde_json::to_string(key).ok()?;
    let mut from = 0;
    while let Some(found) = text[from..].find(&quoted) {
        let start = from + found;
        let after = start + quoted.len();
        if text[after..].trim_start().starts_with(':') {
            let before = &text[..start];
            let line = before.matches('\n').count() + 1;
            let column = start - before.rfind('\n').map_or(0, |i| i + 1) + 1;
            return Some((line, column));
        }
        from = after;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_located() {
        let text = "{\n  \"a\": \"x\",\n  \"forcing\": {\n    \"x\" : 1 }\n}";
        assert_eq!(locate_key(text, "a"), Some((2, 3)));
        // "x" as a value is skipped; the key is found.
        assert_eq!(locate_key(text, "x"), Some((4, 5)));
        assert_eq!(locate_key(text, "missing"), None);
    }
}
