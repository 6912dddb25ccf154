//! `gearsim`: run scenario files, list the law catalogue, print law templates
//! (`examples::gearsim`, docs/scenarios.md).
//!
//! ```sh
//! cargo install --path examples     # installs `gearsim` (and the example binaries)
//! gearsim laws
//! gearsim template din3990
//! gearsim run examples/scenarios/spur_pair_stribeck.json --out out --format mat
//! ```

use std::process::ExitCode;

use clap::Parser;
use examples::gearsim::{self, Cli};

fn main() -> ExitCode {
    // Link the plugin crate so that its law is registered (typetag name and catalogue entry):
    // without this line `stribeck_friction::Stribeck` would be an unknown variant.
    stribeck_friction::link();
    gearsim::main(Cli::parse())
}
