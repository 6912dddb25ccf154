//! Runs the `stick_slip_wheel_torque` example (see `examples::figures::car_figures`).

fn main() -> std::process::ExitCode {
    examples::registry::main("stick_slip_wheel_torque")
}
