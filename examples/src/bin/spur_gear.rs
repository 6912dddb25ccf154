//! Runs the `spur_gear` example (see `examples::models::spur_gear`).

fn main() -> std::process::ExitCode {
    examples::registry::main("spur_gear")
}
