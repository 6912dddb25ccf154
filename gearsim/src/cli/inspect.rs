//! Looking at results: `gearsim channels RESULT`, `gearsim model RESULT` and
//! `gearsim plot RESULT --channels a,b [--from T0 --to T1] --out fig.png`.

use std::fmt::Write;
use std::path::Path;

use crate::error::GearsimError;
use crate::plot::{draw, Axis, Figure, Panel, Series};
use crate::result::read_result;

/// One line per channel: `name [unit]`, then the number of rows and the time span.
pub fn channels(result: &Path) -> Result<String, GearsimError> {
    let r = read_result(result)?;
    let mut text = String::new();
    for (name, unit, _) in &r.channels {
        let _ = writeln!(text, "{name} [{unit}]");
    }
    let (first, last) = (
        r.time.first().copied().unwrap_or(0.0),
        r.time.last().copied().unwrap_or(0.0),
    );
    let _ = writeln!(
        text,
        "{} channels, {} rows, t = {first} … {last} s",
        r.channels.len(),
        r.time.len()
    );
    Ok(text)
}

/// The resolved model file of the result's provenance, as pretty JSON.
pub fn model(result: &Path) -> Result<String, GearsimError> {
    let r = read_result(result)?;
    let provenance = r.provenance.ok_or_else(|| {
        GearsimError::Result(format!(
            "{}: no provenance sidecar (`.provenance.json`) beside it",
            result.display()
        ))
    })?;
    let text = serde_json::to_string_pretty(&provenance.model)
        .map_err(|e| GearsimError::Result(e.to_string()))?;
    Ok(text + "\n")
}

/// Draws `channels` of the result over time, one panel per unit, into `out` (PNG) and the
/// SVG beside it.
pub fn plot(
    result: &Path,
    channels: &[String],
    from: Option<f64>,
    to: Option<f64>,
    out: &Path,
) -> Result<String, GearsimError> {
    let r = read_result(result)?;
    let (from, to) = (
        from.unwrap_or(f64::NEG_INFINITY),
        to.unwrap_or(f64::INFINITY),
    );
    let mut units: Vec<String> = vec![];
    let mut panels: Vec<Panel> = vec![];
    for name in channels {
        let values = r.channel(name)?;
        let unit = r.unit(name).to_string();
        let points: Vec<(f64, f64)> = r
            .time
            .iter()
            .zip(values)
            .filter(|(t, _)| (from..=to).contains(*t))
            .map(|(&t, &v)| (t, v))
            .collect();
        if points.is_empty() {
            return Err(GearsimError::Result(format!(
                "channel `{name}` has no samples between {from} and {to} s"
            )));
        }
        let series = Series::new(name, points);
        match units.iter().position(|u| *u == unit) {
            Some(i) => {
                let panel = panels.remove(i);
                panels.insert(i, panel.with_series(series));
            }
            None => {
                units.push(unit.clone());
                panels.push(
                    Panel::new(Axis::new("time", "s"), Axis::new("", &unit)).with_series(series),
                );
            }
        }
    }
    let mut panels = panels.into_iter();
    let first = panels
        .next()
        .ok_or_else(|| GearsimError::Result("no channels to plot".to_string()))?;
    let title = result
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let figure = panels.fold(Figure::new(&title, first), Figure::with_panel);
    let dir = out
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "plot".to_string());
    draw(&figure, dir, &stem).map_err(|source| GearsimError::Write {
        file: out.to_path_buf(),
        source: std::io::Error::other(source.to_string()),
    })?;
    Ok(format!(
        "wrote {} and {}\n",
        dir.join(format!("{stem}.png")).display(),
        dir.join(format!("{stem}.svg")).display()
    ))
}
