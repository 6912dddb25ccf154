//! Running a model with the GIL released and Ctrl-C heard.

use std::time::{Duration, Instant};

use gearsim::model::LoadedModel;
use planar_mech::{Control, Run};
use pyo3::prelude::*;

use crate::error::to_py;

/// How often a running model takes the GIL to check Python's signals, wall time.
const SIGNAL_CHECK: Duration = Duration::from_millis(50);

/// Runs `loaded` with the GIL released (other Python threads go on). Every
/// [`SIGNAL_CHECK`] of wall time the run's monitor takes the GIL and checks Python's signals:
/// a Ctrl-C (or any exception a signal handler raises) stops the run at the step it reached
/// and is raised here, as `KeyboardInterrupt`. In a thread other than the main one signals
/// are not checked (Python delivers them to the main thread).
pub fn run_interruptible(py: Python<'_>, loaded: &LoadedModel) -> PyResult<Run> {
    let mut raised: Option<PyErr> = None;
    let result = py.detach(|| {
        let mut checked = Instant::now();
        loaded.run_with(&mut |_time| {
            if checked.elapsed() < SIGNAL_CHECK {
                return Control::Continue;
            }
            checked = Instant::now();
            match Python::attach(|py| py.check_signals()) {
                Ok(()) => Control::Continue,
                Err(e) => {
                    raised = Some(e);
                    Control::Stop("interrupted from Python".to_string())
                }
            }
        })
    });
    match (result, raised) {
        (_, Some(e)) => Err(e),
        (Ok(run), None) => Ok(run),
        (Err(e), None) => Err(to_py(e)),
    }
}
