//! The `simulation` section of a model file: the end time and overrides of any other
//! [`SimulationOptions`] field.

use planar_mech::{Method, SimulationOptions};
use serde::{Deserialize, Serialize};

/// The simulated time and overrides of the [`SimulationOptions`] defaults; absent fields keep
/// the default (output every 1 ms, rtol 1e-6, atol 1e-9, BDF, …). A misspelt or unknown
/// field is an error.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationSpec {
    /// Simulated time from t = 0, s.
    pub end_time: f64,
    /// Interval of the output grid, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub output_interval: Option<f64>,
    /// Relative tolerance.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rtol: Option<f64>,
    /// Absolute tolerance (all states).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub atol: Option<f64>,
    /// Integration method: `bdf`, `esdirk34` or `tr_bdf2`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub method: Option<Method>,
    /// Maximum number of internal steps.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_steps: Option<usize>,
    /// First step size, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial_step: Option<f64>,
    /// Chattering limit: more than this many events of one element ...
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub chatter_events: Option<usize>,
    /// ... within this window (s) stops the run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub chatter_window: Option<f64>,
}

impl SimulationSpec {
    /// Runs to `end_time` with the default options.
    pub fn until(end_time: f64) -> Self {
        Self::from_options(&SimulationOptions {
            end_time,
            ..SimulationOptions::default()
        })
    }

    /// Every field given: the options as they are.
    pub fn from_options(o: &SimulationOptions) -> Self {
        Self {
            end_time: o.end_time,
            output_interval: Some(o.output_interval),
            rtol: Some(o.rtol),
            atol: Some(o.atol),
            method: Some(o.method),
            max_steps: Some(o.max_steps),
            initial_step: Some(o.initial_step),
            chatter_events: Some(o.chatter_events),
            chatter_window: Some(o.chatter_window),
        }
    }

    /// The simulation options: the defaults with these overrides.
    pub fn resolve(&self) -> SimulationOptions {
        let d = SimulationOptions::default();
        SimulationOptions {
            end_time: self.end_time,
            output_interval: self.output_interval.unwrap_or(d.output_interval),
            rtol: self.rtol.unwrap_or(d.rtol),
            atol: self.atol.unwrap_or(d.atol),
            method: self.method.unwrap_or(d.method),
            max_steps: self.max_steps.unwrap_or(d.max_steps),
            initial_step: self.initial_step.unwrap_or(d.initial_step),
            chatter_events: self.chatter_events.unwrap_or(d.chatter_events),
            chatter_window: self.chatter_window.unwrap_or(d.chatter_window),
            linear_solver: d.linear_solver,
        }
    }
}
