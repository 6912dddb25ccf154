//! Runs the MSL Backlash example (see `examples::models::backlash`).

fn main() -> std::process::ExitCode {
    examples::registry::main("backlash")
}
