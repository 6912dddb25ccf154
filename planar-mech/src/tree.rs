//! The kinematic tree: bodies on joints in minimal coordinates, and its forward kinematics
//! (frame states, point Jacobians and velocity-product accelerations) evaluated once per RHS.

use std::collections::HashMap;
use std::sync::Mutex;

use gear_core::{require_finite, InvalidParameter};
use nalgebra::{DMatrix, Matrix2, Vector2, Vector3};

use crate::body::{BodySpec, Joint, Motion, HOUSING};
use crate::error::ModelError;

/// Planar pose and velocity of a body frame (world frame, SI units).
pub type FrameState = gear_core::WheelState;

/// Where an element attaches: the housing (fixed) or a body of the tree.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Anchor {
    /// The fixed housing (world frame).
    Housing,
    /// A body, by its index in the tree.
    Body(usize),
}

/// A validated body of the tree.
#[derive(Debug, Clone)]
pub(crate) struct TreeBody {
    pub name: String,
    pub mass: f64,
    pub inertia: f64,
    pub parent: Option<usize>,
    pub joint: Joint,
    pub first_dof: usize,
    /// The body's own and all ancestors' coordinates (the non-zero Jacobian columns).
    pub dofs: Vec<usize>,
}

/// Looks up bodies by name while elements bind to them. It notes every body it resolves: the
/// bodies an element resolves in its `bind` are the ones it couples (the structure of the
/// Jacobian, `crate::sparsity`).
#[derive(Debug, Default)]
pub struct BodyTable {
    index: HashMap<String, usize>,
    resolved: Mutex<Vec<usize>>,
}

impl Clone for BodyTable {
    fn clone(&self) -> Self {
        Self {
            index: self.index.clone(),
            resolved: Mutex::new(vec![]),
        }
    }
}

impl BodyTable {
    /// The anchors of an element's two bodies, or an error naming `owner`.
    pub fn resolve_pair(
        &self,
        owner: &str,
        names: &[String; 2],
    ) -> Result<[Anchor; 2], ModelError> {
        Ok([
            self.resolve(owner, &names[0])?,
            self.resolve(owner, &names[1])?,
        ])
    }

    /// The anchor called `name` (`housing` or a body), or an error naming `owner`.
    pub fn resolve(&self, owner: &str, name: &str) -> Result<Anchor, ModelError> {
        if name == HOUSING {
            return Ok(Anchor::Housing);
        }
        let &i = self
            .index
            .get(name)
            .ok_or_else(|| ModelError::UnknownBody {
                owner: owner.to_string(),
                name: name.to_string(),
            })?;
        if let Ok(mut resolved) = self.resolved.lock() {
            resolved.push(i);
        }
        Ok(Anchor::Body(i))
    }

    /// The bodies resolved since the last call, ascending, without repeats.
    pub(crate) fn take_resolved(&self) -> Vec<usize> {
        let mut bodies = self
            .resolved
            .lock()
            .map(|mut r| std::mem::take(&mut *r))
            .unwrap_or_default();
        bodies.sort_unstable();
        bodies.dedup();
        bodies
    }
}

/// The joint tree in topological order (parents before children).
#[derive(Debug, Clone)]
pub(crate) struct Tree {
    pub bodies: Vec<TreeBody>,
    pub dof_count: usize,
    pub initial_position: Vec<f64>,
    pub initial_speed: Vec<f64>,
    pub motions: Vec<Motion>,
    pub table: BodyTable,
}

