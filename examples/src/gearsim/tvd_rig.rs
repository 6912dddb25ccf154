//! The `tvd_rig` scenario model: the torque vectoring drive on its test rig
//! ([`crate::models::tvd_rig::model`]) with the mesh configuration of the scenario file, under
//! the paper's maneuver (Fig. 10 motor torques).
//!
//! Channels (as the `tvd_rig` example writes them): `main_motor.w`, `diff_motor.w`,
//! `wheel_left.w`, `wheel_right.w` (rad/s), `wheel_left.tau`, `wheel_right.tau`,
//! `main_motor.tau`, `diff_motor.tau` (N·m) and the friction mode `tvd.<mesh>.mode` of every
//! contact.

use planar_mech::{simulate, ModelBuilder, Run};
use serde::{Deserialize, Serialize};
use vehicle::tvd::{add_tvd, MeshConfiguration, TvdParameters};

use super::error::GearsimError;
use super::options::OptionsSpec;
use super::output::select;
use crate::models::tvd_rig;

/// The name prefix of the drive in the rig model (mesh names are `tvd.<mesh>`).
pub const PREFIX: &str = "tvd";

/// A `tvd_rig` scenario (docs/scenarios.md).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TvdRigScenario {
    /// The laws of the ten meshes (a `vehicle::tvd::MeshConfiguration`, e.g. one of the
    /// paper's Table 1 configurations in `vehicle/data/`), inline.
    pub configuration: MeshConfiguration,
    /// Simulated time, s (the maneuver runs 10 s).
    pub end_time: f64,
    /// Simulation option overrides.
    #[serde(default)]
    pub options: OptionsSpec,
}

impl TvdRigScenario {
    /// The full names of the drive's ten meshes with `configuration` (the keys
    /// `configuration.forcing` accepts; the rig and the car name them alike), or `None` when
    /// the drive cannot be assembled with it (building the model then reports why).
    pub fn drive_meshes(configuration: &MeshConfiguration) -> Option<Vec<String>> {
        let parameters = TvdParameters::shipped().ok()?;
        let ports = add_tvd(&mut ModelBuilder::new(), &parameters, configuration, PREFIX).ok()?;
        Some(ports.meshes)
    }

    /// Builds and simulates the rig; the run has the rig's output channels only.
    pub fn run(&self) -> Result<Run, GearsimError> {
        let model =
            tvd_rig::model(&self.configuration).map_err(|e| GearsimError::Model(e.to_string()))?;
        let options = self.options.resolve(self.end_time);
        let mut run = simulate(model, &options).map_err(|e| GearsimError::Model(e.to_string()))?;
        tvd_rig::add_wheel_torques(&mut run).map_err(|e| GearsimError::Model(e.to_string()))?;
        let channels = tvd_rig::output_channels(&run);
        select(&run, &channels).map_err(GearsimError::Model)
    }
}
