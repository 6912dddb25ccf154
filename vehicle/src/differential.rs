//! An open (ideal) differential as a stiff elastic coupling.

use gear_core::{require_non_negative, require_positive};
use nalgebra::Vector2;
use planar_mech::{
    Anchor, BodyTable, ChannelSpec, ElementContext, ElementError, ForceElement, Loads, ModelError,
};
use serde::{Deserialize, Serialize};

use crate::error::VehicleError;

/// Open differential between a ring (input) shaft and two side shafts, as a stiff elastic
/// coupling of the ring to the mean of the sides:
///
/// τ = c (φ_ring − (φ_left + φ_right)/2) + d (ω_ring − (ω_left + ω_right)/2),
///
/// acting −τ on the ring and +τ/2 on each side (N·m; c in N·m/rad, d in N·m·s/rad). It is
/// the kinematics of PlanarMechanics `DifferentialGear` (an `IdealPlanetary` of ratio −2:
/// ω_ring = (ω_left + ω_right)/2, equal side torques) made elastic, so the tree needs no
/// closed loop; it is lossless apart from the damping of the twist, and the ring needs a
/// (small) inertia of its own.
#[derive(Debug, Clone)]
pub struct Differential {
    name: String,
    bodies: [String; 3],
    stiffness: f64,
    damping: f64,
    anchors: [Anchor; 3],
}

/// Coupling constants and the ring inertia of a vehicle's central differential.
///
/// Defaults: c = 1e6 N·m/rad, d = 200 N·m·s/rad, ring 0.05 kg·m² (with the default drive
/// inertias the twist mode is at about 0.8 kHz, half critically damped: stiff against the
/// driveshafts).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DifferentialParameters {
    /// Coupling stiffness c, N·m/rad.
    pub stiffness: f64,
    /// Coupling damping d, N·m·s/rad.
    pub damping: f64,
    /// Inertia of the ring (input) shaft, kg·m².
    pub ring_inertia: f64,
}

impl Default for DifferentialParameters {
    fn default() -> Self {
        Self {
            stiffness: 1e6,
            damping: 200.0,
            ring_inertia: 0.05,
        }
    }
}

impl DifferentialParameters {
    /// Checks c, d ≥ 0 and the ring inertia > 0; fields prefixed with `prefix.`.
    pub fn validate(&self, prefix: &str) -> Result<(), VehicleError> {
        require_non_negative(format_args!("{prefix}.stiffness"), self.stiffness)?;
        require_non_negative(format_args!("{prefix}.damping"), self.damping)?;
        require_positive(format_args!("{prefix}.ring_inertia"), self.ring_inertia)?;
        Ok(())
    }
}

impl Differential {
    /// Differential `name` with input `ring` and outputs `left`, `right` (shaft bodies),
    /// stiffness c (N·m/rad) and damping d (N·m·s/rad).
    pub fn new(
        name: &str,
        ring: &str,
        left: &str,
        right: &str,
        stiffness: f64,
        damping: f64,
    ) -> Self {
        Self {
            name: name.into(),
            bodies: [ring.into(), left.into(), right.into()],
            stiffness,
            damping,
            anchors: [Anchor::Housing; 3],
        }
    }

    /// Twist φ_ring − (φ_l + φ_r)/2 (rad) and its rate (rad/s).
    fn twist(&self, ctx: &ElementContext) -> (f64, f64) {
        let [r, l, s] = self.anchors.map(|a| ctx.frame(a));
        (
            r.angle - 0.5 * (l.angle + s.angle),
            r.angular_velocity - 0.5 * (l.angular_velocity + s.angular_velocity),
        )
    }

    fn torque(&self, ctx: &ElementContext) -> f64 {
        let (phi, w) = self.twist(ctx);
        self.stiffness * phi + self.damping * w
    }
}

impl ForceElement for Differential {
    fn name(&self) -> &str {
        &self.name
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        require_non_negative(format_args!("{}.stiffness", self.name), self.stiffness)?;
        require_non_negative(format_args!("{}.damping", self.name), self.damping)?;
        for (a, b) in self.anchors.iter_mut().zip(&self.bodies) {
            *a = bodies.resolve(&self.name, b)?;
        }
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        let tau = self.torque(ctx);
        loads.add(self.anchors[0], Vector2::zeros(), -tau);
        loads.add(self.anchors[1], Vector2::zeros(), 0.5 * tau);
        loads.add(self.anchors[2], Vector2::zeros(), 0.5 * tau);
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        vec![
            ChannelSpec::new(format!("{}.twist", self.name), "rad"),
            ChannelSpec::new(format!("{}.tau", self.name), "N.m"),
        ]
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        out.extend([self.twist(ctx).0, self.torque(ctx)]);
    }
}
