//! Result files of `gearsim run`: CSV or MAT v4 (docs/results.md).

use std::path::{Path, PathBuf};

use planar_mech::Run;

/// The result file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Format {
    /// CSV: header `time [s]`, `name [unit]`, …; full precision (`Run::write_csv`).
    #[default]
    Csv,
    /// MAT v4 in the Dymola / OpenModelica trajectory layout (`Run::write_mat`).
    Mat,
}

impl Format {
    /// The file extension.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Csv => "csv",
            Format::Mat => "mat",
        }
    }
}

/// Writes `run` as `dir/<stem>.<csv|mat>` (creating `dir`) and returns the path.
pub fn write(run: &Run, dir: &Path, stem: &str, format: Format) -> std::io::Result<PathBuf> {
    let path = dir.join(format!("{stem}.{}", format.extension()));
    match format {
        Format::Csv => run.write_csv(&path)?,
        Format::Mat => run.write_mat(&path)?,
    }
    Ok(path)
}

/// The run with only the channels `names`, in that order (time, events and statistics kept);
/// a missing channel is an error naming it.
pub fn select(run: &Run, names: &[String]) -> Result<Run, String> {
    let mut out = Run {
        channels: vec![],
        time: run.time.clone(),
        columns: vec![],
        events: run.events.clone(),
        statistics: run.statistics.clone(),
    };
    for name in names {
        let i = run
            .channels
            .iter()
            .position(|(n, _)| n == name)
            .ok_or_else(|| format!("no channel `{name}` in the run"))?;
        out.channels.push(run.channels[i].clone());
        out.columns.push(run.columns[i].clone());
    }
    Ok(out)
}
