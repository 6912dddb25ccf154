//! The hybrid simulation: diffsol's stiff integrators (BDF, ESDIRK34, TR-BDF2) stepped by
//! hand, with located events (element guards), mode switches, restarts at signal breakpoints,
//! dense output on a fixed grid, and statistics.

use std::cell::RefCell;

use diffsol::matrix::MatrixRef;
use diffsol::{
    DefaultDenseMatrix, FaerSparseLU, FaerSparseMat, Matrix, NalgebraMat, OdeBuilder, OdeEquations,
    OdeSolverMethod, OdeSolverStopReason, Vector, VectorRef,
};
use gear_core::Bound;
use serde::{Deserialize, Serialize};

use crate::body::Motion;
use crate::equations::{Equations, HostVector};
use crate::error::{SimulationError, SolverContext};
use crate::linear::OperatingPoint;
use crate::model::Model;
use crate::position_reduced_lu::PositionReducedLu;
use crate::run::{Event, RowBlock, Run, Statistics};
use crate::system::{Dynamics, SampleSelection};

/// The stiff integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Variable-order BDF (default).
    #[default]
    Bdf,
    /// Four-stage, third-order ESDIRK (a one-step cross-check; restarts cheaply at events).
    Esdirk34,
    /// TR-BDF2 (trapezoidal stage plus BDF2; second order, little numerical damping).
    TrBdf2,
}

/// Options of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimulationOptions {
    /// End time, s.
    pub end_time: f64,
    /// Interval of the output grid, s.
    pub output_interval: f64,
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance (all states).
    pub atol: f64,
    /// Integration method.
    pub method: Method,
    /// Maximum number of internal steps.
    pub max_steps: usize,
    /// First step size, s.
    pub initial_step: f64,
    /// Chattering limit: more than this many events of one element ...
    pub chatter_events: usize,
    /// ... within this window (s) stops the run with [`SimulationError::Chattering`].
    pub chatter_window: f64,
    /// The Newton matrix's linear solver (default: by the size of the model).
    #[serde(skip_serializing_if = "LinearSolver::is_automatic")]
    pub linear_solver: LinearSolver,
}

/// How the Newton matrix I − h γ ∂f/∂x is stored and factorised. Both take the Jacobian on
/// its structural pattern by compressed central differences (one pair of right-hand sides
/// per colour of columns, `Dynamics::compressed_jacobian`) and give the same steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LinearSolver {
    /// Sparse from [`SPARSE_STATES`] states on, dense below.
    #[default]
    Automatic,
    /// A dense LU (nalgebra); the Jacobian's pattern follows the locks.
    Dense,
    /// A sparse LU (faer) on the Jacobian's pattern of the modes at the start with each
    /// lockable element locked alone (the lock envelope): locks that close together later
    /// and couple blocks no single one does lose those entries of the Newton matrix (Newton
    /// converges slower; docs/decisions.md §25).
    Sparse,
}

impl LinearSolver {
    fn is_automatic(&self) -> bool {
        *self == Self::Automatic
    }
}

impl Default for SimulationOptions {
    fn default() -> Self {
        Self {
            end_time: 1.0,
            output_interval: 1e-3,
            rtol: 1e-6,
            atol: 1e-9,
            method: Method::Bdf,
            max_steps: 10_000_000,
            initial_step: 1e-6,
            chatter_events: 1000,
            chatter_window: 1e-3,
            linear_solver: LinearSolver::Automatic,
        }
    }
}

impl SimulationOptions {
    /// Options ending at `end_time` with output every `output_interval`.
    pub fn new(end_time: f64, output_interval: f64) -> Self {
        Self {
            end_time,
            output_interval,
            ..Self::default()
        }
    }

    /// Checks every option ([`END_TIME`], [`RELATIVE_TOLERANCE`], the others finite and > 0);
    /// the error names the option. [`simulate`] calls it first.
    pub fn validate(&self) -> Result<(), SimulationError> {
        let check = |field: &'static str, value: f64, bound: Bound| {
            bound
                .check(field, value)
                .map(|_| ())
                .map_err(|_| SimulationError::InvalidOption {
                    field,
                    value,
                    requirement: bound.requirement,
                })
        };
        let positive = Bound {
            min: f64::MIN_POSITIVE,
            max: f64::MAX,
            requirement: "finite and > 0",
        };
        check("end_time", self.end_time, END_TIME)?;
        check("output_interval", self.output_interval, positive)?;
        check("rtol", self.rtol, RELATIVE_TOLERANCE)?;
        check("atol", self.atol, positive)?;
        check("initial_step", self.initial_step, positive)?;
        check("chatter_window", self.chatter_window, positive)
    }
}

