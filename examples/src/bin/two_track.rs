//! Runs the PlanarMechanics TwoTrackWithDifferentialGear example (see `examples::models::two_track`).

fn main() -> std::process::ExitCode {
    examples::registry::main("two_track")
}
