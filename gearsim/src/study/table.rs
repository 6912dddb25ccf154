//! The results of a study: one JSON file per finished case (`cases/<id>.json`, written
//! atomically, so an interrupted study restarts where it stopped and shards merge by
//! copying), and the table `table.csv` built from them — one row per case: axis values,
//! measures, relative measures, class, status, wall time, steps, events, error.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::{Case, ClassRule, Study};
use crate::error::GearsimError;

/// What one case gave.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseResult {
    /// The case's id (`3`, or `b0` for a baseline).
    pub id: String,
    /// Its axis values.
    pub values: Vec<Value>,
    /// The measures in study order; `None` where the case failed or a measure could not be
    /// computed.
    pub measures: Vec<Option<f64>>,
    /// Why the case failed (empty: it did not).
    pub error: String,
    /// Wall time, s.
    pub wall_time: f64,
    /// Accepted steps.
    pub steps: usize,
    /// Located events.
    pub events: usize,
}

/// The file of case `id` in `dir`.
pub fn case_file(dir: &Path, id: &str) -> PathBuf {
    dir.join(format!("{id}.json"))
}

/// Writes a case's result atomically (temporary file, then rename).
pub fn write_case(dir: &Path, result: &CaseResult) -> Result<(), GearsimError> {
    let path = case_file(dir, &result.id);
    let text = serde_json::to_string_pretty(result).map_err(|e| GearsimError::Write {
        file: path.clone(),
        source: std::io::Error::other(e),
    })?;
    let tmp = dir.join(format!(".{}.{}.tmp", result.id, std::process::id()));
    std::fs::write(&tmp, text)
        .and_then(|()| std::fs::rename(&tmp, &path))
        .map_err(|source| GearsimError::Write { file: path, source })
}

/// The results of a study found in some directories, in table order.
#[derive(Debug, Clone)]
pub struct Table {
    /// Column names.
    pub columns: Vec<String>,
    /// One row per case found, in case order; cells as written.
    pub rows: Vec<Vec<String>>,
    /// The cases' results, in case order (`None` for cases not found).
    pub results: Vec<Option<CaseResult>>,
    /// The baselines' results.
    pub baselines: Vec<Option<CaseResult>>,
}

fn read_case(dirs: &[PathBuf], id: &str) -> Result<Option<CaseResult>, GearsimError> {
    for dir in dirs {
        let path = case_file(&dir.join("cases"), id);
        if path.exists() {
            let text = std::fs::read_to_string(&path).map_err(|source| GearsimError::Read {
                file: path.clone(),
                source,
            })?;
            return serde_json::from_str(&text)
                .map(Some)
                .map_err(|e| GearsimError::Result(format!("{}: {e}", path.display())));
        }
    }
    Ok(None)
}

/// A number as the table writes it: shortest exact form; empty for none.
fn cell(x: Option<f64>) -> String {
    x.map(|v| format!("{v}")).unwrap_or_default()
}

/// An axis value as the table writes it: its label, a number, or compact JSON.
fn axis_cell(study: &Study, axis: usize, value: &Value) -> String {
    let a = &study.file.axes[axis];
    if let (Some(labels), Ok(values)) = (&a.labels, a.values()) {
        if let Some(k) = values.iter().position(|v| v == value) {
            return format!("{}", labels[k]);
        }
    }
    match value {
        Value::Null => String::new(),
        Value::Number(n) => n.as_f64().map_or_else(|| n.to_string(), |x| format!("{x}")),
        Value::String(s) => s.clone(),
        v => v.to_string().replace(',', ";"),
    }
}

impl Table {
    /// The table of `study` from the case files in `dirs` (a case is taken from the first
    /// directory that has it).
    pub fn collect(study: &Study, dirs: &[PathBuf]) -> Result<Self, GearsimError> {
        let results = study
            .cases
            .iter()
            .map(|c| read_case(dirs, &c.id))
            .collect::<Result<Vec<_>, _>>()?;
        let baselines = study
            .baselines
            .iter()
            .map(|c| read_case(dirs, &c.id))
            .collect::<Result<Vec<_>, _>>()?;
        let f = &study.file;
        let mut columns = vec!["case".to_string()];
        columns.extend(f.axes.iter().map(|a| a.name.clone()));
        columns.extend(f.measures.iter().map(|m| m.name.clone()));
        columns.extend(
            f.measures
                .iter()
                .filter(|m| m.relative)
                .map(|m| format!("{}_relative", m.name)),
        );
        columns
            .extend(["class", "status", "wall_time", "steps", "events", "error"].map(String::from));
        let mut rows = vec![];
        for (case, result) in study.cases.iter().zip(&results) {
            let Some(r) = result else { continue };
            let baseline = baseline_of(study, case, &baselines);
            let relative: Vec<Option<f64>> = f
                .measures
                .iter()
                .enumerate()
                .filter(|(_, m)| m.relative)
                .map(|(i, _)| {
                    let base = baseline.and_then(|b| b.measures[i]);
                    r.measures[i].zip(base).map(|(x, b)| x / b)
                })
                .collect();
            let mut row = vec![r.id.clone()];
            row.extend(
                r.values
                    .iter()
                    .enumerate()
                    .map(|(k, v)| axis_cell(study, k, v)),
            );
            row.extend(r.measures.iter().map(|m| cell(*m)));
            row.extend(relative.iter().map(|m| cell(*m)));
            row.push(classify(study, r, &relative));
            row.push(if r.error.is_empty() { "ok" } else { "failed" }.to_string());
            row.push(cell(Some(r.wall_time)));
            row.push(r.steps.to_string());
            row.push(r.events.to_string());
            row.push(r.error.replace([',', '\n'], ";"));
            rows.push(row);
        }
        Ok(Self {
            columns,
            rows,
            results,
            baselines,
        })
    }