/// The simulated time of a run, s.
pub const END_TIME: Bound = Bound {
    min: f64::MIN_POSITIVE,
    max: 1e5,
    requirement: "> 0 and at most 1e5 s (about a day): a tooth-level model resolves mesh \
                  vibrations of 0.1 ms, so a day of it is 1e9 steps or more; longer spans are \
                  duty cycles for a reduced model",
};

/// The relative tolerance of a run.
pub const RELATIVE_TOLERANCE: Bound = Bound {
    min: 1e-13,
    max: 0.1,
    requirement: "in [1e-13, 0.1]: above 0.1 the result has no correct digit; below 1e-13 \
                  the error test asks for less than the round-off of the states (2.2e-16 \
                  times the growth of the errors)",
};

/// Times closer together than this (relative to the end time, at least 1 s) are one time:
/// signal breakpoints and stops that close to each other, to t = 0, to the end or to an event
/// just located are merged. 1e-12 is thousands of round-offs of the time (2.2e-16 · t) and far
/// below any time constant of a drive (the stiffest mesh vibrates at ≈ 10 µs).
pub const TIME_RESOLUTION: f64 = 1e-12;

/// The time resolution of a run to `end`, s.
pub(crate) fn time_resolution(end: f64) -> f64 {
    TIME_RESOLUTION * end.max(1.0)
}

/// What a run's monitor tells the simulation after each accepted step.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Control {
    /// Go on.
    Continue,
    /// Stop now with [`SimulationError::Stopped`] and this reason.
    Stop(String),
}

/// Simulates `model` from t = 0 to `options.end_time`.
pub fn simulate(model: Model, options: &SimulationOptions) -> Result<Run, SimulationError> {
    simulate_with(model, options, &mut |_| Control::Continue)
}

/// Simulates `model` like [`simulate`], calling `monitor` with the time reached after every
/// accepted step: it can show progress, or stop the run (a wall-clock limit, an interrupt) by
/// returning [`Control::Stop`].
pub fn simulate_with(
    model: Model,
    options: &SimulationOptions,
    monitor: &mut dyn FnMut(f64) -> Control,
) -> Result<Run, SimulationError> {
    Ok(run(model, options, monitor, &[])?.0)
}

/// Simulates `model` like [`simulate_with`], recording only the channels named in
/// `channels`, in that order (all when empty): the run holds those columns only, and an
/// element none of whose channels is recorded is not asked for its values. A name the model
/// does not have is [`SimulationError::UnknownChannel`].
pub fn simulate_recording(
    model: Model,
    options: &SimulationOptions,
    channels: &[String],
    monitor: &mut dyn FnMut(f64) -> Control,
) -> Result<Run, SimulationError> {
    let all = model.channels();
    let selection = channels
        .iter()
        .map(|name| {
            all.iter()
                .position(|(n, _)| n == name)
                .ok_or_else(|| SimulationError::UnknownChannel { name: name.clone() })
        })
        .collect::<Result<Vec<usize>, _>>()?;
    let system = Dynamics::new(model);
    let x0 = system.initial_state();
    let selection = (!channels.is_empty()).then_some(selection);
    Ok(run_from(system, 0.0, x0, options, monitor, &[], selection)?.0)
}

/// Simulates `model` like [`simulate`] and keeps a copy of the system at each of `times`
/// (sorted or not; times ≤ 0 give the consistent initial point, times ≥ the end time the
/// final one): operating points with their state and every element's mode, for
/// [`OperatingPoint::linearise`]. The integrator stops exactly at each time (without a
/// restart), so the run equals a plain one to within the solver tolerance.
pub fn operating_points(
    model: Model,
    options: &SimulationOptions,
    times: &[f64],
) -> Result<(Run, Vec<OperatingPoint>), SimulationError> {
    let (run, mut points) = run(model, options, &mut |_| Control::Continue, times)?;
    points.sort_by(|a, b| a.time.total_cmp(&b.time));
    Ok((run, points))
}

