//! Runs the `fig11_wheel_torque` example (see `examples::figures::car_figures`).

use examples::figures::car_figures::FIG11;

fn main() -> std::process::ExitCode {
    examples::cli::example_main("fig11_wheel_torque", |args| FIG11.run(args))
}
