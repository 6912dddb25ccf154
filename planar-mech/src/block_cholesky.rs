//! Cholesky factorisation of a mass matrix that the tree makes block diagonal.
//!
//! The mass matrix M = Σ Jᵀ diag(m, m, J) J of a kinematic tree couples two rates only when
//! some body's frame depends on both, i.e. when they lie on one path from the root. Bodies on
//! separate branches of the housing — the shafts of a gearbox, or a drive and the vehicle it
//! is joined to by springs — give independent diagonal blocks. Factorising the blocks one by
//! one instead of the whole matrix turns the paper's car (30 rates) into one block of the
//! vehicle, a few small planet-carrier blocks and single rates.

use nalgebra::{Cholesky, DMatrix, DVector, Dyn};

/// One diagonal block of two or more coupled rates.
#[derive(Debug, Clone)]
struct Block {
    /// The rates of the block, ascending.
    rates: Vec<usize>,
    /// The factor of the last [`BlockCholesky::factor`]; `None` before the first.
    factor: Option<Cholesky<f64, Dyn>>,
    /// Spare storage for the block's matrix.
    spare: DMatrix<f64>,
    /// The right-hand side gathered for the block.
    work: DVector<f64>,
}

/// The blocks of a mass matrix and their factors; solving does not allocate.
#[derive(Debug, Clone)]
pub(crate) struct BlockCholesky {
    /// Rates coupled to no other: M x = b is x = b / M_kk there (rate, M_kk).
    single: Vec<(usize, f64)>,
    blocks: Vec<Block>,
}

impl BlockCholesky {
    /// The block structure of `rate_count` rates, two rates being coupled when they appear in
    /// one of the `coupled` lists (each body's rates: its own joint's and its ancestors').
    pub(crate) fn new<'a>(rate_count: usize, coupled: impl Iterator<Item = &'a [usize]>) -> Self {
        let mut root: Vec<usize> = (0..rate_count).collect();
        fn find(root: &mut [usize], mut k: usize) -> usize {
            while root[k] != k {
                root[k] = root[root[k]];
                k = root[k];
            }
            k
        }
        for rates in coupled {
            if let Some((&first, rest)) = rates.split_first() {
                for &k in rest {
                    let (a, b) = (find(&mut root, first), find(&mut root, k));
                    root[a.max(b)] = a.min(b);
                }
            }
        }
        let mut groups: Vec<Vec<usize>> = vec![vec![]; rate_count];
        for k in 0..rate_count {
            let r = find(&mut root, k);
            groups[r].push(k);
        }
        let mut single = vec![];
        let mut blocks = vec![];
        for rates in groups.into_iter().filter(|g| !g.is_empty()) {
            if rates.len() == 1 {
                single.push((rates[0], 0.0));
            } else {
                let n = rates.len();
                blocks.push(Block {
                    rates,
                    factor: None,
                    spare: DMatrix::zeros(n, n),
                    work: DVector::zeros(n),
                });
            }
        }
        Self { single, blocks }
    }

    /// Factorises the blocks of `mass`; false when one is not positive definite (the
    /// factors are then unusable until the next successful call).
    pub(crate) fn factor(&mut self, mass: &DMatrix<f64>) -> bool {
        let mut ok = true;
        for (k, diagonal) in &mut self.single {
            *diagonal = mass[(*k, *k)];
            ok &= *diagonal > 0.0;
        }
        for block in &mut self.blocks {
            let n = block.rates.len();
            let mut m = match block.factor.take() {
                Some(chol) => chol.unpack(),
                None => std::mem::replace(&mut block.spare, DMatrix::zeros(0, 0)),
            };
            if m.nrows() != n {
                m = DMatrix::zeros(n, n);
            }
            for (i, &r) in block.rates.iter().enumerate() {
                for (j, &c) in block.rates.iter().enumerate() {
                    m[(i, j)] = mass[(r, c)];
                }
            }
            block.factor = Cholesky::new(m);
            ok &= block.factor.is_some();
        }
        ok
    }

    /// Solves M x = b in place (after a successful [`BlockCholesky::factor`]).
    pub(crate) fn solve(&mut self, b: &mut [f64]) {
        for &(k, diagonal) in &self.single {
            b[k] /= diagonal;
        }
        for block in &mut self.blocks {
            let Some(chol) = &block.factor else { continue };
            for (w, &r) in block.work.iter_mut().zip(&block.rates) {
                *w = b[r];
            }
            chol.solve_mut(&mut block.work);
            for (w, &r) in block.work.iter().zip(&block.rates) {
                b[r] = *w;
            }
        }
    }

    /// Solves M X = B in place for the first `columns` columns of `b`.
    pub(crate) fn solve_columns(&mut self, b: &mut DMatrix<f64>, columns: usize) {
        for j in 0..columns {
            self.solve(b.column_mut(j).as_mut_slice());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// A tree of 6 rates: rates 0–2 on one path (a carrier, a planet on it, a wheel on the
    /// planet), 3 alone, 4–5 on another path.
    fn structure() -> Vec<Vec<usize>> {
        vec![
            vec![0],
            vec![0, 1],
            vec![0, 1, 2],
            vec![3],
            vec![4],
            vec![4, 5],
        ]
    }

    fn mass() -> DMatrix<f64> {
        let mut m = DMatrix::zeros(6, 6);
        let blocks: [&[usize]; 3] = [&[0, 1, 2], &[3], &[4, 5]];
        for (b, rates) in blocks.iter().enumerate() {
            for (i, &r) in rates.iter().enumerate() {
                for (j, &c) in rates.iter().enumerate() {
                    m[(r, c)] = if i == j {
                        4.0 + r as f64
                    } else {
                        0.5 + 0.1 * b as f64
                    };
                }
            }
        }
        m
    }

    #[test]
    fn rates_on_one_path_form_a_block() {
        let s = structure();
        let f = BlockCholesky::new(6, s.iter().map(Vec::as_slice));
        assert_eq!(f.single.iter().map(|s| s.0).collect::<Vec<_>>(), vec![3]);
        let blocks: Vec<&[usize]> = f.blocks.iter().map(|b| b.rates.as_slice()).collect();
        assert_eq!(blocks, vec![&[0, 1, 2][..], &[4, 5][..]]);
    }

    #[test]
    fn block_solution_is_the_dense_solution() {
        let s = structure();
        let m = mass();
        let mut f = BlockCholesky::new(6, s.iter().map(Vec::as_slice));
        let b = DVector::from_vec(vec![1.0, -2.0, 0.5, 3.0, -1.0, 2.0]);
        let dense = Cholesky::new(m.clone()).unwrap().solve(&b);
        for _ in 0..2 {
            // Twice: refactorising reuses the storage.
            assert!(f.factor(&m));
            let mut x = b.clone();
            f.solve(x.as_mut_slice());
            assert_relative_eq!(x, dense, epsilon = 1e-14);
        }
        let mut columns = DMatrix::from_columns(&[b.clone(), 2.0 * &b, b.clone()]);
        f.solve_columns(&mut columns, 2);
        assert_relative_eq!(
            columns.column(1).clone_owned(),
            2.0 * &dense,
            epsilon = 1e-14
        );
        assert_eq!(columns.column(2).clone_owned(), b);
    }

    #[test]
    fn an_indefinite_block_is_reported() {
        let s = structure();
        let mut m = mass();
        m[(5, 5)] = -1.0;
        let mut f = BlockCholesky::new(6, s.iter().map(Vec::as_slice));
        assert!(!f.factor(&m));
        m[(5, 5)] = 9.0;
        assert!(f.factor(&m));
    }
}