/// The run behind [`simulate_with`] and [`operating_points`].
fn run(
    model: Model,
    options: &SimulationOptions,
    monitor: &mut dyn FnMut(f64) -> Control,
    snapshots: &[f64],
) -> Result<(Run, Vec<OperatingPoint>), SimulationError> {
    let system = Dynamics::new(model);
    let x0 = system.initial_state();
    run_from(system, 0.0, x0, options, monitor, snapshots, None)
}

impl OperatingPoint {
    /// Continues the run from this point to time `to` (s) — events, mode switches and signal
    /// breakpoints included, tolerances and output interval from `options` (its end time is
    /// ignored) — and moves the point there. The modes are first made consistent at the
    /// point (an input changed since may break a stuck element loose). Returns the samples
    /// from this point's time to `to`; on an error the point is left as it was. Each call
    /// starts the integrator afresh at the point; a master that steps many times keeps it
    /// alive with [`crate::CoSimulation`] instead.
    pub fn advance(
        &mut self,
        to: f64,
        options: &SimulationOptions,
    ) -> Result<Run, SimulationError> {
        if !(to.is_finite() && to > self.time) {
            return Err(SimulationError::InvalidOption {
                field: "to",
                value: to,
                requirement: "finite and later than the operating point",
            });
        }
        let options = SimulationOptions {
            end_time: to,
            ..options.clone()
        };
        let system = self.dynamics.clone();
        let (run, mut points) = run_from(
            system,
            self.time,
            self.state.clone(),
            &options,
            &mut |_| Control::Continue,
            &[to],
            None,
        )?;
        if let Some(point) = points.pop() {
            *self = point;
        }
        Ok(run)
    }

    /// The inputs of the model (see [`Dynamics::inputs`]).
    pub fn inputs(&self) -> Vec<(String, &'static str)> {
        self.dynamics.inputs()
    }

    /// Sets input `k` (numbered as in [`OperatingPoint::inputs`]) to `value` from now on;
    /// false when there is no such input.
    pub fn set_input(&mut self, k: usize, value: f64) -> bool {
        self.dynamics.set_input(k, value)
    }
}

/// Runs `system` from state `x0` at time `t0` to `options.end_time`, taking operating points
/// at `snapshots`, recording the channels of `selection` (indices into the model's channels;
/// all when `None`).
fn run_from(
    system: Dynamics,
    t0: f64,
    x0: Vec<f64>,
    options: &SimulationOptions,
    monitor: &mut dyn FnMut(f64) -> Control,
    snapshots: &[f64],
    selection: Option<Vec<usize>>,
) -> Result<(Run, Vec<OperatingPoint>), SimulationError> {
    options.validate()?;
    let system = RefCell::new(system);
    let mut x0 = x0;
    // The output grid's rows, reserved so that the columns do not grow by copying.
    let grid_rows = ((options.end_time - t0) / options.output_interval).max(0.0) + 2.0;
    let recorder = start(&system, t0, &mut x0, options, selection, grid_rows as usize)?;
    let initial_points = snapshots.iter().filter(|&&t| t <= t0);
    let mut points: Vec<OperatingPoint> = initial_points
        .map(|_| OperatingPoint::new(t0, x0.clone(), system.borrow().clone()))
        .collect();
    let end = options.end_time;
    let stops = stop_list(system.borrow().breakpoints(t0, end), snapshots, t0, end);
    let final_points = snapshots.iter().filter(|&&t| t >= end).count();
    let driver = Driver {
        recorder,
        monitor,
        stops,
        points: &mut points,
        final_points,
        start: t0,
        options,
    };
    let run = with_solver(&system, t0, &x0, options, driver)?;
    Ok((run, points))
}

/// The start of a run at `t0`: the channel contract checked and consistent initial modes (a
/// mesh at rest may be stuck, or slide at once), logged as events at the start with a row
/// before and after, as Dymola does. Returns the recorder holding them; `x0` is moved onto
/// the modes' constraints. The recorder keeps the channels of `selection` (all when `None`),
/// with room for `rows` rows.
pub(crate) fn start(
    system: &RefCell<Dynamics>,
    t0: f64,
    x0: &mut [f64],
    options: &SimulationOptions,
    selection: Option<Vec<usize>>,
    rows: usize,
) -> Result<Recorder, SimulationError> {
    let mut recorder = Recorder::new(&system.borrow(), selection, rows);
    recorder.sample(system, t0, x0);
    system.borrow().check_channel_contract(t0, x0)?;
    let changed = system.borrow_mut().update_modes(t0, x0);
    if changed.is_empty() {
        recorder.pop_row();
    } else {
        recorder.log_events(system, t0, changed, options)?;
    }
    Ok(recorder)
}

