//! Helpers shared by the vehicle tests.
#![allow(dead_code)]

use planar_mech::{simulate, Run, SimulationOptions};
use vehicle::{Maneuver, Vehicle, VehicleParameters};

/// Simulates `maneuver` with `parameters` to `end` s, output every `dt` s, tight tolerances.
pub fn drive(parameters: VehicleParameters, maneuver: Maneuver, end: f64, dt: f64) -> Run {
    let car = Vehicle::new(parameters, maneuver);
    let options = SimulationOptions {
        rtol: 1e-9,
        atol: 1e-11,
        ..SimulationOptions::new(end, dt)
    };
    let run = simulate(car.model().unwrap(), &options).unwrap();
    println!("{}", run.statistics);
    run
}

/// Channel `name` of `run`.
pub fn channel<'a>(run: &'a Run, name: &str) -> &'a [f64] {
    run.channel(name)
        .unwrap_or_else(|| panic!("no channel {name}"))
}

/// Value of channel `name` at the row nearest to time `t`.
pub fn at(run: &Run, name: &str, t: f64) -> f64 {
    let i = run
        .time
        .iter()
        .position(|&s| s >= t - 1e-12)
        .unwrap_or(run.time.len() - 1);
    channel(run, name)[i]
}
