//! A mesh configuration: the laws every gear contact of the drive uses (the paper's Table 1).

use std::collections::BTreeMap;

use gear_core::{ForcingError, FrictionLaw, StiffnessLaw};
use serde::{Deserialize, Serialize};

use super::error::TvdError;

/// The friction and stiffness laws and the backlash of all ten meshes, plus forcing errors of
/// named meshes — one of the paper's Table 1 configurations, read from a scenario file.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshConfiguration {
    /// The configuration's name as the paper gives it (legends use it).
    pub name: String,
    /// Friction law of every mesh.
    pub friction: Box<dyn FrictionLaw>,
    /// Stiffness law of every mesh.
    pub stiffness: Box<dyn StiffnessLaw>,
    /// Total backlash of every mesh along the line of action, m.
    #[serde(default)]
    pub backlash: f64,
    /// Forcing errors by mesh name (e.g. `tvd.spur1`); other meshes have none.
    #[serde(default)]
    pub forcing: BTreeMap<String, Box<dyn ForcingError>>,
}

impl MeshConfiguration {
    /// Parses a configuration; parse errors name the file, line and column.
    pub fn from_json(file: &str, text: &str) -> Result<Self, TvdError> {
        serde_json::from_str(text).map_err(|e| TvdError::Parse {
            file: file.to_string(),
            line: e.line(),
            column: e.column(),
            message: e.to_string(),
        })
    }
}

/// The paper's Table 1 configurations shipped with the crate (`vehicle/data/*.json`), as
/// (file stem, configuration): *Fixed eta*, *Fixed eta with backlash*, *DIN 3990 eta with
/// backlash*.
pub fn table1() -> Result<Vec<(&'static str, MeshConfiguration)>, TvdError> {
    [
        ("fixed_eta", include_str!("../../data/fixed_eta.json")),
        (
            "fixed_eta_backlash",
            include_str!("../../data/fixed_eta_backlash.json"),
        ),
        (
            "din3990_backlash",
            include_str!("../../data/din3990_backlash.json"),
        ),
    ]
    .into_iter()
    .map(|(stem, text)| {
        Ok((
            stem,
            MeshConfiguration::from_json(&format!("vehicle/data/{stem}.json"), text)?,
        ))
    })
    .collect()
}