/// What runs an integrator once it is built: the event loop of a run ([`Driver`]) or of a
/// co-simulation. The integrator's type (method, with or without a root function) is the
/// loop's type parameter.
pub(crate) trait SolverLoop {
    /// What the loop returns.
    type Output;

    /// Runs the loop on `solver`, whose equations are those of `system`.
    fn run<'a, Eqn, S>(
        self,
        solver: S,
        system: &RefCell<Dynamics>,
    ) -> Result<Self::Output, SimulationError>
    where
        Eqn: OdeEquations<T = f64> + 'a,
        Eqn::V: HostVector,
        S: OdeSolverMethod<'a, Eqn> + Clone;
}

/// Builds the integrator of `options.method` for `system` from state `x0` at `t0` (with a
/// root function over the guards where the model has guards) and runs `solver_loop` on it.
pub(crate) fn with_solver<L: SolverLoop>(
    system: &RefCell<Dynamics>,
    t0: f64,
    x0: &[f64],
    options: &SimulationOptions,
    solver_loop: L,
) -> Result<L::Output, SimulationError> {
    let n = system.borrow().state_count();
    let solver_error = |e: diffsol::error::DiffsolError| SimulationError::Solver {
        time: t0,
        cause: e.to_string(),
        context: Box::new(SolverContext {
            non_finite: None,
            last_event: None,
            modes: system.borrow().modes(),
        }),
    };
    let sparse = match options.linear_solver {
        LinearSolver::Automatic => n >= SPARSE_STATES,
        LinearSolver::Dense => false,
        LinearSolver::Sparse => true,
    };
    let start = (t0, x0.to_vec());
    if sparse {
        integrate::<FaerSparseMat<f64>, FaerSparseLU<f64>, L>(
            system,
            start,
            options,
            solver_loop,
            &solver_error,
        )
    } else {
        integrate::<NalgebraMat<f64>, PositionReducedLu, L>(
            system,
            start,
            options,
            solver_loop,
            &solver_error,
        )
    }
}

/// Models with at least this many states get the sparse LU ([`LinearSolver::Automatic`]). The dense LU is as fast up to ≈ 40 states (the crossover
/// measured by `cargo bench -p geardyn-examples --bench scaling -- --crossover`); 64 keeps
/// the paper's car (60 states) on the dense LU its reference results were made with
/// (docs/decisions.md §25).
pub const SPARSE_STATES: usize = 64;

/// The accepted steps after which the integrator evaluates a fresh Jacobian ∂f/∂x when
/// nothing else has asked for one: 200. It is fresh anyway after every event and restart and
/// after a Newton convergence failure. diffsol's and CVODE's default is 50: in these models
/// that refreshes a Jacobian that still converges, and costs the smooth car a quarter of
/// its RHS (docs/decisions.md §43).
pub const JACOBIAN_REFRESH_STEPS: usize = 200;

/// Builds the integrator of `options.method` for `system` from `start` = (t0, x0) with
/// matrix type `M` and linear solver `LS`, and runs `solver_loop` on it.
fn integrate<M, LS, L: SolverLoop>(
    system: &RefCell<Dynamics>,
    (t0, x0): (f64, Vec<f64>),
    options: &SimulationOptions,
    solver_loop: L,
    solver_error: &dyn Fn(diffsol::error::DiffsolError) -> SimulationError,
) -> Result<L::Output, SimulationError>
where
    M: Matrix<T = f64>,
    M::V: HostVector + DefaultDenseMatrix<T = f64, C = M::C>,
    for<'b> &'b M::V: VectorRef<M::V>,
    for<'b> &'b M: MatrixRef<M>,
    LS: diffsol::LinearSolver<M>,
{
    let equations = Equations::<M>::new(system, x0).map_err(|e| solver_error(e.into()))?;
    let mut problem = OdeBuilder::<M>::new()
        .t0(t0)
        .rtol(options.rtol)
        .atol([options.atol])
        .h0(options.initial_step)
        .build_from_eqn(equations)
        .map_err(solver_error)?;
    problem.ode_options.max_number_timesteps = options.max_steps;
    problem.ode_options.update_rhs_jacobian_after_steps = JACOBIAN_REFRESH_STEPS;
    match options.method {
        Method::Bdf => solver_loop.run(problem.bdf::<LS>().map_err(solver_error)?, system),
        Method::TrBdf2 => solver_loop.run(problem.tr_bdf2::<LS>().map_err(solver_error)?, system),
        Method::Esdirk34 => {
            solver_loop.run(problem.esdirk34::<LS>().map_err(solver_error)?, system)
        }
    }
}

