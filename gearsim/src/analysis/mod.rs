//! Linear analysis of model files ([`planar_mech::linear`]): the modes at an operating point,
//! a Campbell diagram of the modes along a run ([`campbell()`]), and Bode responses; tables
//! ([`tables`]) and figures ([`figures`]) of each.
//!
//! ```
//! use gearsim::analysis;
//! use gearsim::model::LoadedModel;
//! use gearsim::source::Format;
//! use planar_mech::linear::ModalOptions;
//!
//! // A flywheel of 0.5 kg·m² on a torsion spring of 2 kN·m/rad: ω_n = √(k/J) = 63.2 rad/s.
//! let text = r#"{
//!   "bodies": [{"name": "flywheel", "mass": 0.0, "inertia": 0.5, "parent": "housing",
//!               "joint": {"joint": "revolute", "offset": [0.0, 0.0]}}],
//!   "elements": [{"element": "rotational_spring_damper", "name": "spring", "a": "flywheel",
//!                 "b": "housing", "stiffness": 2000.0, "damping": 0.0}],
//!   "simulation": {"end_time": 1.0}
//! }"#;
//! let model = LoadedModel::from_text("flywheel.json", text, Format::Json)?;
//! let modes = analysis::modes(&model, 0.0, &ModalOptions::default())?;
//! let f = modes.oscillatory().next().unwrap().natural_frequency;
//! assert!((f - 2000f64.sqrt() / 0.5f64.sqrt() / std::f64::consts::TAU).abs() < 1e-9);
//! # Ok::<(), gearsim::GearsimError>(())
//! ```

pub mod campbell;
pub mod figures;
pub mod tables;

use planar_mech::linear::{FrequencyResponse, ModalOptions, Modes};
use planar_mech::{operating_points, OperatingPoint};

use crate::error::GearsimError;
use crate::model::LoadedModel;

pub use campbell::{campbell, Campbell, CampbellMode, CampbellOptions, Crossing};

/// The model's operating point at time `at` (s): the consistent initial point for `at` ≤ 0,
/// else the state and element modes a run of the model reaches at `at`.
pub fn operating_point(model: &LoadedModel, at: f64) -> Result<OperatingPoint, GearsimError> {
    let built = model.build()?;
    if !at.is_finite() {
        return Err(planar_mech::LinearError::InvalidOption {
            field: "at",
            value: at,
            requirement: "a finite time (s)",
        }
        .into());
    }
    if at <= 0.0 {
        return Ok(OperatingPoint::initial(built));
    }
    let mut options = model.model.simulation.resolve();
    options.end_time = at;
    options.output_interval = options.output_interval.max(at / 1000.0);
    let (_, mut points) = operating_points(built, &options, &[at])
        .map_err(|e| GearsimError::Simulation(e.to_string()))?;
    points
        .pop()
        .ok_or_else(|| GearsimError::Simulation(format!("no operating point at t = {at} s")))
}

/// The modes of the model at time `at` (s).
pub fn modes(model: &LoadedModel, at: f64, options: &ModalOptions) -> Result<Modes, GearsimError> {
    Ok(operating_point(model, at)?.modes(options)?)
}

/// The frequency response at time `at` (s) from `input` (an element input such as
/// `main_motor.tau_ref`) to the channel `output`, at `frequencies` (Hz).
pub fn bode(
    model: &LoadedModel,
    at: f64,
    input: &str,
    output: &str,
    frequencies: &[f64],
) -> Result<FrequencyResponse, GearsimError> {
    let linear = operating_point(model, at)?.linearise(&[input], &[output])?;
    Ok(linear.frequency_response(input, output, frequencies)?)
}
