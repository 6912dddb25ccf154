//! The equations of motion M(q) u̇ = Q(q, u, t) in minimal coordinates, with preallocated
//! work space: the right-hand side and its Jacobian-vector product never allocate.

use nalgebra::{Cholesky, DMatrix, DVector, Vector2, Vector3};

use crate::block_cholesky::{BlockCholesky, Slot};
use crate::body::Motion;
use crate::elements::{ElementContext, ForceElement, Loads};
use crate::error::{NonFinite, SimulationError};
use crate::model::Model;
use crate::tree::{Anchor, Kinematics};

/// The first failure of an element inside the right-hand side.
#[derive(Debug, Clone)]
pub(crate) struct Failure {
    pub time: f64,
    pub element: String,
    pub mode: String,
    pub cause: String,
}

impl Failure {
    /// The simulation error it is.
    pub(crate) fn into_error(self) -> SimulationError {
        SimulationError::Element {
            time: self.time,
            element: self.element,
            mode: self.mode,
            cause: self.cause,
        }
    }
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
///
/// # The hybrid layer: driving it yourself
///
/// A model's friction elements switch modes (Forward / Stuck / Backward) and its contacts
/// close and open; an external integrator (CVODE, an FMU master, a fixed-step real-time
/// stepper) runs any model, locks included, with the same calls [`simulate`](crate::simulate)
/// makes:
///
/// 1. at the start, [`Dynamics::update_modes`] on the initial state: the modes made
///    consistent (a mesh at rest may be stuck), the stuck elements' relative rates pinned;
/// 2. integrate [`Dynamics::derivative`] and watch the [`Dynamics::guard_count`] functions of
///    [`Dynamics::guards`]: an event lies where one changes sign;
/// 3. at an event (located to the driver's accuracy), [`Dynamics::update_modes`] on the
///    state there, then restart the integrator from the state it returns (the derivative
///    jumps: a multistep method starts again at order 1);
/// 4. restart likewise at every time of [`Dynamics::breakpoints`] (signals with a kink or a
///    jump), without a mode update;
/// 5. after every accepted step, [`Dynamics::take_failure`]: an element that failed inside
///    the right-hand side (a law out of its domain) ends the run with its error; then
///    [`Dynamics::settle_modes`] on the step's end state (no restart).
///
/// [`Dynamics::pin_locks`] alone removes the drift of a stuck element's relative rate (the
/// lock holds the relative acceleration at zero; a fixed-step driver may pin after each step).
/// A driver that skips the guards integrates the modes found at the start, which is wrong as
/// soon as an element should switch.
#[derive(Debug, Clone)]
pub struct Dynamics {
    pub(crate) model: Model,
    pub(crate) kin: Kinematics,
    loads: Loads,
    q: Vec<f64>,
    u: Vec<f64>,
    /// The mass matrix, assembled and factorised by the tree's blocks.
    mass_factor: BlockCholesky,
    /// Where each entry [`crate::tree::Tree::mass_entries`] adds, in its order (which the
    /// tree's structure fixes): the assembly then looks nothing up.
    mass_slots: Vec<Slot>,
    accel: DVector<f64>,
    /// Work vectors of the central differences: the shifted state and the right-hand sides
    /// on either side ([`Dynamics::jacobian_vector`], `Dynamics::compressed_jacobian`).
    pub(crate) jvp_shifted: Vec<f64>,
    pub(crate) jvp_forward: Vec<f64>,
    pub(crate) jvp_backward: Vec<f64>,
    prescribed_accel: Vec<f64>,
    lock_rows: DMatrix<f64>,
    lock_bias: Vec<f64>,
    lock_prescribed_rate: Vec<f64>,
    lock_owner: Vec<usize>,
    lock_count: usize,
    lock_solutions: DMatrix<f64>,
    schur: Vec<DMatrix<f64>>,
    schur_rhs: Vec<DVector<f64>>,
    pub(crate) lock_moments: Vec<f64>,
    state_offsets: Vec<usize>,
    body_accelerations: Vec<Vector3<f64>>,
    /// A sample's state derivative and bodies' joint forces, kept from one sample to the
    /// next (no allocation each).
    sample_rates: Vec<f64>,
    sample_joint_forces: Vec<Vector2<f64>>,
    has_position: Vec<bool>,
    pub(crate) failure: Option<Failure>,
    /// The first element whose force or torque was not finite since the last accepted step.
    pub(crate) non_finite: Option<NonFinite>,
    pub(crate) counters: Counters,
    /// Whether an element may still have a mode to settle ([`Dynamics::settle_modes`]).
    unsettled: bool,
    /// Whether the derivative being evaluated is a sample's: the elements then record while
    /// they are applied, where they can ([`ForceElement::apply_and_record`]).
    ///
    /// [`ForceElement::apply_and_record`]: crate::ForceElement::apply_and_record
    sampling: bool,
    /// Per element, its part of the sample being taken.
    applied_records: Vec<AppliedRecord>,
}

/// An element's part of a sample taken while the loads are applied.
#[derive(Debug, Clone, Default)]
struct AppliedRecord {
    /// Whether the sample records the element.
    wanted: bool,
    /// Whether `values` hold its channels (else `record` is asked after the solve).
    recorded: bool,
    values: Vec<f64>,
}

impl Dynamics {
    /// Work space for `model`.
    pub fn new(model: Model) -> Self {
        let n = model.tree.dof_count;
        let total = 2 * n
            + model
                .elements
                .iter()
                .map(|e| e.state_count())
                .sum::<usize>();
        let max_locks = model.elements.iter().filter(|e| e.can_lock()).count();
        let kin = model.tree.kinematics();
        let mass_factor = BlockCholesky::new(n, model.tree.bodies.iter().map(|b| &b.dofs[..]));
        let mut mass_slots = vec![];
        model
            .tree
            .mass_entries(&kin, |k, l, _| mass_slots.push(mass_factor.slot(k, l)));
        Self {
            prescribed_accel: vec![0.0; n],
            lock_rows: DMatrix::zeros(max_locks, n),
            lock_bias: vec![0.0; max_locks],
            lock_prescribed_rate: vec![0.0; max_locks],
            lock_owner: vec![0; max_locks],
            lock_count: 0,
            lock_solutions: DMatrix::zeros(n, max_locks),
            schur: (0..=max_locks).map(|m| DMatrix::zeros(m, m)).collect(),
            schur_rhs: (0..=max_locks).map(DVector::zeros).collect(),
            lock_moments: vec![0.0; model.elements.len()],
            state_offsets: model
                .elements
                .iter()
                .scan(2 * n, |next, e| {
                    let offset = *next;
                    *next += e.state_count();
                    Some(offset)
                })
                .collect(),
            body_accelerations: vec![Vector3::zeros(); model.tree.bodies.len()],
            sample_rates: vec![0.0; total],
            sample_joint_forces: vec![Vector2::zeros(); model.tree.bodies.len()],
            has_position: model.tree.has_position_channels(),
            kin,
            loads: Loads::new(model.tree.bodies.len()),
            q: vec![0.0; n],
            u: vec![0.0; n],
            mass_factor,
            mass_slots,
            accel: DVector::zeros(n),
            jvp_shifted: vec![0.0; total],
            jvp_forward: vec![0.0; total],
            jvp_backward: vec![0.0; total],
            failure: None,
            non_finite: None,
            counters: Counters::default(),
            unsettled: true,
            sampling: false,
            applied_records: vec![AppliedRecord::default(); model.elements.len()],
            model,
        }
    }

