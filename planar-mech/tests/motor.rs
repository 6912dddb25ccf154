//! The motor's first-order lag and the auxiliary states of elements.

use approx::assert_relative_eq;
use gear_core::InvalidParameter;
use planar_mech::{
    simulate, BodySpec, ModelBuilder, ModelError, Motor, Signal, SimulationOptions, HOUSING,
};

/// A 10 N·m step at 0.1 s through T = 1 ms reaches 63.2 % at t = 0.1 + T; the shaft
/// (J = 0.5) integrates the torque exactly: ω(t) = (10/J)(t' − T(1 − e^(−t'/T))).
#[test]
fn step_response_of_the_lag() {
    let (t0, tau, j) = (0.1, 1e-3, 0.5);
    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("rotor", j)).element(Motor::new(
        "motor",
        "rotor",
        HOUSING,
        Signal::Step {
            height: 10.0,
            offset: 0.0,
            start_time: t0,
        },
        tau,
    ));
    let options = SimulationOptions {
        rtol: 1e-10,
        atol: 1e-12,
        ..SimulationOptions::new(0.2, 1e-4)
    };
    let run = simulate(m.build().unwrap(), &options).unwrap();
    let (t, torque) = (&run.time, run.channel("motor.tau").unwrap());
    // Locate 63.2 % of the step by linear interpolation.
    let target = 10.0 * (1.0 - (-1f64).exp());
    let i = torque.iter().position(|&v| v >= target).unwrap();
    let crossing =
        t[i - 1] + (t[i] - t[i - 1]) * (target - torque[i - 1]) / (torque[i] - torque[i - 1]);
    println!(
        "63.2 % at {crossing}, expected {}; {}",
        t0 + tau,
        run.statistics
    );
    assert!((crossing - (t0 + tau)).abs() < 1e-6, "{crossing}");
    let w = run.last("rotor.w").unwrap();
    let s = 0.2 - t0;
    assert_relative_eq!(
        w,
        10.0 / j * (s - tau * (1.0 - (-s / tau).exp())),
        max_relative = 1e-6
    );
}

#[test]
fn bad_time_constant() {
    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("rotor", 1.0)).element(Motor::new(
        "motor",
        "rotor",
        HOUSING,
        Signal::constant(1.0),
        0.0,
    ));
    match m.build().unwrap_err() {
        ModelError::InvalidParameter(InvalidParameter { field, value, .. }) => {
            assert_eq!((field.as_str(), value), ("motor.time_constant", 0.0))
        }
        e => panic!("{e}"),
    }
}
