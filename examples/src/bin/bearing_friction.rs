//! Runs the MSL bearing-friction test (see `examples::models::bearing_friction`).

fn main() -> std::process::ExitCode {
    examples::registry::main("bearing_friction")
}