/// Checks one body's numbers, joint, initial state and motions; the error names the field.
fn validate_spec(s: &BodySpec) -> Result<(), ModelError> {
    for (field, v) in [("mass", s.mass), ("inertia", s.inertia)] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(
                InvalidParameter::new(format!("{}.{field}", s.name), v, "finite and >= 0").into(),
            );
        }
    }
    let o = s.joint.offset();
    require_finite(format_args!("{}.joint.offset[0]", s.name), o.x)?;
    require_finite(format_args!("{}.joint.offset[1]", s.name), o.y)?;
    match &s.joint {
        Joint::Prismatic { axis, .. } => {
            let n = Vector2::new(axis[0], axis[1]).norm();
            if !(n.is_finite() && n > 0.0) {
                return Err(InvalidParameter::new(
                    format!("{}.joint.axis", s.name),
                    n,
                    "a finite non-zero vector",
                )
                .into());
            }
        }
        Joint::Rigid { angle, .. } => {
            require_finite(format_args!("{}.joint.angle", s.name), *angle)?;
        }
        _ => {}
    }
    let dofs = s.joint.dofs();
    for (field, v) in [
        ("initial_position", &s.initial_position),
        ("initial_speed", &s.initial_speed),
    ] {
        if v.len() > dofs {
            return Err(InvalidParameter::new(
                format!("{}.{field}", s.name),
                v.len() as f64,
                "at most one value per joint coordinate",
            )
            .into());
        }
        for (k, x) in v.iter().enumerate() {
            require_finite(format_args!("{}.{field}[{k}]", s.name), *x)?;
        }
    }
    if s.motion.len() > dofs {
        return Err(InvalidParameter::new(
            format!("{}.motion", s.name),
            s.motion.len() as f64,
            "at most one motion per joint coordinate",
        )
        .into());
    }
    for (k, m) in s.motion.iter().enumerate() {
        match m {
            Motion::Free => {}
            Motion::Position { signal }
            | Motion::Speed { signal }
            | Motion::Acceleration { signal } => {
                signal.validate(&format!("{}.motion[{k}].signal", s.name))?
            }
        }
    }
    Ok(())
}

/// The index of each body's parent (`None`: the housing); an unknown parent is an error of
/// the body's joint.
fn parent_indices(
    specs: &[BodySpec],
    by_name: &HashMap<&str, usize>,
) -> Result<Vec<Option<usize>>, ModelError> {
    let mut parent_of = Vec::with_capacity(specs.len());
    for s in specs {
        parent_of.push(if s.parent == HOUSING {
            None
        } else {
            Some(
                *by_name
                    .get(s.parent.as_str())
                    .ok_or_else(|| ModelError::UnknownBody {
                        owner: format!("{}.joint", s.name),
                        name: s.parent.clone(),
                    })?,
            )
        });
    }
    Ok(parent_of)
}

/// The bodies in an order in which every parent comes before its children (depth first); a
/// body met twice on the current path closes a cycle, which is the error.
fn depth_first_order(
    specs: &[BodySpec],
    parent_of: &[Option<usize>],
) -> Result<Vec<usize>, ModelError> {
    let mut order = Vec::with_capacity(specs.len());
    let mut state = vec![0u8; specs.len()]; // 0 new, 1 on path, 2 done
    for start in 0..specs.len() {
        let mut path = vec![];
        let mut i = start;
        loop {
            match state[i] {
                2 => break,
                1 => {
                    let pos = path.iter().position(|&p| p == i).unwrap_or(0);
                    return Err(ModelError::Cycle(
                        path[pos..]
                            .iter()
                            .map(|&p: &usize| specs[p].name.clone())
                            .collect(),
                    ));
                }
                _ => {}
            }
            state[i] = 1;
            path.push(i);
            match parent_of[i] {
                Some(p) => i = p,
                None => break,
            }
        }
        for &p in path.iter().rev() {
            if state[p] != 2 {
                state[p] = 2;
                order.push(p);
            }
        }
    }
    Ok(order)
}

impl Tree {
    /// The name of every joint coordinate, in coordinate order: `<body>.angle` (revolute, the
    /// angle relative to the parent), `<body>.s` (prismatic), `<body>.x`, `<body>.y`,
    /// `<body>.angle` (planar, in the parent's frame).
    pub(crate) fn coordinate_names(&self) -> Vec<String> {
        let mut names = vec![];
        for b in &self.bodies {
            let coordinates: &[&str] = match b.joint {
                Joint::Revolute { .. } => &["angle"],
                Joint::Prismatic { .. } => &["s"],
                Joint::Planar { .. } => &["x", "y", "angle"],
                Joint::Rigid { .. } => &[],
            };
            names.extend(coordinates.iter().map(|c| format!("{}.{c}", b.name)));
        }
        names
    }

