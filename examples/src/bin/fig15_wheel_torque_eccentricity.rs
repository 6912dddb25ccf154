//! Runs the `fig15_wheel_torque_eccentricity` example (see `examples::figures::car_figures`).

fn main() -> std::process::ExitCode {
    examples::registry::main("fig15_wheel_torque_eccentricity")
}
