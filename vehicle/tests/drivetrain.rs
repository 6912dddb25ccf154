//! Motors, driveshafts, the differential and the brake of the vehicle.

mod common;

use approx::assert_relative_eq;
use common::{at, channel};
use planar_mech::{simulate, AppliedTorque, BodySpec, ModelBuilder, Signal, SimulationOptions};
use vehicle::{
    Differential, DriveInput, Driveshaft, Maneuver, MotorParameters, Vehicle, VehicleParameters,
};

/// The vehicle's motors follow a step through T = 1 ms: 63.2 % at t₀ + T within 1e-6 s.
#[test]
fn motor_torque_reaches_63_percent_at_the_time_constant() {
    let p = VehicleParameters::default();
    assert_eq!(
        p.motor,
        MotorParameters {
            time_constant: 1e-3
        }
    );
    let t0 = 0.05;
    let step = Signal::Step {
        height: 100.0,
        offset: 0.0,
        start_time: t0,
    };
    let m = Maneuver {
        drive: DriveInput::TwoMotors {
            left: step.clone(),
            right: step,
        },
        ..Maneuver::default()
    };
    let options = SimulationOptions {
        rtol: 1e-10,
        atol: 1e-12,
        ..SimulationOptions::new(0.06, 1e-5)
    };
    let run = simulate(Vehicle::new(p, m).model().unwrap(), &options).unwrap();
    let (t, tau) = (&run.time, channel(&run, "motor_rl.tau"));
    let target = 100.0 * (1.0 - (-1f64).exp());
    let i = tau.iter().position(|&v| v >= target).unwrap();
    let crossing = t[i - 1] + (t[i] - t[i - 1]) * (target - tau[i - 1]) / (tau[i] - tau[i - 1]);
    println!(
        "63.2 % at {crossing:.9} s (expected {:.9} s, error {:.1e} s)",
        t0 + 1e-3,
        crossing - (t0 + 1e-3)
    );
    assert!((crossing - (t0 + 1e-3)).abs() < 1e-6);
    assert!(run.channel("motor_rr.w").is_some() && run.channel("motor_rl.power").is_some());
}

/// The stiff driveshaft is ten times stiffer and more damped; its torsion settles faster and
/// both deliver the motor torque to the wheel.
#[test]
fn nominal_and_stiff_driveshafts() {
    assert_eq!(
        Driveshaft::STIFF.stiffness,
        10.0 * Driveshaft::NOMINAL.stiffness
    );
    assert_eq!(
        Driveshaft::STIFF.damping,
        10.0 * Driveshaft::NOMINAL.damping
    );
    let mut twist = vec![];
    for shaft in [Driveshaft::NOMINAL, Driveshaft::STIFF] {
        let p = VehicleParameters {
            driveshaft: shaft,
            ..VehicleParameters::default()
        };
        let m = Maneuver::straight(Signal::Step {
            height: 200.0,
            offset: 0.0,
            start_time: 0.0,
        });
        let run = common::drive(p, m, 0.5, 1e-3);
        let (phi, tau) = (
            channel(&run, "driveshaft_rl.phi_rel"),
            channel(&run, "driveshaft_rl.tau"),
        );
        // Peak overshoot of the delivered torque over the motor torque.
        let overshoot = tau.iter().fold(0.0f64, |m, &t| m.max(t)) / 200.0 - 1.0;
        println!(
            "c = {}: twist at 0.5 s {:.3e} rad, torque {:.3} N·m, overshoot {overshoot:.3}",
            shaft.stiffness,
            phi[phi.len() - 1],
            tau[tau.len() - 1]
        );
        // The wheel sees the torque minus what accelerates the drive inertia (small).
        assert_relative_eq!(tau[tau.len() - 1], 200.0, max_relative = 0.02);
        twist.push(phi[phi.len() - 1].abs());
    }
    assert_relative_eq!(twist[0] / twist[1], 10.0, max_relative = 0.02);
}

/// The open differential splits the ring torque equally and turns the ring at the mean speed.
#[test]
fn differential_splits_torque_equally() {
    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("ring", 0.01))
        .body(BodySpec::shaft("left", 1.0))
        .body(BodySpec::shaft("right", 2.0))
        .element(Differential::new(
            "diff", "ring", "left", "right", 1e6, 100.0,
        ))
        .element(AppliedTorque::new("drive", "ring", Signal::constant(12.0)));
    let options = SimulationOptions {
        rtol: 1e-10,
        atol: 1e-12,
        ..SimulationOptions::new(1.0, 1e-3)
    };
    let run = simulate(m.build().unwrap(), &options).unwrap();
    let (wl, wr, wg) = (
        at(&run, "left.w", 1.0),
        at(&run, "right.w", 1.0),
        at(&run, "ring.w", 1.0),
    );
    let tau = at(&run, "diff.tau", 1.0);
    // Equal side torques τ/2: ω_l = (τ/2) t / 1, ω_r = (τ/2) t / 2; the ring's own inertia
    // takes J_ring ω̇_ring of the 12 N·m (ω̇_ring = ω_ring / t, uniform acceleration).
    let expected = 12.0 - 0.01 * wg / 1.0;
    println!("ω_l {wl:.6}, ω_r {wr:.6}, ring {wg:.6}, τ {tau:.6} (expected {expected:.6})");
    assert_relative_eq!(tau, expected, max_relative = 1e-6);
    assert_relative_eq!(wl / wr, 2.0, max_relative = 1e-6);
    assert_relative_eq!(wg, 0.5 * (wl + wr), max_relative = 1e-6);
    assert_relative_eq!(wl, 0.5 * tau, max_relative = 1e-3);
}

/// The brake stops a rolling vehicle and holds it; braking decelerates all four wheels alike.
#[test]
fn brakes_stop_the_wheels() {
    let m = Maneuver {
        brake: Some(Signal::constant(200.0)),
        initial_speed: 5.0,
        ..Maneuver::default()
    };
    let run = common::drive(VehicleParameters::default(), m, 3.0, 0.01);
    let v = at(&run, "vehicle.vx", 3.0);
    let tau = channel(&run, "brake_fl.tau");
    println!("v(3 s) {v:.2e} m/s, brake torque at 0 s {:.1} N·m", tau[0]);
    assert!(v.abs() < 1e-6);
    assert_relative_eq!(
        tau[0],
        -200.0 * 16.6667 / 16.6667f64.hypot(0.1),
        max_relative = 1e-3
    );
}
