//! The structure of the Jacobian ∂f/∂x of the equations of motion, from the model alone, a
//! colouring of its columns and the compressed Jacobian: one central-difference pair of
//! right-hand sides per colour instead of one per state.
//!
//! Which states a derivative can depend on:
//! - q̇_k = u_k;
//! - u̇ = M(q)⁻¹ Q(q, u, z, t) (with the lock moments of stuck elements): the tree couples in
//!   M only rates on one body's path (the blocks of [`BlockCholesky`]); an element locked now
//!   (a stuck mesh) couples the blocks of its bodies through the lock's Schur complement (a
//!   *group* of blocks), so the pattern belongs to the current modes. The rates of a group depend on the coordinates and rates of the group and on
//!   every input of every element that loads a body of the group: the coordinates and rates
//!   of the element's bodies and its own auxiliary states;
//! - ż of an element: its own states, its inputs, and — as it may read its bodies'
//!   accelerations — whatever the accelerations of its bodies' groups depend on.
//!
//! An element's bodies are those it resolved in its `bind` ([`crate::BodyTable`]); the
//! pattern is a superset of the true non-zeros. Two columns share a colour when no row
//! depends on both, so perturbing all columns of a colour at once gives each of their
//! entries exactly as perturbing the column alone would.

use crate::block_cholesky::BlockCholesky;
use crate::system::Dynamics;

/// The non-zero pattern of the Jacobian ∂f/∂x and a colouring of its columns.
#[derive(Debug, Clone, PartialEq)]
pub struct JacobianPattern {
    size: usize,
    /// (row, column) of every structural non-zero, by column, rows ascending.
    entries: Vec<(usize, usize)>,
    /// The columns of each colour.
    colours: Vec<Vec<usize>>,
    /// The entries (indices into `entries`) of each colour's columns.
    colour_entries: Vec<Vec<usize>>,
}

impl JacobianPattern {
    /// Number of states (rows and columns).
    pub fn size(&self) -> usize {
        self.size
    }

    /// (row, column) of every structural non-zero, by column, rows ascending.
    pub fn entries(&self) -> &[(usize, usize)] {
        &self.entries
    }

    /// Number of colours: the right-hand-side pairs a compressed Jacobian costs.
    pub fn colour_count(&self) -> usize {
        self.colours.len()
    }

    /// Whether every entry of `other` is one of this pattern's.
    pub fn covers(&self, other: &JacobianPattern) -> bool {
        other.entries.iter().all(|&(r, c)| self.contains(r, c))
    }

    /// Whether entry (row, column) may be non-zero.
    pub fn contains(&self, row: usize, column: usize) -> bool {
        self.entries
            .binary_search_by(|&(r, c)| (c, r).cmp(&(column, row)))
            .is_ok()
    }

    /// The pattern of `system`'s model in its current modes (the locks active now).
    pub(crate) fn new(system: &Dynamics, mass: &BlockCholesky) -> Self {
        Self::from_rows(row_dependencies(system, mass, &system.locked()))
    }

    /// The pattern of the current locks together with each lockable element locked alone:
    /// the sparse matrix's, fixed for a run. It covers every mode in which at most one lock
    /// closes beyond the current ones (and those in which the closed locks' groups do not
    /// touch); where more close together, the entries beyond it are left out of the Jacobian.
    fn lock_envelope(system: &Dynamics, mass: &BlockCholesky) -> Self {
        let now = system.locked();
        let mut rows = row_dependencies(system, mass, &now);
        for (e, element) in system.model().elements.iter().enumerate() {
            if !element.can_lock() || now[e] {
                continue;
            }
            let mut alone = now.clone();
            alone[e] = true;
            for (row, more) in rows.iter_mut().zip(row_dependencies(system, mass, &alone)) {
                row.extend(more);
                row.sort_unstable();
                row.dedup();
            }
        }
        Self::from_rows(rows)
    }

    /// The pattern whose row r may depend on the columns `rows[r]`, coloured.
    fn from_rows(rows: Vec<Vec<usize>>) -> Self {
        let size = rows.len();
        let mut entries: Vec<(usize, usize)> = rows
            .iter()
            .enumerate()
            .flat_map(|(r, cols)| cols.iter().map(move |&c| (r, c)))
            .collect();
        entries.sort_unstable_by_key(|&(r, c)| (c, r));
        entries.dedup();
        let colour_of = colour_columns(size, &rows, &entries);
        let count = colour_of.iter().map(|&c| c + 1).max().unwrap_or(0);
        let mut colours = vec![vec![]; count];
        for (column, &c) in colour_of.iter().enumerate() {
            colours[c].push(column);
        }
        let mut colour_entries = vec![vec![]; count];
        for (k, &(_, column)) in entries.iter().enumerate() {
            colour_entries[colour_of[column]].push(k);
        }
        Self {
            size,
            entries,
            colours,
            colour_entries,
        }
    }
}

