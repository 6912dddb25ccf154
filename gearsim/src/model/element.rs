//! The force elements of a model file, tagged by `element` (first field): each variant holds
//! the element's name, the bodies it acts on and its parameters, and becomes one
//! `planar_mech::ForceElement`.

use std::fmt;

use planar_mech::{
    AppliedForce, AppliedTorque, BearingFriction, ForceElement, Motor, PlanarSpringDamper,
    RotationalElastoBacklash, RotationalSpringDamper, Signal, TranslationalSpringDamper, HOUSING,
};
use serde::de::value::MapAccessDeserializer;
use serde::de::{MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};
use vehicle::{Differential, TyreLaw, WheelBrake, WheelRoad};

use super::gear::{GearMeshSpec, GearSetSpec};
use crate::source::tagged::read_tag;
use crate::source::FieldPath;

/// The tag field of an element.
pub const TAG: &str = "element";

fn housing() -> String {
    HOUSING.to_string()
}

fn one() -> f64 {
    1.0
}

/// Friction in a bearing (`planar_mech::BearingFriction`, MSL `BearingFriction`).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BearingFrictionSpec {
    /// Element name.
    pub name: String,
    /// The rotating body.
    pub rotor: String,
    /// Its stator (default `housing`).
    #[serde(default = "housing")]
    pub stator: String,
    /// Sliding friction torque τ(|w|) as rows `[w rad/s, τ N·m]`.
    pub table: Vec<[f64; 2]>,
    /// Static friction τ_static = peak · τ(0), peak ≥ 1 (default 1).
    #[serde(default = "one")]
    pub peak: f64,
    /// Hysteresis of the stick-slip guards, rad/s (default: the element's, 1e-6).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_threshold: Option<f64>,
}

/// A rotational spring-damper τ = c (φ_rel − φ_0) + d ω_rel, or with `backlash` an
/// elasto-backlash coupling (MSL `SpringDamper` / `ElastoBacklash`).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotationalSpec {
    /// Element name.
    pub name: String,
    /// First body (flange a; `housing` allowed).
    pub a: String,
    /// Second body (flange b).
    pub b: String,
    /// Stiffness c, N·m/rad.
    pub stiffness: f64,
    /// Damping d, N·m·s/rad.
    pub damping: f64,
    /// Relative angle φ_0 of zero spring torque, rad (default 0).
    #[serde(default)]
    pub rest_angle: f64,
}

/// An elasto-backlash coupling (MSL `ElastoBacklash`).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElastoBacklashSpec {
    /// Element name.
    pub name: String,
    /// First body.
    pub a: String,
    /// Second body.
    pub b: String,
    /// Stiffness c in contact, N·m/rad.
    pub stiffness: f64,
    /// Damping d in contact, N·m·s/rad.
    pub damping: f64,
    /// Total backlash, rad.
    pub backlash: f64,
    /// Centre of the backlash, rad (default 0).
    #[serde(default)]
    pub rest_angle: f64,
}

/// A spring-damper along the line between two body points.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TranslationalSpec {
    /// Element name.
    pub name: String,
    /// First body.
    pub a: String,
    /// The point on `a`, in its frame, m (default origin).
    #[serde(default)]
    pub point_a: [f64; 2],
    /// Second body.
    pub b: String,
    /// The point on `b`, m (default origin).
    #[serde(default)]
    pub point_b: [f64; 2],
    /// Stiffness c, N/m.
    pub stiffness: f64,
    /// Damping d, N·s/m.
    pub damping: f64,
    /// Unstretched length s_0, m.
    pub rest_length: f64,
}

/// A planar bushing: x, y, φ stiffness and damping in the first body's frame.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanarSpec {
    /// Element name.
    pub name: String,
    /// First body.
    pub a: String,
    /// The point on `a`, m (default origin).
    #[serde(default)]
    pub point_a: [f64; 2],
    /// Second body.
    pub b: String,
    /// The point on `b`, m (default origin).
    #[serde(default)]
    pub point_b: [f64; 2],
    /// Stiffnesses (N/m, N/m, N·m/rad).
    pub stiffness: [f64; 3],
    /// Dampings (N·s/m, N·s/m, N·m·s/rad).
    pub damping: [f64; 3],
    /// Rest deflection (m, m, rad; default 0).
    #[serde(default)]
    pub rest: [f64; 3],
}

