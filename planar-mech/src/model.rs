//! Building and validating a model: bodies on joints plus force elements.

use nalgebra::Vector2;

use gear_core::InvalidParameter;

use crate::body::{BodySpec, Motion};
use crate::elements::{ElementContext, ForceElement};
use crate::error::ModelError;
use crate::tree::Tree;

/// Collects bodies and elements; [`ModelBuilder::build`] validates everything once.
#[derive(Debug, Default)]
pub struct ModelBuilder {
    bodies: Vec<BodySpec>,
    elements: Vec<Box<dyn ForceElement>>,
    gravity: [f64; 2],
}

impl ModelBuilder {
    /// An empty model without gravity.
    pub fn new() -> Self {
        Self::default()
    }

    /// The names of the bodies added so far, in order.
    pub fn body_names(&self) -> impl Iterator<Item = &str> {
        self.bodies.iter().map(|b| b.name.as_str())
    }

    /// The names of the elements added so far, in order.
    pub fn element_names(&self) -> impl Iterator<Item = &str> {
        self.elements.iter().map(|e| e.name())
    }

    /// Sets the gravitational acceleration in the plane, m/s² (default zero).
    pub fn gravity(&mut self, g: [f64; 2]) -> &mut Self {
        self.gravity = g;
        self
    }

    /// Adds a body.
    pub fn body(&mut self, spec: BodySpec) -> &mut Self {
        self.bodies.push(spec);
        self
    }

    /// Adds a force element.
    pub fn element(&mut self, element: impl ForceElement + 'static) -> &mut Self {
        self.elements.push(Box::new(element));
        self
    }

    /// Adds a boxed force element (e.g. one built from a scenario file).
    pub fn boxed_element(&mut self, element: Box<dyn ForceElement>) -> &mut Self {
        self.elements.push(element);
        self
    }

    /// Validates the tree, binds and prepares the elements, and checks that every free
    /// coordinate has inertia.
    pub fn build(self) -> Result<Model, ModelError> {
        for (i, g) in self.gravity.iter().enumerate() {
            if !g.is_finite() {
                return Err(InvalidParameter::new(format!("gravity[{i}]"), *g, "finite").into());
            }
        }
        let tree = Tree::new(&self.bodies)?;
        let mut elements = self.elements;
        let mut names = std::collections::HashSet::new();
        let mut element_bodies = Vec::with_capacity(elements.len());
        for e in elements.iter_mut() {
            if !names.insert(e.name().to_string()) || tree.table.resolve("", e.name()).is_ok() {
                return Err(ModelError::DuplicateElement(e.name().to_string()));
            }
            tree.table.take_resolved();
            e.bind(&tree.table)?;
            element_bodies.push(tree.table.take_resolved());
        }
        let reference = {
            let mut kin = tree.kinematics();
            let zeros = vec![0.0; tree.dof_count];
            tree.forward(&zeros, &zeros, &mut kin);
            kin
        };
        let mut initial_q = tree.initial_position.clone();
        let mut initial_u = tree.initial_speed.clone();
        for (k, m) in tree.motions.iter().enumerate() {
            match m {
                Motion::Position { signal } => {
                    initial_q[k] = signal.value(0.0);
                    initial_u[k] = signal.derivative(0.0);
                }
                Motion::Speed { signal } => initial_u[k] = signal.value(0.0),
                Motion::Free | Motion::Acceleration { .. } => {}
            }
        }
        let mut initial = tree.kinematics();
        tree.forward(&initial_q, &initial_u, &mut initial);
        let (r, i) = (
            ElementContext::new(0.0, &reference),
            ElementContext::new(0.0, &initial),
        );
        for e in elements.iter_mut() {
            e.prepare(&r, &i)?;
        }
        tree.check_inertia(&initial)?;
        Ok(Model {
            tree,
            elements,
            element_bodies,
            gravity: Vector2::new(self.gravity[0], self.gravity[1]),
            initial_q,
            initial_u,
        })
    }
}

/// A validated model, ready to simulate (cloneable: element modes included).
#[derive(Debug, Clone)]
pub struct Model {
    pub(crate) tree: Tree,
    pub(crate) elements: Vec<Box<dyn ForceElement>>,
    /// The bodies each element resolved in its `bind`: those it reads and loads.
    pub(crate) element_bodies: Vec<Vec<usize>>,
    pub(crate) gravity: Vector2<f64>,
    pub(crate) initial_q: Vec<f64>,
    pub(crate) initial_u: Vec<f64>,
}

impl Model {
    /// Number of joint coordinates (degrees of freedom, free and prescribed).
    pub fn dof_count(&self) -> usize {
        self.tree.dof_count
    }

    /// Body names in tree order.
    pub fn body_names(&self) -> Vec<&str> {
        self.tree.bodies.iter().map(|b| b.name.as_str()).collect()
    }

    /// The elements of the model.
    pub fn elements(&self) -> &[Box<dyn ForceElement>] {
        &self.elements
    }

    /// The channels a run of this model records, with units, in the order of a run's
    /// columns: every body's `phi` and `w` (and, where it or a descendant has mass, `x`, `y`,
    /// `vx`, `vy`, `bearing.fx`, `bearing.fy`), then every element's channels.
    pub fn channels(&self) -> Vec<(String, &'static str)> {
        let mut channels = vec![];
        let has_position = self.tree.has_position_channels();
        for (b, &pos) in self.tree.bodies.iter().zip(&has_position) {
            channels.push((format!("{}.phi", b.name), "rad"));
            channels.push((format!("{}.w", b.name), "rad/s"));
            if pos {
                for (c, unit) in [
                    ("x", "m"),
                    ("y", "m"),
                    ("vx", "m/s"),
                    ("vy", "m/s"),
                    ("bearing.fx", "N"),
                    ("bearing.fy", "N"),
                ] {
                    channels.push((format!("{}.{c}", b.name), unit));
                }
            }
        }
        for e in &self.elements {
            channels.extend(e.channels().into_iter().map(|c| (c.name, c.unit)));
        }
        channels
    }
}
