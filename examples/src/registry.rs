//! The examples, by name: the one list that the example binaries (`src/bin/<name>.rs`), the
//! `paper-figures` runner and the registry test (`tests/registry.rs`) use.

use std::process::ExitCode;

use crate::cli::{example_main, Example};
use crate::figures::car_figures::{FIG11, FIG12, FIG13, FIG14, FIG15, FIG16, STICK_SLIP_STUDY};

/// Every example in the order `paper-figures` runs them: the reference models, the TVD rig,
/// the paper's figures, the stick-slip study.
pub const EXAMPLES: &[(&str, Example)] = &[
    ("free_body", crate::models::free_body::run),
    ("pendulum", crate::models::pendulum::run),
    ("spring_damper", crate::models::spring_damper::run),
    ("spur_gear", crate::models::spur_gear::run),
    ("backlash", crate::models::backlash::run),
    ("bearing_friction", crate::models::bearing_friction::run),
    ("epicyclic", crate::models::epicyclic::run),
    ("lossy_gear_demo1", crate::models::lossy_gear::run_demo1),
    ("lossy_gear_demo3", crate::models::lossy_gear::run_demo3),
    ("dry_friction_wheel", crate::models::dry_friction_wheel::run),
    ("two_track", crate::models::two_track::run),
    ("tvd_rig", crate::models::tvd_rig::run),
    (
        "fig05_epicyclic_geometry",
        crate::figures::fig05_epicyclic_geometry::run,
    ),
    (
        "fig10_motor_torques",
        crate::figures::fig10_motor_torques::run,
    ),
    ("fig11_wheel_torque", |a| FIG11.run(a)),
    ("fig12_diff_motor_speed", |a| FIG12.run(a)),
    ("fig13_wheel_torque_stiff", |a| FIG13.run(a)),
    ("fig14_diff_motor_speed_stiff", |a| FIG14.run(a)),
    ("fig15_wheel_torque_eccentricity", |a| FIG15.run(a)),
    ("fig16_diff_motor_speed_eccentricity", |a| FIG16.run(a)),
    ("stick_slip_wheel_torque", |a| STICK_SLIP_STUDY.run(a)),
];

/// The example called `name`.
pub fn example(name: &str) -> Option<Example> {
    EXAMPLES.iter().find(|(n, _)| *n == name).map(|(_, e)| *e)
}

/// The `main` of the example binary `name`: runs it with the command-line options.
pub fn main(name: &str) -> ExitCode {
    match example(name) {
        Some(e) => example_main(name, e),
        None => {
            eprintln!("{name}: not an example of the registry");
            ExitCode::FAILURE
        }
    }
}
