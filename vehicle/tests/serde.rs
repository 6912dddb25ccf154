//! Parameters and maneuvers as scenario files: defaults, round trips, nested signals.

use planar_mech::Signal;
use vehicle::{DriveInput, Driveshaft, Maneuver, SteeringInput, Vehicle, VehicleParameters};

#[test]
fn defaults_are_the_papers_car() {
    let p = VehicleParameters::default();
    assert_eq!((p.mass, p.wheelbase, p.track), (1000.0, 2.6, 1.45));
    assert_eq!(p.motor.time_constant, 1e-3);
    assert_eq!(p.driveshaft, Driveshaft::NOMINAL);
    // Rear-wheel drive: the drive outputs couple to the rear wheels.
    let model = Vehicle::default().model().unwrap();
    let names = model.body_names();
    for body in [
        "chassis",
        "drive_rl",
        "drive_rr",
        "wheel_rl",
        "knuckle_fl",
        "hub_fr",
    ] {
        assert!(names.contains(&body), "{body} missing: {names:?}");
    }
    let elements: Vec<&str> = model.elements().iter().map(|e| e.name()).collect();
    for e in [
        "vehicle",
        "driveshaft_rl",
        "driveshaft_rr",
        "motor_rl",
        "motor_rr",
        "tie_rod",
    ] {
        assert!(elements.contains(&e), "{e} missing: {elements:?}");
    }
}

#[test]
fn parameters_and_maneuvers_round_trip() {
    let p = VehicleParameters {
        driveshaft: Driveshaft::STIFF,
        ..VehicleParameters::default()
    };
    let json = serde_json::to_string_pretty(&p).unwrap();
    assert!(json.contains(r#""law": "slip_based""#), "{json}");
    let back: VehicleParameters = serde_json::from_str(&json).unwrap();
    assert_eq!(serde_json::to_string_pretty(&back).unwrap(), json);
    // A partial file fills in the defaults; the tyre is chosen by name.
    let q: VehicleParameters = serde_json::from_str(
        r#"{"mass": 1200, "tyre": {"law": "magic_formula", "peak": 0.9,
             "longitudinal": {"stiffness": 10, "shape": 1.9, "curvature": 0.97},
             "lateral": {"stiffness": 8, "shape": 1.3, "curvature": -1}, "min_speed": 0.5}}"#,
    )
    .unwrap();
    assert_eq!(
        (q.mass, q.track, q.tyre.peak_friction()),
        (1200.0, 1.45, 0.9)
    );
    q.validate().unwrap();

    let m = Maneuver {
        drive: DriveInput::TwoMotors {
            left: Signal::Ramp {
                height: 15.0,
                duration: 1.0,
                offset: 0.0,
                start_time: 0.0,
            },
            right: Signal::Sum {
                terms: vec![
                    Signal::Table {
                        points: vec![[0.0, 0.0], [1.0, 5.0], [2.0, -5.0]],
                    },
                    Signal::Sine {
                        amplitude: 1.0,
                        frequency: 2.0,
                        phase: 0.0,
                        offset: 0.0,
                        start_time: 1.0,
                    },
                ],
            },
        },
        steering: SteeringInput::Angle {
            signal: Signal::Step {
                height: 0.02,
                offset: 0.0,
                start_time: 0.5,
            },
        },
        brake: None,
        initial_speed: 12.0,
        ..Maneuver::default()
    };
    let json = serde_json::to_string(&m).unwrap();
    let back: Maneuver = serde_json::from_str(&json).unwrap();
    assert_eq!(back, m);
    let file: Maneuver = serde_json::from_str(
        r#"{"drive": {"drive": "central", "torque": {"signal": "ramp", "height": 15, "duration": 1}},
            "steering": {"steering": "free"}, "initial_speed": 3}"#,
    )
    .unwrap();
    assert!(matches!(file.drive, DriveInput::Central { .. }));
    assert_eq!(file.steering, SteeringInput::Free);
    file.validate().unwrap();
}
