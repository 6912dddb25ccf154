//! The equations of motion M(q) u̇ = Q(q, u, t) in minimal coordinates, with preallocated
//! work space: the right-hand side and its Jacobian-vector product never allocate.

use nalgebra::{Cholesky, DMatrix, DVector, Vector2};

use crate::body::Motion;
use crate::elements::{ElementContext, Loads};
use crate::model::Model;
use crate::tree::Kinematics;

/// The first failure of an element inside the right-hand side.
#[derive(Debug, Clone)]
pub(crate) struct Failure {
    pub time: f64,
    pub element: String,
    pub mode: String,
    pub cause: String,
}

/// Counters of right-hand-side work.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Counters {
    pub rhs: usize,
    pub jvp: usize,
}

/// The equations of motion of a model with their work space: x = (q, u), dx/dt = (u, u̇).
///
/// [`simulate`](crate::simulate) drives it; it is public for benchmarks, linearisation and
/// custom drivers. [`Dynamics::derivative`] and [`Dynamics::jacobian_vector`] do not allocate.
#[derive(Debug)]
pub struct Dynamics {
    pub(crate) model: Model,
    pub(crate) kin: Kinematics,
    loads: Loads,
    q: Vec<f64>,
    u: Vec<f64>,
    mass: DMatrix<f64>,
    factor: DMatrix<f64>,
    accel: DVector<f64>,
    jvp_point: Vec<f64>,
    jvp_base: Vec<f64>,
    jvp_shifted: Vec<f64>,
    jvp_result: Vec<f64>,
    jvp_time: f64,
    pub(crate) failure: Option<Failure>,
    pub(crate) counters: Counters,
}

impl Dynamics {
    /// Work space for `model`.
    pub fn new(model: Model) -> Self {
        let n = model.tree.dof_count;
        Self {
            kin: model.tree.kinematics(),
            loads: Loads::new(model.tree.bodies.len()),
            q: vec![0.0; n],
            u: vec![0.0; n],
            mass: DMatrix::zeros(n, n),
            factor: DMatrix::zeros(n, n),
            accel: DVector::zeros(n),
            jvp_point: vec![f64::NAN; 2 * n],
            jvp_base: vec![0.0; 2 * n],
            jvp_shifted: vec![0.0; 2 * n],
            jvp_result: vec![0.0; 2 * n],
            jvp_time: f64::NAN,
            failure: None,
            counters: Counters::default(),
            model,
        }
    }

    /// Number of states: coordinates and rates.
    pub fn state_count(&self) -> usize {
        2 * self.model.tree.dof_count
    }

    /// The initial state vector.
    pub fn initial_state(&self) -> Vec<f64> {
        let mut x = self.model.initial_q.clone();
        x.extend_from_slice(&self.model.initial_u);
        x
    }

    /// Number of guard functions over all elements (at least one, a constant, for the solver).
    pub(crate) fn guard_count(&self) -> usize {
        self.model
            .elements
            .iter()
            .map(|e| e.guard_count())
            .sum::<usize>()
            .max(1)
    }

    /// Sets q, u from the state, applies prescribed motions and runs forward kinematics.
    pub(crate) fn update_kinematics(&mut self, t: f64, x: &[f64]) {
        let n = self.model.tree.dof_count;
        self.q.copy_from_slice(&x[..n]);
        self.u.copy_from_slice(&x[n..2 * n]);
        for (k, m) in self.model.tree.motions.iter().enumerate() {
            match m {
                Motion::Position { signal } => {
                    self.q[k] = signal.value(t);
                    self.u[k] = signal.derivative(t);
                }
                Motion::Speed { signal } => self.u[k] = signal.value(t),
                Motion::Free | Motion::Acceleration { .. } => {}
            }
        }
        self.model.tree.forward(&self.q, &self.u, &mut self.kin);
    }

    /// Evaluates the element wrenches at the current kinematics.
    fn apply_elements(&mut self, t: f64) {
        self.loads.clear();
        let ctx = ElementContext {
            time: t,
            kinematics: &self.kin,
        };
        for e in &self.model.elements {
            if let Err(err) = e.apply(&ctx, &mut self.loads) {
                if self.failure.is_none() {
                    self.failure = Some(Failure {
                        time: t,
                        element: e.name().to_string(),
                        mode: e.mode_name().to_string(),
                        cause: err.cause,
                    });
                }
            }
        }
    }