    /// The first state of each element's auxiliary states.
    pub(crate) fn state_offsets(&self) -> &[usize] {
        &self.state_offsets
    }

    /// The mass matrix's block structure.
    pub(crate) fn mass_blocks(&self) -> &BlockCholesky {
        &self.mass_factor
    }

    /// Number of states: coordinates q, rates u, then the elements' auxiliary states.
    pub fn state_count(&self) -> usize {
        self.jvp_shifted.len()
    }

    /// The initial state vector.
    pub fn initial_state(&self) -> Vec<f64> {
        let mut x = self.model.initial_q.clone();
        x.extend_from_slice(&self.model.initial_u);
        x.resize(self.state_count(), 0.0);
        for (e, &offset) in self.model.elements.iter().zip(&self.state_offsets) {
            e.initial_state(&mut x[offset..offset + e.state_count()]);
        }
        x
    }

    /// The context of element `i` at (t, x).
    fn context<'a>(&'a self, i: usize, t: f64, x: &'a [f64]) -> ElementContext<'a> {
        element_context(
            t,
            &self.kin,
            self.lock_moments[i],
            &x[self.state_offsets[i]..self.state_offsets[i] + self.model.elements[i].state_count()],
            &self.body_accelerations,
        )
    }

    /// The current mode of every element with guards, as (element name, mode name), in
    /// element order.
    pub fn modes(&self) -> Vec<(String, &'static str)> {
        self.model
            .elements
            .iter()
            .filter(|e| e.guard_count() > 0)
            .map(|e| (e.name().to_string(), e.mode_name()))
            .collect()
    }

