//! Runs the PlanarMechanics TestDryFrictionWheel example (see `examples::models::dry_friction_wheel`).

fn main() -> std::process::ExitCode {
    examples::cli::example_main(
        "dry_friction_wheel",
        examples::models::dry_friction_wheel::run,
    )
}
