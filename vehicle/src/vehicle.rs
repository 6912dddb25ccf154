//! The vehicle assembly: bodies, joints and elements of the planar car in a model builder.

use planar_mech::{BodySpec, Joint, Model, ModelBuilder, Motion, RotationalSpringDamper, HOUSING};

use crate::brake::WheelBrake;
use crate::chassis::Chassis;
use crate::differential::Differential;
use crate::error::VehicleError;
use crate::maneuver::{DriveInput, Maneuver};
use crate::names::*;
use crate::parameters::VehicleParameters;
use crate::sprung_mass::SprungMass;
use crate::steering::SteeringInput;

/// A planar rear-wheel-drive car driving a maneuver.
///
/// Bodies ([`crate::names`]): the chassis on a planar joint (x forward, y left, yaw CCW),
/// rear hubs welded to it at (−b, ±track/2); front knuckles on revolute joints at
/// (a, ±track/2) — free (steering inertia, tie rod) or driven by the steering angle — with
/// their hubs `trail` behind the pin; four wheel spin shafts; two drive-output shafts, each
/// coupled to its rear wheel by a driveshaft. Elements: the [`Chassis`] (sprung mass,
/// tyres, drag, rolling resistance), driveshafts, motors (two rear motors, or a main motor and
/// an open differential, or none for an external drivetrain), brakes and the tie rod.
#[derive(Debug, Clone, Default)]
pub struct Vehicle {
    /// The vehicle's parameters.
    pub parameters: VehicleParameters,
    /// The maneuver.
    pub maneuver: Maneuver,
}

impl Vehicle {
    /// The vehicle `parameters` driving `maneuver`.
    pub fn new(parameters: VehicleParameters, maneuver: Maneuver) -> Self {
        Self {
            parameters,
            maneuver,
        }
    }

    /// The chassis element of this vehicle.
    pub fn chassis(&self) -> Chassis {
        let p = &self.parameters;
        let sprung = SprungMass::new(
            p.mass,
            p.roll_inertia,
            p.pitch_inertia,
            p.cog_height,
            p.wheelbase,
            p.cog_to_front_axle,
            p.track,
            &p.suspension,
            p.gravity,
        );
        let m = &self.maneuver;
        Chassis::new(
            VEHICLE,
            CHASSIS,
            HUBS,
            WHEELS,
            p.wheel_radius,
            p.tyre.clone(),
            sprung,
            p.aero,
            p.rolling_resistance,
        )
        .with_initial_body(m.initial_heave, m.initial_roll, m.initial_pitch)
    }

    /// Validates the vehicle and the maneuver and adds every body and element to `m` (which
    /// may hold more, e.g. a drivetrain connected to [`DRIVES`]).
    pub fn add_to(&self, m: &mut ModelBuilder) -> Result<(), VehicleError> {
        self.parameters.validate()?;
        self.maneuver.validate()?;
        self.add_chassis(m);
        self.add_knuckles(m);
        self.add_drive(m);
        if let Some(torque) = &self.maneuver.brake {
            for (brake, wheel) in BRAKES.iter().zip(WHEELS) {
                m.element(WheelBrake::new(brake, wheel, torque.clone()));
            }
        }
        self.add_free_steering(m);
        m.element(self.chassis());
        Ok(())
    }

    /// The chassis on its planar joint at the initial speed, and the rear hubs fixed to it.
    fn add_chassis(&self, m: &mut ModelBuilder) {
        let p = &self.parameters;
        let (b, half) = (p.cog_to_rear_axle(), 0.5 * p.track);
        m.body(
            BodySpec::new(
                CHASSIS,
                p.mass,
                p.yaw_inertia,
                HOUSING,
                Joint::Planar { offset: [0.0, 0.0] },
            )
            .moving(&[self.maneuver.initial_speed, 0.0, 0.0]),
        );
        for (hub, y) in [(HUBS[2], half), (HUBS[3], -half)] {
            m.body(BodySpec::new(
                hub,
                0.0,
                0.0,
                CHASSIS,
                Joint::Rigid {
                    offset: [-b, y],
                    angle: 0.0,
                },
            ));
        }
    }

