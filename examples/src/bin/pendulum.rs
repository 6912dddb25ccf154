//! Runs the `pendulum` example (see `examples::models::pendulum`).

fn main() -> std::process::ExitCode {
    examples::registry::main("pendulum")
}
