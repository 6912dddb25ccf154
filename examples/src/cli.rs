//! The command-line options every example binary takes.

use std::path::PathBuf;

use clap::Parser;

/// `--out DIR` (default `out/`) and `--quick` (a shortened run for CI).
#[derive(Debug, Clone, Parser)]
pub struct ExampleArgs {
    /// Directory for the CSV (and plot) files.
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Shortened run (for CI).
    #[arg(long)]
    pub quick: bool,
}
