//! Runs the `fig12_diff_motor_speed` example (see `examples::figures::car_figures`).

use examples::figures::car_figures::FIG12;

fn main() -> std::process::ExitCode {
    examples::cli::example_main("fig12_diff_motor_speed", |args| FIG12.run(args))
}
