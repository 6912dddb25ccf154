//! Rigid bodies and the joints that place them in the kinematic tree.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::signal::Signal;

/// The reserved name of the fixed housing (world frame), the root of the joint tree.
pub const HOUSING: &str = "housing";

/// How a body is attached to its parent (the housing or another body).
///
/// Every joint sits at `offset`, a point fixed in the parent's frame; the child's frame origin
/// (its centre of mass, and a wheel's centre) is at the joint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "joint", rename_all = "snake_case", deny_unknown_fields)]
pub enum Joint {
    /// One rotation q (rad) about the joint point: a bearing. Child angle = parent angle + q.
    Revolute {
        /// Joint position in the parent frame, m.
        offset: [f64; 2],
    },
    /// One translation q (m) along `axis` (unit vector in the parent frame); no rotation.
    Prismatic {
        /// Start point in the parent frame, m.
        offset: [f64; 2],
        /// Direction of motion in the parent frame (normalised at build).
        axis: [f64; 2],
    },
    /// Three coordinates (x, y, φ) relative to the parent frame: a free planar body.
    Planar {
        /// Origin of the coordinates in the parent frame, m.
        offset: [f64; 2],
    },
    /// No coordinate: the child is welded to the parent at `offset`, turned by `angle` (rad).
    Rigid {
        /// Position in the parent frame, m.
        offset: [f64; 2],
        /// Fixed relative angle, rad.
        #[serde(default)]
        angle: f64,
    },
}

impl Joint {
    /// A bearing at `(x, y)` of the parent.
    pub fn revolute(x: f64, y: f64) -> Self {
        Joint::Revolute { offset: [x, y] }
    }

    /// Number of coordinates the joint adds.
    pub fn dofs(&self) -> usize {
        match self {
            Joint::Revolute { .. } | Joint::Prismatic { .. } => 1,
            Joint::Planar { .. } => 3,
            Joint::Rigid { .. } => 0,
        }
    }

    /// The joint position in the parent frame.
    pub fn offset(&self) -> Vector2<f64> {
        match self {
            Joint::Revolute { offset }
            | Joint::Prismatic { offset, .. }
            | Joint::Planar { offset }
            | Joint::Rigid { offset, .. } => Vector2::new(offset[0], offset[1]),
        }
    }
}

/// Whether a joint coordinate is free or driven by a signal (a speed source).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(tag = "motion", rename_all = "snake_case", deny_unknown_fields)]
pub enum Motion {
    /// Moves under the forces acting on it.
    #[default]
    Free,
    /// Coordinate q(t) = signal (rad or m).
    Position {
        /// q(t).
        signal: Signal,
    },
    /// Rate u(t) = signal (rad/s or m/s); q is integrated from its initial value.
    Speed {
        /// u(t).
        signal: Signal,
    },
    /// Acceleration u̇(t) = signal; q and u are integrated from their initial values.
    Acceleration {
        /// u̇(t).
        signal: Signal,
    },
}

/// A rigid body in the plane: mass, inertia about its centre of mass, and its joint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    /// Unique name (signals are named `<name>.phi`, `<name>.w`, …).
    pub name: String,
    /// Mass m, kg (≥ 0; zero for a purely rotational shaft).
    pub mass: f64,
    /// Moment of inertia about the centre of mass J, kg·m² (≥ 0).
    pub inertia: f64,
    /// Parent body name, or [`HOUSING`].
    pub parent: String,
    /// The joint to the parent.
    pub joint: Joint,
    /// Initial joint coordinates (one per joint coordinate; missing ones are zero).
    #[serde(default)]
    pub initial_position: Vec<f64>,
    /// Initial joint rates (one per joint coordinate; missing ones are zero).
    #[serde(default)]
    pub initial_speed: Vec<f64>,
    /// Prescribed motion of each joint coordinate (missing ones are free).
    #[serde(default)]
    pub motion: Vec<Motion>,
}

impl BodySpec {
    /// A body on a joint to `parent`, at rest in the reference configuration, all coordinates free.
    pub fn new(name: &str, mass: f64, inertia: f64, parent: &str, joint: Joint) -> Self {
        Self {
            name: name.to_string(),
            mass,
            inertia,
            parent: parent.to_string(),
            joint,
            initial_position: vec![],
            initial_speed: vec![],
            motion: vec![],
        }
    }

    /// A 1-D rotating shaft: a massless body with inertia J on a bearing at the housing origin.
    pub fn shaft(name: &str, inertia: f64) -> Self {
        Self::new(name, 0.0, inertia, HOUSING, Joint::revolute(0.0, 0.0))
    }

    /// Sets the initial coordinates.
    pub fn at(mut self, position: &[f64]) -> Self {
        self.initial_position = position.to_vec();
        self
    }

    /// Sets the initial rates.
    pub fn moving(mut self, speed: &[f64]) -> Self {
        self.initial_speed = speed.to_vec();
        self
    }

    /// Prescribes the motion of the (first) joint coordinate.
    pub fn driven(mut self, motion: Motion) -> Self {
        self.motion = vec![motion];
        self
    }
}
