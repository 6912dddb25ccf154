//! The dense Newton matrix of a mechanical system solved through its speeds: the linear
//! solver the dense branch of [`simulate`](crate::simulate) hands to diffsol.
//!
//! The state is (q, u, s): coordinates, speeds, element states. Since q̇ = u depends on
//! neither q nor time-varying data beyond u, the rows of q in the Newton matrix
//! A = I − c ∂f/∂x are [I, −c I, 0] and A has an identity leading block. Block elimination
//! with that block as pivot,
//!
//! ```text
//! A = [ I  B ]    S = D − C B,    S y₂ = b₂ − C b₁,    y₁ = b₁ − B y₂,
//!     [ C  D ]
//! ```
//!
//! leaves the Schur complement S = I − c ∂u̇/∂u − c² ∂u̇/∂q (with the element states) of half
//! the size to factorise: the matrix M + c D + c² K every implicit structural integrator
//! factorises (Newmark, HHT, generalised-α), in the BDF's c. An LU of n states costs n³; S
//! costs (n/2)³, and the product C B (n/2)² where B is diagonal (q̇ = u), (n/2)³ otherwise.
//! The leading identity block is found in the matrix itself, entry by entry, so the solver
//! is exact for any matrix (a block of size 0 is the plain LU). Why: docs/decisions.md §41.

use diffsol::{LaError, LaLinearOp, MatrixCommon, NalgebraContext, NalgebraMat, NalgebraVec};
use nalgebra::{DMatrix, Dyn, LU};

use crate::equations::HostVector;

/// LU of the Newton matrix through the Schur complement of its leading identity block
/// (module docs). Holds the matrix diffsol writes, the block's size and the LU of the
/// complement.
#[derive(Default)]
pub struct PositionReducedLu {
    /// The Newton matrix as diffsol assembles it (the blocks B, C are read from here).
    matrix: Option<NalgebraMat<f64>>,
    /// Size of the leading identity block.
    identity: usize,
    /// Whether B is [diag(b) 0] (the products with B then take its diagonal alone).
    diagonal: bool,
    /// LU of the Schur complement D − C B (`None` before the first factorisation).
    complement: Option<LU<f64, Dyn, Dyn>>,
}

impl PositionReducedLu {
    /// Factorises the matrix: finds the identity block, forms D − C B and its LU.
    fn factorise(&mut self) {
        let a = self
            .matrix
            .as_ref()
            .expect("set_sparsity comes first")
            .inner();
        let n = a.nrows();
        let mut k = 0;
        while k < n && a[(k, k)] == 1.0 && (0..k).all(|j| a[(k, j)] == 0.0 && a[(j, k)] == 0.0) {
            k += 1;
        }
        self.identity = k;
        let m = n - k;
        let mut complement = DMatrix::zeros(m, m);
        complement.copy_from(&a.view((k, k), (m, m)));
        let (lower_left, upper_right) = (a.view((k, 0), (m, k)), a.view((0, k), (k, m)));
        self.diagonal = leading_diagonal(&upper_right);
        if self.diagonal {
            // B = [diag(b) 0] (q̇ = u: b ≈ −c): C B = [C diag(b) 0].
            for j in 0..k {
                let b = upper_right[(j, j)];
                complement
                    .column_mut(j)
                    .axpy(-b, &lower_left.column(j), 1.0);
            }
        } else {
            complement.gemm(-1.0, &lower_left, &upper_right, 1.0);
        }
        self.complement = Some(LU::new(complement));
    }

