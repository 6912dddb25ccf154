//! Steering: the prescribed angle drives the knuckles; free steering self-aligns by its trail.

mod common;

use common::{at, channel, drive};
use planar_mech::Signal;
use vehicle::{Maneuver, SteeringInput, VehicleParameters};

#[test]
fn a_prescribed_angle_turns_the_knuckles_and_the_car() {
    let signal = Signal::Sine {
        amplitude: 0.02,
        frequency: 0.5,
        phase: 0.0,
        offset: 0.0,
        start_time: 0.0,
    };
    let m = Maneuver {
        steering: SteeringInput::Angle {
            signal: signal.clone(),
        },
        initial_speed: 10.0,
        ..Maneuver::straight(Signal::constant(30.0))
    };
    let run = drive(VehicleParameters::default(), m, 1.0, 0.01);
    let (chassis, left, right) = (
        channel(&run, "chassis.phi"),
        channel(&run, "knuckle_fl.phi"),
        channel(&run, "knuckle_fr.phi"),
    );
    for i in 0..run.time.len() {
        let delta = signal.value(run.time[i]);
        assert!((left[i] - chassis[i] - delta).abs() < 1e-12);
        assert!((right[i] - chassis[i] - delta).abs() < 1e-12);
    }
    // Steered left for the first half period: the car yaws left.
    assert!(at(&run, "chassis.w", 0.5) > 0.0);
}

#[test]
fn free_steering_self_aligns_by_the_caster_trail() {
    let m = Maneuver {
        initial_speed: 20.0,
        initial_steer: 0.05,
        ..Maneuver::straight(Signal::constant(20.0))
    };
    let run = drive(VehicleParameters::default(), m, 4.0, 0.01);
    let steer = |t: f64| at(&run, "knuckle_fl.phi", t) - at(&run, "chassis.phi", t);
    println!(
        "steering angle: 0 s {:.4}, 0.5 s {:.2e}, 4 s {:.2e} rad; tie rod twist at 4 s {:.2e} rad",
        steer(0.0),
        steer(0.5),
        steer(4.0),
        at(&run, "tie_rod.phi_rel", 4.0)
    );
    assert!(steer(4.0).abs() < 1e-4);
    assert!(at(&run, "tie_rod.phi_rel", 4.0).abs() < 1e-6);
}
