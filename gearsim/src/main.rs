//! `gearsim`: run model files, inspect and plot results, list the law catalogue
//! (docs/scenarios.md). A user crate ships its own `gearsim` with its laws linked by the same
//! five lines (docs/extending.md).

use std::process::ExitCode;

fn main() -> ExitCode {
    gearsim::cli::main()
}
