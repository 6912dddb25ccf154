//! Runs the `fig05_epicyclic_geometry` example (see `examples::figures::fig05_epicyclic_geometry`).

fn main() -> std::process::ExitCode {
    examples::cli::example_main(
        "fig05_epicyclic_geometry",
        examples::figures::fig05_epicyclic_geometry::run,
    )
}
