//! One FMU instance: the model file, its variables, the parameter and input values and the
//! system at the current communication point, in safe Rust (the C layer is
//! [`crate::exports`]).

use std::path::Path;

use gearsim::fmu::{guid, with_parameters, Interface, VariableKind, MODEL_RESOURCE};
use gearsim::model::LoadedModel;
use gearsim::source::Format;
use planar_mech::{OperatingPoint, SimulationOptions};

use crate::logger::Logger;
use crate::types::Status;

/// Where the instance is in the FMI 2.0 Co-Simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// After `fmi2Instantiate` or `fmi2Reset`: parameters may be set.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    Initialization,
    /// Stepping (`fmi2DoStep`).
    StepMode,
    /// After `fmi2Terminate`.
    Terminated,
}

/// What `fmi2GetFMUstate` saves: the system (state and every element's mode, inputs
/// included) and every variable's value.
#[derive(Debug, Clone)]
pub struct Snapshot {
    point: OperatingPoint,
    values: Vec<f64>,
    phase: Phase,
}

/// An FMU instance.
#[derive(Debug)]
pub struct Instance {
    /// The importer's logger.
    pub logger: Logger,
    text: String,
    interface: Interface,
    options: SimulationOptions,
    current: Snapshot,
}

/// The largest mismatch between the importer's `currentCommunicationPoint` and the
/// instance's time, relative to max(1, t).
const TIME_TOLERANCE: f64 = 1e-9;

impl Instance {
    /// The instance of the FMU whose `resources/` folder is `resources`, checked against the
    /// model description's `guid`.
    pub fn new(logger: Logger, resources: &Path, expected_guid: &str) -> Result<Self, String> {
        let file = resources.join(MODEL_RESOURCE);
        let text = std::fs::read_to_string(&file)
            .map_err(|e| format!("cannot read {}: {e}", file.display()))?;
        if guid(&text) != expected_guid {
            return Err(format!(
                "the GUID {expected_guid} is not that of {} ({}): the FMU's files do not belong \
                 together",
                file.display(),
                guid(&text)
            ));
        }
        let loaded = LoadedModel::from_text(MODEL_RESOURCE, &text, Format::Json)
            .map_err(|e| e.to_string())?;
        let interface = Interface::of(&loaded).map_err(|e| e.to_string())?;
        let options = loaded.model.simulation.resolve();
        let model = loaded.build().map_err(|e| e.to_string())?;
        let values = interface
            .variables
            .iter()
            .map(|v| v.start.unwrap_or(0.0))
            .collect();
        Ok(Self {
            logger,
            text,
            interface,
            options,
            current: Snapshot {
                point: OperatingPoint::initial(model),
                values,
                phase: Phase::Instantiated,
            },
        })
    }

    /// The phase.
    pub fn phase(&self) -> Phase {
        self.current.phase
    }

    /// Moves to `phase`.
    pub fn set_phase(&mut self, phase: Phase) {
        self.current.phase = phase;
    }

    /// `fmi2Reset`: the start values and the initial point again.
    pub fn reset(&mut self) -> Status {
        let starts: Vec<f64> = self
            .interface
            .variables
            .iter()
            .map(|v| v.start.unwrap_or(0.0))
            .collect();
        self.current.values = starts;
        match self.rebuild() {
            Ok(()) => {
                self.current.phase = Phase::Instantiated;
                Status::Ok
            }
            Err(message) => self.logger.error(&message),
        }
    }

    /// `fmi2SetupExperiment`: a tolerance, if given, replaces the model file's rtol; the
    /// model starts at t = 0.
    pub fn setup(&mut self, tolerance: Option<f64>, start: f64) -> Status {
        if start != 0.0 {
            return self.logger.error(&format!(
                "startTime = {start} s: the model starts at t = 0 (its initial state)"
            ));
        }
        if let Some(rtol) = tolerance {
            let options = SimulationOptions {
                rtol,
                ..self.options.clone()
            };
            if let Err(e) = options.validate() {
                return self.logger.error(&format!("tolerance: {e}"));
            }
            self.options = options;
        }
        Status::Ok
    }

