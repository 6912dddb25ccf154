//! Composite components of a model file, tagged by `component` (first field): each expands
//! into bodies and elements — the torque vectoring drive, the planar vehicle, and the paper's
//! full car (vehicle + drive + driveshafts + motors).
//!
//! The drive's parameters (`drive`) are overrides of the shipped parameter file
//! (`vehicle/data/tvd.json`, [`TvdParameters::shipped`]): only the fields given change, e.g.
//! `{"ravigneaux": {"planet_sets": 4}}`. The vehicle's (`vehicle`, `parameters`) have their
//! documented defaults field by field ([`VehicleParameters`]).

use std::fmt;

use planar_mech::{ModelBuilder, ModelError};
use serde::de::value::MapAccessDeserializer;
use serde::de::{MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};
use serde_json::Value;
use vehicle::tvd::{add_tvd, MeshConfiguration, TvdCarRun, TvdError, TvdParameters};
use vehicle::{Maneuver, Vehicle, VehicleError, VehicleParameters};

use super::element::ElementError;
use crate::source::tagged::read_tag;
use crate::source::{FieldPath, Strict};

/// The tag field of a component.
pub const TAG: &str = "component";

fn tvd_prefix() -> String {
    "tvd".to_string()
}

fn empty() -> Value {
    Value::Object(Default::default())
}

/// The torque vectoring drive (`vehicle::tvd::add_tvd`): spur train, Ravigneaux differential
/// and superimposing gear, ten meshes, under a name prefix.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TvdSpec {
    /// Name prefix of its bodies and elements (default `tvd`: meshes `tvd.spur1`, …).
    #[serde(default = "tvd_prefix")]
    pub prefix: String,
    /// Overrides of the shipped drive parameters (default none).
    #[serde(default = "empty")]
    pub drive: Value,
    /// The laws of the meshes: one set for all, per-unit and per-mesh overrides.
    pub configuration: MeshConfiguration,
}

/// The planar vehicle (`vehicle::Vehicle`) under a maneuver.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    /// Vehicle parameters (each field defaults to the documented value).
    #[serde(default)]
    pub parameters: VehicleParameters,
    /// Drive, steering, brakes and the initial state (default: no torque, straight ahead).
    #[serde(default)]
    pub maneuver: Maneuver,
}

/// The paper's full car (`vehicle::tvd::TvdCarRun`): the vehicle with free steering, the
/// drive on its rear axle, elastic driveshafts and the two lagged motors.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TvdCarSpec {
    /// The run: `label`, `configuration`, `driveshaft`, `main_motor`, `diff_motor`,
    /// `initial_speed`.
    pub run: TvdCarRun,
    /// Vehicle parameters (each field defaults to the documented value; `driveshaft` is the
    /// run's).
    #[serde(default)]
    pub vehicle: VehicleParameters,
    /// Overrides of the shipped drive parameters (default none).
    #[serde(default = "empty")]
    pub drive: Value,
}

/// A composite component of a model file.
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "component", rename_all = "snake_case")]
pub enum ComponentSpec {
    /// The torque vectoring drive.
    Tvd(TvdSpec),
    /// The planar vehicle.
    Vehicle(VehicleSpec),
    /// The paper's car.
    TvdCar(TvdCarSpec),
}

#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "snake_case")]
enum Kind {
    Tvd,
    Vehicle,
    TvdCar,
}

impl<'de> Deserialize<'de> for ComponentSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(ComponentVisitor)
    }
}

struct ComponentVisitor;

impl<'de> Visitor<'de> for ComponentVisitor {
    type Value = ComponentSpec;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a component object, {\"component\": \"tvd\" | \"vehicle\" | \"tvd_car\", ...}")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<ComponentSpec, A::Error> {
        let kind: Kind = read_tag(&mut map, TAG, "a component")?;
        let rest = MapAccessDeserializer::new(map);
        Ok(match kind {
            Kind::Tvd => ComponentSpec::Tvd(Deserialize::deserialize(rest)?),
            Kind::Vehicle => ComponentSpec::Vehicle(Deserialize::deserialize(rest)?),
            Kind::TvdCar => ComponentSpec::TvdCar(Deserialize::deserialize(rest)?),
        })
    }
}

