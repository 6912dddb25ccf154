//! A co-simulation keeps its integrator between communication points: stepped on a run's
//! output grid it repeats the run bit for bit, events and breakpoints inside the steps
//! included; an input changed between steps acts from then on; a saved state repeats the
//! steps after it bit for bit.
//!
//! The model: a flywheel (J = 0.01 kg·m²) whose bearing friction sticks and slips (1 N·m
//! sliding, 1.5 N·m static) under a 2 N·m, 1 Hz sine with a 0.5 N·m step at 0.6 s (a
//! breakpoint), its torque `drive.tau` an input.

mod common;

use common::{stick_slip_flywheel as flywheel, FLYWHEEL_J as J};
use planar_mech::{simulate, CoSimulation, Run, SimulationError, SimulationOptions};

const END: f64 = 2.0;

fn options(output_interval: f64) -> SimulationOptions {
    SimulationOptions {
        rtol: 1e-8,
        atol: 1e-10,
        ..SimulationOptions::new(END, output_interval)
    }
}

/// The run's row at grid time `t` (after an event at that very time, the last one).
fn row(run: &Run, t: f64) -> Vec<f64> {
    let i = run.time.iter().rposition(|&s| s == t).unwrap();
    run.columns.iter().map(|c| c[i]).collect()
}

#[test]
fn stepping_on_the_output_grid_repeats_the_run_bit_for_bit() {
    for dt in [1e-2, 1e-3] {
        let run = simulate(flywheel(), &options(dt)).unwrap();
        assert!(run.events.len() >= 4, "{:?}", run.events);
        let mut cosimulation = CoSimulation::start(flywheel(), &options(dt)).unwrap();
        let mut events = vec![];
        assert_eq!(cosimulation.outputs(), row(&run, 0.0).as_slice());
        let steps = (END / dt).round() as usize;
        for k in 1..=steps {
            let t = (k as f64 * dt).min(END);
            events.extend(cosimulation.step_to(t).unwrap());
            assert_eq!(cosimulation.outputs(), row(&run, t).as_slice(), "t = {t} s");
        }
        // The events at the start (the flywheel at rest sticks) come with the run's.
        let after_start: Vec<_> = run.events.iter().filter(|e| e.time > 0.0).collect();
        assert_eq!(events.iter().collect::<Vec<_>>(), after_start);
    }
}

#[test]
fn an_unchanged_input_changes_nothing_and_a_new_one_acts_from_the_point_on() {
    let dt = 1e-2;
    let run = simulate(flywheel(), &options(dt)).unwrap();
    let mut cosimulation = CoSimulation::start(flywheel(), &options(dt)).unwrap();
    assert_eq!(cosimulation.inputs(), [("drive.tau".to_string(), "N.m")]);
    for k in 1..=100 {
        cosimulation.set_input(0, 0.0).unwrap();
        cosimulation.step_to(k as f64 * dt).unwrap();
    }
    assert_eq!(cosimulation.outputs(), row(&run, 1.0).as_slice());
    // From 1 s on, 3 N·m more: the flywheel slides forward under 2 sin(2π t) + 0.5 + 3 N·m
    // against 1 N·m of friction, so it gains ∫ (2 sin 2πt + 2.5) dt / J over [1, 1.1] s.
    let w = |outputs: &[f64]| outputs[1];
    let w_1 = w(cosimulation.outputs());
    cosimulation.set_input(0, 3.0).unwrap();
    cosimulation.step_to(1.1).unwrap();
    let tau = std::f64::consts::TAU;
    let gain = (2.0 * (1.0 - (0.1 * tau).cos()) / tau + 2.5 * 0.1) / J;
    assert!(w_1 > 0.0, "{w_1}");
    approx::assert_relative_eq!(w(cosimulation.outputs()) - w_1, gain, max_relative = 1e-6);
}

#[test]
fn a_saved_state_repeats_the_steps_after_it_bit_for_bit() {
    let dt = 1e-3;
    let mut cosimulation = CoSimulation::start(flywheel(), &options(dt)).unwrap();
    cosimulation.step_to(0.55).unwrap();
    let saved = cosimulation.save().unwrap();
    let steps = |c: &mut CoSimulation| {
        let mut outputs = vec![];
        let mut events = vec![];
        for k in 1..=100 {
            events.extend(c.step_to(0.55 + k as f64 * dt).unwrap());
            outputs.push(c.outputs().to_vec());
        }
        (outputs, events)
    };
    let first = steps(&mut cosimulation);
    cosimulation.restore(&saved).unwrap();
    assert_eq!(cosimulation.time(), 0.55);
    let second = steps(&mut cosimulation);
    assert!(!first.1.is_empty(), "no event across the step at 0.6 s");
    assert_eq!(first, second);
}

#[test]
fn steps_outside_the_experiment_and_unknown_inputs_are_refused() {
    let mut cosimulation = CoSimulation::start(flywheel(), &options(1e-2)).unwrap();
    cosimulation.step_to(0.5).unwrap();
    let back = cosimulation.step_to(0.4).unwrap_err();
    assert!(
        matches!(back, SimulationError::InvalidOption { field: "to", .. }),
        "{back}"
    );
    let beyond = cosimulation.step_to(END + 1.0).unwrap_err();
    assert!(beyond.to_string().contains("stop time"), "{beyond}");
    let unknown = cosimulation.set_input(1, 1.0).unwrap_err();
    assert!(unknown.to_string().contains("input"), "{unknown}");
    let nan = cosimulation.set_input(0, f64::NAN).unwrap_err();
    assert!(nan.to_string().contains("finite"), "{nan}");
    let mut other = CoSimulation::start(flywheel(), &options(1e-2)).unwrap();
    let foreign = other.save().unwrap();
    let refused = cosimulation.restore(&foreign).unwrap_err();
    assert!(
        refused.to_string().contains("another co-simulation"),
        "{refused}"
    );
    // The refused calls left it where it was.
    cosimulation.step_to(0.6).unwrap();
    assert_eq!(cosimulation.time(), 0.6);
}
