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
use crate::system::{jacobian_step, Dynamics};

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
        Self::from_rows(Dependencies::new(system, mass, &system.locked()).rows())
    }

    /// The pattern of the current locks together with each lockable element locked alone:
    /// the sparse matrix's, fixed for a run. It covers every mode in which at most one lock
    /// closes beyond the current ones (and those in which the closed locks' groups do not
    /// touch); where more close together, the entries beyond it are left out of the Jacobian.
    ///
    /// A lock closing alone merges the groups of its element's rates into one; that adds, to
    /// the rows of the merged groups' rates and of the auxiliary states of the elements that
    /// load them, the merged group's dependencies: the union of its parts'. So each lockable
    /// element costs what its own groups hold, and the envelope of a chain of N lockable
    /// meshes costs O(N).
    fn lock_envelope(system: &Dynamics, mass: &BlockCholesky) -> Self {
        let now = system.locked();
        let deps = Dependencies::new(system, mass, &now);
        let mut rows = deps.rows();
        let n = deps.rates;
        let mut members: Vec<Vec<usize>> = vec![vec![]; n];
        for k in 0..n {
            members[deps.group_of[k]].push(k);
        }
        let model = system.model();
        let offsets = system.state_offsets();
        // The elements with auxiliary states that load each group.
        let mut loading: Vec<Vec<usize>> = vec![vec![]; n];
        for (e, element) in model.elements.iter().enumerate() {
            if element.state_count() > 0 {
                for g in deps.groups_of(e) {
                    loading[g].push(e);
                }
            }
        }
        for (e, element) in model.elements.iter().enumerate() {
            let merged = deps.groups_of(e);
            if !element.can_lock() || now[e] || merged.len() < 2 {
                continue;
            }
            let mut union: Vec<usize> = merged
                .iter()
                .flat_map(|&g| deps.group_deps[g].iter().copied())
                .collect();
            union.sort_unstable();
            union.dedup();
            let mut extended: Vec<usize> = merged
                .iter()
                .flat_map(|&g| members[g].iter().map(|&k| n + k))
                .collect();
            for &other in merged.iter().flat_map(|&g| &loading[g]) {
                let count = model.elements[other].state_count();
                extended.extend(offsets[other]..offsets[other] + count);
            }
            for r in extended {
                rows[r].extend_from_slice(&union);
            }
        }
        for row in &mut rows {
            row.sort_unstable();
            row.dedup();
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

/// What the derivatives depend on with the elements of a given set locked: the group of every
/// rate (its mass block's, blocks joined by every locked element) and each group's
/// dependencies.
struct Dependencies {
    /// Number of rates (and of coordinates).
    rates: usize,
    /// Number of states.
    size: usize,
    /// The rates of each element's bodies (sorted).
    element_rates: Vec<Vec<usize>>,
    /// Each element's inputs: its bodies' coordinates and rates, its own states.
    inputs: Vec<Vec<usize>>,
    /// The group of each rate (the smallest rate of the group's first block).
    group_of: Vec<usize>,
    /// The states each group's rates depend on (sorted, no repeats), by group.
    group_deps: Vec<Vec<usize>>,
    /// The first state of each element's auxiliary states, and their number.
    states: Vec<(usize, usize)>,
}

impl Dependencies {
    /// The dependencies of `system`'s derivatives with the elements of `locked` locked.
    fn new(system: &Dynamics, mass: &BlockCholesky, locked: &[bool]) -> Self {
        let model = system.model();
        let tree = &model.tree;
        let n = tree.dof_count;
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
        let element_rates: Vec<Vec<usize>> = model
            .element_bodies
            .iter()
            .map(|bodies| {
                let mut r: Vec<usize> = bodies
                    .iter()
                    .flat_map(|&b| tree.bodies[b].dofs.iter().copied())
                    .collect();
                r.sort_unstable();
                r.dedup();
                r
            })
            .collect();
        for (rates, _) in element_rates.iter().zip(locked).filter(|(_, &l)| l) {
            if let Some((&first, rest)) = rates.split_first() {
                for &k in rest {
                    let (a, b) = (find(&mut root, group[first]), find(&mut root, group[k]));
                    root[a.max(b)] = a.min(b);
                }
            }
        }
        let group_of: Vec<usize> = (0..n).map(|k| find(&mut root, group[k])).collect();
        let offsets = system.state_offsets();
        let states: Vec<(usize, usize)> = model
            .elements
            .iter()
            .enumerate()
            .map(|(e, element)| (offsets[e], element.state_count()))
            .collect();
        let inputs: Vec<Vec<usize>> = element_rates
            .iter()
            .zip(&states)
            .map(|(rates, &(first, count))| {
                let mut cols: Vec<usize> = rates.iter().flat_map(|&k| [k, n + k]).collect();
                cols.extend(first..first + count);
                cols
            })
            .collect();
        let mut deps = Self {
            rates: n,
            size: system.state_count(),
            element_rates,
            inputs,
            group_of,
            group_deps: vec![vec![]; n],
            states,
        };
        for k in 0..n {
            deps.group_deps[deps.group_of[k]].extend([k, n + k]);
        }
        for e in 0..deps.element_rates.len() {
            for g in deps.groups_of(e) {
                let inputs = &deps.inputs[e];
                deps.group_deps[g].extend_from_slice(inputs);
            }
        }
        for d in &mut deps.group_deps {
            d.sort_unstable();
            d.dedup();
        }
        deps
    }

    /// The groups of element `e`'s rates (sorted, no repeats).
    fn groups_of(&self, e: usize) -> Vec<usize> {
        let mut groups: Vec<usize> = self.element_rates[e]
            .iter()
            .map(|&k| self.group_of[k])
            .collect();
        groups.sort_unstable();
        groups.dedup();
        groups
    }

    /// Per row of f, the columns of x it may depend on (sorted, no repeats):
    /// q̇_k on u_k, u̇_k on its group's dependencies, an element's ż on its inputs and on the
    /// dependencies of its bodies' groups (it may read their accelerations).
    fn rows(&self) -> Vec<Vec<usize>> {
        let n = self.rates;
        let mut rows: Vec<Vec<usize>> = vec![vec![]; self.size];
        for k in 0..n {
            rows[k] = vec![n + k];
            rows[n + k] = self.group_deps[self.group_of[k]].clone();
        }
        for (e, &(first, count)) in self.states.iter().enumerate() {
            if count == 0 {
                continue;
            }
            let mut deps = self.inputs[e].clone();
            for g in self.groups_of(e) {
                deps.extend_from_slice(&self.group_deps[g]);
            }
            deps.sort_unstable();
            deps.dedup();
            for row in &mut rows[first..first + count] {
                *row = deps.clone();
            }
        }
        rows
    }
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
    /// [`JacobianPattern::entries`]): per colour one central difference, each of the colour's
    /// columns j shifted by its own step εⱼ = [`jacobian_step`]`(|xⱼ|)` and each entry divided
    /// by 2εⱼ of its column. Entry for entry the column-by-column central difference
    /// ([`Dynamics::jacobian_vector`] along the unit vectors); no allocation.
    pub fn compressed_jacobian(
        &mut self,
        t: f64,
        x: &[f64],
        pattern: &JacobianPattern,
        values: &mut [f64],
    ) {
        let mut shifted = std::mem::take(&mut self.jvp_shifted);
        let mut forward = std::mem::take(&mut self.jvp_forward);
        let mut backward = std::mem::take(&mut self.jvp_backward);
        shifted.clear();
        shifted.extend_from_slice(x);
        forward.resize(x.len(), 0.0);
        backward.resize(x.len(), 0.0);
        for (columns, entries) in pattern.colours.iter().zip(&pattern.colour_entries) {
            self.counters.jvp += 1;
            for (sign, out) in [(1.0, &mut forward), (-1.0, &mut backward)] {
                for &c in columns {
                    shifted[c] = x[c] + sign * jacobian_step(x[c].abs());
                }
                self.derivative(t, &shifted, out);
            }
            columns.iter().for_each(|&c| shifted[c] = x[c]);
            for &k in entries {
                let (row, column) = pattern.entries[k];
                let step = jacobian_step(x[column].abs());
                values[k] = (forward[row] - backward[row]) / (2.0 * step);
            }
        }
        self.jvp_shifted = shifted;
        self.jvp_forward = forward;
        self.jvp_backward = backward;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::HOUSING;
    use crate::{BearingFriction, BodySpec, GearMesh, Joint, Model, ModelBuilder, Motor, Signal};
    use gear_core::{GearContact, PairGeometry, WheelParameters};

    /// The envelope by its definition: the union of the patterns with each lockable element
    /// locked alone beside the current locks.
    fn envelope_by_union(system: &Dynamics) -> JacobianPattern {
        let mass = system.mass_blocks();
        let now = system.locked();
        let mut rows = Dependencies::new(system, mass, &now).rows();
        for (e, element) in system.model().elements.iter().enumerate() {
            if element.can_lock() && !now[e] {
                let mut alone = now.clone();
                alone[e] = true;
                let more = Dependencies::new(system, mass, &alone).rows();
                for (row, more) in rows.iter_mut().zip(more) {
                    row.extend(more);
                    row.sort_unstable();
                    row.dedup();
                }
            }
        }
        JacobianPattern::from_rows(rows)
    }

    /// A mesh of `teeth` with stiction (fixed efficiency), internal wheel B where `internal`.
    fn mesh(name: &str, a: (&str, u32), b: (&str, u32), internal: bool) -> (GearMesh, f64) {
        let wheel = |teeth, internal: bool| {
            let alpha = 20f64.to_radians();
            if internal {
                WheelParameters::internal(teeth, 2e-3, alpha, 0.02)
            } else {
                WheelParameters::external(teeth, 2e-3, alpha, 0.02)
            }
        };
        let pair = PairGeometry::new(
            wheel(a.1, false).build(a.0).unwrap(),
            wheel(b.1, internal).build(b.0).unwrap(),
        )
        .unwrap();
        let distance = pair.nominal_centre_distance;
        let contact = GearContact::new(
            pair,
            Box::new(gear_friction::FixedEfficiency::default()) as Box<dyn gear_core::FrictionLaw>,
            Box::new(gear_elasticity::Linear::default()) as Box<dyn gear_core::StiffnessLaw>,
            Box::new(gear_forcing::NoError) as Box<dyn gear_core::ForcingError>,
        );
        (GearMesh::new(name, a.0, b.0, contact), distance)
    }

    /// A planetary set (sun, carrier with a bearing friction, planet on the carrier, ring on
    /// a bearing) with its two meshes separate and lockable, beside a chain of three spur
    /// wheels whose first is driven by a motor (an element with a state of its own, which a
    /// lock of the first mesh couples to the third wheel): every kind of group the envelope
    /// merges.
    fn model() -> Model {
        let (sun_planet, arm) = mesh("sp", ("sun", 20), ("planet", 20), false);
        let (planet_ring, _) = mesh("pr", ("planet", 20), ("ring", 60), true);
        let (spur, distance) = mesh("spur", ("w1", 24), ("w2", 36), false);
        let (spur2, _) = mesh("spur2", ("w2", 36), ("w3", 24), false);
        let revolute = |name: &str, parent: &str, x: f64| {
            BodySpec::new(name, 0.5, 1e-3, parent, Joint::revolute(x, 0.0))
        };
        let mut m = ModelBuilder::new();
        m.body(revolute("sun", HOUSING, 0.0))
            .body(revolute("carrier", HOUSING, 0.0))
            .body(revolute("planet", "carrier", arm))
            .body(revolute("ring", HOUSING, 0.0))
            .body(revolute("w1", HOUSING, 1.0))
            .body(revolute("w2", HOUSING, 1.0 + distance))
            .body(revolute("w3", HOUSING, 1.0 + 2.0 * distance))
            .element(sun_planet)
            .element(planet_ring)
            .element(spur)
            .element(spur2)
            .element(BearingFriction::new(
                "bearing",
                "carrier",
                HOUSING,
                vec![[0.0, 0.1]],
                1.2,
            ))
            .element(Motor::new(
                "motor",
                "w1",
                HOUSING,
                Signal::constant(1.0),
                1e-3,
            ));
        m.build().unwrap()
    }

    /// The envelope merged group by group is the union of the patterns of each lock alone,
    /// entry for entry, in the modes the model starts in (some locks closed) and with every
    /// element sliding.
    #[test]
    fn the_envelope_is_the_union_of_the_single_locks() {
        let mut system = Dynamics::new(model());
        let mut x = system.initial_state();
        system.update_modes(0.0, &mut x);
        let locked = system.locked();
        assert!(locked.iter().any(|&l| l) && !locked.iter().all(|&l| l));
        let envelope = JacobianPattern::lock_envelope(&system, system.mass_blocks());
        assert_eq!(envelope.entries, envelope_by_union(&system).entries);
        assert!(envelope.covers(&system.jacobian_pattern()));
        // The same model turning: nothing stuck.
        let rates = system.model().tree.dof_count;
        x[rates..2 * rates].fill(1.0);
        let mut turning = Dynamics::new(model());
        turning.update_modes(0.0, &mut x);
        assert!(turning.locked().iter().all(|&l| !l));
        let envelope = JacobianPattern::lock_envelope(&turning, turning.mass_blocks());
        assert_eq!(envelope.entries, envelope_by_union(&turning).entries);
        let pattern = turning.jacobian_pattern();
        assert!(envelope.covers(&pattern) && envelope.entries.len() > pattern.entries.len());
    }
}