    /// dx/dt = (u, u̇) at time `t` (s) and state `x` = (q, u); `dx` has the state's length.
    pub fn derivative(&mut self, t: f64, x: &[f64], dx: &mut [f64]) {
        self.counters.rhs += 1;
        let n = self.model.tree.dof_count;
        self.update_kinematics(t, x);
        self.apply_elements(t);
        self.mass.fill(0.0);
        self.model.tree.add_mass_matrix(&self.kin, &mut self.mass);
        let forces = self.accel.as_mut_slice();
        forces.fill(0.0);
        self.model
            .tree
            .add_generalized_forces(&self.kin, &self.loads, self.model.gravity, forces);
        for (k, m) in self.model.tree.motions.iter().enumerate() {
            let a = match m {
                Motion::Free => continue,
                Motion::Position { signal } => signal.second_derivative(t),
                Motion::Speed { signal } => signal.derivative(t),
                Motion::Acceleration { signal } => signal.value(t),
            };
            for (i, f) in forces.iter_mut().enumerate() {
                *f -= self.mass[(i, k)] * a;
                self.mass[(i, k)] = 0.0;
                self.mass[(k, i)] = 0.0;
            }
            self.mass[(k, k)] = 1.0;
            forces[k] = a;
        }
        let mut factor = std::mem::take(&mut self.factor);
        factor.copy_from(&self.mass);
        match Cholesky::new(factor) {
            Some(chol) => {
                chol.solve_mut(&mut self.accel);
                self.factor = chol.unpack();
            }
            None => {
                // Not positive definite (cannot happen for a validated tree): poison the step.
                self.factor = DMatrix::zeros(n, n);
                self.accel.fill(f64::NAN);
            }
        }
        dx[..n].copy_from_slice(&self.u);
        dx[n..2 * n].copy_from_slice(self.accel.as_slice());
    }

    /// Jacobian-vector product (∂f/∂x) v by a forward difference (the base value is cached for
    /// the repeated calls diffsol makes at one point while it builds the Jacobian).
    pub fn jacobian_vector(&mut self, t: f64, x: &[f64], v: &[f64], jv: &mut [f64]) {
        self.counters.jvp += 1;
        let v_max = v.iter().fold(0.0f64, |m, &a| m.max(a.abs()));
        if v_max == 0.0 {
            jv.fill(0.0);
            return;
        }
        if t != self.jvp_time || x != self.jvp_point.as_slice() {
            let mut base = std::mem::take(&mut self.jvp_base);
            self.derivative(t, x, &mut base);
            self.jvp_base = base;
            self.jvp_point.copy_from_slice(x);
            self.jvp_time = t;
        }
        let x_max = x.iter().fold(0.0f64, |m, &a| m.max(a.abs()));
        let eps = f64::EPSILON.sqrt() * (1.0 + x_max) / v_max;
        for ((s, &xi), &vi) in self.jvp_shifted.iter_mut().zip(x).zip(v) {
            *s = xi + eps * vi;
        }
        let shifted = std::mem::take(&mut self.jvp_shifted);
        let mut result = std::mem::take(&mut self.jvp_result);
        self.derivative(t, &shifted, &mut result);
        for ((out, &r), &b) in jv.iter_mut().zip(&result).zip(&self.jvp_base) {
            *out = (r - b) / eps;
        }
        self.jvp_shifted = shifted;
        self.jvp_result = result;
    }

    /// Forgets the cached Jacobian base point (after a mode change).
    pub(crate) fn invalidate_cache(&mut self) {
        self.jvp_time = f64::NAN;
    }

    /// Guard values of all elements at (t, x).
    pub(crate) fn guards(&mut self, t: f64, x: &[f64], g: &mut [f64]) {
        self.update_kinematics(t, x);
        g.fill(1.0);
        let ctx = ElementContext {
            time: t,
            kinematics: &self.kin,
        };
        let mut offset = 0;
        for e in &self.model.elements {
            let n = e.guard_count();
            e.guards(&ctx, &mut g[offset..offset + n]);
            offset += n;
        }
    }

    /// Lets every element update its mode at (t, x); returns (element, new mode) of changes.
    pub(crate) fn update_modes(&mut self, t: f64, x: &[f64]) -> Vec<(usize, &'static str)> {
        self.update_kinematics(t, x);
        let ctx = ElementContext {
            time: t,
            kinematics: &self.kin,
        };
        let mut changed = vec![];
        for (i, e) in self.model.elements.iter_mut().enumerate() {
            if let Some(mode) = e.update_mode(&ctx) {
                changed.push((i, mode));
            }
        }
        self.invalidate_cache();
        changed
    }

    /// Joint reaction force on each body from its parent (world frame), after `derivative`.
    pub(crate) fn joint_forces(&self) -> Vec<Vector2<f64>> {
        let tree = &self.model.tree;
        let j = &self.kin.jacobian;
        let mut f = vec![Vector2::zeros(); tree.bodies.len()];
        for (i, b) in tree.bodies.iter().enumerate().rev() {
            let r = 3 * i;
            let mut a = Vector2::new(self.kin.bias[i].x, self.kin.bias[i].y);
            for &k in &b.dofs {
                a += Vector2::new(j[(r, k)], j[(r + 1, k)]) * self.accel[k];
            }
            f[i] += a * b.mass - self.loads.force(i) - self.model.gravity * b.mass;
            if let Some(p) = b.parent {
                let fi = f[i];
                f[p] += fi;
            }
        }
        f
    }
}
