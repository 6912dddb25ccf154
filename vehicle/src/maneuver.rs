//! Maneuver inputs: drive torques, steering, brakes and the initial state, as serde types.
//!
//! The time signals are [`planar_mech::Signal`]s: constant, step, ramp, sine, piecewise-linear
//! table and sums of these (`{"signal": "sum", "terms": [...]}`).

use gear_core::require_finite;
use planar_mech::Signal;
use serde::{Deserialize, Serialize};

use crate::check::signal as check_signal;
use crate::error::VehicleError;
use crate::steering::SteeringInput;

/// What drives the rear wheels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "drive", rename_all = "snake_case", deny_unknown_fields)]
pub enum DriveInput {
    /// One motor per rear wheel on its drive output (torque vectoring by two references),
    /// torque references in N·m at the drive outputs.
    TwoMotors {
        /// Reference torque of the rear-left motor, N·m.
        left: Signal,
        /// Reference torque of the rear-right motor, N·m.
        right: Signal,
    },
    /// One main motor on the ring of an open differential to the two drive outputs.
    Central {
        /// Reference torque of the main motor, N·m.
        torque: Signal,
    },
    /// No motors: the drive outputs are left for an external drivetrain (e.g. a torque
    /// vectoring drive) to connect to.
    External,
}

impl Default for DriveInput {
    fn default() -> Self {
        DriveInput::TwoMotors {
            left: Signal::constant(0.0),
            right: Signal::constant(0.0),
        }
    }
}

/// A driving maneuver: inputs over time and the initial state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct Maneuver {
    /// Drive torques.
    pub drive: DriveInput,
    /// Steering.
    pub steering: SteeringInput,
    /// Brake torque on each of the four wheels, N·m (none when absent).
    pub brake: Option<Signal>,
    /// Initial forward speed, m/s (the wheels roll without slip).
    pub initial_speed: f64,
    /// Initial steering angle of free steering (both knuckles), rad (positive to the left).
    pub initial_steer: f64,
    /// Initial heave of the sprung mass, m.
    pub initial_heave: f64,
    /// Initial roll, rad.
    pub initial_roll: f64,
    /// Initial pitch, rad.
    pub initial_pitch: f64,
}

impl Maneuver {
    /// Equal torque references `torque` (N·m) on both rear motors, free steering.
    pub fn straight(torque: Signal) -> Self {
        Self {
            drive: DriveInput::TwoMotors {
                left: torque.clone(),
                right: torque,
            },
            ..Self::default()
        }
    }

    /// Checks every signal and number; fields are prefixed with `maneuver.`.
    pub fn validate(&self) -> Result<(), VehicleError> {
        match &self.drive {
            DriveInput::TwoMotors { left, right } => {
                check_signal("maneuver.drive.left", left)?;
                check_signal("maneuver.drive.right", right)?;
            }
            DriveInput::Central { torque } => check_signal("maneuver.drive.torque", torque)?,
            DriveInput::External => {}
        }
        if let SteeringInput::Angle { signal } = &self.steering {
            check_signal("maneuver.steering.signal", signal)?;
        }
        if let Some(b) = &self.brake {
            check_signal("maneuver.brake", b)?;
        }
        require_finite("maneuver.initial_speed", self.initial_speed)?;
        require_finite("maneuver.initial_steer", self.initial_steer)?;
        require_finite("maneuver.initial_heave", self.initial_heave)?;
        require_finite("maneuver.initial_roll", self.initial_roll)?;
        require_finite("maneuver.initial_pitch", self.initial_pitch)?;
        Ok(())
    }
}
