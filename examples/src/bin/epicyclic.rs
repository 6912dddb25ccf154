//! Runs the `epicyclic` example (see `examples::models::epicyclic`).

fn main() -> std::process::ExitCode {
    examples::cli::example_main("epicyclic", examples::models::epicyclic::run)
}
