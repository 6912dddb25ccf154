//! Cholesky factorisation of a mass matrix that the tree makes block diagonal.
//!
//! The mass matrix M = Σ Jᵀ diag(m, m, J) J of a kinematic tree couples two rates only when
//! some body's frame depends on both, i.e. when they lie on one path from the root. Bodies on
//! separate branches of the housing — the shafts of a gearbox, or a drive and the vehicle it
//! is joined to by springs — give independent diagonal blocks. Factorising the blocks one by
//! one instead of the whole matrix turns the paper's car (30 rates) into one block of the
//! vehicle, a few small planet-carrier blocks and single rates.

use nalgebra::{Cholesky, DMatrix, DVector, Dyn};

/// Where a rate's row and column live.
#[derive(Debug, Clone, Copy)]
enum Place {
    /// A rate coupled to no other: entry `i` of the single diagonal.
    Single(usize),
    /// Row and column `i` of block `b`.
    Block { b: usize, i: usize },
}

/// Where one entry of the mass matrix is stored: found once by [`BlockCholesky::slot`], added
/// to by [`BlockCholesky::add_at`] at every assembly.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Slot {
    /// The diagonal of single rate `s`.
    Single(usize),
    /// Entry `index` (column-major) of block `b`.
    Block { b: usize, index: usize },
}

/// One diagonal block of two or more coupled rates.
#[derive(Debug, Clone)]
struct Block {
    /// The rates of the block, ascending.
    rates: Vec<usize>,
    /// The block of the mass matrix being assembled.
    matrix: DMatrix<f64>,
    /// The factor of the last [`BlockCholesky::factor`]; `None` before the first.
    factor: Option<Cholesky<f64, Dyn>>,
    /// Spare storage for the factor.
    spare: DMatrix<f64>,
    /// The right-hand side gathered for the block.
    work: DVector<f64>,
}

