//! `gear_dynamics.Study`: a study file read, its cases run one by one (on any machine: the
//! study pickles as its two texts) or all at once as `gearsim sweep` runs them.

use std::path::PathBuf;
use std::sync::atomic::Ordering;

use gearsim::source::{Format, Source};
use gearsim::study::{case_file, write_case, Case, CaseResult, Shard, Study};
use pyo3::exceptions::{PyKeyError, PyValueError};
use pyo3::prelude::*;

use crate::error::to_py;
use crate::monitor::interruptible;
use crate::table::StudyTable;

/// A design study (docs/sweeps.md): a base model, axes, measures, classes.
///
/// `gear_dynamics.sweep` runs it; the methods here are its parts. A Study pickles as the
/// texts of the study file and its base model, so a Dask worker on another machine rebuilds
/// it without the files.
#[pyclass(module = "gear_dynamics", name = "Study", frozen)]
pub struct PyStudy {
    study: Study,
}

/// A pickled study: the study file's name, text and format, then its base model's.
type Sources = (String, String, &'static str, String, String, &'static str);

/// A format's name in a pickle.
fn format_name(format: Format) -> &'static str {
    match format {
        Format::Json => "json",
        Format::Toml => "toml",
    }
}

/// The format of a name in a pickle.
fn format_of(name: &str) -> PyResult<Format> {
    match name {
        "json" => Ok(Format::Json),
        "toml" => Ok(Format::Toml),
        other => Err(PyValueError::new_err(format!("unknown format `{other}`"))),
    }
}

/// Rebuilds a pickled `Study` from its two texts (`Study.__reduce__`).
#[pyfunction]
pub fn _study_from_sources(
    name: &str,
    text: &str,
    format: &str,
    base_name: &str,
    base_text: &str,
    base_format: &str,
) -> PyResult<PyStudy> {
    let source = Source::new(name, text, format_of(format)?);
    let base = Source::new(base_name, base_text, format_of(base_format)?);
    let study = Study::new(source, base).map_err(to_py)?;
    Ok(PyStudy { study })
}

impl PyStudy {
    /// The case or baseline `id`.
    fn case(&self, id: &str) -> PyResult<&Case> {
        self.study
            .cases
            .iter()
            .chain(&self.study.baselines)
            .find(|c| c.id == id)
            .ok_or_else(|| PyKeyError::new_err(format!("the study has no case `{id}`")))
    }
}

#[pymethods]
impl PyStudy {
    /// Reads a study file and its base model and expands the cases; errors raise
    /// `ModelError` naming the file, line and field.
    #[staticmethod]
    fn read(path: PathBuf) -> PyResult<Self> {
        let study = Study::read(&path).map_err(to_py)?;
        Ok(Self { study })
    }

    /// The study file as given.
    #[getter]
    fn name(&self) -> &str {
        &self.study.source.name
    }

    /// The ids of the cases (`"0"`, `"1"`, …) then of the baselines (`"b0"`, …): the names of
    /// `cases/<id>.json` and the `case` column of the table.
    #[getter]
    fn ids(&self) -> Vec<String> {
        self.study
            .cases
            .iter()
            .chain(&self.study.baselines)
            .map(|c| c.id.clone())
            .collect()
    }

    /// Cases (baselines not counted).
    fn __len__(&self) -> usize {
        self.study.cases.len()
    }

    /// The ids of the cases and baselines not yet in `out/cases/` (those a restarted sweep
    /// still runs).
    fn pending(&self, out: PathBuf) -> Vec<String> {
        let cases = out.join("cases");
        self.ids()
            .into_iter()
            .filter(|id| !case_file(&cases, id).exists())
            .collect()
    }

    /// Runs case `id` (the GIL released) and returns its result as JSON (the text of
    /// `cases/<id>.json`); a failing case is recorded in the result, not raised. `quick` runs
    /// to the study's `quick_end_time`.
    #[pyo3(signature = (id, quick = false))]
    fn run_case(&self, py: Python<'_>, id: &str, quick: bool) -> PyResult<String> {
        let case = self.case(id)?;
        let end_time = self.study.end_time(quick);
        let result = py.detach(|| self.study.run_case(case, end_time));
        serde_json::to_string(&result).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// The result (JSON) of case `id` that could not be run at all (its worker died or
    /// raised): no measures, `error` as given.
    fn failed_case(&self, id: &str, error: &str) -> PyResult<String> {
        let case = self.case(id)?;
        let result = CaseResult {
            id: case.id.clone(),
            values: case.values.clone(),
            measures: vec![None; self.study.file.measures.len()],
            error: error.to_string(),
            wall_time: 0.0,
            steps: 0,
            events: 0,
        };
        serde_json::to_string(&result).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// Writes a case's result (JSON from `run_case` or `failed_case`) as `out/cases/<id>.json`
    /// (atomically), where `sweep` finds it.
    fn record(&self, out: PathBuf, result: &str) -> PyResult<()> {
        let result: CaseResult = serde_json::from_str(result)
            .map_err(|e| PyValueError::new_err(format!("not a case result: {e}")))?;
        self.case(&result.id)?;
        let cases = out.join("cases");
        std::fs::create_dir_all(&cases).map_err(|source| {
            to_py(gearsim::GearsimError::Write {
                file: cases.clone(),
                source,
            })
        })?;
        write_case(&cases, &result).map_err(to_py)
    }

    /// Runs the cases not yet in `out/cases/` as `gearsim sweep STUDY --out OUT` does (in
    /// parallel, the GIL released), then writes `out/table.csv` and the study's figures;
    /// returns the table. Ctrl-C starts no further case: the cases running finish and are
    /// written (a later run goes on from there), then `KeyboardInterrupt` is raised.
    #[pyo3(signature = (out, quick = false))]
    fn run(&self, py: Python<'_>, out: PathBuf, quick: bool) -> PyResult<StudyTable> {
        let table = interruptible(py, |stop| {
            let stop = || stop.load(Ordering::Relaxed);
            self.study.run_until(&out, Shard::ALL, quick, &stop)
        })?
        .map_err(to_py)?;
        Ok(StudyTable::new(table))
    }

    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, Sources)> {
        let rebuild = py
            .import("gear_dynamics._native")?
            .getattr("_study_from_sources")?;
        let (s, b) = (&self.study.source, &self.study.base_source);
        Ok((
            rebuild,
            (
                s.name.clone(),
                s.text.clone(),
                format_name(s.format),
                b.name.clone(),
                b.text.clone(),
                format_name(b.format),
            ),
        ))
    }

    fn __repr__(&self) -> String {
        format!(
            "<gear_dynamics.Study {}: {} cases, {} baselines>",
            self.study.source.name,
            self.study.cases.len(),
            self.study.baselines.len()
        )
    }
}
