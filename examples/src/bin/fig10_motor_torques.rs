//! Runs the `fig10_motor_torques` example (see `examples::figures::fig10_motor_torques`).

fn main() -> std::process::ExitCode {
    examples::cli::example_main(
        "fig10_motor_torques",
        examples::figures::fig10_motor_torques::run,
    )
}
