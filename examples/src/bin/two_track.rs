//! Runs the PlanarMechanics TwoTrackWithDifferentialGear example (see `examples::models::two_track`).

fn main() -> std::process::ExitCode {
    examples::cli::example_main("two_track", examples::models::two_track::run)
}
