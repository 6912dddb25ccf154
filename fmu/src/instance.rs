//! One FMU instance: the model file, its variables, the parameter and input values, and the
//! model — before the first step its initial point, from then on its co-simulation, whose
//! integrator lives from one `fmi2DoStep` to the next — in safe Rust (the C layer is
//! [`crate::exports`]).

use std::path::Path;

use gearsim::fmu::{guid, with_parameters, Interface, VariableKind, MODEL_RESOURCE};
use gearsim::model::LoadedModel;
use gearsim::source::Format;
use planar_mech::{CoSimulation, Model, OperatingPoint, SavedState, SimulationOptions, END_TIME};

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

/// The model built with the parameter values and its initial point (for the outputs at
/// t = 0).
#[derive(Debug, Clone)]
struct Initial {
    model: Model,
    point: OperatingPoint,
}

/// The model of an instance.
#[derive(Debug)]
enum Stage {
    /// Before the first step.
    Ready(Box<Initial>),
    /// From the first step on.
    Running(CoSimulation),
}

/// What `fmi2GetFMUstate` saves: every variable's value, the phase, and the initial point
/// or the co-simulation's saved state (integrator, system with every element's mode,
/// inputs).
#[derive(Debug)]
pub struct Snapshot {
    values: Vec<f64>,
    phase: Phase,
    stage: SavedStage,
}

#[derive(Debug)]
enum SavedStage {
    Ready(Box<Initial>),
    Running(SavedState),
}