    /// Per body: whether it has meaningful position channels (it or a descendant has mass).
    pub(crate) fn has_position_channels(&self) -> Vec<bool> {
        let mut subtree_mass: Vec<f64> = self.bodies.iter().map(|b| b.mass).collect();
        for (i, b) in self.bodies.iter().enumerate().rev() {
            if let Some(p) = b.parent {
                subtree_mass[p] += subtree_mass[i];
            }
        }
        subtree_mass.iter().map(|&m| m > 0.0).collect()
    }

    /// Validates the specs, resolves parents, detects cycles and orders the bodies.
    pub fn new(specs: &[BodySpec]) -> Result<Self, ModelError> {
        let mut by_name: HashMap<&str, usize> = HashMap::new();
        for (i, s) in specs.iter().enumerate() {
            if s.name == HOUSING || by_name.insert(&s.name, i).is_some() {
                return Err(ModelError::DuplicateBody(s.name.clone()));
            }
            validate_spec(s)?;
        }
        let parent_of = parent_indices(specs, &by_name)?;
        let order = depth_first_order(specs, &parent_of)?;
        let mut new_index = vec![0; specs.len()];
        for (new, &old) in order.iter().enumerate() {
            new_index[old] = new;
        }
        let mut bodies: Vec<TreeBody> = Vec::with_capacity(specs.len());
        let (mut q0, mut u0, mut motions) = (vec![], vec![], vec![]);
        let mut table = BodyTable::default();
        for &old in &order {
            let s = &specs[old];
            let parent = parent_of[old].map(|p| new_index[p]);
            let first_dof = q0.len();
            let n = s.joint.dofs();
            for k in 0..n {
                q0.push(s.initial_position.get(k).copied().unwrap_or(0.0));
                u0.push(s.initial_speed.get(k).copied().unwrap_or(0.0));
                motions.push(s.motion.get(k).cloned().unwrap_or_default());
            }
            let mut dofs = parent.map(|p| bodies[p].dofs.clone()).unwrap_or_default();
            dofs.extend(first_dof..first_dof + n);
            let joint = match &s.joint {
                Joint::Prismatic { offset, axis } => {
                    let a = Vector2::new(axis[0], axis[1]).normalize();
                    Joint::Prismatic {
                        offset: *offset,
                        axis: [a.x, a.y],
                    }
                }
                j => j.clone(),
            };
            table.index.insert(s.name.clone(), bodies.len());
            bodies.push(TreeBody {
                name: s.name.clone(),
                mass: s.mass,
                inertia: s.inertia,
                parent,
                joint,
                first_dof,
                dofs,
            });
        }
        Ok(Self {
            dof_count: q0.len(),
            bodies,
            initial_position: q0,
            initial_speed: u0,
            motions,
            table,
        })
    }

    /// Fresh kinematics storage for this tree.
    pub fn kinematics(&self) -> Kinematics {
        let mut carries = vec![false; self.bodies.len()];
        for p in self.bodies.iter().filter_map(|b| b.parent) {
            carries[p] = true;
        }
        Kinematics {
            frames: vec![FrameState::default(); self.bodies.len()],
            jacobian: DMatrix::zeros(3 * self.bodies.len(), self.dof_count),
            bias: vec![Vector3::zeros(); self.bodies.len()],
            rotations: vec![Matrix2::identity(); self.bodies.len()],
            carries,
        }
    }

