//! Reading a CSV result back: channels with units and values, and its provenance sidecar.

use std::path::Path;

use super::{sidecar, Provenance};
use crate::error::GearsimError;

/// A result file as read: the time column, the channels (name, unit, values) and the
/// provenance, where the sidecar exists.
#[derive(Debug, Clone)]
pub struct ResultFile {
    /// Time, s.
    pub time: Vec<f64>,
    /// `(name, unit, values)` per channel, in file order.
    pub channels: Vec<(String, String, Vec<f64>)>,
    /// The provenance record (`<stem>.provenance.json`), if present.
    pub provenance: Option<Provenance>,
}

impl ResultFile {
    /// The values of channel `name`; an error lists the channels there are.
    pub fn channel(&self, name: &str) -> Result<&[f64], GearsimError> {
        self.channels
            .iter()
            .find(|(n, _, _)| n == name)
            .map(|(_, _, v)| v.as_slice())
            .ok_or_else(|| {
                let known: Vec<&str> = self.channels.iter().map(|(n, _, _)| n.as_str()).collect();
                GearsimError::Result(format!(
                    "no channel `{name}` in the result; it has: {}",
                    known.join(", ")
                ))
            })
    }

    /// The unit of channel `name` (empty if unknown).
    pub fn unit(&self, name: &str) -> &str {
        self.channels
            .iter()
            .find(|(n, _, _)| n == name)
            .map_or("", |(_, u, _)| u.as_str())
    }
}

/// Splits a CSV header cell `name [unit]` into its name and unit.
fn name_and_unit(cell: &str) -> (String, String) {
    let cell = cell.trim().trim_matches('"');
    match cell.rfind(" [") {
        Some(i) if cell.ends_with(']') => (
            cell[..i].to_string(),
            cell[i + 2..cell.len() - 1].to_string(),
        ),
        _ => (cell.to_string(), String::new()),
    }
}

/// Reads a CSV result written by `gearsim run` (or any CSV with a `time [s]` first column and
/// `name [unit]` headers) and its provenance sidecar, if there is one.
pub fn read_result(path: &Path) -> Result<ResultFile, GearsimError> {
    let bad = |message: String| GearsimError::Result(format!("{}: {message}", path.display()));
    if path.extension().and_then(|e| e.to_str()) != Some("csv") {
        return Err(bad(
            "only CSV results can be read here; read MAT files with scipy (docs/results.md)"
                .to_string(),
        ));
    }
    let text = std::fs::read_to_string(path).map_err(|source| GearsimError::Read {
        file: path.to_path_buf(),
        source,
    })?;
    let mut lines = text.lines();
    let header = lines.next().ok_or_else(|| bad("empty file".to_string()))?;
    let mut names = header.split(',').map(name_and_unit);
    if names.next().map(|(n, _)| n) != Some("time".to_string()) {
        return Err(bad("the first column is not `time`".to_string()));
    }
    let mut channels: Vec<(String, String, Vec<f64>)> =
        names.map(|(n, u)| (n, u, vec![])).collect();
    let mut time = vec![];
    for (row, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let mut cells = line.split(',');
        let number = |cell: Option<&str>| -> Result<f64, GearsimError> {
            cell.and_then(|c| c.trim().parse().ok()).ok_or_else(|| {
                bad(format!(
                    "line {}: not a number or a missing column",
                    row + 2
                ))
            })
        };
        time.push(number(cells.next())?);
        for (_, _, values) in channels.iter_mut() {
            values.push(number(cells.next())?);
        }
    }
    let side = sidecar(path);
    let provenance = if side.exists() {
        let text = std::fs::read_to_string(&side).map_err(|source| GearsimError::Read {
            file: side.clone(),
            source,
        })?;
        Some(
            serde_json::from_str(&text)
                .map_err(|e| GearsimError::Result(format!("{}: {e}", side.display())))?,
        )
    } else {
        None
    };
    Ok(ResultFile {
        time,
        channels,
        provenance,
    })
}