/// An FMU instance.
#[derive(Debug)]
pub struct Instance {
    /// The importer's logger.
    pub logger: Logger,
    text: String,
    interface: Interface,
    options: SimulationOptions,
    /// `fmi2SetupExperiment`'s stop time, if defined, s.
    stop_time: Option<f64>,
    values: Vec<f64>,
    phase: Phase,
    stage: Stage,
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
            stop_time: None,
            values,
            phase: Phase::Instantiated,
            stage: Stage::Ready(Box::new(Initial {
                point: OperatingPoint::initial(model.clone()),
                model,
            })),
        })
    }

    /// The phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// Moves to `phase`.
    pub fn set_phase(&mut self, phase: Phase) {
        self.phase = phase;
    }

    /// `fmi2Reset`: the start values and the initial point again.
    pub fn reset(&mut self) -> Status {
        self.values = self
            .interface
            .variables
            .iter()
            .map(|v| v.start.unwrap_or(0.0))
            .collect();
        match self.rebuild() {
            Ok(()) => {
                self.phase = Phase::Instantiated;
                Status::Ok
            }
            Err(message) => self.logger.error(&message),
        }
    }

    /// `fmi2SetupExperiment`: a tolerance, if given, replaces the model file's rtol; the
    /// model starts at t = 0; a stop time, if given, is where the integrator stops exactly
    /// (as `gearsim run` does at its end time) and no step may go beyond.
    pub fn setup(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        if start != 0.0 {
            return self.logger.error(&format!(
                "startTime = {start} s: the model starts at t = 0 (its initial state)"
            ));
        }
        let mut options = self.options.clone();
        if let Some(rtol) = tolerance {
            options.rtol = rtol;
        }
        options.end_time = stop.unwrap_or(END_TIME.max);
        if let Err(e) = options.validate() {
            return self.logger.error(&format!("fmi2SetupExperiment: {e}"));
        }
        self.options = options;
        self.stop_time = stop;
        Status::Ok
    }

    /// The model rebuilt with the current parameter values, its initial point with the
    /// current inputs.
    fn rebuild(&mut self) -> Result<(), String> {
        let parameters: Vec<(&str, f64)> = self
            .interface
            .variables
            .iter()
            .zip(&self.values)
            .filter_map(|(v, &x)| match &v.kind {
                VariableKind::Parameter(field) => Some((field.as_str(), x)),
                _ => None,
            })
            .collect();
        let (_, model) =
            with_parameters(MODEL_RESOURCE, &self.text, &parameters).map_err(|e| e.to_string())?;
        let mut point = OperatingPoint::initial(model.clone());
        for (k, x) in self.inputs() {
            point.set_input(k, x);
        }
        self.stage = Stage::Ready(Box::new(Initial { model, point }));
        Ok(())
    }

    /// The inputs (number, value).
    fn inputs(&self) -> Vec<(usize, f64)> {
        self.interface
            .variables
            .iter()
            .zip(&self.values)
            .filter_map(|(v, &x)| match v.kind {
                VariableKind::Input(k) => Some((k, x)),
                _ => None,
            })
            .collect()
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
                VariableKind::Output(k) => match &self.stage {
                    Stage::Ready(initial) => {
                        channels.get_or_insert_with(|| initial.point.channel_values())[k]
                    }
                    Stage::Running(c) => c.outputs()[k],
                },
                _ => self.values[*vr as usize],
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
                    self.values[vr as usize] = x;
                    let events = match &mut self.stage {
                        Stage::Ready(initial) => {
                            initial.point.set_input(k, x);
                            Ok(vec![])
                        }
                        Stage::Running(c) => c.set_input(k, x),
                    };
                    match events {
                        Ok(events) => self.log_events(&events),
                        Err(e) => {
                            return self
                                .logger
                                .error(&format!("input `{name}` = {x} refused: {e}"))
                        }
                    }
                }
                VariableKind::Output(_) => {
                    return self
                        .logger
                        .error(&format!("`{name}` is an output: it cannot be set"));
                }
                VariableKind::Parameter(_) => {
                    if !matches!(self.phase, Phase::Instantiated | Phase::Initialization) {
                        return self.logger.error(&format!(
                            "parameter `{name}` is fixed after initialisation (set it before \
                             fmi2ExitInitializationMode)"
                        ));
                    }
                    let old = self.values[vr as usize];
                    self.values[vr as usize] = x;
                    if let Err(message) = self.rebuild() {
                        self.values[vr as usize] = old;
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
    /// inside the step included. The first step starts the co-simulation; its integrator
    /// goes on from step to step, restarted only where an input changed, so with the same
    /// inputs the outputs at the communication points are those of `gearsim run` with its
    /// output grid on them. After a failed step the instance fails further steps until
    /// `fmi2SetFMUstate` or `fmi2Reset`.
    pub fn step(&mut self, time: f64, step: f64) -> Status {
        let at = self.time();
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
        let to = match self.stop_time {
            // The importer's last step lands on the stop time up to its round-off.
            Some(stop) if (time + step - stop).abs() <= TIME_TOLERANCE * stop.max(1.0) => stop,
            _ => time + step,
        };
        let result = self
            .running()
            .and_then(|c| c.step_to(to).map_err(|e| e.to_string()));
        match result {
            Ok(events) => {
                self.log_events(&events);
                Status::Ok
            }
            Err(e) => self.logger.error(&format!(
                "fmi2DoStep from t = {time} s by {step} s failed: {e}"
            )),
        }
    }

    /// The co-simulation, started from the initial point with the inputs set so far.
    fn running(&mut self) -> Result<&mut CoSimulation, String> {
        if let Stage::Ready(initial) = &self.stage {
            let mut c = CoSimulation::start(initial.model.clone(), &self.options)
                .map_err(|e| e.to_string())?;
            for (k, x) in self.inputs() {
                let events = c.set_input(k, x).map_err(|e| e.to_string())?;
                self.log_events(&events);
            }
            self.stage = Stage::Running(c);
        }
        match &mut self.stage {
            Stage::Running(c) => Ok(c),
            Stage::Ready(_) => unreachable!("started above"),
        }
    }

    /// Logs located events (with logging on).
    fn log_events(&self, events: &[planar_mech::Event]) {
        if self.logger.debug {
            for e in events {
                let message = format!("t = {:.9} s: {} → {}", e.time, e.element, e.mode);
                self.logger.log(Status::Ok, "logEvents", &message);
            }
        }
    }

    /// The time of the current communication point, s.
    pub fn time(&self) -> f64 {
        match &self.stage {
            Stage::Ready(_) => 0.0,
            Stage::Running(c) => c.time(),
        }
    }

    /// `fmi2GetFMUstate`: the instance's state.
    pub fn snapshot(&mut self) -> Result<Snapshot, String> {
        let stage = match &mut self.stage {
            Stage::Ready(initial) => SavedStage::Ready(initial.clone()),
            Stage::Running(c) => SavedStage::Running(c.save().map_err(|e| e.to_string())?),
        };
        Ok(Snapshot {
            values: self.values.clone(),
            phase: self.phase,
            stage,
        })
    }

    /// `fmi2SetFMUstate`: back to a saved state.
    pub fn restore(&mut self, snapshot: &Snapshot) -> Result<(), String> {
        match (&snapshot.stage, &mut self.stage) {
            (SavedStage::Ready(initial), stage) => *stage = Stage::Ready(initial.clone()),
            (SavedStage::Running(saved), Stage::Running(c)) => {
                c.restore(saved).map_err(|e| e.to_string())?
            }
            (SavedStage::Running(_), Stage::Ready(_)) => {
                return Err("the state was saved before an fmi2Reset".into())
            }
        }
        self.values = snapshot.values.clone();
        self.phase = snapshot.phase;
        Ok(())
    }
}
