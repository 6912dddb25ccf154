//! The equations of motion as diffsol's equation traits: the right-hand side, its
//! Jacobian-vector product and — instead of diffsol's one product per state — the Jacobian
//! on its structural pattern by compressed central differences (`crate::sparsity`), the
//! guards as root functions (none for a model without guards) and the initial state. One
//! implementation for every matrix type: dense (nalgebra) and sparse (faer) alike.

use std::cell::RefCell;

use diffsol::{
    ConstantOp, FaerVec, LaError, Matrix, NalgebraVec, NonLinearOp, NonLinearOpJacobian,
    OdeEquations, OdeEquationsRef, Op, ParameterisedOp, UnitCallable, Vector, VectorIndex,
};

use diffsol::matrix::sparsity::MatrixSparsity;
use diffsol::VectorCommon;

use crate::sparsity::JacobianPattern;
use crate::system::Dynamics;

/// A state vector whose values the host reads and writes as one slice.
pub(crate) trait HostVector: Vector<T = f64> {
    /// The values.
    fn values(&self) -> &[f64];
    /// The values, writable.
    fn values_mut(&mut self) -> &mut [f64];
}

impl HostVector for NalgebraVec<f64> {
    fn values(&self) -> &[f64] {
        self.batch_as_slice(0)
    }
    fn values_mut(&mut self) -> &mut [f64] {
        self.batch_as_mut_slice(0)
    }
}

impl HostVector for FaerVec<f64> {
    fn values(&self) -> &[f64] {
        self.inner()
            .col(0)
            .try_as_col_major()
            .map(|c| c.as_slice())
            .unwrap_or(&[])
    }
    fn values_mut(&mut self) -> &mut [f64] {
        self.inner_mut()
            .col_mut(0)
            .try_as_col_major_mut()
            .map(|c| c.as_slice_mut())
            .unwrap_or(&mut [])
    }
}

/// The Jacobian's pattern in the current modes and where its entries go in the matrix.
struct Layout<M: Matrix> {
    /// The elements locked when the pattern was made.
    locked: Vec<bool>,
    pattern: JacobianPattern,
    /// Where each pattern entry goes in the matrix's data, and where it comes from in
    /// `values` (0, 1, …).
    destination: <M::V as Vector>::Index,
    source: <M::V as Vector>::Index,
    values: M::V,
}

impl<M: Matrix<T = f64>> Layout<M> {
    /// The layout of `pattern` (made with `locked`) in a matrix of `sparsity`: the entries
    /// it does not hold are left out.
    fn new(
        locked: Vec<bool>,
        pattern: JacobianPattern,
        sparsity: &M::Sparsity,
        matrix: &JacobianPattern,
        context: &M::C,
    ) -> Self {
        let kept: Vec<usize> = (0..pattern.entries().len())
            .filter(|&k| {
                let (r, c) = pattern.entries()[k];
                !<M::Sparsity as MatrixSparsity<M>>::is_sparse() || matrix.contains(r, c)
            })
            .collect();
        let entries: Vec<(usize, usize)> = kept.iter().map(|&k| pattern.entries()[k]).collect();
        Self {
            destination: sparsity.get_index(&entries, context.clone()),
            source: <M::V as Vector>::Index::from_vec(kept, context.clone()),
            values: M::V::zeros(pattern.entries().len(), context.clone()),
            locked,
            pattern,
        }
    }
}

/// The equations of a [`Dynamics`] for diffsol, with matrix type `M`.
pub(crate) struct Equations<'s, M: Matrix> {
    system: &'s RefCell<Dynamics>,
    /// The matrix's pattern: fixed for a sparse matrix (made in the modes at the start).
    matrix: JacobianPattern,
    sparsity: M::Sparsity,
    layout: RefCell<Layout<M>>,
    initial: Vec<f64>,
    guards: usize,
    context: M::C,
}

impl<'s, M> Equations<'s, M>
where
    M: Matrix<T = f64>,
    M::V: HostVector,
{
    /// The equations of `system` starting from `initial`, with a root function when the
    /// model has guards. A sparse matrix holds the pattern of the current modes with each
    /// lockable element locked alone ([`JacobianPattern::lock_envelope`]).
    pub(crate) fn new(system: &'s RefCell<Dynamics>, initial: Vec<f64>) -> Result<Self, LaError> {
        let sparse = <M::Sparsity as MatrixSparsity<M>>::is_sparse();
        let (pattern, matrix, locked, guards) = {
            let s = system.borrow();
            let pattern = s.jacobian_pattern();
            let matrix = if sparse {
                s.jacobian_lock_envelope()
            } else {
                pattern.clone()
            };
            (pattern, matrix, s.locked(), s.guard_count())
        };
        let context = M::C::default();
        let n = matrix.size();
        let sparsity = M::Sparsity::try_from_indices(n, n, matrix.entries().to_vec())?;
        let layout = Layout::new(locked, pattern, &sparsity, &matrix, &context);
        Ok(Self {
            system,
            matrix,
            sparsity,
            layout: RefCell::new(layout),
            initial,
            guards,
            context,
        })
    }
}

