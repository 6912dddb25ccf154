//! SUNDIALS CVODE (BDF, Newton, a dense or a KLU sparse direct solver, root finding) driving a
//! `planar_mech::Dynamics` through its public hybrid layer: the guards are CVODE's root
//! functions, a located root is followed by `update_modes` and `CVodeReInit`, and so is every
//! signal breakpoint (a stop time), as `planar_mech::simulate` does with diffsol.

use std::ffi::{c_int, c_long, c_void};
use std::ptr;

use planar_mech::{Dynamics, Model};
use sundials_sys::*;

/// The linear solver of CVODE's Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Linear {
    /// SUNDIALS' dense LU, CVODE's own difference-quotient Jacobian (forward differences,
    /// one right-hand side per column).
    Dense,
    /// KLU on a fixed pattern; the Jacobian by forward differences grouped by a colouring of
    /// the pattern (one right-hand side per colour).
    Klu,
}

/// Work counters of a CVODE run, summed over its restarts.
#[derive(Debug, Clone, Copy, Default)]
pub struct Counts {
    /// Internal steps.
    pub steps: i64,
    /// Error-test failures.
    pub rejected: i64,
    /// Right-hand sides, all of them (the integrator's and the Jacobians').
    pub rhs: usize,
    /// Jacobian evaluations.
    pub jacobians: i64,
    /// Newton-matrix factorisations.
    pub setups: i64,
    /// Root-function evaluations.
    pub guard_calls: usize,
    /// Restarts (events and breakpoints).
    pub restarts: usize,
}

/// What the callbacks see.
struct User {
    dynamics: Dynamics,
    rhs: usize,
    guard_calls: usize,
    /// The sparsity pattern (CSC: column pointers, row indices) and its colouring, for KLU.
    pattern: Option<Pattern>,
    scratch: Vec<f64>,
    shifted: Vec<f64>,
    /// The smallest |y_j| a difference increment scales with: atol / rtol.
    floor: f64,
}

/// A fixed sparsity pattern in compressed columns with a greedy column colouring.
pub struct Pattern {
    /// Column pointers (length n + 1).
    pub columns: Vec<usize>,
    /// Row indices, sorted within each column.
    pub rows: Vec<usize>,
    /// The colour of every column (columns of one colour share no row).
    pub colour: Vec<usize>,
    /// The number of colours.
    pub colours: usize,
}

impl Pattern {
    /// The pattern of ∂f/∂x found numerically: the union of the non-zeros of forward-
    /// difference Jacobians at the given states, with the diagonal (KLU needs it).
    pub fn probe(dynamics: &mut Dynamics, t: f64, states: &[Vec<f64>]) -> Self {
        let n = dynamics.state_count();
        let mut nonzero = vec![vec![false; n]; n];
        let (mut f0, mut f1) = (vec![0.0; n], vec![0.0; n]);
        for x in states {
            dynamics.derivative(t, x, &mut f0);
            let mut xs = x.clone();
            for j in 0..n {
                let h = 1e-7 * x[j].abs().max(1e-3);
                xs[j] = x[j] + h;
                dynamics.derivative(t, &xs, &mut f1);
                xs[j] = x[j];
                for i in 0..n {
                    if f1[i] != f0[i] {
                        nonzero[j][i] = true;
                    }
                }
            }
        }
        let mut columns = vec![0];
        let mut rows = vec![];
        for (j, column) in nonzero.iter_mut().enumerate() {
            column[j] = true;
            rows.extend((0..n).filter(|&i| column[i]));
            columns.push(rows.len());
        }
        // Greedy colouring: a column takes the first colour none of whose columns shares a row.
        let mut colour = vec![usize::MAX; n];
        let mut used: Vec<Vec<bool>> = vec![];
        for j in 0..n {
            let rows_j = &rows[columns[j]..columns[j + 1]];
            let c = (0..used.len())
                .find(|&c| rows_j.iter().all(|&i| !used[c][i]))
                .unwrap_or_else(|| {
                    used.push(vec![false; n]);
                    used.len() - 1
                });
            for &i in rows_j {
                used[c][i] = true;
            }
            colour[j] = c;
        }
        Self {
            columns,
            rows,
            colour,
            colours: used.len(),
        }
    }

    /// The number of stored entries.
    pub fn entries(&self) -> usize {
        self.rows.len()
    }
}

unsafe fn slice<'a>(v: N_Vector) -> &'a mut [f64] {
    let n = N_VGetLength_Serial(v) as usize;
    std::slice::from_raw_parts_mut(N_VGetArrayPointer(v), n)
}

unsafe extern "C" fn rhs(t: f64, y: N_Vector, dy: N_Vector, user: *mut c_void) -> c_int {
    let u = &mut *(user as *mut User);
    u.rhs += 1;
    let dy = slice(dy);
    u.dynamics.derivative(t, slice(y), dy);
    // A non-finite derivative is a recoverable failure: CVODE retries with a smaller step.
    if dy.iter().all(|v| v.is_finite()) {
        0
    } else {
        1
    }
}