/// A time the driver stops at: a signal breakpoint (restart there) and/or a snapshot (copy
/// the system there).
#[derive(Debug, Clone, Copy)]
struct Stop {
    time: f64,
    restart: bool,
    snapshot: bool,
}

/// The stops in (start, end), latest first (the driver pops them).
fn stop_list(breakpoints: Vec<f64>, snapshots: &[f64], start: f64, end: f64) -> Vec<Stop> {
    let mut stops: Vec<Stop> = breakpoints
        .into_iter()
        .map(|time| Stop {
            time,
            restart: true,
            snapshot: false,
        })
        .collect();
    for &time in snapshots.iter().filter(|&&t| t > start && t < end) {
        match stops.iter_mut().find(|s| s.time == time) {
            Some(s) => s.snapshot = true,
            None => stops.push(Stop {
                time,
                restart: false,
                snapshot: true,
            }),
        }
    }
    stops.sort_by(|a, b| b.time.total_cmp(&a.time));
    stops
}

/// The event loop of a run: the recorder, the monitor, the stops still ahead, the operating
/// points taken and the options.
struct Driver<'m, 'p, 'o> {
    recorder: Recorder,
    monitor: &'m mut dyn FnMut(f64) -> Control,
    stops: Vec<Stop>,
    points: &'p mut Vec<OperatingPoint>,
    /// How many snapshots fall at or after the end time (taken there).
    final_points: usize,
    /// The start time of the run, s (the output grid starts there).
    start: f64,
    options: &'o SimulationOptions,
}

impl SolverLoop for Driver<'_, '_, '_> {
    type Output = Run;

    /// The event loop over diffsol's `step()`: steps to each stop (a breakpoint, a snapshot,
    /// the end), restarting or copying the system there.
    fn run<'a, Eqn, S>(
        self,
        mut solver: S,
        system: &RefCell<Dynamics>,
    ) -> Result<Run, SimulationError>
    where
        Eqn: OdeEquations<T = f64> + 'a,
        Eqn::V: HostVector,
        S: OdeSolverMethod<'a, Eqn> + Clone,
    {
        let Driver {
            mut recorder,
            monitor,
            mut stops,
            points,
            final_points,
            start,
            options,
        } = self;
        let end = options.end_time;
        let mut grid = Grid::new(start, end, options.output_interval);
        let mut restarts = 0;
        loop {
            let t_now = solver.state().t;
            let stop = stops.last().map_or(end, |s| s.time);
            // A stop within the time resolution after an event is reached already.
            let reached = if stop < end && stop - t_now <= time_resolution(end) {
                t_now
            } else {
                solver
                    .set_stop_time(stop)
                    .map_err(|e| failure(system, &recorder.run.events, t_now, e.to_string()))?;
                step_to_stop(
                    &mut solver,
                    system,
                    options,
                    &mut recorder,
                    &mut grid,
                    monitor,
                )?
            };
            // Grid points up to the stop time (the solver sits exactly at `reached`).
            grid.sample(&solver, system, &mut recorder, reached, true)?;
            let y = solver.state().y.clone_as_vec();
            let copy = || OperatingPoint::new(reached, y.clone(), system.borrow().clone());
            if reached >= end {
                points.extend((0..final_points).map(|_| copy()));
                break;
            }
            let Some(s) = stops.pop() else { break };
            if s.snapshot {
                points.push(copy());
            }
            if s.restart {
                restarts += 1;
                restart(&mut solver, system, reached, &y);
            }
        }
        recorder.finish(solver.get_statistics(), &system.borrow(), restarts);
        Ok(recorder.run)
    }
}