/// The diagonal blocks of a mass matrix, assembled in place and factorised block by block:
/// clearing, assembling, factorising and solving touch only the blocks (no n × n storage) and
/// do not allocate.
#[derive(Debug, Clone)]
pub(crate) struct BlockCholesky {
    place: Vec<Place>,
    /// Rates coupled to no other: (rate, M_kk); M x = b is x = b / M_kk there.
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
        let mut place = vec![Place::Single(0); rate_count];
        let mut single = vec![];
        let mut blocks = vec![];
        for rates in groups.into_iter().filter(|g| !g.is_empty()) {
            if rates.len() == 1 {
                place[rates[0]] = Place::Single(single.len());
                single.push((rates[0], 0.0));
            } else {
                let n = rates.len();
                for (i, &k) in rates.iter().enumerate() {
                    place[k] = Place::Block { b: blocks.len(), i };
                }
                blocks.push(Block {
                    rates,
                    matrix: DMatrix::zeros(n, n),
                    factor: None,
                    spare: DMatrix::zeros(n, n),
                    work: DVector::zeros(n),
                });
            }
        }
        Self {
            place,
            single,
            blocks,
        }
    }

    /// The rates of each block of two or more coupled rates.
    pub(crate) fn blocks(&self) -> impl Iterator<Item = &[usize]> {
        self.blocks.iter().map(|b| b.rates.as_slice())
    }

    /// Sets every entry of the blocks to zero.
    pub(crate) fn clear(&mut self) {
        self.single.iter_mut().for_each(|s| s.1 = 0.0);
        self.blocks.iter_mut().for_each(|b| b.matrix.fill(0.0));
    }

    /// Where entry (k, l) is stored; k and l lie in one block (the tree couples no others).
    pub(crate) fn slot(&self, k: usize, l: usize) -> Slot {
        match (self.place[k], self.place[l]) {
            (Place::Block { b, i }, Place::Block { i: j, .. }) => Slot::Block {
                b,
                index: i + j * self.blocks[b].rates.len(),
            },
            (Place::Single(s), _) => Slot::Single(s),
            (Place::Block { .. }, Place::Single(_)) => {
                debug_assert!(false, "rates {k} and {l} lie in different blocks");
                Slot::Single(0)
            }
        }
    }

    /// Adds `value` to the entry stored at `slot`.
    pub(crate) fn add_at(&mut self, slot: Slot, value: f64) {
        match slot {
            Slot::Single(s) => self.single[s].1 += value,
            Slot::Block { b, index } => self.blocks[b].matrix.as_mut_slice()[index] += value,
        }
    }

    /// Makes rate k prescribed with acceleration `a`: moves its column times `a` to the
    /// right-hand side `forces`, replaces its row and column by the identity's and sets
    /// `forces[k] = a`.
    pub(crate) fn prescribe(&mut self, k: usize, a: f64, forces: &mut [f64]) {
        match self.place[k] {
            Place::Single(s) => self.single[s].1 = 1.0,
            Place::Block { b, i } => {
                let block = &mut self.blocks[b];
                for (j, &r) in block.rates.iter().enumerate() {
                    forces[r] -= block.matrix[(j, i)] * a;
                    block.matrix[(j, i)] = 0.0;
                    block.matrix[(i, j)] = 0.0;
                }
                block.matrix[(i, i)] = 1.0;
            }
        }
        forces[k] = a;
    }

    /// Factorises the assembled blocks; false when one is not positive definite (the factors
    /// are then unusable until the next successful call).
    pub(crate) fn factor(&mut self) -> bool {
        let mut ok = self.single.iter().all(|&(_, m)| m > 0.0);
        for block in &mut self.blocks {
            let mut m = match block.factor.take() {
                Some(chol) => chol.unpack(),
                None => std::mem::replace(&mut block.spare, DMatrix::zeros(0, 0)),
            };
            if m.shape() != block.matrix.shape() {
                // A failed factorisation consumed the storage.
                m = block.matrix.clone();
            }
            m.copy_from(&block.matrix);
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
        let blocks: Vec<&[usize]> = f.blocks().collect();
        assert_eq!(blocks, vec![&[0, 1, 2][..], &[4, 5][..]]);
    }

    /// Assembles the dense `m` into the blocks of `f` (its zero blocks skipped).
    fn assemble(f: &mut BlockCholesky, m: &DMatrix<f64>) {
        f.clear();
        for k in 0..m.nrows() {
            for l in 0..m.ncols() {
                if m[(k, l)] != 0.0 {
                    f.add_at(f.slot(k, l), m[(k, l)]);
                }
            }
        }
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
            assemble(&mut f, &m);
            assert!(f.factor());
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
        assemble(&mut f, &m);
        assert!(!f.factor());
        m[(5, 5)] = 9.0;
        assemble(&mut f, &m);
        assert!(f.factor());
    }

    /// A prescribed rate moves its column times its acceleration to the right-hand side and
    /// solves to that acceleration, as the dense elimination does.
    #[test]
    fn a_prescribed_rate_is_eliminated_as_in_the_dense_matrix() {
        let s = structure();
        let mut m = mass();
        let mut f = BlockCholesky::new(6, s.iter().map(Vec::as_slice));
        assemble(&mut f, &m);
        let mut forces = vec![1.0, -2.0, 0.5, 3.0, -1.0, 2.0];
        let mut dense_forces = forces.clone();
        f.prescribe(1, 0.7, &mut forces);
        f.prescribe(3, -0.2, &mut forces);
        for (k, a) in [(1, 0.7), (3, -0.2)] {
            for (i, f) in dense_forces.iter_mut().enumerate() {
                *f -= m[(i, k)] * a;
                m[(i, k)] = 0.0;
                m[(k, i)] = 0.0;
            }
            m[(k, k)] = 1.0;
            dense_forces[k] = a;
        }
        assert_eq!(forces, dense_forces);
        assert!(f.factor());
        f.solve(&mut forces);
        let dense = Cholesky::new(m)
            .unwrap()
            .solve(&DVector::from_vec(dense_forces));
        assert_relative_eq!(DVector::from_vec(forces.clone()), dense, epsilon = 1e-14);
        assert_eq!((forces[1], forces[3]), (0.7, -0.2));
    }
}