    /// The steering knuckles (driven by the steering angle, or free at the initial steer
    /// angle) and the front hubs behind them by the trail.
    fn add_knuckles(&self, m: &mut ModelBuilder) {
        let p = &self.parameters;
        let (a, half) = (p.cog_to_front_axle, 0.5 * p.track);
        for ((knuckle, hub), y) in KNUCKLES.iter().zip(&HUBS[..2]).zip([half, -half]) {
            let mut spec = BodySpec::new(
                knuckle,
                0.0,
                p.steering.inertia,
                CHASSIS,
                Joint::revolute(a, y),
            );
            match &self.maneuver.steering {
                SteeringInput::Angle { signal } => {
                    spec = spec.driven(Motion::Position {
                        signal: signal.clone(),
                    })
                }
                SteeringInput::Free => spec = spec.at(&[self.maneuver.initial_steer]),
            }
            m.body(spec).body(BodySpec::new(
                hub,
                0.0,
                0.0,
                knuckle,
                Joint::Rigid {
                    offset: [-p.steering.trail, 0.0],
                    angle: 0.0,
                },
            ));
        }
    }

    /// Free steering's tie rod and king-pin dampers (where they have stiffness or damping).
    fn add_free_steering(&self, m: &mut ModelBuilder) {
        if self.maneuver.steering != SteeringInput::Free {
            return;
        }
        let s = &self.parameters.steering;
        if s.tie_rod_stiffness > 0.0 || s.tie_rod_damping > 0.0 {
            m.element(RotationalSpringDamper::new(
                TIE_ROD,
                KNUCKLES[0],
                KNUCKLES[1],
                s.tie_rod_stiffness,
                s.tie_rod_damping,
            ));
        }
        if s.damping > 0.0 {
            for (damper, knuckle) in KING_PIN_DAMPERS.iter().zip(KNUCKLES) {
                m.element(RotationalSpringDamper::new(
                    damper, CHASSIS, knuckle, 0.0, s.damping,
                ));
            }
        }
    }

    /// The wheels, the rear drive flanges on their elastic driveshafts, and the drive: two
    /// motors, a central motor through the differential, or nothing (an external drive).
    fn add_drive(&self, m: &mut ModelBuilder) {
        let p = &self.parameters;
        let w0 = self.maneuver.initial_speed / p.wheel_radius;
        for wheel in WHEELS {
            m.body(BodySpec::shaft(wheel, p.wheel_inertia).moving(&[w0]));
        }
        for ((drive, shaft), wheel) in DRIVES.iter().zip(DRIVESHAFTS).zip(&WHEELS[2..]) {
            m.body(BodySpec::shaft(drive, p.drive_inertia).moving(&[w0]))
                .element(p.driveshaft.element(shaft, drive, wheel));
        }
        match &self.maneuver.drive {
            DriveInput::TwoMotors { left, right } => {
                for ((motor, drive), reference) in MOTORS.iter().zip(DRIVES).zip([left, right]) {
                    m.element(p.motor.motor(motor, drive, reference.clone()));
                }
            }
            DriveInput::Central { torque } => {
                let d = &p.differential;
                m.body(BodySpec::shaft(RING, d.ring_inertia).moving(&[w0]))
                    .element(p.motor.motor(MAIN_MOTOR, RING, torque.clone()))
                    .element(Differential::new(
                        DIFFERENTIAL,
                        RING,
                        DRIVES[0],
                        DRIVES[1],
                        d.stiffness,
                        d.damping,
                    ));
            }
            DriveInput::External => {}
        }
    }

    /// Validates and builds the model of the vehicle alone.
    pub fn model(&self) -> Result<Model, VehicleError> {
        let mut m = ModelBuilder::new();
        self.add_to(&mut m)?;
        Ok(m.build()?)
    }
}
