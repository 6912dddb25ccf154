//! Advancing an operating point step by step (a co-simulation master's loop): the same
//! trajectory as one run, inputs set between steps, repeatable from a copy bit for bit.

use approx::assert_relative_eq;
use planar_mech::{
    simulate, AppliedTorque, BodySpec, Joint, Model, ModelBuilder, OperatingPoint,
    RotationalSpringDamper, Signal, SimulationError, SimulationOptions, HOUSING,
};

/// J = 0.3 kg·m² on a spring of 2 kN·m/rad and a damper of 4 N·m·s/rad, driven by
/// `drive.tau` = 10 N·m from the signal plus the input.
fn oscillator() -> Model {
    let mut m = ModelBuilder::new();
    m.body(BodySpec::new(
        "body",
        0.0,
        0.3,
        HOUSING,
        Joint::revolute(0.0, 0.0),
    ))
    .element(RotationalSpringDamper::new(
        "spring", "body", HOUSING, 2e3, 4.0,
    ))
    .element(AppliedTorque::new("drive", "body", Signal::constant(10.0)));
    m.build().unwrap()
}

#[test]
fn steps_of_a_point_follow_the_single_run() {
    let options = SimulationOptions {
        rtol: 1e-10,
        atol: 1e-13,
        ..SimulationOptions::new(1.0, 1e-3)
    };
    let whole = simulate(oscillator(), &options).unwrap();
    let mut point = OperatingPoint::initial(oscillator());
    for k in 1..=100 {
        let run = point.advance(0.01 * f64::from(k), &options).unwrap();
        assert_eq!(run.time.first().copied(), Some(0.01 * f64::from(k - 1)));
    }
    assert_relative_eq!(point.time(), 1.0, max_relative = 1e-15);
    let phi = whole.last("body.phi").unwrap();
    assert_relative_eq!(point.state()[0], phi, max_relative = 1e-7);
}

#[test]
fn an_input_set_between_steps_acts_from_then_on_and_a_copy_repeats_a_step_exactly() {
    let options = SimulationOptions::new(1.0, 1e-3);
    let mut point = OperatingPoint::initial(oscillator());
    assert_eq!(point.inputs(), vec![("drive.tau".to_string(), "N.m")]);
    point.advance(0.5, &options).unwrap();
    assert!(point.set_input(0, 30.0));
    assert!(!point.set_input(1, 1.0));
    let saved = point.clone();
    point.advance(3.0, &options).unwrap();
    // The static deflection under 10 + 30 N·m.
    assert_relative_eq!(point.state()[0], 40.0 / 2e3, max_relative = 1e-4);
    let mut again = saved.clone();
    again.advance(3.0, &options).unwrap();
    assert_eq!(
        again.state(),
        point.state(),
        "a rolled-back step repeats bit for bit"
    );
    let before = saved.state().to_vec();
    let mut stale = saved;
    let err = stale.advance(0.2, &options).unwrap_err();
    assert!(
        matches!(err, SimulationError::InvalidOption { field: "to", .. }),
        "{err}"
    );
    assert_eq!(
        stale.state(),
        &before[..],
        "a failed step leaves the point as it was"
    );
}
