//! `gearsim run MODEL --out DIR [--format csv|mat]` and `gearsim check MODEL`.

use std::fmt::Write;
use std::path::Path;
use std::time::Instant;

use super::monitor::RunMonitor;
use crate::error::GearsimError;
use crate::model::LoadedModel;
use crate::result::{remove, write, Format, Provenance};

/// The file stem of a model path (`scenario` if it has none).
fn stem(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "model".to_string())
}

/// Reads the model, simulates it, writes `out/<model stem>.<csv|mat>` with its provenance
/// and returns the report: simulated and wall time, rows, events, solver statistics and the
/// file. Progress shows on stderr ([`RunMonitor`]: a bar on a terminal, else a line every
/// `progress_interval` seconds of wall time); a run longer than `wall_limit` seconds stops.
/// A run that fails — a bad file, a failed simulation, a result that cannot be written —
/// removes a previous result of the same name, so no stale result looks current.
pub fn run(
    model: &Path,
    out: &Path,
    format: Format,
    wall_limit: Option<f64>,
    progress_interval: f64,
) -> Result<String, GearsimError> {
    let stem = stem(model);
    let report = simulate(model, out, &stem, format, wall_limit, progress_interval);
    if report.is_err() {
        let _ = remove(out, &stem, format);
    }
    report
}

/// [`run`] without the removal of the stale result.
fn simulate(
    model: &Path,
    out: &Path,
    stem: &str,
    format: Format,
    wall_limit: Option<f64>,
    progress_interval: f64,
) -> Result<String, GearsimError> {
    let loaded = LoadedModel::read(model)?;
    let resolved = loaded.resolved()?;
    let started = Instant::now();
    let end = loaded.model.simulation.end_time;
    let mut monitor = RunMonitor::new(stem, end, wall_limit, progress_interval);
    let run = loaded.run_with(&mut |t| monitor.check(t));
    monitor.finish();
    let run = run?;
    let wall = started.elapsed().as_secs_f64();
    let provenance = Provenance::of(&loaded.source.name, resolved, &run, wall);
    let path =
        write(&run, &provenance, out, stem, format).map_err(|source| GearsimError::Write {
            file: out.join(format!("{stem}.{}", format.extension())),
            source,
        })?;
    let mut report = String::new();
    let _ = writeln!(
        report,
        "{stem}: {end} s simulated in {wall:.3} s wall (real-time factor {:.3}), {} rows, {} events",
        wall / end,
        run.time.len(),
        run.events.len()
    );
    let _ = writeln!(report, "solver statistics: {}", run.statistics);
    let _ = writeln!(report, "wrote {}", path.display());
    Ok(report)
}

/// Builds the model without simulating it and describes it: bodies, elements, channels.
pub fn check(model: &Path) -> Result<String, GearsimError> {
    let loaded = LoadedModel::read(model)?;
    let built = loaded.build()?;
    let mut report = String::new();
    let _ = writeln!(
        report,
        "{}: {} bodies ({} degrees of freedom), {} elements",
        loaded.source.name,
        built.body_names().len(),
        built.dof_count(),
        built.elements().len()
    );
    let _ = writeln!(report, "bodies: {}", built.body_names().join(", "));
    let names: Vec<&str> = built.elements().iter().map(|e| e.name()).collect();
    let _ = writeln!(report, "elements: {}", names.join(", "));
    let channels: Vec<String> = built
        .channels()
        .into_iter()
        .map(|(n, u)| format!("{n} [{u}]"))
        .collect();
    let _ = writeln!(
        report,
        "channels ({}): {}",
        channels.len(),
        channels.join(", ")
    );
    Ok(report)
}
