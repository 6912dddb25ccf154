//! Runs the `fig14_diff_motor_speed_stiff` example (see `examples::figures::car_figures`).

use examples::figures::car_figures::FIG14;

fn main() -> std::process::ExitCode {
    examples::cli::example_main("fig14_diff_motor_speed_stiff", |args| FIG14.run(args))
}