    /// The model rebuilt with the current parameter values, its initial point with the
    /// current inputs.
    fn rebuild(&mut self) -> Result<(), String> {
        let values = &self.current.values;
        let parameters: Vec<(&str, f64)> = self
            .interface
            .variables
            .iter()
            .zip(values)
            .filter_map(|(v, &x)| match &v.kind {
                VariableKind::Parameter(field) => Some((field.as_str(), x)),
                _ => None,
            })
            .collect();
        let (_, model) =
            with_parameters(MODEL_RESOURCE, &self.text, &parameters).map_err(|e| e.to_string())?;
        let mut point = OperatingPoint::initial(model);
        for (v, &x) in self.interface.variables.iter().zip(values) {
            if let VariableKind::Input(k) = v.kind {
                point.set_input(k, x);
            }
        }
        self.current.point = point;
        Ok(())
    }

    /// `fmi2GetReal`: the values at value references `vrs` into `out`.
    pub fn get(&self, vrs: &[u32], out: &mut [f64]) -> Status {
        let mut channels: Option<Vec<f64>> = None;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let Some(v) = self.interface.variables.get(*vr as usize) else {
                return self
                    .logger
                    .error(&format!("no variable has value reference {vr}"));
            };
            *slot = match v.kind {
                VariableKind::Output(k) => {
                    channels.get_or_insert_with(|| self.current.point.channel_values())[k]
                }
                _ => self.current.values[*vr as usize],
            };
        }
        Status::Ok
    }

    /// `fmi2SetReal`: inputs at any time; parameters before `fmi2ExitInitializationMode`,
    /// each rebuilding the model — a value the model refuses is `fmi2Error`, logged with
    /// the parameter's name and the model file's message, and the old value stays.
    pub fn set(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        for (&vr, &x) in vrs.iter().zip(values) {
            let Some(v) = self.interface.variables.get(vr as usize) else {
                return self
                    .logger
                    .error(&format!("no variable has value reference {vr}"));
            };
            let name = v.name.clone();
            match v.kind {
                VariableKind::Input(k) => {
                    if !x.is_finite() {
                        return self
                            .logger
                            .error(&format!("input `{name}` = {x}: not a finite number"));
                    }
                    self.current.values[vr as usize] = x;
                    self.current.point.set_input(k, x);
                }
                VariableKind::Output(_) => {
                    return self
                        .logger
                        .error(&format!("`{name}` is an output: it cannot be set"));
                }
                VariableKind::Parameter(_) => {
                    if !matches!(
                        self.current.phase,
                        Phase::Instantiated | Phase::Initialization
                    ) {
                        return self.logger.error(&format!(
                            "parameter `{name}` is fixed after initialisation (set it before \
                             fmi2ExitInitializationMode)"
                        ));
                    }
                    let old = self.current.values[vr as usize];
                    self.current.values[vr as usize] = x;
                    if let Err(message) = self.rebuild() {
                        self.current.values[vr as usize] = old;
                        return self
                            .logger
                            .error(&format!("parameter `{name}` = {x} refused: {message}"));
                    }
                }
            }
        }
        Status::Ok
    }

    /// `fmi2DoStep`: from `time` (which must be the instance's) to `time + step`, events
    /// inside the step included; on a failure the instance stays at `time`.
    pub fn step(&mut self, time: f64, step: f64) -> Status {
        let at = self.current.point.time();
        if (time - at).abs() > TIME_TOLERANCE * at.abs().max(1.0) {
            return self.logger.error(&format!(
                "fmi2DoStep from t = {time} s, but the FMU is at t = {at} s (roll back with \
                 fmi2SetFMUstate)"
            ));
        }
        if !(step > 0.0 && step.is_finite()) {
            return self.logger.error(&format!(
                "communicationStepSize = {step} s: must be positive"
            ));
        }
        let options = SimulationOptions {
            output_interval: step,
            ..self.options.clone()
        };
        match self.current.point.advance(time + step, &options) {
            Ok(run) => {
                if self.logger.debug {
                    for e in &run.events {
                        let message = format!("t = {:.9} s: {} → {}", e.time, e.element, e.mode);
                        self.logger.log(Status::Ok, "logEvents", &message);
                    }
                }
                Status::Ok
            }
            Err(e) => self.logger.error(&format!(
                "fmi2DoStep from t = {time} s by {step} s failed: {e}"
            )),
        }
    }

    /// The time of the current communication point, s.
    pub fn time(&self) -> f64 {
        self.current.point.time()
    }

    /// `fmi2GetFMUstate`: a copy of the instance's state.
    pub fn snapshot(&self) -> Snapshot {
        self.current.clone()
    }

    /// `fmi2SetFMUstate`: back to a saved state.
    pub fn restore(&mut self, snapshot: &Snapshot) {
        self.current = snapshot.clone();
    }
}
