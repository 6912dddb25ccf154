//! The `gearsim` command: run scenario files, list the law catalogue, print law templates.
//!
//! ```text
//! gearsim laws                                   # every friction, stiffness, forcing and tyre law
//! gearsim template din3990 [--kind friction]     # a default instance in the scenario format
//! gearsim run SCENARIO.json --out DIR [--format csv|mat]
//! ```
//!
//! The scenario format is documented in docs/scenarios.md ([`scenario`]). Exit codes: 0 on
//! success, 2 for wrong input (a bad scenario file, an unknown law name, bad arguments), 1
//! when a model cannot be built or simulated or its results cannot be written
//! ([`error::GearsimError::exit_code`]).
//!
//! Laws from user crates are listed and accepted in scenario files only if the final binary
//! links those crates: the `gearsim` binary calls `stribeck_friction::link()` for the plugin
//! law `stribeck_friction::Stribeck` (docs/extending.md, step 5).

pub mod args;
pub mod catalogue;
pub mod error;
pub mod laws;
pub mod options;
pub mod output;
pub mod run;
pub mod scenario;
pub mod signal;
pub mod spur_pair;
pub mod template;
pub mod tvd_car;
pub mod tvd_rig;

use std::io::Write;
use std::process::ExitCode;

pub use args::{Cli, Command};
pub use error::GearsimError;
pub use scenario::Scenario;

/// Runs the parsed command: its output goes to stdout, an error to stderr (prefixed
/// `gearsim: `) with its exit code.
pub fn main(cli: Cli) -> ExitCode {
    let result = match cli.command {
        Command::Laws => Ok(laws::listing()),
        Command::Template { law, kind } => template::template(&law, kind),
        Command::Run {
            scenario,
            out,
            format,
        } => run::run(&scenario, &out, format),
    };
    match result {
        Ok(text) => {
            // A closed pipe (`gearsim laws | head`) is not an error worth a panic.
            let _ = std::io::stdout().write_all(text.as_bytes());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("gearsim: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
