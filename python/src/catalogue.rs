//! `gear_dynamics.laws()`: the law catalogue (friction, stiffness, forcing error, tyre).

use gearsim::catalogue::{entries, LawKind};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::error::SimulationError;

/// The laws linked into gear_dynamics, grouped by kind (friction, stiffness, forcing, tyre)
/// and sorted by name: each a dict `{"kind", "name", "summary", "default"}`, where `default`
/// is the law's default as a model file writes it (`{"law": name, …parameters}`). `kind`
/// keeps one kind.
#[pyfunction]
#[pyo3(signature = (kind = None))]
pub fn laws<'py>(py: Python<'py>, kind: Option<&str>) -> PyResult<Bound<'py, PyList>> {
    let kind = kind
        .map(|k| {
            LawKind::ALL
                .into_iter()
                .find(|l| l.name() == k)
                .ok_or_else(|| {
                    let names: Vec<&str> = LawKind::ALL.iter().map(|l| l.name()).collect();
                    PyValueError::new_err(format!(
                        "kind `{k}`: expected one of {}",
                        names.join(", ")
                    ))
                })
        })
        .transpose()?;
    let list = PyList::empty(py);
    for e in entries()
        .into_iter()
        .filter(|e| kind.is_none_or(|k| e.kind() == k))
    {
        let template = e
            .template()
            .map_err(|err| SimulationError::new_err(format!("{e:?}: {err}")))?;
        let default: serde_json::Value = serde_json::from_str(&template)
            .map_err(|err| SimulationError::new_err(format!("{e:?}: {err}")))?;
        let d = PyDict::new(py);
        d.set_item("kind", e.kind().name())?;
        d.set_item("name", e.name())?;
        d.set_item("summary", e.summary())?;
        d.set_item("default", pythonize::pythonize(py, &default)?)?;
        list.append(d)?;
    }
    Ok(list)
}