/// The drive parameters: the shipped ones with `overrides` merged in (objects member by
/// member, anything else replaced). An error names the field under `drive`.
pub fn drive_parameters(overrides: &Value) -> Result<TvdParameters, ElementError> {
    let drive = FieldPath::root().key("drive");
    let shipped = TvdParameters::shipped().map_err(|e| ElementError {
        field: drive.clone(),
        message: e.to_string(),
    })?;
    let mut merged = serde_json::to_value(&shipped).map_err(|e| ElementError {
        field: drive.clone(),
        message: e.to_string(),
    })?;
    merge(&mut merged, overrides);
    let parameters: TvdParameters =
        serde_path_to_error::deserialize(Strict(merged)).map_err(|e| ElementError {
            field: drive.join(&FieldPath::parse(&e.path().to_string())),
            message: e.into_inner().to_string(),
        })?;
    parameters
        .validate()
        .map_err(|e| tvd_error(&drive, &drive, e))?;
    Ok(parameters)
}

/// RFC 7386-style merge without deletion: objects member by member, other values replaced.
fn merge(base: &mut Value, patch: &Value) {
    match (base, patch) {
        (Value::Object(b), Value::Object(p)) => {
            for (k, v) in p {
                merge(b.entry(k.clone()).or_insert(Value::Null), v);
            }
        }
        (b, p) => *b = p.clone(),
    }
}

/// A drive error as an element error: a named parameter under `at` (`drive.…`), an unknown
/// mesh under the configuration at `config`, anything else at the component.
fn tvd_error(at: &FieldPath, config: &FieldPath, e: TvdError) -> ElementError {
    let field = match &e {
        TvdError::InvalidParameter(p) => dotted(at, &p.field),
        TvdError::UnknownMesh { field, name, .. } => {
            let kind = field.split('.').next().unwrap_or("forcing");
            config.key(kind).key(name)
        }
        TvdError::Model(ModelError::InvalidParameter(p)) if p.field.starts_with("vehicle.") => {
            vehicle_field("vehicle", &p.field)
        }
        _ => FieldPath::root(),
    };
    ElementError {
        field,
        message: e.to_string(),
    }
}

fn dotted(at: &FieldPath, field: &str) -> FieldPath {
    field.split('.').fold(at.clone(), |p, k| p.key(k))
}

/// A vehicle error as an element error: `vehicle.…` parameters under `parameters` (the key
/// the component keeps them in), `maneuver.…` fields under `maneuver`.
fn vehicle_error(parameters: &str, e: VehicleError) -> ElementError {
    let field = match &e {
        VehicleError::InvalidParameter(p) => vehicle_field(parameters, &p.field),
        _ => FieldPath::root(),
    };
    ElementError {
        field,
        message: e.to_string(),
    }
}

fn vehicle_field(parameters: &str, field: &str) -> FieldPath {
    let root = FieldPath::root();
    match field.split_once('.') {
        Some(("vehicle", rest)) => dotted(&root.key(parameters), rest),
        Some(("maneuver", rest)) => dotted(&root.key("maneuver"), rest),
        _ => root,
    }
}

impl ComponentSpec {
    /// Replaces the drive overrides by the complete drive parameters (every field written
    /// out), so the component says all it builds. Idempotent.
    pub fn resolve(&mut self) -> Result<(), ElementError> {
        if let ComponentSpec::Tvd(TvdSpec { drive, .. })
        | ComponentSpec::TvdCar(TvdCarSpec { drive, .. }) = self
        {
            let parameters = drive_parameters(drive)?;
            *drive = serde_json::to_value(parameters).map_err(|e| ElementError {
                field: FieldPath::root().key("drive"),
                message: e.to_string(),
            })?;
        }
        Ok(())
    }

    /// Adds the component's bodies and elements to `m`.
    pub fn add_to(&self, m: &mut ModelBuilder) -> Result<(), ElementError> {
        let root = FieldPath::root();
        match self {
            ComponentSpec::Tvd(s) => {
                let drive = drive_parameters(&s.drive)?;
                add_tvd(m, &drive, &s.configuration, &s.prefix)
                    .map_err(|e| tvd_error(&root.key("drive"), &root.key("configuration"), e))?;
            }
            ComponentSpec::Vehicle(s) => Vehicle::new(s.parameters.clone(), s.maneuver.clone())
                .add_to(m)
                .map_err(|e| vehicle_error("parameters", e))?,
            ComponentSpec::TvdCar(s) => {
                let drive = drive_parameters(&s.drive)?;
                s.run.add_to(m, &drive, &s.vehicle).map_err(|e| {
                    let config = root.key("run").key("configuration");
                    tvd_error(&root.key("drive"), &config, e)
                })?;
            }
        }
        Ok(())
    }
}
