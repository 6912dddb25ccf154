//! `gearsim` with the Stribeck law linked: the five lines a plugin crate needs to ship its own
//! command (docs/extending.md). Runs the model files that use `stribeck_friction::Stribeck`,
//! e.g. `examples/models/spur_pair_stribeck.json`.

use std::process::ExitCode;

fn main() -> ExitCode {
    stribeck_friction::link();
    gearsim::cli::main()
}