unsafe extern "C" fn guards(t: f64, y: N_Vector, g: *mut f64, user: *mut c_void) -> c_int {
    let u = &mut *(user as *mut User);
    u.guard_calls += 1;
    let n = u.dynamics.guard_count();
    u.dynamics
        .guards(t, slice(y), std::slice::from_raw_parts_mut(g, n));
    0
}

/// The sparse Jacobian on the pattern by coloured forward differences, increment
/// √ε·max(|y_j|, atol/rtol) (CVODE's dense quotients use √ε·max(|y_j|, 1/ewt_j)).
unsafe extern "C" fn sparse_jacobian(
    t: f64,
    y: N_Vector,
    fy: N_Vector,
    jac: SUNMatrix,
    user: *mut c_void,
    _t1: N_Vector,
    _t2: N_Vector,
    _t3: N_Vector,
) -> c_int {
    let u = &mut *(user as *mut User);
    let y = slice(y);
    let fy = slice(fy);
    let Some(pattern) = u.pattern.take() else {
        return -1;
    };
    let n = y.len();
    let data = std::slice::from_raw_parts_mut(SUNSparseMatrix_Data(jac), pattern.entries());
    let rows = std::slice::from_raw_parts_mut(SUNSparseMatrix_IndexValues(jac), pattern.entries());
    let cols = std::slice::from_raw_parts_mut(SUNSparseMatrix_IndexPointers(jac), n + 1);
    for (c, &p) in cols.iter_mut().zip(&pattern.columns) {
        *c = p as sunindextype;
    }
    for (r, &i) in rows.iter_mut().zip(&pattern.rows) {
        *r = i as sunindextype;
    }
    let floor = u.floor;
    let step = |j: usize| f64::EPSILON.sqrt() * y[j].abs().max(floor);
    for colour in 0..pattern.colours {
        u.shifted.copy_from_slice(y);
        for j in (0..n).filter(|&j| pattern.colour[j] == colour) {
            u.shifted[j] += step(j);
        }
        u.rhs += 1;
        u.dynamics.derivative(t, &u.shifted, &mut u.scratch);
        for j in (0..n).filter(|&j| pattern.colour[j] == colour) {
            let h = step(j);
            let entries = pattern.columns[j]..pattern.columns[j + 1];
            for (entry, &i) in data[entries.clone()].iter_mut().zip(&pattern.rows[entries]) {
                *entry = (u.scratch[i] - fy[i]) / h;
            }
        }
    }
    u.pattern = Some(pattern);
    0
}

/// One CVODE run of `model` to `end` at tolerances (rtol, atol), sampling the states at the
/// grid `k·interval` (and `end`) through `sample`.
pub fn run(
    model: Model,
    end: f64,
    interval: f64,
    (rtol, atol): (f64, f64),
    linear: Linear,
    pattern: Option<Pattern>,
    sample: &mut dyn FnMut(&mut Dynamics, f64, &[f64]),
) -> Result<Counts, String> {
    let mut dynamics = Dynamics::new(model);
    let n = dynamics.state_count();
    let mut x = dynamics.initial_state();
    dynamics.update_modes(0.0, &mut x);
    let roots = dynamics.guard_count();
    let mut stops = dynamics.breakpoints(0.0, end);
    stops.reverse();
    let mut user = Box::new(User {
        dynamics,
        rhs: 0,
        guard_calls: 0,
        pattern,
        scratch: vec![0.0; n],
        shifted: vec![0.0; n],
        floor: atol / rtol,
    });
    let mut counts = Counts::default();
    let count = (end / interval).round() as usize;
    let grid = |k: usize| if k >= count { end } else { k as f64 * interval };
    unsafe {
        let mut ctx: SUNContext = ptr::null_mut();
        check(
            SUNContext_Create(comm_no_mpi(), &mut ctx),
            "SUNContext_Create",
        )?;
        let y = N_VNew_Serial(n as sunindextype, ctx);
        slice(y).copy_from_slice(&x);
        let mem = CVodeCreate(CV_BDF, ctx);
        check(CVodeInit(mem, Some(rhs), 0.0, y), "CVodeInit")?;
        check(CVodeSStolerances(mem, rtol, atol), "CVodeSStolerances")?;
        check(
            CVodeSetUserData(mem, &mut *user as *mut User as *mut c_void),
            "CVodeSetUserData",
        )?;
        check(CVodeSetMaxNumSteps(mem, 10_000_000), "CVodeSetMaxNumSteps")?;
        let nnz = user.pattern.as_ref().map_or(0, |p| p.entries());
        let (matrix, solver) = linear_solver(mem, y, n, linear, nnz, ctx)?;
        if roots > 0 {
            check(
                CVodeRootInit(mem, roots as c_int, Some(guards)),
                "CVodeRootInit",
            )?;
        }
        sample(&mut user.dynamics, 0.0, &x);
        let mut k = 1;
        let mut t = 0.0;
        let mut result = Ok(());
        while k <= count {
            let stop = stops.last().copied().unwrap_or(end);
            check(CVodeSetStopTime(mem, stop), "CVodeSetStopTime")?;
            let tout = grid(k).min(stop);
            let flag = CVode(mem, tout, y, &mut t, CV_NORMAL);
            if let Some(e) = user.dynamics.take_failure() {
                result = Err(e.to_string());
                break;
            }
            if flag < 0 {
                result = Err(format!("CVode failed with flag {flag} at t = {t}"));
                break;
            }
            let state = slice(y);
            while k <= count && grid(k) <= t {
                sample_at(mem, (grid(k), t), state, ctx, &mut |tk, x| {
                    sample(&mut user.dynamics, tk, x)
                });
                k += 1;
            }
            if flag != CV_ROOT_RETURN {
                // The recipe's step 5 (planar_mech::Dynamics): modes that change no force.
                user.dynamics.settle_modes(t, state);
            }
            let restart = match flag {
                CV_ROOT_RETURN => {
                    user.dynamics.update_modes(t, state);
                    true
                }
                CV_TSTOP_RETURN if t < end => {
                    stops.pop();
                    true
                }
                _ => false,
            };
            if restart {
                add_counters(mem, &mut counts);
                counts.restarts += 1;
                check(CVodeReInit(mem, t, y), "CVodeReInit")?;
            }
        }
        add_counters(mem, &mut counts);
        counts.rhs = user.rhs;
        counts.guard_calls = user.guard_calls;
        free(mem, (matrix, solver), y, ctx);
        result.map(|_| counts)
    }
}

