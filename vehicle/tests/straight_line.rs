//! Straight-line driving: symmetry (no yaw), Newton's law for the chassis, and the yaw moment of
//! a rear torque difference.

mod common;

use common::{at, channel, drive};
use planar_mech::Signal;
use vehicle::{DriveInput, Maneuver, VehicleParameters};

/// Equal rear torques: the yaw rate stays zero, and the acceleration is
/// (ΣF_x − drag − rolling resistance)/m at every output row.
#[test]
fn equal_rear_torques_accelerate_without_yaw() {
    let p = VehicleParameters::default();
    let ramp = Signal::Ramp {
        height: 200.0,
        duration: 0.5,
        offset: 0.0,
        start_time: 0.0,
    };
    let run = drive(p.clone(), Maneuver::straight(ramp), 6.0, 0.01);
    let yaw = channel(&run, "chassis.w");
    let max_yaw = yaw.iter().fold(0.0f64, |m, w| m.max(w.abs()));
    let (ax, fx) = (
        channel(&run, "vehicle.ax"),
        channel(&run, "vehicle.fx_tyres"),
    );
    let (drag, rr) = (
        channel(&run, "vehicle.drag"),
        channel(&run, "vehicle.rolling_resistance"),
    );
    let mut worst = 0.0f64;
    for i in 1..run.time.len() {
        // drag and rolling resistance are recorded as (negative) forces along x.
        let expected = (fx[i] + drag[i] + rr[i]) / p.mass;
        worst = worst.max((ax[i] - expected).abs() / expected.abs().max(1e-3));
    }
    let v = at(&run, "vehicle.vx", 6.0);
    println!(
        "max |yaw rate| {max_yaw:.2e} rad/s, worst relative acceleration error {worst:.2e}, \
         v(6 s) {v:.3} m/s, ΣF_x {:.1} N, drag {:.2} N, rolling resistance {:.2} N",
        fx[fx.len() - 1],
        -drag[drag.len() - 1],
        -rr[rr.len() - 1]
    );
    assert!(max_yaw <= 1e-9);
    assert!(worst < 1e-3);
    assert!(v > 5.0);
    assert!(channel(&run, "knuckle_fl.phi")
        .iter()
        .all(|d| d.abs() < 1e-9));
}

/// A rear torque difference ΔT = T_right − T_left turns the car left (positive yaw) with the
/// yaw moment ΔT·track/(2 r) of the rear longitudinal forces at small slip.
#[test]
fn rear_torque_difference_gives_the_yaw_moment() {
    let p = VehicleParameters::default();
    let (base, delta) = (100.0, 60.0);
    let step = |h: f64| Signal::Sum {
        terms: vec![
            Signal::constant(base),
            Signal::Step {
                height: h,
                offset: 0.0,
                start_time: 1.0,
            },
        ],
    };
    let m = Maneuver {
        drive: DriveInput::TwoMotors {
            left: step(-delta / 2.0),
            right: step(delta / 2.0),
        },
        initial_speed: 10.0,
        ..Maneuver::default()
    };
    let run = drive(p.clone(), m, 2.0, 0.005);
    let expected = delta * p.track / (2.0 * p.wheel_radius);
    for t in [1.1, 1.2, 1.3] {
        let (left, right) = (
            at(&run, "vehicle.rl.f_long", t),
            at(&run, "vehicle.rr.f_long", t),
        );
        let moment = (right - left) * p.track / 2.0;
        let slip = at(&run, "vehicle.rr.slip", t);
        println!(
            "t {t}: rear yaw moment {moment:.2} N·m, ΔT·track/(2r) {expected:.2} N·m \
             (error {:.2e}), slip {slip:.4}, yaw rate {:.4} rad/s",
            moment / expected - 1.0,
            at(&run, "chassis.w", t)
        );
        assert!((moment / expected - 1.0).abs() < 0.05);
        assert!(slip.abs() < 0.05);
    }
    assert!(at(&run, "chassis.w", 0.99).abs() < 1e-9);
    assert!(at(&run, "chassis.w", 1.3) > 0.0, "turns left");
    assert!(at(&run, "vehicle.mz_tyres", 1.05) > 0.0);
}

/// A central motor through the open differential drives straight just the same.
#[test]
fn central_drive_through_the_differential_is_symmetric() {
    let p = VehicleParameters::default();
    let m = Maneuver {
        drive: DriveInput::Central {
            torque: Signal::Ramp {
                height: 300.0,
                duration: 0.5,
                offset: 0.0,
                start_time: 0.0,
            },
        },
        ..Maneuver::default()
    };
    let run = drive(p, m, 2.0, 0.01);
    let max_yaw = channel(&run, "chassis.w")
        .iter()
        .fold(0.0f64, |m, w| m.max(w.abs()));
    let (l, r) = (
        at(&run, "driveshaft_rl.tau", 2.0),
        at(&run, "driveshaft_rr.tau", 2.0),
    );
    println!("max |yaw rate| {max_yaw:.2e}; driveshaft torques {l:.4} {r:.4} N·m");
    assert!(max_yaw <= 1e-9);
    assert!((l - 150.0).abs() < 1.0 && (l - r).abs() < 1e-6);
}
