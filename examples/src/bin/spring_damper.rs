//! Runs the `spring_damper` example (see `examples::models::spring_damper`).

fn main() -> std::process::ExitCode {
    examples::registry::main("spring_damper")
}
