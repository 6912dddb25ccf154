//! The command line of `gearsim` (clap derive).

use std::path::PathBuf;

use clap::{Parser, Subcommand};

use crate::catalogue::LawKind;
use crate::result::Format;

/// Gear-train and torque-vectoring-drive simulations from model files.
#[derive(Debug, Clone, Parser)]
#[command(name = "gearsim", version)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands of `gearsim sweep`.
#[derive(Debug, Clone, Subcommand)]
pub enum SweepCommand {
    /// Joins the case files of the shard directories into one table (and the figures).
    Merge {
        /// The shard directories.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// The output directory.
        #[arg(long)]
        out: PathBuf,
    },
}

/// The subcommands.
#[derive(Debug, Clone, Subcommand)]
pub enum Command {
    /// Lists every friction, stiffness, forcing and tyre law linked in, with its summary.
    Laws,
    /// Prints the default instance of a law in the model-file format (JSON).
    Template {
        /// The law's name, as in `{"law": NAME, ...}` (see `gearsim laws`).
        law: String,
        /// The kind of law, for names that several kinds use (`none`, `table`).
        #[arg(long, value_enum)]
        kind: Option<LawKind>,
    },
    /// Runs a model file and writes its results with their provenance.
    Run {
        /// The model file (`.json` or `.toml`, docs/scenarios.md).
        model: PathBuf,
        /// Directory for the result file `<model stem>.csv` or `.mat`.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Result file format.
        #[arg(long, value_enum, default_value_t = Format::Csv)]
        format: Format,
        /// Stop the run (exit code 1, no result) after this many seconds of wall time.
        #[arg(long, value_name = "SECONDS", value_parser = super::monitor::wall_limit)]
        wall_limit: Option<f64>,
        /// Wall time between two progress lines on stderr when it is not a terminal (on a
        /// terminal a bar shows instead).
        #[arg(long, value_name = "SECONDS", default_value_t = 10.0,
              value_parser = super::monitor::progress_interval)]
        progress_interval: f64,
    },
    /// Exports a model file with an `fmu` section as an FMI 2.0 Co-Simulation FMU
    /// (docs/fmu.md).
    Fmu {
        /// The model file.
        model: PathBuf,
        /// The FMU to write (`NAME.fmu`; NAME is its model identifier).
        #[arg(long)]
        out: PathBuf,
        /// The `gearsim-fmu` library (default: `libgearsim_fmu.so` beside this executable).
        #[arg(long)]
        binary: Option<PathBuf>,
    },
    /// Checks a model file and prints the model it describes: bodies, elements, channels.
    Check {
        /// The model file.
        model: PathBuf,
    },
    /// Lists the channels of a CSV result with their units.
    Channels {
        /// The result file (`.csv`).
        result: PathBuf,
    },
    /// Prints the fully resolved model file that produced a result (from its provenance).
    Model {
        /// The result file (`.csv`).
        result: PathBuf,
    },
    /// Runs a design study: every case of its axes, in parallel, into a table and figures.
    #[command(args_conflicts_with_subcommands = true)]
    Sweep {
        /// `merge`: join the case files of shard directories.
        #[command(subcommand)]
        merge: Option<SweepCommand>,
        /// The study file (`.json` or `.toml`, docs/sweeps.md).
        study: Option<PathBuf>,
        /// Directory of the case files, `table.csv` and the figures; re-running into it
        /// skips the cases already there.
        #[arg(long, default_value = "out/study")]
        out: PathBuf,
        /// Run only shard I of N (`I/N`, 0 ≤ I < N); default from `SLURM_ARRAY_TASK_ID` /
        /// `SLURM_ARRAY_TASK_COUNT` or `JOB_COMPLETION_INDEX` / `GEARSIM_SHARD_COUNT`.
        #[arg(long)]
        shard: Option<String>,
        /// Shortened runs (the study's `quick_end_time`).
        #[arg(long)]
        quick: bool,
    },
    /// The modes at an operating point: frequencies, damping, where they live (CSV, JSON,
    /// figure).
    Modes {
        /// The model file.
        model: PathBuf,
        /// The operating point: the state a run reaches at this time, s (0: the initial one).
        #[arg(long, default_value_t = 0.0)]
        at: f64,
        /// Directory for `<stem>_modes.csv|json|png|svg`.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// The Campbell diagram: modes at the times a channel reaches given values along the
    /// model's run, with every mesh's excitation orders and their crossings.
    Campbell {
        /// The model file.
        model: PathBuf,
        /// The channel that sets the operating points (e.g. `chassis.vx`).
        #[arg(long)]
        channel: String,
        /// Its values `A:B:N` (N points from A to B).
        #[arg(long, value_parser = super::analysis::parse_range)]
        speeds: (f64, f64, usize),
        /// Modes and orders above this frequency are left out, Hz.
        #[arg(long, default_value_t = 200.0)]
        max_frequency: f64,
        /// Directory for `<stem>_campbell.csv`, `_campbell_crossings.csv` and the figure.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// The frequency response (Bode) from an element input to a channel at an operating
    /// point.
    Bode {
        /// The model file.
        model: PathBuf,
        /// The input (an applied load's `<name>.tau` / `<name>.f`, a motor's
        /// `<name>.tau_ref`).
        #[arg(long)]
        input: String,
        /// The output channel.
        #[arg(long)]
        output: String,
        /// The operating point's time, s.
        #[arg(long, default_value_t = 0.0)]
        at: f64,
        /// Frequencies `A:B:N`, Hz, logarithmically spaced.
        #[arg(long, default_value = "0.5:200:400", value_parser = super::analysis::parse_range)]
        frequencies: (f64, f64, usize),
        /// Directory for `<stem>_bode.csv` and the figure.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Plots channels of a CSV result (PNG and SVG), one panel per unit.
    Plot {
        /// The result file (`.csv`).
        result: PathBuf,
        /// The channels, comma separated (`gearsim channels` lists them).
        #[arg(long, value_delimiter = ',', required = true)]
        channels: Vec<String>,
        /// Start of the time window, s.
        #[arg(long)]
        from: Option<f64>,
        /// End of the time window, s.
        #[arg(long)]
        to: Option<f64>,
        /// The figure: `fig.png` writes `fig.png` and `fig.svg`.
        #[arg(long, default_value = "plot.png")]
        out: PathBuf,
    },
}
