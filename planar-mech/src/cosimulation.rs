//! A co-simulation of a model: the integrator kept alive from one communication point to the
//! next, so that a master stepping it (an FMU importer, a controller in the loop) gets the
//! trajectory of one uninterrupted run — the same steps, events and round-off as
//! [`crate::simulate`] with its output grid on the communication points — for as long as it
//! leaves the inputs alone. An input that changes restarts the integrator at the
//! communication point, as a signal breakpoint does.
//!
//! diffsol's integrator borrows its problem, and the problem the system; a value that lives
//! between the master's calls cannot hold both. The integrator therefore runs on a worker
//! thread of the co-simulation, which owns problem, integrator and system, and takes the
//! master's calls as commands over a channel. Saved states stay on that thread too; a
//! [`SavedState`] is the master's handle to one.

use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::thread::JoinHandle;

use diffsol::{OdeEquations, OdeSolverMethod, OdeSolverStopReason, Vector};

use crate::equations::HostVector;
use crate::error::SimulationError;
use crate::model::Model;
use crate::run::Event;
use crate::simulation::{
    failure, handle_root, restart, start, take_step, time_resolution, with_solver, Recorder,
    SimulationOptions, SolverLoop,
};
use crate::system::Dynamics;

/// A model under co-simulation from t = 0: step it from communication point to
/// communication point with [`CoSimulation::step_to`], set its inputs between steps, read its
/// channels at the point reached, save and restore its state.
///
/// The options' end time is the stop time of the experiment: the integrator stops exactly
/// there, as a run does at its end, and no step goes beyond it. Their output interval is not
/// used (the master's steps are the output points).
#[derive(Debug)]
pub struct CoSimulation {
    commands: Sender<Command>,
    replies: Receiver<Result<Reply, SimulationError>>,
    worker: Option<JoinHandle<()>>,
    /// Which co-simulation this is (saved states belong to one).
    id: u64,
    next_state: u64,
    time: f64,
    /// The stop time of the experiment, s.
    end: f64,
    outputs: Vec<f64>,
    channels: Vec<(String, &'static str)>,
    inputs: Vec<(String, &'static str)>,
}

/// The master's handle to a state saved by [`CoSimulation::save`]; dropping it frees the
/// state.
#[derive(Debug)]
pub struct SavedState {
    owner: u64,
    id: u64,
    time: f64,
    outputs: Vec<f64>,
    free: Sender<Command>,
}

impl SavedState {
    /// The time of the saved state, s.
    pub fn time(&self) -> f64 {
        self.time
    }
}

impl Drop for SavedState {
    fn drop(&mut self) {
        // A co-simulation that has ended has freed its states already.
        let _ = self.free.send(Command::Free { id: self.id });
    }
}

/// What the master asks of the worker.
#[derive(Debug)]
enum Command {
    Step { to: f64 },
    SetInput { input: usize, value: f64 },
    Save { id: u64 },
    Restore { id: u64 },
    Free { id: u64 },
}

/// The worker's answer: the channel values at the communication point and the events since
/// the last answer.
#[derive(Debug)]
struct Reply {
    outputs: Vec<f64>,
    events: Vec<Event>,
}

/// Numbers the co-simulations of a process.
static NEXT_ID: AtomicU64 = AtomicU64::new(0);

impl CoSimulation {
    /// Starts the co-simulation of `model` at t = 0 with `options` (its end time the stop
    /// time of the experiment), the initial modes made consistent as a run's are. Fails when
    /// the options or the model's start are invalid.
    pub fn start(model: Model, options: &SimulationOptions) -> Result<Self, SimulationError> {
        options.validate()?;
        let system = Dynamics::new(model);
        let channels = system.model().channels();
        let inputs = system.inputs();
        let (commands, orders) = channel();
        let (answers, replies) = channel();
        let worker_options = options.clone();
        let worker = std::thread::Builder::new()
            .name("co-simulation".into())
            .spawn(move || work(system, &worker_options, orders, answers))
            .map_err(|e| SimulationError::Stopped {
                time: 0.0,
                reason: format!("cannot start the co-simulation's worker thread: {e}"),
            })?;
        let mut cosimulation = Self {
            commands,
            replies,
            worker: Some(worker),
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
            next_state: 0,
            time: 0.0,
            end: options.end_time,
            outputs: vec![],
            channels,
            inputs,
        };
        cosimulation.outputs = cosimulation.answer()?.outputs;
        Ok(cosimulation)
    }

    /// The time of the communication point reached, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The model's channels (name, unit), in the order of [`CoSimulation::outputs`].
    pub fn channels(&self) -> &[(String, &'static str)] {
        &self.channels
    }

    /// Every channel's value at the communication point reached.
    pub fn outputs(&self) -> &[f64] {
        &self.outputs
    }

    /// The model's inputs (name, unit), numbered for [`CoSimulation::set_input`]: offsets
    /// added to their elements' signals, 0 at the start.
    pub fn inputs(&self) -> &[(String, &'static str)] {
        &self.inputs
    }

    /// Sets input `input` to `value` from the communication point reached on. A value other
    /// than the input's present one restarts the integrator there with modes made consistent
    /// (a stuck element may break loose: those are the returned events); the same value
    /// changes nothing.
    pub fn set_input(&mut self, input: usize, value: f64) -> Result<Vec<Event>, SimulationError> {
        if input >= self.inputs.len() {
            return Err(SimulationError::InvalidOption {
                field: "input",
                value: input as f64,
                requirement: "the number of one of the model's inputs",
            });
        }
        if !value.is_finite() {
            return Err(SimulationError::InvalidOption {
                field: "input",
                value,
                requirement: "finite",
            });
        }
        self.send(Command::SetInput { input, value })?;
        let reply = self.answer()?;
        self.outputs = reply.outputs;
        Ok(reply.events)
    }

    /// Integrates from the communication point reached to `to` (s), events inside the step
    /// included, and returns those events. After a failure the co-simulation fails every
    /// further step until a saved state is restored; a refused `to` (not after the point
    /// reached, beyond the stop time) changes nothing.
    pub fn step_to(&mut self, to: f64) -> Result<Vec<Event>, SimulationError> {
        if !(to.is_finite() && to > self.time) {
            return Err(SimulationError::InvalidOption {
                field: "to",
                value: to,
                requirement: "finite and later than the communication point reached",
            });
        }
        if to > self.end + time_resolution(self.end) {
            return Err(SimulationError::InvalidOption {
                field: "to",
                value: to,
                requirement: "at most the stop time of the experiment",
            });
        }
        self.send(Command::Step { to })?;
        let reply = self.answer()?;
        self.time = to;
        self.outputs = reply.outputs;
        Ok(reply.events)
    }

    /// Saves the state at the communication point reached: integrator (its history, step
    /// size and order), system (every element's mode) and inputs. Restoring it and repeating
    /// the master's calls repeats their results bit for bit.
    pub fn save(&mut self) -> Result<SavedState, SimulationError> {
        let id = self.next_state;
        self.next_state += 1;
        self.send(Command::Save { id })?;
        self.answer()?;
        Ok(SavedState {
            owner: self.id,
            id,
            time: self.time,
            outputs: self.outputs.clone(),
            free: self.commands.clone(),
        })
    }

    /// Goes back (or forward) to a state saved by this co-simulation.
    pub fn restore(&mut self, state: &SavedState) -> Result<(), SimulationError> {
        if state.owner != self.id {
            return Err(SimulationError::Stopped {
                time: self.time,
                reason: "the saved state belongs to another co-simulation".into(),
            });
        }
        self.send(Command::Restore { id: state.id })?;
        self.answer()?;
        self.time = state.time;
        self.outputs = state.outputs.clone();
        Ok(())
    }

    fn send(&mut self, command: Command) -> Result<(), SimulationError> {
        if self.commands.send(command).is_err() {
            return Err(self.worker_ended());
        }
        Ok(())
    }

    fn answer(&mut self) -> Result<Reply, SimulationError> {
        match self.replies.recv() {
            Ok(reply) => reply,
            Err(_) => Err(self.worker_ended()),
        }
    }

    /// The error of a worker that has ended (it panicked: the panic's message).
    fn worker_ended(&mut self) -> SimulationError {
        let panic = self.worker.take().and_then(|w| w.join().err());
        let message = panic
            .as_ref()
            .and_then(|p| {
                p.downcast_ref::<String>()
                    .cloned()
                    .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
            })
            .unwrap_or_else(|| "it has ended".into());
        SimulationError::Stopped {
            time: self.time,
            reason: format!("the co-simulation's worker failed: {message}"),
        }
    }
}

impl Drop for CoSimulation {
    fn drop(&mut self) {
        // Closing the command channel ends the worker; saved states only hold a sender.
        let (closed, _) = channel();
        self.commands = closed;
        if let Some(worker) = self.worker.take() {
            let _ = worker.join();
        }
    }
}

/// The worker thread: the start of the run, then the session's loop on the integrator.
fn work(
    system: Dynamics,
    options: &SimulationOptions,
    orders: Receiver<Command>,
    answers: Sender<Result<Reply, SimulationError>>,
) {
    let system = RefCell::new(system);
    let mut x0 = system.borrow().initial_state();
    let end = options.end_time;
    // The recorder keeps the start's rows and the event log: the master takes the outputs.
    let started = start(&system, 0.0, &mut x0, options, None, 2).and_then(|recorder| {
        let mut stops = system.borrow().breakpoints(0.0, end);
        stops.reverse();
        let session = Session {
            recorder,
            options,
            stops,
            orders: &orders,
            answers: &answers,
        };
        with_solver(&system, 0.0, &x0, options, session)
    });
    if let Err(e) = started {
        let _ = answers.send(Err(e));
    }
}

/// What the integrator has not yet done at a communication point it stepped past: the
/// event it located beyond the point, or the restart at a breakpoint on or beyond it. A
/// further step does it first, exactly where the uninterrupted run does; an input change
/// drops it (the integrator goes back to the point and restarts there).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Pending {
    Nothing,
    Root(f64),
    Restart(f64),
}

/// The worker's loop: the integrator, the breakpoints ahead, the saved states.
struct Session<'s> {
    recorder: Recorder,
    options: &'s SimulationOptions,
    /// The signal breakpoints ahead, latest first.
    stops: Vec<f64>,
    orders: &'s Receiver<Command>,
    answers: &'s Sender<Result<Reply, SimulationError>>,
}

/// A saved state on the worker.
struct Saved<S> {
    solver: S,
    system: Dynamics,
    recorder: Recorder,
    stops: Vec<f64>,
    position: Position,
}

/// Where the worker's session is.
#[derive(Clone)]
struct Position {
    /// The communication point reached, s.
    at: f64,
    pending: Pending,
    /// The inputs' present values.
    inputs: Vec<f64>,
    /// Why the last step failed (further steps fail until a restore).
    failed: Option<SimulationError>,
}

impl SolverLoop for Session<'_> {
    type Output = ();

    fn run<'a, Eqn, S>(
        mut self,
        mut solver: S,
        system: &RefCell<Dynamics>,
    ) -> Result<(), SimulationError>
    where
        Eqn: OdeEquations<T = f64> + 'a,
        Eqn::V: HostVector,
        S: OdeSolverMethod<'a, Eqn> + Clone,
    {
        let mut position = Position {
            at: 0.0,
            pending: Pending::Nothing,
            inputs: vec![0.0; system.borrow().inputs().len()],
            failed: None,
        };
        self.aim(&mut solver, system)?;
        let first = self.reply(&solver, system, &position);
        let _ = self.answers.send(first);
        let mut saved: HashMap<u64, Saved<S>> = HashMap::new();
        while let Ok(command) = self.orders.recv() {
            let result = match command {
                Command::Step { to } => {
                    let stepped = self.step(&mut solver, system, &mut position, to);
                    if let Err(e) = &stepped {
                        position.failed.get_or_insert_with(|| e.clone());
                    }
                    stepped
                }
                Command::SetInput { input, value } => {
                    self.set_input(&mut solver, system, &mut position, input, value)
                }
                Command::Save { id } => {
                    // A checkpoint refreshes the Jacobian here, as the restore will: both
                    // continuations start from the same Newton matrix.
                    solver.checkpoint();
                    saved.insert(
                        id,
                        Saved {
                            solver: solver.clone(),
                            system: system.borrow().clone(),
                            recorder: self.recorder.clone(),
                            stops: self.stops.clone(),
                            position: position.clone(),
                        },
                    );
                    Ok(())
                }
                Command::Restore { id } => match saved.get(&id) {
                    Some(s) => {
                        solver = s.solver.clone();
                        solver.set_state(s.solver.state_clone());
                        *system.borrow_mut() = s.system.clone();
                        self.recorder = s.recorder.clone();
                        self.stops = s.stops.clone();
                        position = Position {
                            failed: None,
                            ..s.position.clone()
                        };
                        Ok(())
                    }
                    None => Err(SimulationError::Stopped {
                        time: position.at,
                        reason: "the saved state has been freed".into(),
                    }),
                },
                Command::Free { id } => {
                    saved.remove(&id);
                    continue;
                }
            };
            let reply = result.and_then(|()| self.reply(&solver, system, &position));
            if self.answers.send(reply).is_err() {
                break;
            }
        }
        Ok(())
    }
}

