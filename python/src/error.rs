//! The Python exceptions of `gear_dynamics` and the conversion of gearsim's errors into them.
//!
//! `GearDynamicsError` is the base; `ModelError` is a model or study file that does not parse
//! or describes no valid model (with `file`, `line`, `column`, `field` and `message` where the
//! error is placed in a file), an unknown law name or result channel; `SimulationError` a run
//! that fails. A file that cannot be read or written raises `OSError` (`FileNotFoundError`
//! where it does not exist).

use gearsim::error::EXIT_INPUT;
use gearsim::{FileError, GearsimError};
use pyo3::exceptions::{PyException, PyFileNotFoundError, PyOSError};
use pyo3::prelude::*;

pyo3::create_exception!(
    gear_dynamics,
    GearDynamicsError,
    PyException,
    "The base of every gear_dynamics error."
);
pyo3::create_exception!(
    gear_dynamics,
    ModelError,
    GearDynamicsError,
    "A model or study file that does not parse or describes no valid model, an unknown law \
     or channel. Where the error is placed in a file, `file`, `line`, `column` (1-based) and \
     `field` (e.g. `elements[2].friction.law`) say where, and `message` what; otherwise they \
     are None."
);
pyo3::create_exception!(
    gear_dynamics,
    SimulationError,
    GearDynamicsError,
    "A simulation that fails (the solver gives up, a non-finite state)."
);

/// The Python exception of a gearsim error.
pub fn to_py(e: GearsimError) -> PyErr {
    Python::attach(|py| {
        let text = e.to_string();
        match e {
            GearsimError::Read { file, source } | GearsimError::Write { file, source } => {
                let args = (source.raw_os_error().unwrap_or(0), text, file);
                if source.kind() == std::io::ErrorKind::NotFound {
                    PyFileNotFoundError::new_err(args)
                } else {
                    PyOSError::new_err(args)
                }
            }
            GearsimError::File(f) => model_error(py, text, Some(&f)),
            // Wrong input (an unknown format, law or channel) or a run that fails, as
            // gearsim's exit code classes them.
            other if other.exit_code() == EXIT_INPUT => model_error(py, text, None),
            _ => SimulationError::new_err(text),
        }
    })
}

/// A `ModelError` with its place (`file`, `line`, `column`, `field`; None where unplaced) and
/// `message` as attributes.
fn model_error(py: Python<'_>, text: String, place: Option<&FileError>) -> PyErr {
    let err = ModelError::new_err(text.clone());
    let value = err.value(py);
    let set = || -> PyResult<()> {
        match place {
            Some(f) => {
                value.setattr("file", &f.file)?;
                value.setattr("line", f.line)?;
                value.setattr("column", f.column)?;
                value.setattr("field", &f.field)?;
                value.setattr("message", &f.message)
            }
            None => {
                for name in ["file", "line", "column", "field"] {
                    value.setattr(name, py.None())?;
                }
                value.setattr("message", &text)
            }
        }
    };
    match set() {
        Ok(()) => err,
        Err(e) => e,
    }
}