    /// Whether every case and baseline has a result.
    pub fn is_complete(&self, study: &Study) -> bool {
        self.results.iter().all(Option::is_some)
            && self.baselines.iter().all(Option::is_some)
            && self.results.len() == study.cases.len()
    }

    /// The value of `column` in the row of case index `case` (`None` if empty or missing).
    pub fn value(&self, case: &str, column: &str) -> Option<String> {
        let c = self.columns.iter().position(|n| n == column)?;
        self.rows
            .iter()
            .find(|r| r[0] == case)
            .map(|r| r[c].clone())
            .filter(|v| !v.is_empty())
    }

    /// The table as CSV text.
    pub fn csv(&self) -> String {
        let mut text = self.columns.join(",");
        text.push('\n');
        for r in &self.rows {
            let _ = writeln!(text, "{}", r.join(","));
        }
        text
    }

    /// Writes `out/table.csv`.
    pub fn write(&self, out: &Path) -> Result<(), GearsimError> {
        let path = out.join("table.csv");
        let tmp = out.join(format!(".table.csv.{}.tmp", std::process::id()));
        std::fs::write(&tmp, self.csv())
            .and_then(|()| std::fs::rename(&tmp, &path))
            .map_err(|source| GearsimError::Write { file: path, source })
    }
}

/// The baseline result whose shared axis values equal the case's.
fn baseline_of<'a>(
    study: &Study,
    case: &Case,
    baselines: &'a [Option<CaseResult>],
) -> Option<&'a CaseResult> {
    study
        .baselines
        .iter()
        .zip(baselines)
        .find(|(b, _)| {
            b.values
                .iter()
                .zip(&case.values)
                .all(|(bv, cv)| bv.is_null() || bv == cv)
        })
        .and_then(|(_, r)| r.as_ref())
}

/// The first class rule the case satisfies (`failed` for a failed case, empty if none).
fn classify(study: &Study, r: &CaseResult, relative: &[Option<f64>]) -> String {
    if !r.error.is_empty() {
        return "failed".to_string();
    }
    let f = &study.file;
    let value = |column: &str| -> Option<f64> {
        if let Some(i) = f.measures.iter().position(|m| m.name == column) {
            return r.measures[i];
        }
        let name = column.strip_suffix("_relative")?;
        let k = f
            .measures
            .iter()
            .filter(|m| m.relative)
            .position(|m| m.name == name)?;
        relative[k]
    };
    let holds = |rule: &ClassRule| {
        rule.when.iter().all(|c| {
            value(&c.column)
                .is_some_and(|v| c.above.is_none_or(|a| v > a) && c.below.is_none_or(|b| v < b))
        })
    };
    f.classes
        .iter()
        .find(|rule| holds(rule))
        .map(|rule| rule.label.clone())
        .unwrap_or_default()
}

/// Joins the case files of shard directories `dirs` (each written by `gearsim sweep … --out
/// DIR --shard I/N` of the same study) into `out`: copies the case files and writes the table
/// (and the figures if every case is there).
pub fn merge(study: &Study, dirs: &[PathBuf], out: &Path) -> Result<Table, GearsimError> {
    let cases = out.join("cases");
    std::fs::create_dir_all(&cases).map_err(|source| GearsimError::Write {
        file: cases.clone(),
        source,
    })?;
    let table = Table::collect(study, dirs)?;
    for r in table.results.iter().chain(&table.baselines).flatten() {
        write_case(&cases, r)?;
    }
    table.write(out)?;
    if table.is_complete(study) {
        super::plots::draw_all(study, &table, out)?;
    }
    Ok(table)
}