impl Session<'_> {
    /// Sets the integrator's stop time to the next breakpoint (or the end); a breakpoint
    /// within the time resolution of the present time is passed with a restart.
    fn aim<'a, Eqn, S>(
        &mut self,
        solver: &mut S,
        system: &RefCell<Dynamics>,
    ) -> Result<(), SimulationError>
    where
        Eqn: OdeEquations<T = f64> + 'a,
        Eqn::V: HostVector,
        S: OdeSolverMethod<'a, Eqn>,
    {
        let end = self.options.end_time;
        let t = solver.state().t;
        while let Some(&b) = self.stops.last() {
            if b - t > time_resolution(end) {
                break;
            }
            self.stops.pop();
            let y = solver.state().y.clone_as_vec();
            restart(solver, system, t, &y);
        }
        let stop = self.stops.last().copied().unwrap_or(end);
        if stop > t {
            solver
                .set_stop_time(stop)
                .map_err(|e| failure(system, &self.recorder.run.events, t, e.to_string()))?;
        }
        Ok(())
    }

    /// Steps from the communication point to `to`: first what is pending there, then until
    /// the integrator has passed `to` (it may step beyond it, as an uninterrupted run steps
    /// beyond an output point).
    fn step<'a, Eqn, S>(
        &mut self,
        solver: &mut S,
        system: &RefCell<Dynamics>,
        position: &mut Position,
        to: f64,
    ) -> Result<(), SimulationError>
    where
        Eqn: OdeEquations<T = f64> + 'a,
        Eqn::V: HostVector,
        S: OdeSolverMethod<'a, Eqn>,
    {
        if let Some(e) = &position.failed {
            return Err(e.clone());
        }
        let to = to.min(self.options.end_time);
        // The uninterrupted run samples every output point before an event (up to a
        // breakpoint) from the step that found it, and only then switches (restarts).
        match position.pending {
            Pending::Nothing => {}
            Pending::Root(t_root) if to >= t_root => {
                position.pending = Pending::Nothing;
                handle_root(solver, system, self.options, &mut self.recorder, t_root)?;
            }
            Pending::Restart(t) if to > t => {
                position.pending = Pending::Nothing;
                self.stops.pop();
                let y = solver.state().y.clone_as_vec();
                restart(solver, system, t, &y);
                self.aim(solver, system)?;
            }
            Pending::Root(_) | Pending::Restart(_) => {
                position.at = to;
                return Ok(());
            }
        }
        while solver.state().t < to {
            let reason = take_step(solver, system, &self.recorder)?;
            let t = solver.state().t;
            match reason {
                OdeSolverStopReason::InternalTimestep => {}
                OdeSolverStopReason::TstopReached => {
                    if self.stops.is_empty() {
                        // The end of the experiment.
                        break;
                    }
                    if t < to {
                        self.stops.pop();
                        let y = solver.state().y.clone_as_vec();
                        restart(solver, system, t, &y);
                        self.aim(solver, system)?;
                    } else {
                        position.pending = Pending::Restart(t);
                    }
                }
                OdeSolverStopReason::RootFound(t_root, _) => {
                    if t_root <= to {
                        handle_root(solver, system, self.options, &mut self.recorder, t_root)?;
                    } else {
                        position.pending = Pending::Root(t_root);
                    }
                }
            }
        }
        position.at = to;
        Ok(())
    }

    /// Input `input` = `value` from the communication point on: a new value takes the
    /// integrator back to the point (dropping what is pending beyond it), makes the modes
    /// consistent and restarts there.
    fn set_input<'a, Eqn, S>(
        &mut self,
        solver: &mut S,
        system: &RefCell<Dynamics>,
        position: &mut Position,
        input: usize,
        value: f64,
    ) -> Result<(), SimulationError>
    where
        Eqn: OdeEquations<T = f64> + 'a,
        Eqn::V: HostVector,
        S: OdeSolverMethod<'a, Eqn>,
    {
        if position.inputs[input].to_bits() == value.to_bits() {
            return Ok(());
        }
        let at = position.at;
        if solver.state().t > at {
            solver
                .state_mut_back(at)
                .map_err(|e| failure(system, &self.recorder.run.events, at, e.to_string()))?;
        }
        position.pending = Pending::Nothing;
        position.inputs[input] = value;
        system.borrow_mut().set_input(input, value);
        let mut y = solver.state().y.clone_as_vec();
        let changed = system.borrow_mut().update_modes(at, &mut y);
        self.recorder
            .log_events(system, at, changed, self.options)?;
        restart(solver, system, at, &y);
        self.aim(solver, system)
    }

    /// The answer at the communication point: every channel there (interpolated when the
    /// integrator has stepped past it) and the events logged since the last answer.
    fn reply<'a, Eqn, S>(
        &mut self,
        solver: &S,
        system: &RefCell<Dynamics>,
        position: &Position,
    ) -> Result<Reply, SimulationError>
    where
        Eqn: OdeEquations<T = f64> + 'a,
        Eqn::V: HostVector,
        S: OdeSolverMethod<'a, Eqn>,
    {
        let at = position.at;
        let y = if solver.state().t > at {
            solver
                .interpolate(at)
                .map_err(|e| failure(system, &self.recorder.run.events, at, e.to_string()))?
                .clone_as_vec()
        } else {
            solver.state().y.clone_as_vec()
        };
        let mut outputs = vec![];
        system.borrow_mut().channel_values(at, &y, &mut outputs);
        self.recorder.clear_rows();
        Ok(Reply {
            outputs,
            events: std::mem::take(&mut self.recorder.run.events),
        })
    }
}
