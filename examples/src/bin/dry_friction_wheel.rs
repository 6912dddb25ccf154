//! Runs the PlanarMechanics TestDryFrictionWheel example (see `examples::models::dry_friction_wheel`).

fn main() -> std::process::ExitCode {
    examples::registry::main("dry_friction_wheel")
}