/// The dense or KLU linear solver of `linear` (KLU with `nnz` entries and our Jacobian on the
/// model's pattern) set on `mem`; returns the matrix and the solver to free.
unsafe fn linear_solver(
    mem: *mut c_void,
    y: N_Vector,
    n: usize,
    linear: Linear,
    nnz: usize,
    ctx: SUNContext,
) -> Result<(SUNMatrix, SUNLinearSolver), String> {
    let (matrix, solver) = match linear {
        Linear::Dense => {
            let a = SUNDenseMatrix(n as sunindextype, n as sunindextype, ctx);
            (a, SUNLinSol_Dense(y, a, ctx))
        }
        Linear::Klu => {
            let a = SUNSparseMatrix(
                n as sunindextype,
                n as sunindextype,
                nnz as sunindextype,
                CSC_MAT as c_int,
                ctx,
            );
            (a, SUNLinSol_KLU(y, a, ctx))
        }
    };
    check(
        CVodeSetLinearSolver(mem, solver, matrix),
        "CVodeSetLinearSolver",
    )?;
    if linear == Linear::Klu {
        check(CVodeSetJacFn(mem, Some(sparse_jacobian)), "CVodeSetJacFn")?;
    }
    Ok((matrix, solver))
}

/// Samples grid time `tk` of a step that reached `t` (`state`): the state itself when the
/// grid point was reached exactly (tout), CVODE's interpolant where a stop passed it.
unsafe fn sample_at(
    mem: *mut c_void,
    (tk, t): (f64, f64),
    state: &[f64],
    ctx: SUNContext,
    sample: &mut dyn FnMut(f64, &[f64]),
) {
    if tk == t {
        sample(tk, state);
    } else {
        let v = N_VNew_Serial(state.len() as sunindextype, ctx);
        CVodeGetDky(mem, tk, 0, v);
        sample(tk, slice(v));
        N_VDestroy(v);
    }
}

/// Frees what [`run`] created.
unsafe fn free(
    mut mem: *mut c_void,
    (matrix, solver): (SUNMatrix, SUNLinearSolver),
    y: N_Vector,
    mut ctx: SUNContext,
) {
    CVodeFree(&mut mem);
    SUNLinSolFree(solver);
    SUNMatDestroy(matrix);
    N_VDestroy(y);
    SUNContext_Free(&mut ctx);
}

/// Adds CVODE's counters (reset by `CVodeReInit`) to `counts`.
unsafe fn add_counters(mem: *mut c_void, counts: &mut Counts) {
    let get = |f: unsafe extern "C" fn(*mut c_void, *mut c_long) -> c_int| {
        let mut v: c_long = 0;
        f(mem, &mut v);
        v as i64
    };
    counts.steps += get(CVodeGetNumSteps);
    counts.rejected += get(CVodeGetNumErrTestFails);
    counts.jacobians += get(CVodeGetNumJacEvals);
    counts.setups += get(CVodeGetNumLinSolvSetups);
}

fn check(flag: c_int, what: &str) -> Result<(), String> {
    if flag < 0 {
        Err(format!("{what} failed with flag {flag}"))
    } else {
        Ok(())
    }
}