/// A motor: torque following a reference through a first-order lag.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorSpec {
    /// Element name.
    pub name: String,
    /// The rotor body.
    pub rotor: String,
    /// The stator (default `housing`).
    #[serde(default = "housing")]
    pub stator: String,
    /// Reference torque, N·m (a signal).
    pub reference: Signal,
    /// Lag time constant, s.
    pub time_constant: f64,
    /// Torque at t = 0, N·m (default 0).
    #[serde(default)]
    pub initial_torque: f64,
}

/// A torque τ(t) on a body, N·m.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TorqueSpec {
    /// Element name.
    pub name: String,
    /// The body.
    pub body: String,
    /// The torque, N·m (a signal).
    pub torque: Signal,
}

/// A force F(t) along a fixed world direction at a body's origin, N.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForceSpec {
    /// Element name.
    pub name: String,
    /// The body.
    pub body: String,
    /// Direction in the world frame.
    pub direction: [f64; 2],
    /// The force, N (a signal).
    pub force: Signal,
}

/// A wheel on the road (`vehicle::WheelRoad`): a tyre law between a hub and a spin shaft.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelRoadSpec {
    /// Element name.
    pub name: String,
    /// The hub body (the tyre force acts at its origin).
    pub hub: String,
    /// The spin shaft.
    pub wheel: String,
    /// Rolling radius, m.
    pub radius: f64,
    /// Tyre law, `{"law": NAME, ...}` (`gearsim laws` lists them).
    pub tyre: Box<dyn TyreLaw>,
    /// Normal load F_N, N (a signal, e.g. `{"signal": "constant", "value": 1500.0}`).
    pub normal_load: Signal,
    /// Rolling direction in the hub frame (default `[1, 0]`).
    #[serde(default = "x_axis")]
    pub rolling_direction: [f64; 2],
}

fn x_axis() -> [f64; 2] {
    [1.0, 0.0]
}

/// An open differential between a ring shaft and two output shafts (`vehicle::Differential`).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DifferentialSpec {
    /// Element name.
    pub name: String,
    /// Input (ring) shaft.
    pub ring: String,
    /// Left output shaft.
    pub left: String,
    /// Right output shaft.
    pub right: String,
    /// Stiffness of the kinematic constraint, N·m/rad.
    pub stiffness: f64,
    /// Its damping, N·m·s/rad.
    pub damping: f64,
}

/// A wheel brake (`vehicle::WheelBrake`): torque T(t) ≥ 0 opposing the wheel's spin.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BrakeSpec {
    /// Element name.
    pub name: String,
    /// The spin shaft.
    pub wheel: String,
    /// Brake torque, N·m (a signal).
    pub torque: Signal,
    /// Speed below which the torque is smoothed to zero, rad/s (default 0.1).
    #[serde(default = "smoothing")]
    pub smoothing_speed: f64,
}

fn smoothing() -> f64 {
    0.1
}

/// A force element of a model file.
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "element", rename_all = "snake_case")]
pub enum ElementSpec {
    /// A gear mesh.
    GearMesh(GearMeshSpec),
    /// An epicyclic set's meshes, sticking together.
    GearSet(GearSetSpec),
    /// Bearing friction.
    BearingFriction(BearingFrictionSpec),
    /// A rotational spring-damper.
    RotationalSpringDamper(RotationalSpec),
    /// An elasto-backlash coupling.
    RotationalElastoBacklash(ElastoBacklashSpec),
    /// A translational spring-damper.
    TranslationalSpringDamper(TranslationalSpec),
    /// A planar spring-damper (bushing).
    PlanarSpringDamper(PlanarSpec),
    /// A motor with a lag.
    Motor(MotorSpec),
    /// An applied torque.
    AppliedTorque(TorqueSpec),
    /// An applied force.
    AppliedForce(ForceSpec),
    /// A wheel on the road.
    WheelRoad(WheelRoadSpec),
    /// An open differential.
    Differential(DifferentialSpec),
    /// A wheel brake.
    WheelBrake(BrakeSpec),
}

