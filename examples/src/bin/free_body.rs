//! Runs the `free_body` example (see `examples::models::free_body`).

fn main() -> std::process::ExitCode {
    examples::registry::main("free_body")
}
