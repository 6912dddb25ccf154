//! Runs the MSL LossyGearDemo3 example (see `examples::models::lossy_gear`).

fn main() -> std::process::ExitCode {
    examples::registry::main("lossy_gear_demo3")
}
