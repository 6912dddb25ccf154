//! Runs the `fig13_wheel_torque_stiff` example (see `examples::figures::car_figures`).

use examples::figures::car_figures::FIG13;

fn main() -> std::process::ExitCode {
    examples::cli::example_main("fig13_wheel_torque_stiff", |args| FIG13.run(args))
}
