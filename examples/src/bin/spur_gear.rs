//! Runs the `spur_gear` example (see `examples::models::spur_gear`).

fn main() -> std::process::ExitCode {
    examples::cli::example_main("spur_gear", examples::models::spur_gear::run)
}
