//! `gear_dynamics.Result`: a run's channels as read-only numpy arrays with their units, its
//! events, statistics and provenance; pandas and CSV / MAT files from it.

use std::path::PathBuf;

use gearsim::result::{write, Format, Provenance};
use numpy::{PyArray1, PyArrayMethods, PyUntypedArrayMethods};
use planar_mech::Run;
use pyo3::exceptions::{PyKeyError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::error::to_py;

/// The result of `Model.run()`.
///
/// `result.time` and `result["shaft.w"]` are read-only float64 numpy arrays (SI units,
/// `result.units["shaft.w"]`); `result.channels` names them in the run's order.
/// `result.events` lists the located events, `result.statistics` the solver's work,
/// `result.provenance` the record `gearsim run` writes beside its results (the resolved
/// model, the crate versions, wall time). `to_pandas()` gives a DataFrame indexed by time
/// (pandas is optional), `write(dir)` the CSV or MAT file of `gearsim run`.
#[pyclass(module = "gear_dynamics", name = "Result", frozen)]
pub struct RunResult {
    /// The run's names, units, events and statistics; its time and columns are moved into
    /// `time` and `columns`.
    run: Run,
    time: Py<PyArray1<f64>>,
    columns: Vec<Py<PyArray1<f64>>>,
    provenance: Provenance,
}

/// A read-only numpy array owning `values` (no copy).
fn array(py: Python<'_>, values: Vec<f64>) -> PyResult<Py<PyArray1<f64>>> {
    let a = PyArray1::from_vec(py, values);
    let flags = PyDict::new(py);
    flags.set_item("write", false)?;
    a.call_method("setflags", (), Some(&flags))?;
    Ok(a.unbind())
}

impl RunResult {
    /// The result of `run` with its provenance.
    pub fn new(py: Python<'_>, mut run: Run, provenance: Provenance) -> PyResult<Self> {
        let time = array(py, std::mem::take(&mut run.time))?;
        let columns = std::mem::take(&mut run.columns)
            .into_iter()
            .map(|c| array(py, c))
            .collect::<PyResult<_>>()?;
        Ok(Self {
            run,
            time,
            columns,
            provenance,
        })
    }

    /// The index of channel `name`; `KeyError` lists the channels there are.
    fn index(&self, name: &str) -> PyResult<usize> {
        self.run
            .channels
            .iter()
            .position(|(n, _)| n == name)
            .ok_or_else(|| {
                let known: Vec<&str> = self.run.channels.iter().map(|(n, _)| n.as_str()).collect();
                PyKeyError::new_err(format!(
                    "no channel `{name}` in the result; it has: {}",
                    known.join(", ")
                ))
            })
    }

    /// The run with its values again (for writing).
    fn full_run(&self, py: Python<'_>) -> PyResult<Run> {
        let values = |a: &Py<PyArray1<f64>>| -> PyResult<Vec<f64>> {
            a.bind(py)
                .to_vec()
                .map_err(|e| PyValueError::new_err(e.to_string()))
        };
        let mut run = self.run.clone();
        run.time = values(&self.time)?;
        run.columns = self.columns.iter().map(values).collect::<PyResult<_>>()?;
        Ok(run)
    }
}

#[pymethods]
impl RunResult {
    /// Time of each row, s.
    #[getter]
    fn time(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.time.clone_ref(py)
    }

    /// The channel names, in the run's order (time excluded).
    #[getter]
    fn channels(&self) -> Vec<String> {
        self.run.channels.iter().map(|(n, _)| n.clone()).collect()
    }

    /// The unit of each channel, by name (`"rad/s"`, `"N.m"`, …), in the run's order.
    #[getter]
    fn units<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let units = PyDict::new(py);
        for (name, unit) in &self.run.channels {
            units.set_item(name, unit)?;
        }
        Ok(units)
    }

    /// The values of channel `name`; `KeyError` lists the channels there are.
    fn __getitem__(&self, py: Python<'_>, name: &str) -> PyResult<Py<PyArray1<f64>>> {
        Ok(self.columns[self.index(name)?].clone_ref(py))
    }

    fn __contains__(&self, name: &str) -> bool {
        self.run.channels.iter().any(|(n, _)| n == name)
    }

    /// Rows.
    fn __len__(&self, py: Python<'_>) -> usize {
        PyUntypedArrayMethods::len(self.time.bind(py))
    }

    /// The unit of channel `name`.
    fn unit(&self, name: &str) -> PyResult<&'static str> {
        Ok(self.run.channels[self.index(name)?].1)
    }

    /// The located events in time order, each a dict `{"time", "element", "mode"}`.
    #[getter]
    fn events<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let list = PyList::empty(py);
        for e in &self.run.events {
            let d = PyDict::new(py);
            d.set_item("time", e.time)?;
            d.set_item("element", &e.element)?;
            d.set_item("mode", e.mode)?;
            list.append(d)?;
        }
        Ok(list)
    }

    /// The solver's work: steps, rejected steps, Newton failures, RHS evaluations, Jacobians,
    /// restarts, events per element.
    #[getter]
    fn statistics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(pythonize::pythonize(py, &self.run.statistics)?)
    }

    /// The provenance record: producer, crate versions, source, the resolved model, rows,
    /// events, statistics, wall time (s).
    #[getter]
    fn provenance<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(pythonize::pythonize(py, &self.provenance)?)
    }

    /// A pandas DataFrame: one column per channel, indexed by `time`; the units in
    /// `df.attrs["units"]`. Needs pandas (`pip install pandas`).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pandas = py.import("pandas").map_err(|e| {
            pyo3::exceptions::PyImportError::new_err(format!(
                "Result.to_pandas needs pandas (pip install pandas): {e}"
            ))
        })?;
        let data = PyDict::new(py);
        for ((name, _), column) in self.run.channels.iter().zip(&self.columns) {
            data.set_item(name, column.bind(py))?;
        }
        let index = PyDict::new(py);
        index.set_item("name", "time")?;
        let index = pandas
            .getattr("Index")?
            .call((self.time.bind(py),), Some(&index))?;
        let kwargs = PyDict::new(py);
        kwargs.set_item("index", index)?;
        kwargs.set_item("copy", true)?;
        let df = pandas.getattr("DataFrame")?.call((data,), Some(&kwargs))?;
        df.getattr("attrs")?.set_item("units", self.units(py)?)?;
        Ok(df)
    }

    /// Writes the result as `gearsim run` does: `dir/<stem>.csv` with `<stem>.provenance.json`
    /// beside it (`format="csv"`), or `dir/<stem>.mat` (MAT v4, the provenance inside;
    /// `format="mat"`). Returns the path written.
    #[pyo3(signature = (dir, stem = "result", format = "csv"))]
    fn write(&self, py: Python<'_>, dir: PathBuf, stem: &str, format: &str) -> PyResult<PathBuf> {
        let format = match format {
            "csv" => Format::Csv,
            "mat" => Format::Mat,
            other => {
                return Err(PyValueError::new_err(format!(
                    "format `{other}`: expected \"csv\" or \"mat\""
                )))
            }
        };
        let run = self.full_run(py)?;
        let target = dir.join(format!("{stem}.{}", format.extension()));
        py.detach(|| write(&run, &self.provenance, &dir, stem, format))
            .map_err(|source| {
                to_py(gearsim::GearsimError::Write {
                    file: target,
                    source,
                })
            })
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "<gear_dynamics.Result {} rows, {} channels, {} events>",
            self.__len__(py),
            self.run.channels.len(),
            self.run.events.len()
        )
    }
}
