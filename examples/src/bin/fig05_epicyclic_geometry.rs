//! Runs the `fig05_epicyclic_geometry` example (see `examples::figures::fig05_epicyclic_geometry`).

fn main() -> std::process::ExitCode {
    examples::registry::main("fig05_epicyclic_geometry")
}