/// Per row of f, the columns of x it may depend on (sorted, no repeats), with the elements
/// of `locked` locked.
fn row_dependencies(system: &Dynamics, mass: &BlockCholesky, locked: &[bool]) -> Vec<Vec<usize>> {
    let model = system.model();
    let tree = &model.tree;
    let n = tree.dof_count;
    let size = system.state_count();
    // The group of each rate: its mass block's, blocks joined by every element that can lock.
    let mut group: Vec<usize> = (0..n).collect();
    for rates in mass.blocks() {
        for &k in rates {
            group[k] = rates[0];
        }
    }
    let mut root: Vec<usize> = (0..n).collect();
    fn find(root: &mut [usize], mut k: usize) -> usize {
        while root[k] != k {
            root[k] = root[root[k]];
            k = root[k];
        }
        k
    }
    let rates_of = |bodies: &[usize]| -> Vec<usize> {
        let mut r: Vec<usize> = bodies
            .iter()
            .flat_map(|&b| tree.bodies[b].dofs.clone())
            .collect();
        r.sort_unstable();
        r.dedup();
        r
    };
    let element_rates: Vec<Vec<usize>> = model.element_bodies.iter().map(|b| rates_of(b)).collect();
    let join = |root: &mut Vec<usize>, rates: &[usize]| {
        if let Some((&first, rest)) = rates.split_first() {
            for &k in rest {
                let (a, b) = (find(root, group[first]), find(root, group[k]));
                root[a.max(b)] = a.min(b);
            }
        }
    };
    for (rates, _) in element_rates.iter().zip(locked).filter(|(_, &l)| l) {
        join(&mut root, rates);
    }
    let group_of: Vec<usize> = (0..n).map(|k| find(&mut root, group[k])).collect();
    // Each element's inputs: its bodies' coordinates and rates, its own states.
    let offsets = system.state_offsets();
    let inputs: Vec<Vec<usize>> = element_rates
        .iter()
        .enumerate()
        .map(|(e, rates)| {
            let mut cols: Vec<usize> = rates.iter().flat_map(|&k| [k, n + k]).collect();
            let count = model.elements[e].state_count();
            cols.extend(offsets[e]..offsets[e] + count);
            cols
        })
        .collect();
    // Each group's dependencies.
    let mut group_deps: Vec<Vec<usize>> = vec![vec![]; n];
    for k in 0..n {
        group_deps[group_of[k]].extend([k, n + k]);
    }
    for (e, rates) in element_rates.iter().enumerate() {
        let mut groups: Vec<usize> = rates.iter().map(|&k| group_of[k]).collect();
        groups.sort_unstable();
        groups.dedup();
        for g in groups {
            group_deps[g].extend_from_slice(&inputs[e]);
        }
    }
    for d in &mut group_deps {
        d.sort_unstable();
        d.dedup();
    }
    let mut rows: Vec<Vec<usize>> = vec![vec![]; size];
    for k in 0..n {
        rows[k] = vec![n + k];
        rows[n + k] = group_deps[group_of[k]].clone();
    }
    for (e, rates) in element_rates.iter().enumerate() {
        let count = model.elements[e].state_count();
        if count == 0 {
            continue;
        }
        let mut deps = inputs[e].clone();
        for &k in rates {
            deps.extend_from_slice(&group_deps[group_of[k]]);
        }
        deps.sort_unstable();
        deps.dedup();
        for row in &mut rows[offsets[e]..offsets[e] + count] {
            *row = deps.clone();
        }
    }
    rows
}

/// A greedy colouring of the columns: each column takes the smallest colour of no column
/// that shares a row with it.
fn colour_columns(size: usize, rows: &[Vec<usize>], entries: &[(usize, usize)]) -> Vec<usize> {
    const NONE: usize = usize::MAX;
    let mut colour_of = vec![NONE; size];
    let mut taken: Vec<usize> = vec![NONE; size + 1];
    let mut start = 0;
    for column in 0..size {
        let end = start
            + entries[start..]
                .iter()
                .take_while(|e| e.1 == column)
                .count();
        for &(row, _) in &entries[start..end] {
            for &other in &rows[row] {
                if colour_of[other] != NONE {
                    taken[colour_of[other]] = column;
                }
            }
        }
        colour_of[column] = (0..).find(|&c| taken[c] != column).unwrap_or(0);
        start = end;
    }
    colour_of
}

impl Dynamics {
    /// The structural pattern of the Jacobian ∂f/∂x in the current modes and the colouring of
    /// its columns.
    pub fn jacobian_pattern(&self) -> JacobianPattern {
        JacobianPattern::new(self, self.mass_blocks())
    }

    /// The pattern of the current modes together with each lockable element locked alone
    /// (what a sparse Newton matrix holds for a run, [`LinearSolver::Sparse`]).
    ///
    /// [`LinearSolver::Sparse`]: crate::LinearSolver::Sparse
    pub fn jacobian_lock_envelope(&self) -> JacobianPattern {
        JacobianPattern::lock_envelope(self, self.mass_blocks())
    }

    /// Which elements are locked now (the modes the pattern depends on).
    pub(crate) fn locked(&self) -> Vec<bool> {
        self.model
            .elements
            .iter()
            .map(|e| e.lock().is_some())
            .collect()
    }

    /// The Jacobian ∂f/∂x at (t, x) on `pattern`'s entries, into `values` (in the order of
    /// [`JacobianPattern::entries`]): per colour one central difference
    /// ([`Dynamics::jacobian_vector`]) along the sum of the colour's unit vectors. Entry for
    /// entry the same as the column-by-column central difference; no allocation.
    pub fn compressed_jacobian(
        &mut self,
        t: f64,
        x: &[f64],
        pattern: &JacobianPattern,
        values: &mut [f64],
    ) {
        let mut seed = std::mem::take(&mut self.jacobian_seed);
        let mut product = std::mem::take(&mut self.jacobian_product);
        seed.resize(x.len(), 0.0);
        product.resize(x.len(), 0.0);
        for (columns, entries) in pattern.colours.iter().zip(&pattern.colour_entries) {
            columns.iter().for_each(|&c| seed[c] = 1.0);
            self.jacobian_vector(t, x, &seed, &mut product);
            columns.iter().for_each(|&c| seed[c] = 0.0);
            for &k in entries {
                values[k] = product[pattern.entries[k].0];
            }
        }
        self.jacobian_seed = seed;
        self.jacobian_product = product;
    }
}
