//! Runs the `fig14_diff_motor_speed_stiff` example (see `examples::figures::car_figures`).

fn main() -> std::process::ExitCode {
    examples::registry::main("fig14_diff_motor_speed_stiff")
}
