//! Runs the `fig12_diff_motor_speed` example (see `examples::figures::car_figures`).

fn main() -> std::process::ExitCode {
    examples::registry::main("fig12_diff_motor_speed")
}
