//! The vehicle's parameters with their documented defaults (docs/vehicle.md).

use gear_core::{require_non_negative, require_positive, InvalidParameter};
use serde::{Deserialize, Serialize};

use crate::aero::AeroDrag;
use crate::differential::DifferentialParameters;
use crate::driveshaft::Driveshaft;
use crate::error::VehicleError;
use crate::motor::MotorParameters;
use crate::rolling_resistance::RollingResistance;
use crate::steering::SteeringParameters;
use crate::suspension::Suspension;
use crate::tyre::{SlipBased, TyreLaw};

/// Parameters of the planar vehicle (SI units). Defaults: the paper's small rear-wheel-drive
/// electric car (§4: about 1000 kg, wheelbase 2.6 m, track 1.45 m); the rest chosen plausibly
/// and listed in docs/vehicle.md.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VehicleParameters {
    /// Total mass m, kg (all of it sprung and in the chassis body).
    pub mass: f64,
    /// Yaw inertia about the CoG, kg·m².
    pub yaw_inertia: f64,
    /// Roll inertia of the sprung mass, kg·m².
    pub roll_inertia: f64,
    /// Pitch inertia of the sprung mass, kg·m².
    pub pitch_inertia: f64,
    /// Wheelbase l, m.
    pub wheelbase: f64,
    /// Track (front and rear), m.
    pub track: f64,
    /// Distance a from the front axle back to the CoG, m (0 < a < l).
    pub cog_to_front_axle: f64,
    /// CoG height h above the road, m.
    pub cog_height: f64,
    /// Suspension rates and damping.
    pub suspension: Suspension,
    /// Wheel (rolling) radius r, m.
    pub wheel_radius: f64,
    /// Spin inertia of one wheel, kg·m².
    pub wheel_inertia: f64,
    /// Tyre law of all four wheels.
    pub tyre: Box<dyn TyreLaw>,
    /// Aerodynamic drag.
    pub aero: AeroDrag,
    /// Rolling resistance.
    pub rolling_resistance: RollingResistance,
    /// Steering geometry and free-steering dynamics.
    pub steering: SteeringParameters,
    /// Driveshafts (nominal or [`Driveshaft::STIFF`]).
    pub driveshaft: Driveshaft,
    /// Inertia of each drive output (gearbox output and reflected rotor), kg·m².
    pub drive_inertia: f64,
    /// Motor lag.
    pub motor: MotorParameters,
    /// Central differential (used by [`crate::DriveInput::Central`]).
    pub differential: DifferentialParameters,
    /// Gravitational acceleration g (vertical, for the wheel loads), m/s².
    pub gravity: f64,
}

impl Default for VehicleParameters {
    fn default() -> Self {
        Self {
            mass: 1000.0,
            yaw_inertia: 1400.0,
            roll_inertia: 350.0,
            pitch_inertia: 1250.0,
            wheelbase: 2.6,
            track: 1.45,
            cog_to_front_axle: 1.43,
            cog_height: 0.5,
            suspension: Suspension::default(),
            wheel_radius: 0.3,
            wheel_inertia: 1.0,
            tyre: Box::new(SlipBased::car_dry()),
            aero: AeroDrag::default(),
            rolling_resistance: RollingResistance::default(),
            steering: SteeringParameters::default(),
            driveshaft: Driveshaft::NOMINAL,
            drive_inertia: 0.1,
            motor: MotorParameters::default(),
            differential: DifferentialParameters::default(),
            gravity: 9.81,
        }
    }
}

impl VehicleParameters {
    /// Distance b from the CoG back to the rear axle, m.
    pub fn cog_to_rear_axle(&self) -> f64 {
        self.wheelbase - self.cog_to_front_axle
    }

    /// Static load of one front and one rear wheel, m g b/(2l) and m g a/(2l), N.
    pub fn static_wheel_loads(&self) -> (f64, f64) {
        let w = 0.5 * self.mass * self.gravity / self.wheelbase;
        (w * self.cog_to_rear_axle(), w * self.cog_to_front_axle)
    }

    /// Checks every parameter; errors name the field (`vehicle.…`) and the value.
    pub fn validate(&self) -> Result<(), VehicleError> {
        let p = "vehicle";
        for (field, v) in [
            ("mass", self.mass),
            ("yaw_inertia", self.yaw_inertia),
            ("roll_inertia", self.roll_inertia),
            ("pitch_inertia", self.pitch_inertia),
            ("wheelbase", self.wheelbase),
            ("track", self.track),
            ("cog_to_front_axle", self.cog_to_front_axle),
            ("wheel_radius", self.wheel_radius),
            ("wheel_inertia", self.wheel_inertia),
            ("drive_inertia", self.drive_inertia),
        ] {
            require_positive(format_args!("{p}.{field}"), v)?;
        }
        if self.cog_to_front_axle >= self.wheelbase {
            return Err(InvalidParameter::new(
                format!("{p}.cog_to_front_axle"),
                self.cog_to_front_axle,
                "< wheelbase (the CoG between the axles)",
            )
            .into());
        }
        require_non_negative(format_args!("{p}.cog_height"), self.cog_height)?;
        require_non_negative(format_args!("{p}.gravity"), self.gravity)?;
        self.suspension.validate(&format!("{p}.suspension"))?;
        self.tyre
            .validate()
            .map_err(|e| e.prefixed(&format!("{p}.tyre")))?;
        self.aero.validate(&format!("{p}.aero"))?;
        self.rolling_resistance
            .validate(&format!("{p}.rolling_resistance"))?;
        self.steering.validate(&format!("{p}.steering"))?;
        self.driveshaft.validate(&format!("{p}.driveshaft"))?;
        self.motor.validate(&format!("{p}.motor"))?;
        self.differential.validate(&format!("{p}.differential"))
    }
}
