//! The `gearsim` command: run model files, inspect and plot results, list the law catalogue,
//! print law templates.
//!
//! ```text
//! gearsim laws                                   # every friction, stiffness, forcing and tyre law
//! gearsim template din3990 [--kind friction]     # a default instance in the model-file format
//! gearsim run MODEL.json|MODEL.toml --out DIR [--format csv|mat] [--wall-limit SECONDS]
//!              [--progress-interval SECONDS]
//! gearsim check MODEL                            # build without simulating: bodies, elements, channels
//! gearsim channels RESULT.csv                    # the channels with units
//! gearsim model RESULT.csv                       # the resolved model that produced the result
//! gearsim plot RESULT.csv --channels a,b [--from T0 --to T1] --out fig.png
//! gearsim sweep STUDY --out DIR [--shard I/N] [--quick]   # a design study (docs/sweeps.md)
//! gearsim sweep merge DIR… --out DIR                      # join shards
//! gearsim modes MODEL [--at T] --out DIR                  # modes at an operating point
//! gearsim campbell MODEL --channel C --speeds A:B:N --out DIR   # modes along a run, orders
//! gearsim bode MODEL --input I --output O [--at T] --out DIR    # frequency response
//! gearsim fmu MODEL --out NAME.fmu [--binary LIB]               # FMI 2.0 Co-Simulation FMU
//! ```
//!
//! Exit codes: 0 on success, 2 for wrong input (a bad model file, an unknown law name, bad
//! arguments), 1 when a simulation fails or results cannot be written
//! ([`GearsimError::exit_code`]).
//!
//! Laws from user crates are listed and accepted in model files only if the final binary
//! links those crates. A user's own `gearsim` is five lines (docs/extending.md):
//!
//! ```no_run
//! use std::process::ExitCode;
//!
//! fn main() -> ExitCode {
//!     // my_laws::link();  // name the crate with the user's laws so that they are linked
//!     gearsim::cli::main()
//! }
//! ```

mod analysis;
mod args;
mod fmu;
mod inspect;
mod laws;
mod monitor;
mod run;
mod sweep;
mod template;

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;

pub use args::{Cli, Command, SweepCommand};

use crate::error::GearsimError;

/// Parses the process's arguments and runs the command: output to stdout, an error to stderr
/// (prefixed `gearsim: `) with its exit code.
pub fn main() -> ExitCode {
    execute(Cli::parse())
}

/// Runs a parsed command (see [`main`]).
pub fn execute(cli: Cli) -> ExitCode {
    let result = match cli.command {
        Command::Laws => Ok(laws::listing()),
        Command::Template { law, kind } => template::template(&law, kind),
        Command::Run {
            model,
            out,
            format,
            wall_limit,
            progress_interval,
        } => run::run(&model, &out, format, wall_limit, progress_interval),
        Command::Check { model } => run::check(&model),
        Command::Fmu { model, out, binary } => fmu::fmu(&model, &out, binary.as_deref()),
        Command::Modes { model, at, out } => analysis::modes(&model, at, &out),
        Command::Campbell {
            model,
            channel,
            speeds,
            max_frequency,
            out,
        } => analysis::campbell(&model, &channel, speeds, max_frequency, &out),
        Command::Bode {
            model,
            input,
            output,
            at,
            frequencies,
            out,
        } => analysis::bode(&model, &input, &output, at, frequencies, &out),
        Command::Channels { result } => inspect::channels(&result),
        Command::Model { result } => inspect::model(&result),
        Command::Sweep {
            merge: Some(SweepCommand::Merge { dirs, out }),
            ..
        } => sweep::merge(&dirs, &out),
        Command::Sweep {
            study: Some(study),
            out,
            shard,
            quick,
            ..
        } => sweep::sweep(&study, &out, shard.as_deref(), quick),
        Command::Sweep { .. } => Err(GearsimError::Result(
            "sweep: give a study file, or `merge DIR… --out DIR`".to_string(),
        )),
        Command::Plot {
            result,
            channels,
            from,
            to,
            out,
        } => inspect::plot(&result, &channels, from, to, &out),
    };
    match result {
        Ok(text) => match write_stdout(&text) {
            Ok(()) => ExitCode::SUCCESS,
            // A closed pipe (`gearsim laws | head`) is the reader's choice, not an error.
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("gearsim: cannot write to stdout: {e}");
                ExitCode::from(crate::error::EXIT_RUN)
            }
        },
        Err(e) => report(&e),
    }
}

/// Writes `text` to stdout and flushes it, so that a full disk or a closed descriptor is an
/// error here and not lost when the buffer is dropped at exit.
fn write_stdout(text: &str) -> std::io::Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    out.flush()
}

fn report(e: &GearsimError) -> ExitCode {
    eprintln!("gearsim: {e}");
    ExitCode::from(e.exit_code())
}
