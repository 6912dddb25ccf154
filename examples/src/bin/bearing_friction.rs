//! Runs the MSL bearing-friction test (see `examples::models::bearing_friction`).

fn main() -> std::process::ExitCode {
    examples::cli::example_main("bearing_friction", examples::models::bearing_friction::run)
}
