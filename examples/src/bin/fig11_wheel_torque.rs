//! Runs the `fig11_wheel_torque` example (see `examples::figures::car_figures`).

fn main() -> std::process::ExitCode {
    examples::registry::main("fig11_wheel_torque")
}
