//! Runs the MSL Backlash example (see `examples::models::backlash`).

fn main() -> std::process::ExitCode {
    examples::cli::example_main("backlash", examples::models::backlash::run)
}
