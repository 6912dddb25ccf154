//! Runs the MSL LossyGearDemo1 example (see `examples::models::lossy_gear`).

fn main() -> std::process::ExitCode {
    examples::cli::example_main("lossy_gear_demo1", examples::models::lossy_gear::run_demo1)
}
