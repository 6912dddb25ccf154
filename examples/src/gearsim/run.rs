//! `gearsim run SCENARIO --out DIR [--format csv|mat]`.

use std::fmt::Write;
use std::path::Path;
use std::time::Instant;

use super::error::GearsimError;
use super::output::{write, Format};
use super::scenario::Scenario;

/// Reads the scenario, simulates it, writes `out/<scenario stem>.<csv|mat>` and returns the
/// report: model, simulated and wall time, rows, events, solver statistics and the file.
pub fn run(scenario: &Path, out: &Path, format: Format) -> Result<String, GearsimError> {
    let parsed = Scenario::read(scenario)?;
    let stem = scenario
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "scenario".to_string());
    let started = Instant::now();
    let run = parsed.run()?;
    let wall = started.elapsed().as_secs_f64();
    let path = write(&run, out, &stem, format).map_err(|source| GearsimError::Write {
        file: out.join(format!("{stem}.{}", format.extension())),
        source,
    })?;
    let end = parsed.end_time();
    let mut report = String::new();
    let _ = writeln!(
        report,
        "{stem}: {} model, {end} s simulated in {wall:.3} s wall (real-time factor {:.3}), {} rows, {} events",
        parsed.kind().name(),
        wall / end,
        run.time.len(),
        run.events.len()
    );
    let _ = writeln!(report, "solver statistics: {}", run.statistics);
    let _ = writeln!(report, "wrote {}", path.display());
    Ok(report)
}