/// The element kinds (the values of `element`).
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "snake_case")]
enum Kind {
    GearMesh,
    GearSet,
    BearingFriction,
    RotationalSpringDamper,
    RotationalElastoBacklash,
    TranslationalSpringDamper,
    PlanarSpringDamper,
    Motor,
    AppliedTorque,
    AppliedForce,
    WheelRoad,
    Differential,
    WheelBrake,
}

impl<'de> Deserialize<'de> for ElementSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(ElementVisitor)
    }
}

struct ElementVisitor;

impl<'de> Visitor<'de> for ElementVisitor {
    type Value = ElementSpec;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("an element object, {\"element\": \"gear_mesh\" | \"motor\" | ..., ...}")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<ElementSpec, A::Error> {
        let kind: Kind = read_tag(&mut map, TAG, "an element")?;
        let rest = MapAccessDeserializer::new(map);
        use ElementSpec as E;
        Ok(match kind {
            Kind::GearMesh => E::GearMesh(Deserialize::deserialize(rest)?),
            Kind::GearSet => E::GearSet(Deserialize::deserialize(rest)?),
            Kind::BearingFriction => E::BearingFriction(Deserialize::deserialize(rest)?),
            Kind::RotationalSpringDamper => {
                E::RotationalSpringDamper(Deserialize::deserialize(rest)?)
            }
            Kind::RotationalElastoBacklash => {
                E::RotationalElastoBacklash(Deserialize::deserialize(rest)?)
            }
            Kind::TranslationalSpringDamper => {
                E::TranslationalSpringDamper(Deserialize::deserialize(rest)?)
            }
            Kind::PlanarSpringDamper => E::PlanarSpringDamper(Deserialize::deserialize(rest)?),
            Kind::Motor => E::Motor(Deserialize::deserialize(rest)?),
            Kind::AppliedTorque => E::AppliedTorque(Deserialize::deserialize(rest)?),
            Kind::AppliedForce => E::AppliedForce(Deserialize::deserialize(rest)?),
            Kind::WheelRoad => E::WheelRoad(Deserialize::deserialize(rest)?),
            Kind::Differential => E::Differential(Deserialize::deserialize(rest)?),
            Kind::WheelBrake => E::WheelBrake(Deserialize::deserialize(rest)?),
        })
    }
}

/// An element that cannot be built: the field (relative to the element) and why.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementError {
    /// The field within the element, e.g. `meshes[1].wheel_a`.
    pub field: FieldPath,
    /// What is wrong.
    pub message: String,
}

impl ElementSpec {
    /// The element's name.
    pub fn name(&self) -> &str {
        use ElementSpec as E;
        match self {
            E::GearMesh(s) => &s.name,
            E::GearSet(s) => &s.name,
            E::BearingFriction(s) => &s.name,
            E::RotationalSpringDamper(s) => &s.name,
            E::RotationalElastoBacklash(s) => &s.name,
            E::TranslationalSpringDamper(s) => &s.name,
            E::PlanarSpringDamper(s) => &s.name,
            E::Motor(s) => &s.name,
            E::AppliedTorque(s) => &s.name,
            E::AppliedForce(s) => &s.name,
            E::WheelRoad(s) => &s.name,
            E::Differential(s) => &s.name,
            E::WheelBrake(s) => &s.name,
        }
    }

