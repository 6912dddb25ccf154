//! The `fmu` section of a model file: what an exported FMU (docs/fmu.md) offers an importer —
//! its inputs, outputs and tunable parameters.

use serde::{Deserialize, Serialize};

/// The FMU interface of a model file. Absent, the model exports no FMU.
///
/// ```json
/// "fmu": {"inputs": ["diff_motor.tau_ref"], "outputs": ["chassis.w", "driveshaft_rr.tau"],
///         "parameters": [{"name": "driveshaft_stiffness",
///                         "field": "/components/0/run/driveshaft/stiffness", "unit": "N.m/rad"}]}
/// ```
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FmuSpec {
    /// Element inputs (an applied torque's `<name>.tau`, an applied force's `<name>.f`, a
    /// motor's `<name>.tau_ref`): offsets added to the element's signal in the file, so with
    /// the signal 0 the FMU input is the absolute command.
    #[serde(default)]
    pub inputs: Vec<String>,
    /// Channels the FMU outputs, in this order; empty: those of `output.channels`.
    #[serde(default)]
    pub outputs: Vec<String>,
    /// Scalar fields of the file the importer may set before initialisation.
    #[serde(default)]
    pub parameters: Vec<FmuParameter>,
}

/// A tunable parameter: a number of the model file, addressed by JSON pointer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FmuParameter {
    /// The variable's name in the FMU (unique among inputs, outputs and parameters).
    pub name: String,
    /// The number it sets, as a JSON pointer into the model file
    /// (`/components/0/run/driveshaft/stiffness`, RFC 6901).
    pub field: String,
    /// Its unit (free text, `N.m/rad`).
    pub unit: String,
    /// What it is.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
}