    /// Forward kinematics at coordinates `q` and rates `u` (no allocation).
    pub fn forward(&self, q: &[f64], u: &[f64], kin: &mut Kinematics) {
        let perp = |v: Vector2<f64>| Vector2::new(-v.y, v.x);
        for (i, b) in self.bodies.iter().enumerate() {
            let (parent, c_parent) = match b.parent {
                Some(p) => (kin.frames[p], kin.bias[p]),
                None => (FrameState::default(), Vector3::zeros()),
            };
            let rot = match b.parent {
                Some(p) => kin.rotations[p],
                None => rotation(0.0),
            };
            let w = parent.angular_velocity;
            let k = b.first_dof;
            // Offset d from the parent origin to the child origin, and its rate relative to the parent.
            let (d, d_rel_rate, angle, omega) = match &b.joint {
                Joint::Revolute { .. } => (
                    rot * b.joint.offset(),
                    Vector2::zeros(),
                    parent.angle + q[k],
                    w + u[k],
                ),
                Joint::Prismatic { axis, .. } => {
                    let a = rot * Vector2::new(axis[0], axis[1]);
                    (rot * b.joint.offset() + a * q[k], a * u[k], parent.angle, w)
                }
                Joint::Planar { .. } => (
                    rot * (b.joint.offset() + Vector2::new(q[k], q[k + 1])),
                    rot * Vector2::new(u[k], u[k + 1]),
                    parent.angle + q[k + 2],
                    w + u[k + 2],
                ),
                Joint::Rigid { angle, .. } => (
                    rot * b.joint.offset(),
                    Vector2::zeros(),
                    parent.angle + angle,
                    w,
                ),
            };
            if kin.carries[i] {
                kin.rotations[i] = rotation(angle);
            }
            kin.frames[i] = FrameState {
                position: parent.position + d,
                angle,
                velocity: parent.velocity + perp(d) * w + d_rel_rate,
                angular_velocity: omega,
            };
            let pd = perp(d);
            let c_xy = Vector2::new(c_parent.x, c_parent.y) + pd * c_parent.z - d * (w * w)
                + perp(d_rel_rate) * (2.0 * w);
            kin.bias[i] = Vector3::new(c_xy.x, c_xy.y, c_parent.z);
            let r = 3 * i;
            if let Some(p) = b.parent {
                let rp = 3 * p;
                for &col in &self.bodies[p].dofs {
                    let jt = kin.jacobian[(rp + 2, col)];
                    kin.jacobian[(r, col)] = kin.jacobian[(rp, col)] + pd.x * jt;
                    kin.jacobian[(r + 1, col)] = kin.jacobian[(rp + 1, col)] + pd.y * jt;
                    kin.jacobian[(r + 2, col)] = jt;
                }
            }
            match &b.joint {
                Joint::Revolute { .. } => kin.jacobian[(r + 2, k)] = 1.0,
                Joint::Prismatic { axis, .. } => {
                    let a = rot * Vector2::new(axis[0], axis[1]);
                    kin.jacobian[(r, k)] = a.x;
                    kin.jacobian[(r + 1, k)] = a.y;
                }
                Joint::Planar { .. } => {
                    for j in 0..2 {
                        kin.jacobian[(r, k + j)] = rot[(0, j)];
                        kin.jacobian[(r + 1, k + j)] = rot[(1, j)];
                    }
                    kin.jacobian[(r + 2, k + 2)] = 1.0;
                }
                Joint::Rigid { .. } => {}
            }
        }
    }
}

/// The rotation matrix of angle `phi` (rad).
fn rotation(phi: f64) -> Matrix2<f64> {
    Matrix2::new(phi.cos(), -phi.sin(), phi.sin(), phi.cos())
}

/// Frame states, point Jacobians ∂(x, y, φ)/∂u (3 rows per body) and the accelerations at
/// u̇ = 0 (velocity-product terms) of every body.
#[derive(Debug, Clone)]
pub struct Kinematics {
    /// Pose and velocity of each body frame.
    pub frames: Vec<FrameState>,
    /// Rows 3i..3i+3 hold the Jacobian of body i's (x, y, φ) with respect to the rates u.
    pub jacobian: DMatrix<f64>,
    /// Acceleration of each body's (x, y, φ) when u̇ = 0 (centripetal and Coriolis terms).
    pub bias: Vec<Vector3<f64>>,
    /// The rotation R(φ) of each body that carries others (its children's joints turn with
    /// it), computed once per evaluation; unused for the others.
    rotations: Vec<Matrix2<f64>>,
    /// Whether each body carries others.
    carries: Vec<bool>,
}

impl Kinematics {
    /// The frame state of an anchor (the housing is at rest at the origin).
    #[inline]
    pub fn frame(&self, anchor: Anchor) -> FrameState {
        match anchor {
            Anchor::Housing => FrameState::default(),
            Anchor::Body(i) => self.frames[i],
        }
    }
}