    /// Solves A y = b in place (`transpose`: Aᵀ y = b) from the factorisation.
    fn solve_values(&self, b: &mut [f64], transpose: bool) -> Result<(), LaError> {
        let (Some(lu), Some(matrix)) = (&self.complement, &self.matrix) else {
            return Err(not_factorised());
        };
        let a = matrix.inner();
        let (k, n) = (self.identity, a.nrows());
        if b.len() != n {
            return Err(LaError::Other(format!(
                "the Newton matrix has {n} rows, the right-hand side {}",
                b.len()
            )));
        }
        let (first, second) = b.split_at_mut(k);
        let mut y1 = nalgebra::DVectorViewMut::from_slice(first, k);
        let mut y2 = nalgebra::DVectorViewMut::from_slice(second, n - k);
        // A = [I B; C D]: S y₂ = b₂ − C b₁, y₁ = b₁ − B y₂.
        // Aᵀ = [I Cᵀ; Bᵀ Dᵀ]: Sᵀ y₂ = b₂ − Bᵀ b₁, y₁ = b₁ − Cᵀ y₂.
        let (lower_left, upper_right) = (a.view((k, 0), (n - k, k)), a.view((0, k), (k, n - k)));
        let solved = if transpose {
            if self.diagonal {
                (0..k).for_each(|j| y2[j] -= upper_right[(j, j)] * y1[j]);
            } else {
                y2.gemv_tr(-1.0, &upper_right, &y1, 1.0);
            }
            let solved = n == k || solve_transposed(lu, &mut y2);
            y1.gemv_tr(-1.0, &lower_left, &y2, 1.0);
            solved
        } else {
            y2.gemv(-1.0, &lower_left, &y1, 1.0);
            // An all-identity matrix leaves no complement to solve (nalgebra's solves need a row).
            let solved = n == k || lu.solve_mut(&mut y2);
            if self.diagonal {
                (0..k).for_each(|j| y1[j] -= upper_right[(j, j)] * y2[j]);
            } else {
                y1.gemv(-1.0, &upper_right, &y2, 1.0);
            }
            solved
        };
        if solved {
            Ok(())
        } else {
            Err(LaError::Other(
                "the Newton matrix is singular (its speed block has no LU)".into(),
            ))
        }
    }
}

/// Whether `block` (k × m, k ≤ m) is [diag(b) 0]: zero off its leading diagonal.
fn leading_diagonal(block: &nalgebra::DMatrixView<f64>) -> bool {
    let (k, m) = block.shape();
    k <= m && (0..m).all(|j| (0..k).all(|i| i == j || block[(i, j)] == 0.0))
}

/// Sᵀ y = b for P S = L U: Uᵀ w = b, Lᵀ v = w (unit diagonal), y = Pᵀ v.
fn solve_transposed(lu: &LU<f64, Dyn, Dyn>, b: &mut nalgebra::DVectorViewMut<f64>) -> bool {
    let packed = lu.lu_internal();
    if !packed.tr_solve_upper_triangular_mut(b) {
        return false;
    }
    let n = packed.nrows();
    for i in (0..n.saturating_sub(1)).rev() {
        let s = packed.view_range(i + 1.., i).dot(&b.rows_range(i + 1..));
        b[i] -= s;
    }
    lu.p().inv_permute_rows(b);
    true
}

fn not_factorised() -> LaError {
    LaError::Other("the Newton matrix was not factorised".into())
}

impl diffsol_la::LinearSolver<NalgebraMat<f64>> for PositionReducedLu {
    fn set_linearisation<
        C: LaLinearOp<T = f64, V = NalgebraVec<f64>, M = NalgebraMat<f64>, C = NalgebraContext>,
    >(
        &mut self,
        op: &C,
    ) {
        let matrix = self.matrix.as_mut().expect("set_sparsity comes first");
        op.matrix_inplace(matrix);
        self.factorise();
    }

    fn set_sparsity<
        C: LaLinearOp<T = f64, V = NalgebraVec<f64>, M = NalgebraMat<f64>, C = NalgebraContext>,
    >(
        &mut self,
        op: &C,
    ) {
        let n = op.nrows();
        self.matrix = Some(<NalgebraMat<f64> as diffsol::Matrix>::new_from_sparsity(
            n,
            op.ncols(),
            op.sparsity(),
            *op.context(),
        ));
        self.complement = None;
    }

    fn solve_in_place(&self, b: &mut NalgebraVec<f64>) -> Result<(), LaError> {
        self.solve_values(b.values_mut(), false)
    }

