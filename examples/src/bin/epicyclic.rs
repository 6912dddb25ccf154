//! Runs the `epicyclic` example (see `examples::models::epicyclic`).

fn main() -> std::process::ExitCode {
    examples::registry::main("epicyclic")
}