/// Steps until the solver's stop time, sampling the grid on the way and handling every
/// located event (state put back to the root, modes switched, a restart); returns the time
/// reached.
fn step_to_stop<'a, Eqn, S>(
    solver: &mut S,
    system: &RefCell<Dynamics>,
    options: &SimulationOptions,
    recorder: &mut Recorder,
    grid: &mut Grid<Eqn::V>,
    monitor: &mut dyn FnMut(f64) -> Control,
) -> Result<f64, SimulationError>
where
    Eqn: OdeEquations<T = f64> + 'a,
    Eqn::V: HostVector,
    S: OdeSolverMethod<'a, Eqn>,
{
    loop {
        let reason = take_step(solver, system, recorder)?;
        let t = solver.state().t;
        if let Control::Stop(reason) = monitor(t) {
            return Err(SimulationError::Stopped { time: t, reason });
        }
        match reason {
            OdeSolverStopReason::InternalTimestep => {
                grid.sample(solver, system, recorder, t, true)?
            }
            OdeSolverStopReason::TstopReached => return Ok(t),
            OdeSolverStopReason::RootFound(t_root, _) => {
                grid.sample(solver, system, recorder, t_root, false)?;
                handle_root(solver, system, options, recorder, t_root)?;
            }
        }
    }
}

/// One accepted step of `solver`, or the error of the step (the element's own failure if
/// one was recorded during it); the modes the step has made definite are settled
/// ([`Dynamics::settle_modes`]).
pub(crate) fn take_step<'a, Eqn, S>(
    solver: &mut S,
    system: &RefCell<Dynamics>,
    recorder: &Recorder,
) -> Result<OdeSolverStopReason<f64>, SimulationError>
where
    Eqn: OdeEquations<T = f64> + 'a,
    Eqn::V: HostVector,
    S: OdeSolverMethod<'a, Eqn>,
{
    let reason = solver.step().map_err(|e| {
        failure(
            system,
            &recorder.run.events,
            solver.state().t,
            e.to_string(),
        )
    })?;
    // An accepted step: a non-finite wrench on the way was recovered from.
    let mut s = system.borrow_mut();
    s.non_finite = None;
    if let Some(f) = s.failure.take() {
        return Err(f.into_error());
    }
    // At a root the mode update there settles them (the step's end lies past the event).
    if !matches!(reason, OdeSolverStopReason::RootFound(..)) {
        let state = solver.state();
        s.settle_modes(state.t, state.y.values());
    }
    Ok(reason)
}

/// A located event at `t_root`: the state put back to the root, the modes switched (logged,
/// with a row before and after) and the integrator restarted there.
pub(crate) fn handle_root<'a, Eqn, S>(
    solver: &mut S,
    system: &RefCell<Dynamics>,
    options: &SimulationOptions,
    recorder: &mut Recorder,
    t_root: f64,
) -> Result<(), SimulationError>
where
    Eqn: OdeEquations<T = f64> + 'a,
    Eqn::V: HostVector,
    S: OdeSolverMethod<'a, Eqn>,
{
    solver
        .state_mut_back(t_root)
        .map_err(|e| failure(system, &recorder.run.events, t_root, e.to_string()))?;
    let mut y = solver.state().y.clone_as_vec();
    recorder.sample(system, t_root, &y);
    let changed = system.borrow_mut().update_modes(t_root, &mut y);
    recorder.log_events(system, t_root, changed, options)?;
    restart(solver, system, t_root, &y);
    recorder.sample(system, t_root, &y);
    Ok(())
}

/// The error of a failed solver call at `t`: the element's own failure if one was recorded,
/// else the solver's, with the non-finite element, the last event and the modes.
pub(crate) fn failure(
    system: &RefCell<Dynamics>,
    events: &[Event],
    t: f64,
    cause: String,
) -> SimulationError {
    let mut s = system.borrow_mut();
    if let Some(f) = s.failure.take() {
        return f.into_error();
    }
    SimulationError::Solver {
        time: t,
        cause,
        context: Box::new(SolverContext {
            non_finite: s.non_finite.take(),
            last_event: events.last().cloned(),
            modes: s.modes(),
        }),
    }
}

/// The output grid t = start + k·Δt, its last point the end time exactly, and the next point
/// to sample.
struct Grid<V> {
    start: f64,
    step: f64,
    end: f64,
    count: usize,
    next: usize,
    /// The state interpolated for a sample, kept from one to the next (no allocation each).
    interpolated: Option<V>,
}

impl<V: HostVector> Grid<V> {
    fn new(start: f64, end: f64, step: f64) -> Self {
        Self {
            start,
            step,
            end,
            count: ((end - start) / step).round() as usize,
            next: 0,
            interpolated: None,
        }
    }

