//! The command line of `gearsim` (clap derive).

use std::path::PathBuf;

use clap::{Parser, Subcommand};

use super::catalogue::LawKind;
use super::output::Format;

/// Gear-train and torque-vectoring-drive simulations from scenario files.
#[derive(Debug, Clone, Parser)]
#[command(name = "gearsim", version)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Clone, Subcommand)]
pub enum Command {
    /// Lists every friction, stiffness, forcing and tyre law linked in, with its summary.
    Laws,
    /// Prints the default instance of a law in the scenario format (JSON).
    Template {
        /// The law's name, as in `{"law": NAME, ...}` (see `gearsim laws`).
        law: String,
        /// The kind of law, for names that several kinds use (`none`, `table`).
        #[arg(long, value_enum)]
        kind: Option<LawKind>,
    },
    /// Runs a scenario file and writes its results.
    Run {
        /// The scenario file (JSON, docs/scenarios.md).
        scenario: PathBuf,
        /// Directory for the result file `<scenario stem>.csv` or `.mat`.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Result file format.
        #[arg(long, value_enum, default_value_t = Format::Csv)]
        format: Format,
    },
}