impl Tree {
    /// The mass matrix M = Σ Jᵀ diag(m, m, J) J of all bodies as additions `add(k, l, value)`
    /// to its entries, only those of rates k, l on one body's path (no allocation).
    pub(crate) fn mass_entries(&self, kin: &Kinematics, mut add: impl FnMut(usize, usize, f64)) {
        let j = &kin.jacobian;
        for (i, b) in self.bodies.iter().enumerate() {
            let r = 3 * i;
            for (n, &k) in b.dofs.iter().enumerate() {
                // M is symmetric: each product once, added to both halves (the same bits).
                for &l in &b.dofs[n..] {
                    let m = b.mass * (j[(r, k)] * j[(r, l)] + j[(r + 1, k)] * j[(r + 1, l)])
                        + b.inertia * j[(r + 2, k)] * j[(r + 2, l)];
                    add(k, l, m);
                    if l != k {
                        add(l, k, m);
                    }
                }
            }
        }
    }

    /// Adds the generalised forces Σ Jᵀ (w − diag(m, m, J) c) of the applied wrenches w
    /// (including gravity) to `forces` (no allocation). Body i's applied wrench is
    /// (`body_forces[i]` at its frame origin, `body_torques[i]`), world frame.
    pub fn add_generalized_forces(
        &self,
        kin: &Kinematics,
        (body_forces, body_torques): (&[Vector2<f64>], &[f64]),
        gravity: Vector2<f64>,
        forces: &mut [f64],
    ) {
        self.add_projected(kin, forces, |i, b| {
            let c = kin.bias[i];
            (
                body_forces[i] + gravity * b.mass - Vector2::new(c.x, c.y) * b.mass,
                body_torques[i] - b.inertia * c.z,
            )
        });
    }

    /// Adds the generalised forces Σ Jᵀ w of the applied wrenches alone (no gravity, no
    /// inertial bias) to `forces`: an element's share of Q. The wrenches are given as in
    /// [`Tree::add_generalized_forces`].
    pub fn add_load_forces(
        &self,
        kin: &Kinematics,
        (body_forces, body_torques): (&[Vector2<f64>], &[f64]),
        forces: &mut [f64],
    ) {
        self.add_projected(kin, forces, |i, _| (body_forces[i], body_torques[i]));
    }

    /// Adds Σ Jᵀ (f, τ) over the bodies, with body i's wrench from `wrench(i, body)`.
    fn add_projected(
        &self,
        kin: &Kinematics,
        forces: &mut [f64],
        wrench: impl Fn(usize, &TreeBody) -> (Vector2<f64>, f64),
    ) {
        let j = &kin.jacobian;
        for (i, b) in self.bodies.iter().enumerate() {
            let r = 3 * i;
            let (f, tau) = wrench(i, b);
            for &k in &b.dofs {
                forces[k] += j[(r, k)] * f.x + j[(r + 1, k)] * f.y + j[(r + 2, k)] * tau;
            }
        }
    }

    /// Fails when a free coordinate has no inertia at the initial configuration.
    pub fn check_inertia(&self, kin: &Kinematics) -> Result<(), ModelError> {
        let n = self.dof_count;
        let mut m = DMatrix::zeros(n, n);
        self.mass_entries(kin, |k, l, v| m[(k, l)] += v);
        for (k, motion) in self.motions.iter().enumerate() {
            if !matches!(motion, Motion::Free) {
                m.row_mut(k).fill(0.0);
                m.column_mut(k).fill(0.0);
                m[(k, k)] = 1.0;
            }
        }
        if nalgebra::Cholesky::new(m.clone()).is_some() {
            return Ok(());
        }
        let k = (0..n).find(|&k| m[(k, k)] <= 0.0).unwrap_or(0);
        let body = self
            .bodies
            .iter()
            .find(|b| b.first_dof <= k && k < b.first_dof + b.joint.dofs());
        Err(InvalidParameter::new(
            format!("{}.inertia", body.map(|b| b.name.as_str()).unwrap_or("?")),
            0.0,
            "such that every free joint coordinate has mass or inertia",
        )
        .into())
    }
}