    /// Time of grid point `i` (the last is the end time, not n·Δt rounded).
    fn time(&self, i: usize) -> f64 {
        if i >= self.count {
            self.end
        } else {
            (self.start + i as f64 * self.step).min(self.end)
        }
    }

    /// Samples the grid points up to `limit` (including it when `inclusive`) from the
    /// solver's interpolant; a point at the solver's own time takes its state (as the
    /// co-simulation's answer does), not the interpolant's rounding of it.
    fn sample<'a, Eqn, S>(
        &mut self,
        solver: &S,
        system: &RefCell<Dynamics>,
        recorder: &mut Recorder,
        limit: f64,
        inclusive: bool,
    ) -> Result<(), SimulationError>
    where
        Eqn: OdeEquations<T = f64, V = V> + 'a,
        S: OdeSolverMethod<'a, Eqn>,
    {
        while self.next <= self.count {
            let t = self.time(self.next);
            if t > limit || (!inclusive && t == limit) {
                break;
            }
            if t == solver.state().t {
                recorder.sample(system, t, solver.state().y.values());
            } else {
                let y = self
                    .interpolated
                    .get_or_insert_with(|| solver.state().y.clone());
                solver
                    .interpolate_inplace(t, y)
                    .map_err(|e| failure(system, &recorder.run.events, limit, e.to_string()))?;
                recorder.sample(system, t, y.values());
            }
            self.next += 1;
        }
        Ok(())
    }
}

/// Writes the state back with a consistent derivative for the new mode, so the solver restarts.
pub(crate) fn restart<'a, Eqn, S>(solver: &mut S, system: &RefCell<Dynamics>, t: f64, y: &[f64])
where
    Eqn: OdeEquations<T = f64> + 'a,
    Eqn::V: HostVector,
    S: OdeSolverMethod<'a, Eqn>,
{
    let mut dy = vec![0.0; y.len()];
    system.borrow_mut().derivative(t, y, &mut dy);
    let state = solver.state_mut();
    state
        .y
        .copy_from(&Eqn::V::from_slice(y, state.y.context().clone()));
    state
        .dy
        .copy_from(&Eqn::V::from_slice(&dy, state.dy.context().clone()));
}

/// The most values a recorder reserves at the start (128 MiB); a longer run's columns grow
/// as they fill.
const RESERVED_VALUES: usize = 1 << 24;

/// Samples channels into a [`Run`] and keeps the event log.
#[derive(Debug, Clone)]
pub(crate) struct Recorder {
    pub(crate) run: Run,
    events_per_element: Vec<usize>,
    recent_events: Vec<Vec<f64>>,
    sampling_evaluations: usize,
    /// Every channel's value at the sample.
    row: Vec<f64>,
    /// The rows sampled since the run's columns last took them.
    pending: RowBlock,
    /// The recorded channels' places in `row` (`None`: all) and their values.
    selection: Option<(Vec<usize>, Vec<f64>)>,
    /// Per element: whether one of its channels is recorded, and how many it has.
    elements: Vec<(bool, usize)>,
    /// Whether a bearing force is among the recorded channels.
    bearing_forces: bool,
}

impl Recorder {
    /// A recorder of the channels of `selection` (indices into [`Model::channels`]; all
    /// when `None`), its columns reserved for `rows` rows (the output grid's; at most
    /// [`RESERVED_VALUES`] values in all), so that they do not grow by copying.
    pub(crate) fn new(system: &Dynamics, selection: Option<Vec<usize>>, rows: usize) -> Self {
        let all = system.model.channels();
        let counts: Vec<usize> = system
            .model
            .elements
            .iter()
            .map(|e| e.channels().len())
            .collect();
        let mut first = all.len() - counts.iter().sum::<usize>();
        let elements = counts
            .iter()
            .map(|&count| {
                let places = first..first + count;
                first += count;
                let recorded = selection
                    .as_ref()
                    .is_none_or(|s| s.iter().any(|i| places.contains(i)));
                (recorded, count)
            })
            .collect();
        let channels = match &selection {
            Some(s) => s.iter().map(|&i| all[i].clone()).collect(),
            None => all,
        };
        let rows = rows.min(RESERVED_VALUES / channels.len().max(1));
        let columns = (0..channels.len())
            .map(|_| Vec::with_capacity(rows))
            .collect();
        let element_count = system.model.elements.len();
        let bearing_places = system.bearing_force_places();
        let bearing_forces = selection
            .as_ref()
            .is_none_or(|s| s.iter().any(|i| bearing_places.contains(i)));
        Self {
            run: Run {
                channels,
                columns,
                ..Run::default()
            },
            events_per_element: vec![0; element_count],
            recent_events: vec![vec![]; element_count],
            sampling_evaluations: 0,
            row: vec![],
            pending: RowBlock::default(),
            selection: selection.map(|s| (s, vec![])),
            elements,
            bearing_forces,
        }
    }