    fn solve_transpose_in_place(&self, b: &mut NalgebraVec<f64>) -> Result<(), LaError> {
        self.solve_values(b.values_mut(), true)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A Newton matrix of the mechanical form: q rows [I, −c I, 0], the rest arbitrary.
    fn mechanical(dofs: usize, extra: usize, c: f64) -> DMatrix<f64> {
        let n = 2 * dofs + extra;
        let mut a = DMatrix::from_fn(n, n, |i, j| {
            let x = ((i * 31 + j * 17) % 23) as f64 / 23.0 - 0.5;
            if i == j {
                1.0 + 4.0 * x.abs()
            } else {
                1e3 * x
            }
        });
        for i in 0..dofs {
            for j in 0..n {
                a[(i, j)] = if j == i {
                    1.0
                } else if j == dofs + i {
                    -c
                } else {
                    0.0
                };
            }
        }
        a
    }

    fn solver_for(a: &DMatrix<f64>) -> PositionReducedLu {
        let mut matrix = <NalgebraMat<f64> as diffsol::Matrix>::new_from_sparsity(
            a.nrows(),
            a.ncols(),
            None,
            NalgebraContext::default(),
        );
        diffsol::Matrix::inner_mut(&mut matrix).copy_from(a);
        let mut solver = PositionReducedLu {
            matrix: Some(matrix),
            ..Default::default()
        };
        solver.factorise();
        solver
    }

    fn residual(a: &DMatrix<f64>, y: &[f64], b: &[f64]) -> f64 {
        let r =
            a * nalgebra::DVector::from_column_slice(y) - nalgebra::DVector::from_column_slice(b);
        r.amax() / b.iter().fold(0.0f64, |m, v| m.max(v.abs()))
    }

    #[test]
    fn the_reduced_solve_is_the_solve_of_the_whole_matrix() {
        let mut coupled = mechanical(7, 3, 2e-4);
        coupled[(0, 9)] = 0.3; // q̇ of the first coordinate reads another speed
        for a in [mechanical(7, 3, 2e-4), coupled] {
            solves_alike(&a);
        }
    }

    /// The reduced solves of `a` (a leading identity block of 7) against the whole matrix.
    fn solves_alike(a: &DMatrix<f64>) {
        let a = a.clone();
        let solver = solver_for(&a);
        assert_eq!(solver.identity, 7, "the q rows are found");
        let b: Vec<f64> = (0..17).map(|i| (i as f64 * 0.7).sin()).collect();
        let mut y = b.clone();
        solver.solve_values(&mut y, false).unwrap();
        assert!(residual(&a, &y, &b) < 1e-12, "{}", residual(&a, &y, &b));
        let mut z = b.clone();
        solver.solve_values(&mut z, true).unwrap();
        assert!(residual(&a.transpose(), &z, &b) < 1e-12);
        let whole = a
            .clone()
            .lu()
            .solve(&nalgebra::DVector::from_column_slice(&b))
            .unwrap();
        let close = y
            .iter()
            .zip(whole.iter())
            .all(|(p, q)| (p - q).abs() <= 1e-10 * q.abs().max(1.0));
        assert!(
            close,
            "the same solution as nalgebra's LU of the whole matrix"
        );
    }

    #[test]
    fn an_identity_matrix_is_solved_without_a_complement() {
        let solver = solver_for(&DMatrix::identity(3, 3));
        assert_eq!(solver.identity, 3);
        for transpose in [false, true] {
            let mut y = vec![1.0, -2.0, 3.0];
            solver.solve_values(&mut y, transpose).unwrap();
            assert_eq!(y, [1.0, -2.0, 3.0]);
        }
    }

    #[test]
    fn without_an_identity_block_it_is_the_plain_lu() {
        let a = DMatrix::from_fn(5, 5, |i, j| {
            if i == j {
                3.0
            } else {
                (i + 2 * j) as f64 * 0.1
            }
        });
        let solver = solver_for(&a);
        assert_eq!(solver.identity, 0);
        let b = [1.0, -2.0, 0.5, 4.0, 0.0];
        let mut y = b.to_vec();
        solver.solve_values(&mut y, false).unwrap();
        assert!(residual(&a, &y, &b) < 1e-14);
    }

    #[test]
    fn a_singular_matrix_or_a_missing_factorisation_is_an_error() {
        let mut a = mechanical(2, 0, 1e-3);
        a.row_mut(3).fill(0.0);
        let mut y = vec![1.0; 4];
        assert!(solver_for(&a).solve_values(&mut y, false).is_err());
        assert!(PositionReducedLu::default()
            .solve_values(&mut y, false)
            .is_err());
        let mut short = vec![1.0; 3];
        let message = solver_for(&mechanical(2, 0, 1e-3))
            .solve_values(&mut short, false)
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("4 rows") && message.contains('3'),
            "{message}"
        );
    }
}