    /// The bodies the element refers to, each with its field.
    pub fn bodies(&self) -> Vec<(FieldPath, &str)> {
        let at = |field: &str| FieldPath::root().key(field);
        fn wheels(m: &GearMeshSpec, path: FieldPath) -> [(FieldPath, &str); 2] {
            [
                (path.key("wheel_a").key("body"), m.wheel_a.body.as_str()),
                (path.key("wheel_b").key("body"), m.wheel_b.body.as_str()),
            ]
        }
        use ElementSpec as E;
        match self {
            E::GearMesh(m) => wheels(m, FieldPath::root()).to_vec(),
            E::GearSet(s) => s
                .meshes
                .iter()
                .enumerate()
                .flat_map(|(i, m)| wheels(m, FieldPath::root().key("meshes").index(i)))
                .collect(),
            E::BearingFriction(s) => vec![(at("rotor"), &s.rotor), (at("stator"), &s.stator)],
            E::RotationalSpringDamper(s) => vec![(at("a"), &s.a), (at("b"), &s.b)],
            E::RotationalElastoBacklash(s) => vec![(at("a"), &s.a), (at("b"), &s.b)],
            E::TranslationalSpringDamper(s) => vec![(at("a"), &s.a), (at("b"), &s.b)],
            E::PlanarSpringDamper(s) => vec![(at("a"), &s.a), (at("b"), &s.b)],
            E::Motor(s) => vec![(at("rotor"), &s.rotor), (at("stator"), &s.stator)],
            E::AppliedTorque(s) => vec![(at("body"), &s.body)],
            E::AppliedForce(s) => vec![(at("body"), &s.body)],
            E::WheelRoad(s) => vec![(at("hub"), &s.hub), (at("wheel"), &s.wheel)],
            E::Differential(s) => vec![
                (at("ring"), &s.ring),
                (at("left"), &s.left),
                (at("right"), &s.right),
            ],
            E::WheelBrake(s) => vec![(at("wheel"), &s.wheel)],
        }
    }

    /// The planar-mech element.
    pub fn build(&self) -> Result<Box<dyn ForceElement>, ElementError> {
        let mesh_error = |path: FieldPath, (field, message): (&str, String)| ElementError {
            field: if field.is_empty() {
                path
            } else {
                path.key(field)
            },
            message,
        };
        use ElementSpec as E;
        Ok(match self {
            E::GearMesh(m) => Box::new(m.element().map_err(|e| mesh_error(FieldPath::root(), e))?),
            E::GearSet(s) => Box::new(
                s.element()
                    .map_err(|(i, e)| mesh_error(FieldPath::root().key("meshes").index(i), e))?,
            ),
            E::BearingFriction(s) => {
                let mut f =
                    BearingFriction::new(&s.name, &s.rotor, &s.stator, s.table.clone(), s.peak);
                if let Some(w) = s.speed_threshold {
                    f = f.with_speed_threshold(w);
                }
                Box::new(f)
            }
            E::RotationalSpringDamper(s) => Box::new(
                RotationalSpringDamper::new(&s.name, &s.a, &s.b, s.stiffness, s.damping)
                    .with_rest_angle(s.rest_angle),
            ),
            E::RotationalElastoBacklash(s) => Box::new(
                RotationalElastoBacklash::new(
                    &s.name,
                    &s.a,
                    &s.b,
                    s.stiffness,
                    s.damping,
                    s.backlash,
                )
                .with_rest_angle(s.rest_angle),
            ),
            E::TranslationalSpringDamper(s) => Box::new(TranslationalSpringDamper::new(
                &s.name,
                (&s.a, s.point_a),
                (&s.b, s.point_b),
                s.stiffness,
                s.damping,
                s.rest_length,
            )),
            E::PlanarSpringDamper(s) => Box::new(
                PlanarSpringDamper::new(
                    &s.name,
                    (&s.a, s.point_a),
                    (&s.b, s.point_b),
                    s.stiffness,
                    s.damping,
                )
                .with_rest(s.rest),
            ),
            E::Motor(s) => Box::new(
                Motor::new(
                    &s.name,
                    &s.rotor,
                    &s.stator,
                    s.reference.clone(),
                    s.time_constant,
                )
                .with_initial_torque(s.initial_torque),
            ),
            E::AppliedTorque(s) => Box::new(AppliedTorque::new(&s.name, &s.body, s.torque.clone())),
            E::AppliedForce(s) => Box::new(AppliedForce::new(
                &s.name,
                &s.body,
                s.direction,
                s.force.clone(),
            )),
            E::WheelRoad(s) => Box::new(
                WheelRoad::new(&s.name, &s.hub, &s.wheel, s.radius, s.tyre.clone(), 0.0)
                    .with_load(s.normal_load.clone())
                    .with_rolling_direction(s.rolling_direction),
            ),
            E::Differential(s) => Box::new(Differential::new(
                &s.name,
                &s.ring,
                &s.left,
                &s.right,
                s.stiffness,
                s.damping,
            )),
            E::WheelBrake(s) => Box::new(
                WheelBrake::new(&s.name, &s.wheel, s.torque.clone())
                    .with_smoothing_speed(s.smoothing_speed),
            ),
        })
    }
}
