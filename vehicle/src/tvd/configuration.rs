//! A mesh configuration: the laws every gear contact of the drive uses (the paper's Table 1).

use std::collections::BTreeMap;

use gear_core::{ForcingError, FrictionLaw, StiffnessLaw};
use serde::{Deserialize, Serialize};

use super::error::TvdError;

/// The friction and stiffness laws and the backlash of all ten meshes, plus forcing errors of
/// named meshes — one of the paper's Table 1 configurations, read from a scenario file —
/// with optional overrides per unit (`units`) and per mesh (`meshes`): a mesh takes its own
/// override's law where it gives one, else its unit's, else the configuration's.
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
    /// Laws of all meshes of one unit (e.g. DIN 3990 on the Ravigneaux meshes).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub units: BTreeMap<TvdUnit, MeshLaws>,
    /// Laws of single meshes by full name (e.g. `tvd.spur1`); these win over `units`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub meshes: BTreeMap<String, MeshLaws>,
}

/// The three units of the drive, as `units` keys name them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TvdUnit {
    /// The two-stage spur train (meshes `spur1`, `spur2`).
    SpurTrain,
    /// The Ravigneaux differential (meshes `rav.*`).
    Ravigneaux,
    /// The superimposing gear (meshes `sup.*`).
    Superimposing,
}

/// Overrides of a mesh's laws; an absent field keeps the law it would have had.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshLaws {
    /// Tooth friction law.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction: Option<Box<dyn FrictionLaw>>,
    /// Mesh stiffness law.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stiffness: Option<Box<dyn StiffnessLaw>>,
    /// Total backlash along the line of action, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub backlash: Option<f64>,
}

impl MeshConfiguration {
    /// One law set for all ten meshes: `friction`, `stiffness` and `backlash` (m), no forcing
    /// errors and no overrides.
    pub fn uniform(
        name: &str,
        friction: Box<dyn FrictionLaw>,
        stiffness: Box<dyn StiffnessLaw>,
        backlash: f64,
    ) -> Self {
        Self {
            name: name.to_string(),
            friction,
            stiffness,
            backlash,
            forcing: BTreeMap::new(),
            units: BTreeMap::new(),
            meshes: BTreeMap::new(),
        }
    }

    /// The friction law, stiffness law and backlash of mesh `mesh` (full name) of `unit`.
    pub fn laws_of(
        &self,
        unit: TvdUnit,
        mesh: &str,
    ) -> (
        &(dyn FrictionLaw + 'static),
        &(dyn StiffnessLaw + 'static),
        f64,
    ) {
        let layers = [self.meshes.get(mesh), self.units.get(&unit)];
        let friction = layers
            .iter()
            .flatten()
            .find_map(|l| l.friction.as_deref())
            .unwrap_or(self.friction.as_ref());
        let stiffness = layers
            .iter()
            .flatten()
            .find_map(|l| l.stiffness.as_deref())
            .unwrap_or(self.stiffness.as_ref());
        let backlash = layers
            .iter()
            .flatten()
            .find_map(|l| l.backlash)
            .unwrap_or(self.backlash);
        (friction, stiffness, backlash)
    }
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
