//! Runs the `fig16_diff_motor_speed_eccentricity` example (see `examples::figures::car_figures`).

fn main() -> std::process::ExitCode {
    examples::registry::main("fig16_diff_motor_speed_eccentricity")
}
