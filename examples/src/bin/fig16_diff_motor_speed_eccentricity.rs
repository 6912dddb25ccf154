//! Runs the `fig16_diff_motor_speed_eccentricity` example (see `examples::figures::car_figures`).

use examples::figures::car_figures::FIG16;

fn main() -> std::process::ExitCode {
    examples::cli::example_main("fig16_diff_motor_speed_eccentricity", |args| {
        FIG16.run(args)
    })
}
