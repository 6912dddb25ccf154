//! Linear analysis from Python (`Model.modes`, `Model.bode`, `Model.campbell`): gearsim's
//! `analysis` at an operating point or along a run, as dicts and numpy arrays.

use gearsim::analysis::{self, CampbellOptions};
use gearsim::model::LoadedModel;
use numpy::PyArray1;
use planar_mech::linear::ModalOptions;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error::to_py;

/// The modes of `model` at time `at` as a dict (the GIL released).
pub fn modes<'py>(
    py: Python<'py>,
    model: &LoadedModel,
    at: f64,
    rigid_below: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let options = ModalOptions { rigid_below };
    let modes = py
        .detach(|| analysis::modes(model, at, &options))
        .map_err(to_py)?;
    Ok(pythonize::pythonize(py, &modes)?)
}

/// The frequency response of `model` at time `at` from `input` to `output` at `frequencies`
/// (Hz) as a dict of numpy arrays (the GIL released).
pub fn bode<'py>(
    py: Python<'py>,
    model: &LoadedModel,
    input: &str,
    output: &str,
    frequencies: &[f64],
    at: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let response = py
        .detach(|| analysis::bode(model, at, input, output, frequencies))
        .map_err(to_py)?;
    let d = PyDict::new(py);
    d.set_item("input", response.input)?;
    d.set_item("output", response.output)?;
    d.set_item("frequency", PyArray1::from_vec(py, response.frequency))?;
    d.set_item("magnitude", PyArray1::from_vec(py, response.magnitude))?;
    d.set_item("phase", PyArray1::from_vec(py, response.phase))?;
    Ok(d)
}

/// The Campbell diagram of `model` along its run (the GIL released): the modes at the times
/// `channel` reaches `speeds`, every mesh's excitation orders and their crossings, as a dict
/// (`gearsim::analysis::Campbell`'s fields).
pub fn campbell<'py>(
    py: Python<'py>,
    model: &LoadedModel,
    options: &CampbellOptions,
) -> PyResult<Bound<'py, PyAny>> {
    let campbell = py
        .detach(|| analysis::campbell(model, options))
        .map_err(to_py)?;
    Ok(pythonize::pythonize(py, &campbell)?)
}
