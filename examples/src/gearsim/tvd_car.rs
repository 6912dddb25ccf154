//! The `tvd_car` scenario model: the paper's full car ([`vehicle::tvd::TvdCarRun`]: the
//! planar vehicle with the torque vectoring drive, driveshafts and the two lagged motors, free
//! steering) for one run — a mesh configuration, driveshafts and motor torques — as the runs
//! of the figure scenarios (`vehicle/data/figures/*.json`) are written.
//!
//! Channels: `main_motor.w`, `diff_motor.w`, `wheel_rl.w`, `wheel_rr.w` (rad/s),
//! `main_motor.tau`, `diff_motor.tau`, `driveshaft_rl.tau`, `driveshaft_rr.tau` (N·m),
//! `chassis.vx` (m/s), `chassis.w` (yaw rate, rad/s) and the friction mode `tvd.<mesh>.mode`
//! of every contact.

use planar_mech::{simulate, Run};
use serde::{Deserialize, Serialize};
use vehicle::tvd::{TvdCarRun, TvdParameters};

use super::error::GearsimError;
use super::options::OptionsSpec;
use super::output::select;

/// A `tvd_car` scenario (docs/scenarios.md).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TvdCarScenario {
    /// The run: `label`, `configuration` (the laws of the ten meshes), `driveshaft`,
    /// `main_motor` and `diff_motor` torque signals, `initial_speed`.
    pub run: TvdCarRun,
    /// Simulated time, s.
    pub end_time: f64,
    /// Simulation option overrides.
    #[serde(default)]
    pub options: OptionsSpec,
}

/// The fixed channels of a `tvd_car` result, before the mesh modes.
pub const CHANNELS: [&str; 10] = [
    "main_motor.w",
    "diff_motor.w",
    "wheel_rl.w",
    "wheel_rr.w",
    "main_motor.tau",
    "diff_motor.tau",
    "driveshaft_rl.tau",
    "driveshaft_rr.tau",
    "chassis.vx",
    "chassis.w",
];

impl TvdCarScenario {
    /// Builds and simulates the car; the run has the channels above only.
    pub fn run(&self) -> Result<Run, GearsimError> {
        let drive = TvdParameters::shipped().map_err(|e| GearsimError::Model(e.to_string()))?;
        let (model, _) = self
            .run
            .model(&drive)
            .map_err(|e| GearsimError::Model(e.to_string()))?;
        let run = simulate(model, &self.options.resolve(self.end_time))
            .map_err(|e| GearsimError::Model(e.to_string()))?;
        let mut channels: Vec<String> = CHANNELS.map(String::from).into();
        channels.extend(
            run.channels
                .iter()
                .filter(|(n, _)| n.starts_with("tvd.") && n.ends_with(".mode"))
                .map(|(n, _)| n.clone()),
        );
        select(&run, &channels).map_err(GearsimError::Model)
    }
}
