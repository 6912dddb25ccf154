//! The `spur_pair` scenario model: two external spur wheels A and B (20 and 40 teeth by
//! default) on fixed bearings, one gear mesh with the friction, stiffness and forcing laws and
//! the backlash of the scenario file, a drive torque on A and a load torque on B — a small
//! model to exercise any law, the user's own included.
//!
//! Channels: `a.phi`, `a.w`, `b.phi`, `b.w` (rad, rad/s), the mesh's `mesh.force`,
//! `mesh.friction`, `mesh.deformation`, `mesh.tau_a`, `mesh.tau_b`, `mesh.loss_power`,
//! `mesh.mode`, … and the applied torques `drive.tau`, `load.tau` (N·m).

use gear_core::{ForcingError, FrictionLaw, GearContact, PairGeometry, StiffnessLaw};
use gear_forcing::NoError;
use planar_mech::{
    simulate, AppliedTorque, BodySpec, GearMesh, Joint, Model, ModelBuilder, Run, Signal, HOUSING,
};
use serde::{Deserialize, Serialize};
use vehicle::tvd::GearData;

use super::error::GearsimError;
use super::options::OptionsSpec;
use crate::models::steel_disc;

/// Names of the bodies and elements of the model (channel prefixes).
pub mod names {
    /// Wheel A (the drive torque acts on it).
    pub const WHEEL_A: &str = "a";
    /// Wheel B (the load torque acts on it).
    pub const WHEEL_B: &str = "b";
    /// The gear mesh between A and B.
    pub const MESH: &str = "mesh";
    /// The drive torque on A.
    pub const DRIVE: &str = "drive";
    /// The load torque on B.
    pub const LOAD: &str = "load";
}

/// A `spur_pair` scenario (docs/scenarios.md).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpurPairScenario {
    /// Simulated time, s.
    pub end_time: f64,
    /// Simulation option overrides.
    #[serde(default)]
    pub options: OptionsSpec,
    /// Teeth of wheels A and B (default `[20, 40]`).
    #[serde(default = "default_teeth")]
    pub teeth: [u32; 2],
    /// Module, pressure angle and face width of both wheels (default 2 mm, 20°, 20 mm).
    #[serde(default = "default_gears")]
    pub gears: GearData,
    /// Tooth friction law.
    pub friction: Box<dyn FrictionLaw>,
    /// Mesh stiffness law.
    pub stiffness: Box<dyn StiffnessLaw>,
    /// Forcing error (default `{"law": "none"}`).
    #[serde(default = "no_forcing")]
    pub forcing: Box<dyn ForcingError>,
    /// Total backlash along the line of action, m (default 0).
    #[serde(default)]
    pub backlash: f64,
    /// Polar inertia of wheel A with its shaft, kg·m².
    pub inertia_a: f64,
    /// Polar inertia of wheel B with its shaft, kg·m².
    pub inertia_b: f64,
    /// Torque on A, N·m (positive turns A forwards).
    #[serde(deserialize_with = "super::signal::deserialize")]
    pub drive: Signal,
    /// Torque on B, N·m (positive turns B forwards, i.e. A backwards: a load against a
    /// positive drive).
    #[serde(deserialize_with = "super::signal::deserialize")]
    pub load: Signal,
    /// Initial speed of A, rad/s (B starts at the rolling speed −ω_A z_A / z_B; default 0).
    #[serde(default)]
    pub initial_speed: f64,
}

fn default_teeth() -> [u32; 2] {
    [20, 40]
}

fn default_gears() -> GearData {
    GearData {
        module: 2e-3,
        pressure_angle: 20f64.to_radians(),
        face_width: 0.02,
    }
}

fn no_forcing() -> Box<dyn ForcingError> {
    Box::new(NoError)
}

fn invalid(field: &str, value: f64, requirement: &str) -> GearsimError {
    GearsimError::Model(format!(
        "invalid parameter `{field}` = {value}: must be {requirement}"
    ))
}

impl SpurPairScenario {
    /// The model; errors name the field and the value.
    pub fn model(&self) -> Result<Model, GearsimError> {
        for (field, value) in [("inertia_a", self.inertia_a), ("inertia_b", self.inertia_b)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(invalid(field, value, "finite and > 0"));
            }
        }
        if !self.initial_speed.is_finite() {
            return Err(invalid("initial_speed", self.initial_speed, "finite"));
        }
        let [z_a, z_b] = self.teeth;
        let wheel_a = self
            .gears
            .wheel("wheel A", z_a, false, 1.0)
            .map_err(|e| GearsimError::Model(e.to_string()))?;
        let wheel_b = self
            .gears
            .wheel("wheel B", z_b, false, 1.0)
            .map_err(|e| GearsimError::Model(e.to_string()))?;
        let mass =
            |wheel: &gear_core::Wheel| steel_disc(wheel.reference_radius, self.gears.face_width).0;
        let (mass_a, mass_b) = (mass(&wheel_a), mass(&wheel_b));
        let pair =
            PairGeometry::new(wheel_a, wheel_b).map_err(|e| GearsimError::Model(e.to_string()))?;
        let centre_distance = pair.nominal_centre_distance;
        let contact = GearContact::new(
            pair,
            self.friction.clone(),
            self.stiffness.clone(),
            self.forcing.clone(),
        )
        .with_backlash(self.backlash)
        .map_err(|e| GearsimError::Model(format!("mesh: {e}")))?;
        let speed_b = -self.initial_speed * f64::from(z_a) / f64::from(z_b);
        let mut m = ModelBuilder::new();
        m.body(
            BodySpec::new(
                names::WHEEL_A,
                mass_a,
                self.inertia_a,
                HOUSING,
                Joint::revolute(0.0, 0.0),
            )
            .moving(&[self.initial_speed]),
        )
        .body(
            BodySpec::new(
                names::WHEEL_B,
                mass_b,
                self.inertia_b,
                HOUSING,
                Joint::revolute(centre_distance, 0.0),
            )
            .moving(&[speed_b]),
        )
        .element(GearMesh::new(
            names::MESH,
            names::WHEEL_A,
            names::WHEEL_B,
            contact,
        ))
        .element(AppliedTorque::new(
            names::DRIVE,
            names::WHEEL_A,
            self.drive.clone(),
        ))
        .element(AppliedTorque::new(
            names::LOAD,
            names::WHEEL_B,
            self.load.clone(),
        ));
        m.build().map_err(|e| GearsimError::Model(e.to_string()))
    }

    /// Builds and simulates the model; the run has every channel.
    pub fn run(&self) -> Result<Run, GearsimError> {
        let options = self.options.resolve(self.end_time);
        simulate(self.model()?, &options).map_err(|e| GearsimError::Model(e.to_string()))
    }
}
