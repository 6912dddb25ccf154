//! Work done with the GIL released and Ctrl-C heard.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use pyo3::prelude::*;

/// How often the calling thread checks Python's signals while the work runs, wall time.
const SIGNAL_CHECK: Duration = Duration::from_millis(50);

/// Runs `work` on a thread of its own with the GIL released (other Python threads go on)
/// while this thread checks Python's signals every [`SIGNAL_CHECK`]. A Ctrl-C (or any
/// exception a signal handler raises) sets the flag `work` is given — a run's monitor stops
/// the run at the step it reached, a study starts no further case —, waits for `work` to
/// return and raises the exception (`KeyboardInterrupt`). Python delivers signals to its main
/// thread only: called from another thread, the work is not interrupted.
pub fn interruptible<T: Send>(
    py: Python<'_>,
    work: impl FnOnce(&AtomicBool) -> T + Send,
) -> PyResult<T> {
    let stop = AtomicBool::new(false);
    let mut raised: Option<PyErr> = None;
    let outcome = py.detach(|| {
        std::thread::scope(|scope| {
            let caller = std::thread::current();
            let stop = &stop;
            let worker = scope.spawn(move || {
                let value = work(stop);
                caller.unpark();
                value
            });
            while !worker.is_finished() {
                std::thread::park_timeout(SIGNAL_CHECK);
                if raised.is_none() {
                    if let Err(e) = Python::attach(|py| py.check_signals()) {
                        raised = Some(e);
                        stop.store(true, Ordering::Relaxed);
                    }
                }
            }
            worker.join()
        })
    });
    let value = outcome.unwrap_or_else(|panic| std::panic::resume_unwind(panic));
    match raised {
        Some(e) => Err(e),
        None => Ok(value),
    }
}