    /// Number of guard functions over all elements (the length of [`Dynamics::guards`]'s
    /// output); zero for a model without events, which needs no root finding.
    pub fn guard_count(&self) -> usize {
        self.model.elements.iter().map(|e| e.guard_count()).sum()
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

    /// Evaluates the element wrenches at the current kinematics. An element that fails is
    /// recorded in `failure`, the first whose wrench is not finite in `non_finite`.
    fn apply_elements(&mut self, t: f64, x: &[f64]) {
        self.add_element_loads(t, x, false);
        if self.non_finite.is_none() && !self.loads.is_finite() {
            // Cold path: apply the elements again one by one to find the culprit.
            self.non_finite = self.add_element_loads(t, x, true);
            self.add_element_loads(t, x, false);
        }
    }

    /// Clears the loads and adds every element's wrench. With `find_non_finite` it stops at
    /// the first element after which the loads are not finite, and returns it.
    fn add_element_loads(&mut self, t: f64, x: &[f64], find_non_finite: bool) -> Option<NonFinite> {
        self.loads.clear();
        for (i, (e, &offset)) in self
            .model
            .elements
            .iter()
            .zip(&self.state_offsets)
            .enumerate()
        {
            let ctx = element_context(t, &self.kin, 0.0, &x[offset..offset + e.state_count()], &[]);
            let record = &mut self.applied_records[i];
            let applied = if self.sampling && record.wanted {
                record.values.clear();
                e.apply_and_record(&ctx, &mut self.loads, &mut record.values)
                    .map(|recorded| record.recorded = recorded)
            } else {
                e.apply(&ctx, &mut self.loads)
            };
            if let Err(err) = applied {
                if self.failure.is_none() {
                    self.failure = Some(Failure {
                        time: t,
                        element: e.name().to_string(),
                        mode: e.mode_name().to_string(),
                        cause: err.cause,
                    });
                }
            }
            if find_non_finite && !self.loads.is_finite() {
                return Some(NonFinite {
                    time: t,
                    element: e.name().to_string(),
                    mode: e.mode_name(),
                });
            }
        }
        None
    }

    /// Solves the equations of motion at (t, x): u̇ into `accel`, the lock moments of stuck
    /// elements into `lock_moments` (no allocation).
    fn solve(&mut self, t: f64, x: &[f64]) {
        let n = self.model.tree.dof_count;
        self.update_kinematics(t, x);
        self.apply_elements(t, x);
        self.mass_factor.clear();
        let (mass, slots) = (&mut self.mass_factor, &self.mass_slots);
        let mut next = 0;
        self.model.tree.mass_entries(&self.kin, |_, _, v| {
            mass.add_at(slots[next], v);
            next += 1;
        });
        let forces = self.accel.as_mut_slice();
        forces.fill(0.0);
        self.model.tree.add_generalized_forces(
            &self.kin,
            self.loads.wrenches(),
            self.model.gravity,
            forces,
        );
        for (k, m) in self.model.tree.motions.iter().enumerate() {
            let a = match m {
                Motion::Free => continue,
                Motion::Position { signal } => signal.second_derivative(t),
                Motion::Speed { signal } => signal.derivative(t),
                Motion::Acceleration { signal } => signal.value(t),
            };
            self.prescribed_accel[k] = a;
            self.mass_factor.prescribe(k, a, forces);
        }
        self.gather_locks();
        self.lock_moments.fill(0.0);
        if !self.mass_factor.factor() {
            // Not positive definite (cannot happen for a validated tree): poison the step.
            self.accel.fill(f64::NAN);
            return;
        }
        self.mass_factor.solve(self.accel.as_mut_slice());
        let m = self.lock_count;
        if m > 0 {
            // Y = M⁻¹ Gᵀ, then (G Y) λ = −(c + G u̇₀), u̇ = u̇₀ + Y λ.
            for j in 0..m {
                for k in 0..n {
                    self.lock_solutions[(k, j)] = self.lock_rows[(j, k)];
                }
            }
            self.mass_factor.solve_columns(&mut self.lock_solutions, m);
            let mut rhs = std::mem::take(&mut self.schur_rhs[m]);
            for j in 0..m {
                let g_u = (0..n)
                    .map(|k| self.lock_rows[(j, k)] * self.accel[k])
                    .sum::<f64>();
                rhs[j] = -(self.lock_bias[j] + g_u);
            }
            self.schur_solve(&mut rhs);
            for j in 0..m {
                for k in 0..n {
                    self.accel[k] += self.lock_solutions[(k, j)] * rhs[j];
                }
                // Generalised force Gᵀλ: +λ on anchor a, −λ on b; the element's moment is −λ.
                self.lock_moments[self.lock_owner[j]] = -rhs[j];
            }
            self.schur_rhs[m] = rhs;
        }
    }

    /// Rows G (relative angular rate of each active lock), the bias c_θa − c_θb (with the
    /// prescribed accelerations moved into it) and the prescribed part of G u.
    fn gather_locks(&mut self) {
        let n = self.model.tree.dof_count;
        let mut m = 0;
        for (i, e) in self.model.elements.iter().enumerate() {
            let Some((a, b)) = e.lock() else { continue };
            let (mut bias, mut prescribed_rate) = (0.0, 0.0);
            for k in 0..n {
                let row = |anchor: Anchor| match anchor {
                    Anchor::Housing => 0.0,
                    Anchor::Body(i) => self.kin.jacobian[(3 * i + 2, k)],
                };
                let g = row(a) - row(b);
                if matches!(self.model.tree.motions[k], Motion::Free) {
                    self.lock_rows[(m, k)] = g;
                } else {
                    self.lock_rows[(m, k)] = 0.0;
                    bias += g * self.prescribed_accel[k];
                    prescribed_rate += g * self.u[k];
                }
            }
            let c = |anchor: Anchor| match anchor {
                Anchor::Housing => 0.0,
                Anchor::Body(i) => self.kin.bias[i].z,
            };
            self.lock_bias[m] = bias + c(a) - c(b);
            self.lock_prescribed_rate[m] = prescribed_rate;
            self.lock_owner[m] = i;
            m += 1;
        }
        self.lock_count = m;
    }

    /// Solves (G Y) z = rhs in place for the active locks. A lock that cannot act (it only
    /// involves prescribed coordinates) gets z = 0; dependent locks (a closed loop of stuck
    /// elements) make G Y singular and are regularised by 1e-12 of its largest diagonal (the
    /// lock moments are then statically indeterminate; the held motion creeps at ~1e-10 rad/s).
    fn schur_solve(&mut self, rhs: &mut DVector<f64>) {
        let m = self.lock_count;
        for regularisation in [0.0, 1e-12] {
            let mut s = std::mem::take(&mut self.schur[m]);
            self.fill_schur(&mut s, rhs, regularisation);
            match Cholesky::new(s) {
                Some(chol) => {
                    chol.solve_mut(rhs);
                    self.schur[m] = chol.unpack();
                    return;
                }
                None => self.schur[m] = DMatrix::zeros(m, m),
            }
        }
        rhs.fill(f64::NAN);
    }

    /// S = G Y (+ regularisation × max diag on the diagonal); inert locks get an identity row.
    fn fill_schur(&self, s: &mut DMatrix<f64>, rhs: &mut DVector<f64>, regularisation: f64) {
        let (m, n) = (self.lock_count, self.model.tree.dof_count);
        for i in 0..m {
            for j in 0..m {
                s[(i, j)] = (0..n)
                    .map(|k| self.lock_rows[(i, k)] * self.lock_solutions[(k, j)])
                    .sum();
            }
        }
        let scale = (0..m).map(|i| s[(i, i)]).fold(0.0, f64::max);
        for i in 0..m {
            if s[(i, i)] <= 1e-14 * scale || scale == 0.0 {
                s.row_mut(i).fill(0.0);
                s.column_mut(i).fill(0.0);
                s[(i, i)] = 1.0;
                rhs[i] = 0.0;
            } else {
                s[(i, i)] += regularisation * scale;
            }
        }
    }

    /// dx/dt = (u, u̇) at time `t` (s) and state `x` = (q, u); `dx` has the state's length.
    pub fn derivative(&mut self, t: f64, x: &[f64], dx: &mut [f64]) {
        self.counters.rhs += 1;
        let n = self.model.tree.dof_count;
        self.solve(t, x);
        dx[..n].copy_from_slice(&self.u);
        dx[n..2 * n].copy_from_slice(self.accel.as_slice());
        if dx.len() > 2 * n {
            self.update_body_accelerations();
            for i in 0..self.model.elements.len() {
                let (offset, count) = (self.state_offsets[i], self.model.elements[i].state_count());
                let ctx = self.context(i, t, x);
                self.model.elements[i].state_derivative(&ctx, &mut dx[offset..offset + count]);
            }
        }
    }

    /// Body accelerations J u̇ + c after a solve.
    fn update_body_accelerations(&mut self) {
        let j = &self.kin.jacobian;
        for (i, b) in self.model.tree.bodies.iter().enumerate() {
            let mut a = self.kin.bias[i];
            for &k in &b.dofs {
                for r in 0..3 {
                    a[r] += j[(3 * i + r, k)] * self.accel[k];
                }
            }
            self.body_accelerations[i] = a;
        }
    }

    /// Makes every active lock's relative rate exactly zero in `x` by the smallest
    /// mass-weighted change of the free rates (a tiny impulse), as a stuck element demands
    /// after an event; positions and the elements' states are left alone, and so is `x` when
    /// no element is stuck. [`Dynamics::update_modes`] calls it.
    pub fn pin_locks(&mut self, t: f64, x: &mut [f64]) {
        let n = self.model.tree.dof_count;
        self.solve(t, x);
        let m = self.lock_count;
        if m == 0 {
            return;
        }
        let mut r = std::mem::take(&mut self.schur_rhs[m]);
        for j in 0..m {
            r[j] = (0..n)
                .map(|k| self.lock_rows[(j, k)] * x[n + k])
                .sum::<f64>()
                + self.lock_prescribed_rate[j];
        }
        self.schur_solve(&mut r);
        for k in 0..n {
            if matches!(self.model.tree.motions[k], Motion::Free) {
                x[n + k] -= (0..m)
                    .map(|j| self.lock_solutions[(k, j)] * r[j])
                    .sum::<f64>();
            }
        }
        self.schur_rhs[m] = r;
    }

    /// Jacobian-vector product (∂f/∂x) v by a central difference,
    /// (f(x + εv) − f(x − εv)) / 2ε with ε = [`jacobian_step`]`(s) / ‖v‖∞`, s the largest
    /// |xᵢ| where vᵢ ≠ 0 (an absolute step of 1e-9, independent of the size of the state up
    /// to 4.4e3), into `jv`; `v` and `jv` have the state's length. Two RHS evaluations per
    /// product, truncation error O(ε²), no allocation; zero for v = 0. Why central and why
    /// this step: docs/decisions.md §5, §11, §14 and §42.
    pub fn jacobian_vector(&mut self, t: f64, x: &[f64], v: &[f64], jv: &mut [f64]) {
        self.counters.jvp += 1;
        let (v_max, x_max) = x
            .iter()
            .zip(v)
            .filter(|(_, &vi)| vi != 0.0)
            .fold((0.0f64, 0.0f64), |(vm, xm), (xi, vi)| {
                (vm.max(vi.abs()), xm.max(xi.abs()))
            });
        if v_max == 0.0 {
            jv.fill(0.0);
            return;
        }
        let eps = jacobian_step(x_max) / v_max;
        let mut shifted = std::mem::take(&mut self.jvp_shifted);
        let mut forward = std::mem::take(&mut self.jvp_forward);
        let mut backward = std::mem::take(&mut self.jvp_backward);
        for (sign, out) in [(1.0, &mut forward), (-1.0, &mut backward)] {
            for ((s, &xi), &vi) in shifted.iter_mut().zip(x).zip(v) {
                *s = xi + sign * eps * vi;
            }
            self.derivative(t, &shifted, out);
        }
        for ((out, &f), &b) in jv.iter_mut().zip(&forward).zip(&backward) {
            *out = (f - b) / (2.0 * eps);
        }
        self.jvp_shifted = shifted;
        self.jvp_forward = forward;
        self.jvp_backward = backward;
    }

    /// The guard values of all elements at time `t` and state `x` into `g` (length
    /// [`Dynamics::guard_count`]): an element's mode is due to change where one of its guards
    /// changes sign (a sliding mesh's relative speed, a stuck one's lock moment against its
    /// limit, a contact's clearance). Stuck elements' guards need their lock moments, so with
    /// a lock in the model this solves the equations of motion (the cost of one
    /// [`Dynamics::derivative`]).
    pub fn guards(&mut self, t: f64, x: &[f64], g: &mut [f64]) {
        if self.model.elements.iter().any(|e| e.lock().is_some()) {
            self.solve(t, x); // stuck elements' guards need their lock moments
        } else {
            self.update_kinematics(t, x);
            self.lock_moments.fill(0.0);
        }
        g.fill(1.0);
        let mut offset = 0;
        for (i, e) in self.model.elements.iter().enumerate() {
            let n = e.guard_count();
            e.guards(&self.context(i, t, x), &mut g[offset..offset + n]);
            offset += n;
        }
    }

    /// Lets every element update its mode at time `t` and state `x` until the modes are
    /// consistent (a stuck element may find its lock moment beyond the static limit and
    /// slide, which changes the others' moments; at most 20 rounds); stuck elements get their
    /// relative rate pinned to zero in `x` ([`Dynamics::pin_locks`]). Returns (element index
    /// in [`Model::elements`], new mode name) for every change, in order; empty when every
    /// mode was consistent already.
    pub fn update_modes(&mut self, t: f64, x: &mut [f64]) -> Vec<(usize, &'static str)> {
        let mut changed = vec![];
        for _ in 0..20 {
            self.solve(t, x);
            let before = changed.len();
            self.for_each_element_mut(t, x, |i, e, ctx| {
                if let Some(mode) = e.update_mode(ctx) {
                    changed.push((i, mode));
                }
            });
            if changed.len() == before {
                break;
            }
            self.pin_locks(t, x);
        }
        changed
    }

    /// Settles, after an accepted step ending at (`t`, `x`), the modes the state has made
    /// definite where the switch changes no force (a stiction mesh that started unloaded
    /// takes the direction of its first load, [`ForceElement::settle_mode`]): no event, no
    /// restart. Free once no element has such a mode open (the usual case after the first
    /// steps).
    ///
    /// [`ForceElement::settle_mode`]: crate::ForceElement::settle_mode
    pub fn settle_modes(&mut self, t: f64, x: &[f64]) {
        if !self.unsettled {
            return;
        }
        // Loads depend on the kinematics alone; the lock moments (friction) are not needed.
        self.update_kinematics(t, x);
        let mut open = false;
        self.for_each_element_mut(t, x, |_, e, ctx| open |= e.settle_mode(ctx));
        self.unsettled = open;
    }

    /// Calls `f` with each element (index, element, its context at (`t`, `x`) from the
    /// kinematics and lock moments computed last; no body accelerations).
    fn for_each_element_mut(
        &mut self,
        t: f64,
        x: &[f64],
        mut f: impl FnMut(usize, &mut dyn ForceElement, &ElementContext),
    ) {
        for (i, e) in self.model.elements.iter_mut().enumerate() {
            let offset = self.state_offsets[i];
            let ctx = element_context(
                t,
                &self.kin,
                self.lock_moments[i],
                &x[offset..offset + e.state_count()],
                &[],
            );
            f(i, e.as_mut(), &ctx);
        }
    }

    /// The first failure of an element inside the right-hand side since the last call (a law
    /// evaluated out of its domain, with the time, element and mode), as the error
    /// [`simulate`](crate::simulate) would end with. A driver checks it after every accepted
    /// step.
    pub fn take_failure(&mut self) -> Option<SimulationError> {
        self.failure.take().map(Failure::into_error)
    }

    /// Calls `record` of every element at (t, x), after `derivative`.
    /// Checks that every element records exactly as many values as it names channels (an
    /// element that does not would shift every later column of the result).
    pub(crate) fn check_channel_contract(&self, t: f64, x: &[f64]) -> Result<(), SimulationError> {
        let mut out = vec![];
        for (i, e) in self.model.elements.iter().enumerate() {
            out.clear();
            e.record(&self.context(i, t, x), &mut out);
            let named = e.channels().len();
            if out.len() != named {
                return Err(SimulationError::Element {
                    time: t,
                    element: e.name().to_string(),
                    mode: String::new(),
                    cause: format!(
                        "it records {} values for its {named} channels (its result columns would shift)",
                        out.len()
                    ),
                });
            }
        }
        Ok(())
    }

    /// The values of every channel of [`Model::channels`] at (t, x), in that order, into
    /// `row` (cleared first).
    pub fn channel_values(&mut self, t: f64, x: &[f64], row: &mut Vec<f64>) {
        self.channel_values_of(t, x, None, row);
    }

    /// [`Dynamics::channel_values`], but of a [`SampleSelection`] only when one is given: the
    /// elements it leaves out are not asked and their channels' places hold zeros, as do the
    /// bearing forces when it does not want them. Where nothing selected needs the solve of
    /// the equations of motion (no bearing force, no locked element, none that records
    /// accelerations), the sample only updates the kinematics and asks the selected elements
    /// (docs/decisions.md §39). Returns whether it evaluated the right-hand side.
    pub(crate) fn channel_values_of(
        &mut self,
        t: f64,
        x: &[f64],
        selection: Option<SampleSelection<'_>>,
        row: &mut Vec<f64>,
    ) -> bool {
        let solve = selection.is_none_or(|s| {
            s.bearing_forces
                || self
                    .model
                    .elements
                    .iter()
                    .zip(s.elements)
                    .any(|(e, &(recorded, _))| {
                        recorded && (e.lock().is_some() || e.records_accelerations())
                    })
        });
        let elements = selection.map(|s| s.elements);
        for (i, r) in self.applied_records.iter_mut().enumerate() {
            r.wanted = solve && elements.is_none_or(|s| s[i].0);
            r.recorded = false;
        }
        if solve {
            let mut dx = std::mem::take(&mut self.sample_rates);
            dx.resize(x.len(), 0.0);
            self.sampling = true;
            self.derivative(t, x, &mut dx);
            self.sampling = false;
            self.sample_rates = dx;
            self.failure = None;
            // `derivative` updates them only for a model with auxiliary states.
            self.update_body_accelerations();
            self.update_joint_forces();
        } else {
            self.update_kinematics(t, x);
        }
        let bearings = solve.then_some(&self.sample_joint_forces);
        row.clear();
        for (i, f) in self.kin.frames.iter().enumerate() {
            row.extend([f.angle, f.angular_velocity]);
            if self.has_position[i] {
                let bearing = bearings.as_ref().map_or(Vector2::zeros(), |b| b[i]);
                row.extend([
                    f.position.x,
                    f.position.y,
                    f.velocity.x,
                    f.velocity.y,
                    bearing.x,
                    bearing.y,
                ]);
            }
        }
        for (i, e) in self.model.elements.iter().enumerate() {
            match elements.map(|r| r[i]) {
                Some((false, count)) => row.resize(row.len() + count, 0.0),
                _ if self.applied_records[i].recorded => {
                    row.extend_from_slice(&self.applied_records[i].values)
                }
                _ if solve => e.record(&self.context(i, t, x), row),
                _ => {
                    let state = &x[self.state_offsets[i]..self.state_offsets[i] + e.state_count()];
                    e.record(&element_context(t, &self.kin, 0.0, state, &[]), row)
                }
            }
        }
        solve
    }

    /// The places of the bearing-force channels in [`Model::channels`] (and in a row of
    /// [`Dynamics::channel_values`]).
    pub(crate) fn bearing_force_places(&self) -> Vec<usize> {
        let mut places = vec![];
        let mut place = 0;
        for &position in &self.has_position {
            place += 2; // φ, ω
            if position {
                places.extend([place + 4, place + 5]); // after x, y, vx, vy
                place += 6;
            }
        }
        places
    }

    /// The model (its elements in their current modes).
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The name of every state: `q:<coordinate>` and `u:<coordinate>` for the joint
    /// coordinates and rates, `<element>.state<i>` for the elements' auxiliary states.
    pub fn state_names(&self) -> Vec<String> {
        let coordinates = self.model.tree.coordinate_names();
        let mut names: Vec<String> = coordinates.iter().map(|c| format!("q:{c}")).collect();
        names.extend(coordinates.iter().map(|c| format!("u:{c}")));
        for e in &self.model.elements {
            names.extend((0..e.state_count()).map(|i| format!("{}.state{i}", e.name())));
        }
        names
    }

    /// The inputs of every element (offsets added to their signals), in element order.
    pub fn inputs(&self) -> Vec<(String, &'static str)> {
        self.model
            .elements
            .iter()
            .flat_map(|e| e.inputs())
            .map(|c| (c.name, c.unit))
            .collect()
    }

    /// Sets input `k` (numbered as in [`Dynamics::inputs`]) to `value`; false when there is
    /// no such input.
    pub fn set_input(&mut self, k: usize, value: f64) -> bool {
        let mut first = 0;
        for e in &mut self.model.elements {
            let count = e.inputs().len();
            if k < first + count {
                e.set_input(k - first, value);
                return true;
            }
            first += count;
        }
        false
    }

    /// The generalised force of element `i` alone at (t, x) (Σ Jᵀ of its wrenches, without
    /// a lock moment) into `out` (length: the number of coordinates).
    pub(crate) fn element_generalized_force(
        &mut self,
        i: usize,
        t: f64,
        x: &[f64],
        out: &mut [f64],
    ) {
        self.update_kinematics(t, x);
        self.loads.clear();
        let e = &self.model.elements[i];
        let offset = self.state_offsets[i];
        let ctx = element_context(t, &self.kin, 0.0, &x[offset..offset + e.state_count()], &[]);
        // A failing element contributes nothing here; the simulation reports its failure.
        let _ = e.apply(&ctx, &mut self.loads);
        out.fill(0.0);
        self.model
            .tree
            .add_load_forces(&self.kin, self.loads.wrenches(), out);
    }

    /// The excitation frequencies (Hz) of every element at (t, x) (see
    /// [`ForceElement::excitations`](crate::ForceElement::excitations)), without repeats of
    /// a name.
    pub fn excitations(&mut self, t: f64, x: &[f64]) -> Vec<(String, f64)> {
        self.update_kinematics(t, x);
        let mut out = vec![];
        for (i, e) in self.model.elements.iter().enumerate() {
            e.excitations(&self.context(i, t, x), &mut out);
        }
        let mut seen = std::collections::HashSet::new();
        out.retain(|(name, _)| seen.insert(name.clone()));
        out
    }

    /// The joint reaction force on each body from its parent (world frame), after
    /// `derivative`, into `sample_joint_forces`.
    fn update_joint_forces(&mut self) {
        let tree = &self.model.tree;
        let j = &self.kin.jacobian;
        let f = &mut self.sample_joint_forces;
        f.fill(Vector2::zeros());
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
    }
}

/// What a sample records ([`Dynamics::channel_values_of`]): per element, whether one of its
/// channels is recorded and how many it has, and whether a bearing force is recorded.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SampleSelection<'a> {
    /// Per element: (recorded, channel count).
    pub(crate) elements: &'a [(bool, usize)],
    /// Whether a body's bearing force is among the recorded channels.
    pub(crate) bearing_forces: bool,
}

/// An element's context from the engine's parts.
fn element_context<'a>(
    time: f64,
    kinematics: &'a Kinematics,
    lock_moment: f64,
    state: &'a [f64],
    accelerations: &'a [Vector3<f64>],
) -> ElementContext<'a> {
    ElementContext {
        lock_moment,
        state,
        accelerations,
        ..ElementContext::new(time, kinematics)
    }
}

/// The absolute step of the central differences of the Newton Jacobian for a state of
/// order one (rad, m, rad/s, m/s): 1e-9. A lightly loaded mesh sits a fraction of a
/// nanometre into its flank (a compression of F / c, 0.2 nm at 7 mN on the nonlinear law's
/// 3e7 N/m at zero); a step that moves the mesh further than that reaches past the contact's
/// onset, and its difference quotient takes the stiffness for a fraction of what it is
/// (√ε_mach = 1.5e-8 rad gave three quarters of it on the TVD rig's superimposing gear).
/// At 1e-9 a wheel of 10 mm base radius moves its mesh by 1e-11 m (docs/decisions.md §42).
pub const JACOBIAN_STEP: f64 = 1e-9;

/// The central-difference step for a state of magnitude `magnitude`: [`JACOBIAN_STEP`], or
/// 2¹⁰ ulps of the state where that is larger (above 4.4e3 — wheel angles after long runs),
/// so that x ± ε stays exact to 1e-3 of the step.
pub fn jacobian_step(magnitude: f64) -> f64 {
    JACOBIAN_STEP.max(1024.0 * f64::EPSILON * magnitude)
}
