//! Gear meshes and gear sets of a model file: both wheels' geometry, the three laws by
//! catalogue name, the backlash and the state-machine thresholds.

use gear_core::{
    ForcingError, FrictionLaw, GearContact, PairGeometry, StiffnessLaw, Toothing, WheelParameters,
};
use gear_forcing::NoError;
use planar_mech::{GearMesh, GearSet};
use serde::{Deserialize, Serialize};

/// One wheel of a mesh: the body it is (its centre is the body's origin) and its involute
/// geometry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshWheel {
    /// The body carrying the wheel.
    pub body: String,
    /// Number of teeth z.
    pub teeth: u32,
    /// Normal module m, m.
    pub module: f64,
    /// Normal pressure angle α, rad (20° = 0.3490658503988659).
    pub pressure_angle: f64,
    /// Face width b, m.
    pub face_width: f64,
    /// `external` (default) or `internal` (a ring gear).
    #[serde(default = "external")]
    pub toothing: Toothing,
    /// Profile shift coefficient x (default 0).
    #[serde(default)]
    pub profile_shift: f64,
    /// Addendum coefficient h_a* (default 1).
    #[serde(default = "one")]
    pub addendum: f64,
    /// Dedendum coefficient h_f* (default 1.25).
    #[serde(default = "dedendum")]
    pub dedendum: f64,
}

fn external() -> Toothing {
    Toothing::External
}

fn one() -> f64 {
    1.0
}

fn dedendum() -> f64 {
    1.25
}

fn no_forcing() -> Box<dyn ForcingError> {
    Box::new(NoError)
}

impl MeshWheel {
    /// The wheel's design parameters.
    pub fn parameters(&self) -> WheelParameters {
        WheelParameters {
            teeth: self.teeth,
            module: self.module,
            pressure_angle: self.pressure_angle,
            face_width: self.face_width,
            profile_shift: self.profile_shift,
            addendum: self.addendum,
            dedendum: self.dedendum,
            toothing: self.toothing,
        }
    }
}

/// A gear mesh between two wheel bodies (`planar_mech::GearMesh`).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearMeshSpec {
    /// Element name (channel prefix).
    pub name: String,
    /// Wheel A.
    pub wheel_a: MeshWheel,
    /// Wheel B.
    pub wheel_b: MeshWheel,
    /// Tooth friction law, `{"law": NAME, ...}`.
    pub friction: Box<dyn FrictionLaw>,
    /// Mesh stiffness law (per face width), `{"law": NAME, ...}`.
    pub stiffness: Box<dyn StiffnessLaw>,
    /// Forcing (transmission) error, default `{"law": "none"}`.
    #[serde(default = "no_forcing")]
    pub forcing: Box<dyn ForcingError>,
    /// Total backlash along the line of action, m (default 0).
    #[serde(default)]
    pub backlash: f64,
    /// Speed w_small of the stick-slip machine, rad/s (default: the element's, 1e-6): the mesh
    /// starts stuck within ±w_small; sliding ends at the zero crossing.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_threshold: Option<f64>,
    /// Hysteresis F_hys of the load direction, N (default: the element's, 0.1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub load_threshold: Option<f64>,
}

/// The meshes of one epicyclic set whose friction sticks and slips together
/// (`planar_mech::GearSet`).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearSetSpec {
    /// Element name.
    pub name: String,
    /// The set's meshes (each a gear mesh without the `element` tag).
    pub meshes: Vec<GearMeshSpec>,
    /// Hysteresis of the set's stick-slip guards, rad/s (default: the element's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_threshold: Option<f64>,
    /// Two wheels (bodies of the meshes) between which the set's internal motion is measured
    /// and held, e.g. a differential's two suns (default: the first mesh's wheels).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lock_between: Option<[String; 2]>,
}

/// Why a mesh cannot be built: the field (relative to the mesh) and the message.
pub type MeshError = (&'static str, String);

impl GearMeshSpec {
    /// The element; an error names the mesh's field (`wheel_a`, `wheel_b`, `backlash`, or the
    /// empty field for the pair).
    pub fn element(&self) -> Result<GearMesh, MeshError> {
        let a = self.wheel_a.parameters().build("wheel_a");
        let a = a.map_err(|e| ("wheel_a", e.to_string()))?;
        let b = self.wheel_b.parameters().build("wheel_b");
        let b = b.map_err(|e| ("wheel_b", e.to_string()))?;
        let pair = PairGeometry::new(a, b).map_err(|e| ("", e.to_string()))?;
        let contact = GearContact::new(
            pair,
            self.friction.clone(),
            self.stiffness.clone(),
            self.forcing.clone(),
        )
        .with_backlash(self.backlash)
        .map_err(|e| ("backlash", e.to_string()))?;
        let mut mesh = GearMesh::new(&self.name, &self.wheel_a.body, &self.wheel_b.body, contact);
        if let Some(w) = self.speed_threshold {
            mesh = mesh.with_speed_threshold(w);
        }
        if let Some(f) = self.load_threshold {
            mesh = mesh.with_load_threshold(f);
        }
        Ok(mesh)
    }
}

impl GearSetSpec {
    /// The element; an error names the mesh (`meshes[i]`'s field) that cannot be built.
    pub fn element(&self) -> Result<GearSet, (usize, MeshError)> {
        let meshes = self
            .meshes
            .iter()
            .enumerate()
            .map(|(i, m)| m.element().map_err(|e| (i, e)))
            .collect::<Result<Vec<_>, _>>()?;
        let mut set = GearSet::new(&self.name, meshes);
        if let Some(w) = self.speed_threshold {
            set = set.with_speed_threshold(w);
        }
        if let Some([p, q]) = &self.lock_between {
            set = set.with_lock_between(p, q);
        }
        Ok(set)
    }
}
