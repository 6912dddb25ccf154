//! Runs the `fig10_motor_torques` example (see `examples::figures::fig10_motor_torques`).

fn main() -> std::process::ExitCode {
    examples::registry::main("fig10_motor_torques")
}
