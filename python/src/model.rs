//! `gear_dynamics.Model`: a model file (or dict) read, its fields read and set by path,
//! validated and run.

use std::path::PathBuf;
use std::sync::atomic::Ordering;
use std::time::Instant;

use gearsim::model::LoadedModel;
use gearsim::result::Provenance;
use gearsim::source::Format;
use planar_mech::Control;
use pyo3::exceptions::{PyKeyError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde_json::Value;

use crate::error::to_py;
use crate::monitor::interruptible;
use crate::path::pointer;
use crate::result::RunResult;

/// A model (docs/scenarios.md): bodies, elements, components, simulation and output.
///
/// Read one with `Model.read(path)` (JSON or TOML), `Model.from_dict(d)` or
/// `Model.from_text(text)`. Fields are read and set by path, a JSON pointer
/// (`/simulation/end_time`) or the dotted form errors print (`simulation.end_time`,
/// `elements[2].friction.law`): `model["simulation.end_time"] = 2.0`. A path the file leaves
/// at its default reads from the resolved model (every default written out); setting it
/// makes the model the resolved one with that field set — the same run. A value that does not
/// fit raises `ModelError` naming the field, and the model stays as it was.
#[pyclass(module = "gear_dynamics", name = "Model")]
#[derive(Clone)]
pub struct Model {
    loaded: LoadedModel,
}

impl Model {
    /// The model as JSON (as parsed: the file's fields, serde's defaults of the top level).
    fn value(&self) -> PyResult<Value> {
        serde_json::to_value(&self.loaded.model).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// The resolved model as JSON.
    fn resolved_value(&self) -> PyResult<Value> {
        let resolved = self.loaded.resolved().map_err(to_py)?;
        serde_json::to_value(resolved).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// A model from JSON, its errors placed in the pretty-printed text named `name`.
    fn from_value(name: &str, value: &Value) -> PyResult<Self> {
        let text = serde_json::to_string_pretty(value)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let loaded = LoadedModel::from_text(name, &text, Format::Json).map_err(to_py)?;
        Ok(Self { loaded })
    }

    /// The name of an edited model's text.
    fn edited_name(&self) -> String {
        let name = &self.loaded.source.name;
        if name.ends_with(" (edited)") {
            name.clone()
        } else {
            format!("{name} (edited)")
        }
    }
}

#[pymethods]
impl Model {
    /// Reads a model file (`.json` or `.toml`); errors name the file, line, column and field.
    #[staticmethod]
    fn read(path: PathBuf) -> PyResult<Self> {
        let loaded = LoadedModel::read(&path).map_err(to_py)?;
        Ok(Self { loaded })
    }

    /// A model from a dict of the model-file format; errors name `name` and the line of the
    /// dict's pretty-printed JSON (`Model.text`).
    #[staticmethod]
    #[pyo3(signature = (data, name = "<dict>"))]
    fn from_dict(data: &Bound<'_, PyAny>, name: &str) -> PyResult<Self> {
        let value: Value =
            pythonize::depythonize(data).map_err(|e| PyValueError::new_err(e.to_string()))?;
        Self::from_value(name, &value)
    }

    /// A model from the text of a model file, `format` `"json"` or `"toml"`.
    #[staticmethod]
    #[pyo3(signature = (text, format = "json", name = "<text>"))]
    fn from_text(text: &str, format: &str, name: &str) -> PyResult<Self> {
        let format = match format {
            "json" => Format::Json,
            "toml" => Format::Toml,
            other => {
                return Err(PyValueError::new_err(format!(
                    "format `{other}`: expected \"json\" or \"toml\""
                )))
            }
        };
        let loaded = LoadedModel::from_text(name, text, format).map_err(to_py)?;
        Ok(Self { loaded })
    }

    /// The name errors give: the file as given, `<dict>`, or `… (edited)` once a field was
    /// set from Python.
    #[getter]
    fn name(&self) -> &str {
        &self.loaded.source.name
    }

    /// The text the model was parsed from (the lines errors name).
    #[getter]
    fn text(&self) -> &str {
        &self.loaded.source.text
    }

    /// The model as a dict (the fields of the file; `Model.from_dict` reads it back).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(pythonize::pythonize(py, &self.value()?)?)
    }

    /// The model with every default written out (the complete drive parameters, all solver
    /// options) as a dict: running it gives the same result.
    fn resolved<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(pythonize::pythonize(py, &self.resolved_value()?)?)
    }

    /// The value at `path` (a JSON pointer or a dotted path); a field the model leaves at
    /// its default is read from the resolved model. `KeyError` if there is no such field.
    fn get<'py>(&self, py: Python<'py>, path: &str) -> PyResult<Bound<'py, PyAny>> {
        let p = pointer(path);
        let given = self.value()?;
        let value =
            match given.pointer(&p) {
                Some(v) => v.clone(),
                None => self.resolved_value()?.pointer(&p).cloned().ok_or_else(|| {
                    PyKeyError::new_err(format!("the model has no field `{path}`"))
                })?,
            };
        Ok(pythonize::pythonize(py, &value)?)
    }

    /// Sets the field at `path` (a JSON pointer or a dotted path) to `value`. A field the
    /// model leaves at its default is set on the resolved model; a new key may be added to an
    /// existing table. The model is parsed again: a value that does not fit raises
    /// `ModelError` naming the field, and the model is left unchanged.
    fn set(&mut self, path: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let p = pointer(path);
        let new: Value =
            pythonize::depythonize(value).map_err(|e| PyValueError::new_err(e.to_string()))?;
        let mut model = self.value()?;
        if model.pointer(&p).is_none() && self.resolved_value()?.pointer(&p).is_some() {
            model = self.resolved_value()?;
        }
        if let Some(field) = model.pointer_mut(&p) {
            *field = new;
        } else {
            let (parent, key) = p.rsplit_once('/').unwrap_or(("", &p));
            let key = key.replace("~1", "/").replace("~0", "~");
            match model.pointer_mut(parent).and_then(Value::as_object_mut) {
                Some(table) => {
                    table.insert(key, new);
                }
                None => {
                    return Err(PyKeyError::new_err(format!(
                        "the model has no field `{path}`"
                    )))
                }
            }
        }
        *self = Self::from_value(&self.edited_name(), &model)?;
        Ok(())
    }

    fn __getitem__<'py>(&self, py: Python<'py>, path: &str) -> PyResult<Bound<'py, PyAny>> {
        self.get(py, path)
    }

    fn __setitem__(&mut self, path: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        self.set(path, value)
    }

    /// A copy (set fields on it without changing this model).
    fn copy(&self) -> Self {
        self.clone()
    }

    fn __copy__(&self) -> Self {
        self.clone()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Self {
        self.clone()
    }

    /// Builds the model without running it: raises `ModelError` naming the file, line,
    /// column and field of the first error.
    fn validate(&self) -> PyResult<()> {
        self.loaded.build().map(|_| ()).map_err(to_py)
    }

    /// The channels the built model records, as `(name, unit)` pairs.
    fn channels(&self) -> PyResult<Vec<(String, String)>> {
        let model = self.loaded.build().map_err(to_py)?;
        Ok(model
            .channels()
            .into_iter()
            .map(|(n, u)| (n, u.to_string()))
            .collect())
    }

    /// Simulates the model (the GIL released; Ctrl-C stops the run and raises
    /// `KeyboardInterrupt`) and returns its `Result`, the channels `output.channels` names
    /// (all if none).
    fn run(&self, py: Python<'_>) -> PyResult<RunResult> {
        let resolved = self.loaded.resolved().map_err(to_py)?;
        let started = Instant::now();
        let run = interruptible(py, |stop| {
            self.loaded.run_with(&mut |_time| {
                if stop.load(Ordering::Relaxed) {
                    Control::Stop("interrupted from Python".to_string())
                } else {
                    Control::Continue
                }
            })
        })?
        .map_err(to_py)?;
        let wall = started.elapsed().as_secs_f64();
        let provenance = Provenance::of(&self.loaded.source.name, resolved, &run, wall);
        RunResult::new(py, run, provenance)
    }

    /// The modes of the model linearised at time `at` (s; ≤ 0: the consistent initial point,
    /// else the state and element modes a run reaches at `at`): a dict `{"time", "modes"}`,
    /// each mode `{"kind"` (`rigid`, `oscillatory`, `real`), `"eigenvalue"` (re, im; 1/s),
    /// `"natural_frequency"`, `"damped_frequency"` (Hz), `"damping_ratio"`, `"shape"`,
    /// `"kinetic_energy"`, `"strain_energy"}` (shares per body and element); rigid modes
    /// first, then by natural frequency. Modes below `rigid_below` Hz count as rigid.
    #[pyo3(signature = (at = 0.0, rigid_below = 1e-3))]
    fn modes<'py>(
        &self,
        py: Python<'py>,
        at: f64,
        rigid_below: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        crate::analysis::modes(py, &self.loaded, at, rigid_below)
    }

    /// The frequency response at time `at` (s) from the element input `input` (an applied
    /// load's or motor's reference, e.g. `drive.tau`) to the channel `output`, at
    /// `frequencies` (Hz): a dict `{"input", "output"` ((name, unit) each), `"frequency"`
    /// (Hz), `"magnitude"` (output unit per input unit), `"phase"` (degrees, unwrapped)`}`.
    #[pyo3(signature = (input, output, frequencies, at = 0.0))]
    fn bode<'py>(
        &self,
        py: Python<'py>,
        input: &str,
        output: &str,
        frequencies: Vec<f64>,
        at: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        crate::analysis::bode(py, &self.loaded, input, output, &frequencies, at)
    }

    /// The Campbell diagram along the model's run: the modes at the times the channel
    /// `channel` (e.g. `chassis.vx`) reaches each of `speeds` (in the order the run reaches
    /// them), every mesh's excitation orders (`<mesh>.mesh`, `<wheel>.order1/2`) and their
    /// crossings with the modes damped less than `max_damping`: a dict `{"channel"` ((name,
    /// unit)), `"speeds"`, `"times"`, `"modes"` (per point: `{"frequency"` (Hz), `"damping"`,
    /// `"lives_in"}`), `"orders"` ((name, Hz per point)), `"crossings"` (`{"mode", "order",
    /// "speed", "frequency", "damping"}`)`}`. Modes and orders above `max_frequency` Hz are
    /// left out.
    #[pyo3(signature = (channel, speeds, max_frequency = 200.0, max_damping = 0.3, rigid_below = 1e-3))]
    fn campbell<'py>(
        &self,
        py: Python<'py>,
        channel: String,
        speeds: Vec<f64>,
        max_frequency: f64,
        max_damping: f64,
        rigid_below: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let options = gearsim::analysis::CampbellOptions {
            channel,
            speeds,
            max_frequency,
            max_damping,
            modal: planar_mech::linear::ModalOptions { rigid_below },
        };
        crate::analysis::campbell(py, &self.loaded, &options)
    }

    /// Writes the model as a JSON model file (the fields as `to_dict` gives them).
    fn save(&self, path: PathBuf) -> PyResult<()> {
        if Format::of(&path) != Some(Format::Json) {
            return Err(PyValueError::new_err(format!(
                "{}: a model is saved as JSON: give a `.json` name",
                path.display()
            )));
        }
        let text = serde_json::to_string_pretty(&self.value()?)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        std::fs::write(&path, text + "\n").map_err(|source| {
            to_py(gearsim::GearsimError::Write {
                file: path.clone(),
                source,
            })
        })
    }

    fn __repr__(&self) -> String {
        let m = &self.loaded.model;
        format!(
            "<gear_dynamics.Model {}: {} bodies, {} elements, {} components, {} s>",
            self.loaded.source.name,
            m.bodies.len(),
            m.elements.len(),
            m.components.len(),
            m.simulation.end_time
        )
    }
}
