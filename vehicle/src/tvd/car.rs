//! The paper's full model: the planar vehicle with the torque vectoring drive on its rear
//! axle, elastic driveshafts, the main and differential motors (1 ms lag), free steering.

use planar_mech::{Model, ModelBuilder, Motor, Signal, HOUSING};
use serde::{Deserialize, Serialize};

use super::configuration::MeshConfiguration;
use super::error::TvdError;
use super::parameters::TvdParameters;
use super::{add_tvd, TvdPorts};
use crate::driveshaft::Driveshaft;
use crate::maneuver::{DriveInput, Maneuver};
use crate::names::DRIVES;
use crate::parameters::VehicleParameters;
use crate::steering::SteeringInput;
use crate::vehicle::Vehicle;

/// One run of the paper's vehicle: a mesh configuration, the driveshafts and the motor torques.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TvdCarRun {
    /// The legend of the run (the paper's name of the configuration).
    pub label: String,
    /// The laws of all ten meshes (Table 1), forcing errors by mesh name.
    pub configuration: MeshConfiguration,
    /// Driveshafts (default: nominal, 1e4 N·m/rad and 10 N·m·s/rad).
    #[serde(default)]
    pub driveshaft: Driveshaft,
    /// Main-motor reference torque, N·m.
    pub main_motor: Signal,
    /// Differential-motor reference torque, N·m.
    pub diff_motor: Signal,
    /// Initial forward speed, m/s (wheels rolling, drive turning accordingly).
    #[serde(default)]
    pub initial_speed: f64,
}

/// The names of the drive and motor parts of the car model.
pub const MAIN_MOTOR: &str = "main_motor";
/// The differential motor element.
pub const DIFF_MOTOR: &str = "diff_motor";

impl TvdCarRun {
    /// The paper's maneuver ([`paper_maneuver`](super::paper_maneuver)) from standstill on the
    /// nominal driveshafts with the mesh configuration `configuration`, labelled by its name —
    /// e.g. a Table 1 configuration as published ([`table1`](super::table1)), whose laws run
    /// the stick-slip state machine.
    pub fn paper_maneuver(configuration: MeshConfiguration) -> Self {
        Self {
            label: configuration.name.clone(),
            configuration,
            driveshaft: Driveshaft::default(),
            main_motor: super::paper_maneuver::main_motor_torque(),
            diff_motor: super::paper_maneuver::diff_motor_torque(),
            initial_speed: 0.0,
        }
    }

    /// The model: the default vehicle (1000 kg, 2.6 m, 1.45 m, rear-wheel drive) with free
    /// steering and this run's driveshafts, the drive (prefix `tvd`) coupled to the vehicle's
    /// drive outputs by the drive's unit couplings, and the two motors.
    pub fn model(&self, drive: &TvdParameters) -> Result<(Model, TvdPorts), TvdError> {
        let mut m = ModelBuilder::new();
        let ports = self.add_to(&mut m, drive, &VehicleParameters::default())?;
        Ok((m.build()?, ports))
    }

    /// Adds the car to `m`: the vehicle `vehicle` with free steering and this run's driveshafts
    /// (they replace `vehicle.driveshaft`), the drive `drive` (prefix `tvd`) coupled to the
    /// vehicle's drive outputs by the drive's unit couplings, and the two motors (1 ms lag).
    pub fn add_to(
        &self,
        m: &mut ModelBuilder,
        drive: &TvdParameters,
        vehicle: &VehicleParameters,
    ) -> Result<TvdPorts, TvdError> {
        let parameters = VehicleParameters {
            driveshaft: self.driveshaft,
            ..vehicle.clone()
        };
        let maneuver = Maneuver {
            drive: DriveInput::External,
            steering: SteeringInput::Free,
            initial_speed: self.initial_speed,
            ..Maneuver::default()
        };
        Vehicle::new(parameters, maneuver)
            .add_to(m)
            .map_err(|e| TvdError::Model(e.into()))?;
        let ports = add_tvd(m, drive, &self.configuration, "tvd")?;
        let c = drive.coupling;
        for (output, name, drive_shaft) in [
            (&ports.left_output, "tvd.coupling_left", DRIVES[0]),
            (&ports.right_output, "tvd.coupling_right", DRIVES[1]),
        ] {
            m.element(planar_mech::RotationalSpringDamper::new(
                name,
                output,
                drive_shaft,
                c.stiffness,
                c.damping,
            ));
        }
        m.element(Motor::new(
            MAIN_MOTOR,
            &ports.main_motor_shaft,
            HOUSING,
            self.main_motor.clone(),
            1e-3,
        ))
        .element(Motor::new(
            DIFF_MOTOR,
            &ports.diff_motor_shaft,
            HOUSING,
            self.diff_motor.clone(),
            1e-3,
        ));
        Ok(ports)
    }
}
