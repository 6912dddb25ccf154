//! Runs the `fig15_wheel_torque_eccentricity` example (see `examples::figures::car_figures`).

use examples::figures::car_figures::FIG15;

fn main() -> std::process::ExitCode {
    examples::cli::example_main("fig15_wheel_torque_eccentricity", |args| FIG15.run(args))
}
