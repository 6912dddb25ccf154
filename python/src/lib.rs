//! The extension module `gear_dynamics._native` of the Python package `gear_dynamics`
//! (python/gear_dynamics): gearsim's model files, runs, law catalogue and studies for Python.
//! The package's `__init__.py` re-exports it and adds `sweep` (locally or on Dask);
//! docs/python.md is the tutorial.

mod analysis;
mod catalogue;
mod error;
mod model;
mod monitor;
mod path;
mod result;
mod study;
mod table;

use pyo3::prelude::*;

/// gear_dynamics' native part (import `gear_dynamics`, not this).
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add(
        "GearDynamicsError",
        py.get_type::<error::GearDynamicsError>(),
    )?;
    m.add("ModelError", py.get_type::<error::ModelError>())?;
    m.add("SimulationError", py.get_type::<error::SimulationError>())?;
    m.add_class::<model::Model>()?;
    m.add_class::<result::RunResult>()?;
    m.add_class::<study::PyStudy>()?;
    m.add_class::<table::StudyTable>()?;
    m.add_function(wrap_pyfunction!(catalogue::laws, m)?)?;
    m.add_function(wrap_pyfunction!(study::_study_from_sources, m)?)?;
    Ok(())
}