    /// Logs mode changes at `t`; fails when an element switches more than the chattering
    /// limit allows within the window.
    pub(crate) fn log_events(
        &mut self,
        system: &RefCell<Dynamics>,
        t: f64,
        changed: Vec<(usize, &'static str)>,
        options: &SimulationOptions,
    ) -> Result<(), SimulationError> {
        for (element, mode) in changed {
            self.events_per_element[element] += 1;
            let name = system.borrow().model.elements[element].name().to_string();
            let times = &mut self.recent_events[element];
            times.push(t);
            times.retain(|&s| s > t - options.chatter_window);
            if times.len() > options.chatter_events {
                return Err(SimulationError::Chattering {
                    element: name,
                    count: times.len(),
                    from: times[0],
                    to: t,
                });
            }
            self.run.events.push(Event {
                time: t,
                element: name,
                mode,
            });
        }
        Ok(())
    }

    /// Writes the run's statistics from the solver's and the system's counters.
    fn finish(
        &mut self,
        stats: &diffsol::ode_solver::OdeSolverStatistics,
        system: &Dynamics,
        restarts: usize,
    ) {
        self.pending.flush(&mut self.run);
        self.run.statistics = Statistics {
            steps: stats.number_of_steps,
            rejected_steps: stats.number_of_error_test_failures,
            nonlinear_failures: stats.number_of_nonlinear_solver_fails,
            rhs_evaluations: system.counters.rhs - self.sampling_evaluations,
            jacobian_vector_products: system.counters.jvp,
            jacobian_evaluations: stats.number_of_linear_solver_setups,
            events_per_element: system
                .model
                .elements
                .iter()
                .zip(&self.events_per_element)
                .filter(|(e, _)| e.guard_count() > 0)
                .map(|(e, &n)| (e.name().to_string(), n))
                .collect(),
            restarts,
        };
    }

    pub(crate) fn sample(&mut self, system: &RefCell<Dynamics>, t: f64, x: &[f64]) {
        let selection = self.selection.as_ref().map(|_| SampleSelection {
            elements: &self.elements,
            bearing_forces: self.bearing_forces,
        });
        if system
            .borrow_mut()
            .channel_values_of(t, x, selection, &mut self.row)
        {
            self.sampling_evaluations += 1;
        }
        match &mut self.selection {
            Some((places, values)) => {
                values.clear();
                values.extend(places.iter().map(|&i| self.row[i]));
                self.pending.push(&mut self.run, t, values);
            }
            None => self.pending.push(&mut self.run, t, &self.row),
        }
    }

    /// Removes the last row sampled.
    pub(crate) fn pop_row(&mut self) {
        self.pending.pop(&mut self.run);
    }

    /// Drops the rows sampled (kept: the event log).
    pub(crate) fn clear_rows(&mut self) {
        self.pending.clear();
        self.run.time.clear();
        self.run.columns.iter_mut().for_each(Vec::clear);
    }
}

impl Dynamics {
    /// The times in (`start`, `end`) at which an element's signal or a prescribed motion jumps
    /// or kinks, sorted: an integrator stops and restarts there (see the hybrid layer on
    /// [`Dynamics`]). Times within [`TIME_RESOLUTION`] of `start`, of `end` or of the one
    /// before are merged.
    pub fn breakpoints(&self, start: f64, end: f64) -> Vec<f64> {
        let mut b: Vec<f64> = self
            .model
            .elements
            .iter()
            .flat_map(|e| e.breakpoints())
            .collect();
        for m in &self.model.tree.motions {
            if let Motion::Position { signal }
            | Motion::Speed { signal }
            | Motion::Acceleration { signal } = m
            {
                b.extend(signal.breakpoints());
            }
        }
        let resolution = time_resolution(end);
        b.retain(|&t| t >= start + resolution && t <= end - resolution);
        b.sort_by(f64::total_cmp);
        b.dedup_by(|later, kept| *later - *kept < resolution);
        b
    }
}
