//! Runs the MSL LossyGearDemo3 example (see `examples::models::lossy_gear`).

fn main() -> std::process::ExitCode {
    examples::cli::example_main("lossy_gear_demo3", examples::models::lossy_gear::run_demo3)
}
