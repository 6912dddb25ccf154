//! Runs the `fig13_wheel_torque_stiff` example (see `examples::figures::car_figures`).

fn main() -> std::process::ExitCode {
    examples::registry::main("fig13_wheel_torque_stiff")
}
