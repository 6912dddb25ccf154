//! The command-line options every example binary takes.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;
use planar_mech::Run;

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

/// What an example does: run with the options, write its files, return the run.
pub type Example = fn(&ExampleArgs) -> Result<Run, Box<dyn std::error::Error>>;

/// The `main` of an example binary: parses the options, runs, prints a summary.
pub fn example_main(name: &str, example: Example) -> ExitCode {
    let args = ExampleArgs::parse();
    let started = std::time::Instant::now();
    match example(&args) {
        Ok(run) => {
            println!(
                "{name}: {} rows in {:.3} s wall; {}",
                run.time.len(),
                started.elapsed().as_secs_f64(),
                run.statistics
            );
            println!("wrote {}", args.out.join(format!("{name}.csv")).display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("{name}: {e}");
            ExitCode::FAILURE
        }
    }
}
