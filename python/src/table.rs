//! `gear_dynamics.Table`: the table of a study, as `gearsim sweep` writes it to `table.csv`.

use gearsim::study::Table;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A study's table: one row per case — axis values, measures, relative measures, class,
/// status, wall time, steps, events, error (docs/sweeps.md) — its cells as `table.csv` has
/// them.
#[pyclass(module = "gear_dynamics", name = "Table", frozen)]
pub struct StudyTable {
    table: Table,
}

impl StudyTable {
    /// The table for Python.
    pub fn new(table: Table) -> Self {
        Self { table }
    }
}

#[pymethods]
impl StudyTable {
    /// Column names.
    #[getter]
    fn columns(&self) -> Vec<String> {
        self.table.columns.clone()
    }

    /// The rows, cells as text (empty where a value is missing).
    #[getter]
    fn rows(&self) -> Vec<Vec<String>> {
        self.table.rows.clone()
    }

    /// Rows.
    fn __len__(&self) -> usize {
        self.table.rows.len()
    }

    /// The table as CSV text, byte for byte `table.csv`.
    fn csv(&self) -> String {
        self.table.csv()
    }

    /// The table as a pandas DataFrame (numbers parsed, `case` as text, empty cells NaN). Needs pandas.
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pandas = py.import("pandas").map_err(|e| {
            pyo3::exceptions::PyImportError::new_err(format!(
                "Table.to_pandas needs pandas (pip install pandas): {e}"
            ))
        })?;
        let text = py.import("io")?.getattr("StringIO")?.call1((self.csv(),))?;
        let dtype = PyDict::new(py);
        dtype.set_item("case", "str")?;
        let kwargs = PyDict::new(py);
        kwargs.set_item("dtype", dtype)?;
        pandas.getattr("read_csv")?.call((text,), Some(&kwargs))
    }

    fn __repr__(&self) -> String {
        format!(
            "<gear_dynamics.Table {} rows × {} columns>",
            self.table.rows.len(),
            self.table.columns.len()
        )
    }
}