impl<M: Matrix<T = f64>> Op for Equations<'_, M> {
    type T = f64;
    type V = M::V;
    type M = M;
    type C = M::C;
    fn context(&self) -> &M::C {
        &self.context
    }
    fn nstates(&self) -> usize {
        self.initial.len()
    }
    fn nout(&self) -> usize {
        self.initial.len()
    }
    fn nparams(&self) -> usize {
        0
    }
}

/// The right-hand side operator.
pub(crate) struct Rhs<'a, 's, M: Matrix>(&'a Equations<'s, M>);
/// The guards as a root function.
pub(crate) struct Root<'a, 's, M: Matrix>(&'a Equations<'s, M>);
/// The initial state.
pub(crate) struct Init<'a, 's, M: Matrix>(&'a Equations<'s, M>);

macro_rules! delegate_op {
    ($op:ident, $e:ident => $nout:expr) => {
        impl<M: Matrix<T = f64>> Op for $op<'_, '_, M> {
            type T = f64;
            type V = M::V;
            type M = M;
            type C = M::C;
            fn context(&self) -> &M::C {
                &self.0.context
            }
            fn nstates(&self) -> usize {
                self.0.initial.len()
            }
            fn nout(&self) -> usize {
                let $e = self.0;
                $nout
            }
            fn nparams(&self) -> usize {
                0
            }
        }
    };
}

delegate_op!(Rhs, e => e.initial.len());
delegate_op!(Root, e => e.guards);
delegate_op!(Init, e => e.initial.len());

impl<M> NonLinearOp for Rhs<'_, '_, M>
where
    M: Matrix<T = f64>,
    M::V: HostVector,
{
    fn call_inplace(&self, x: &M::V, t: f64, y: &mut M::V) {
        self.0
            .system
            .borrow_mut()
            .derivative(t, x.values(), y.values_mut());
    }
}

impl<M> NonLinearOpJacobian for Rhs<'_, '_, M>
where
    M: Matrix<T = f64>,
    M::V: HostVector,
{
    fn jac_mul_inplace(&self, x: &M::V, t: f64, v: &M::V, y: &mut M::V) {
        self.0
            .system
            .borrow_mut()
            .jacobian_vector(t, x.values(), v.values(), y.values_mut());
    }

    fn jacobian_sparsity(&self) -> Option<M::Sparsity> {
        Some(self.0.sparsity.clone())
    }

    /// The Jacobian on the pattern of the current modes. When the locks have changed since
    /// the last one, the entries of the old pattern are cleared first; a sparse matrix keeps
    /// the lock envelope of the start, and entries beyond it (locks closed together since,
    /// coupling blocks no single lock does) are left out (docs/decisions.md §25).
    fn jacobian_inplace(&self, x: &M::V, t: f64, y: &mut M) {
        let e = self.0;
        let mut system = e.system.borrow_mut();
        let mut layout = e.layout.borrow_mut();
        let locked = system.locked();
        if locked != layout.locked {
            layout.values.fill(0.0);
            y.set_data_with_indices(&layout.destination, &layout.source, &layout.values);
            let pattern = system.jacobian_pattern();
            *layout = Layout::new(locked, pattern, &e.sparsity, &e.matrix, &e.context);
        }
        let Layout {
            pattern, values, ..
        } = &mut *layout;
        system.compressed_jacobian(t, x.values(), pattern, values.values_mut());
        y.set_data_with_indices(&layout.destination, &layout.source, &layout.values);
    }
}

impl<M> NonLinearOp for Root<'_, '_, M>
where
    M: Matrix<T = f64>,
    M::V: HostVector,
{
    fn call_inplace(&self, x: &M::V, t: f64, y: &mut M::V) {
        self.0
            .system
            .borrow_mut()
            .guards(t, x.values(), y.values_mut());
    }
}

impl<M> ConstantOp for Init<'_, '_, M>
where
    M: Matrix<T = f64>,
    M::V: HostVector,
{
    fn call_inplace(&self, _t: f64, y: &mut M::V) {
        y.values_mut().copy_from_slice(&self.0.initial);
    }
}

impl<'a, 's, M> OdeEquationsRef<'a> for Equations<'s, M>
where
    M: Matrix<T = f64>,
    M::V: HostVector,
{
    type Mass = ParameterisedOp<'a, UnitCallable<M>>;
    type Rhs = Rhs<'a, 's, M>;
    type Root = Root<'a, 's, M>;
    type Init = Init<'a, 's, M>;
    type Out = ParameterisedOp<'a, UnitCallable<M>>;
    type Reset = ParameterisedOp<'a, UnitCallable<M>>;
}

impl<'s, M> OdeEquations for Equations<'s, M>
where
    M: Matrix<T = f64>,
    M::V: HostVector,
{
    fn rhs(&self) -> Rhs<'_, 's, M> {
        Rhs(self)
    }
    fn mass(&self) -> Option<ParameterisedOp<'_, UnitCallable<M>>> {
        None
    }
    fn root(&self) -> Option<Root<'_, 's, M>> {
        (self.guards > 0).then_some(Root(self))
    }
    fn init(&self) -> Init<'_, 's, M> {
        Init(self)
    }
    fn set_params(&mut self, _p: &M::V) {}
    fn get_params(&self, _p: &mut M::V) {}
}
