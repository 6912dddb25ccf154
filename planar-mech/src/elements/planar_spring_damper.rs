//! Planar spring-damper (a bushing) between points of two bodies: x, y and φ, each with its
//! own stiffness and damping, in the first body's frame.

use gear_core::{require_finite, require_non_negative, Dotted};
use nalgebra::{Rotation2, Vector2};

use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::tree::{Anchor, BodyTable};

/// Linear planar spring-damper (PlanarMechanics `Parts.SpringDamper`, a bushing or mount):
/// with r = R_aᵀ (p_b − p_a) the position of point b relative to point a resolved in body a's
/// frame and φ = φ_b − φ_a,
///
/// f = (c_x (r_x − r_x0) + d_x ṙ_x, c_y (r_y − r_y0) + d_y ṙ_y)  (N, in frame a),
/// τ = c_φ (φ − φ_0) + d_φ φ̇  (N·m),
///
/// with ṙ the rate of r as seen in frame a. The force R_a f pulls body a towards point b and
/// −R_a f pulls body b back, both at point b (so the pair exerts no net moment); +τ acts on
/// a and −τ on b. Stiffness in N/m and N·m/rad, damping in N·s/m and N·m·s/rad.
#[derive(Debug, Clone)]
pub struct PlanarSpringDamper {
    name: String,
    bodies: [String; 2],
    points: [Vector2<f64>; 2],
    stiffness: [f64; 3],
    damping: [f64; 3],
    rest: [f64; 3],
    anchors: [Anchor; 2],
}

impl PlanarSpringDamper {
    /// Spring-damper `name` from `point_a` on body `a` to `point_b` on body `b` (body frames,
    /// m), stiffness (c_x, c_y, c_φ) and damping (d_x, d_y, d_φ); unstretched at r = 0, φ = 0.
    pub fn new(
        name: &str,
        (a, point_a): (&str, [f64; 2]),
        (b, point_b): (&str, [f64; 2]),
        stiffness: [f64; 3],
        damping: [f64; 3],
    ) -> Self {
        Self {
            name: name.into(),
            bodies: [a.into(), b.into()],
            points: [
                Vector2::new(point_a[0], point_a[1]),
                Vector2::new(point_b[0], point_b[1]),
            ],
            stiffness,
            damping,
            rest: [0.0; 3],
            anchors: [Anchor::Housing; 2],
        }
    }

    /// Sets the unstretched state (r_x0 m, r_y0 m, φ_0 rad).
    pub fn with_rest(mut self, rest: [f64; 3]) -> Self {
        self.rest = rest;
        self
    }

    /// The deflections (r_x, r_y, φ) and their rates relative to the rest state, and point b.
    fn deflection(&self, ctx: &ElementContext) -> ([f64; 3], [f64; 3], Vector2<f64>) {
        let (fa, fb) = (ctx.frame(self.anchors[0]), ctx.frame(self.anchors[1]));
        let (pa, va) = fa.point(self.points[0]);
        let (pb, vb) = fb.point(self.points[1]);
        let to_a = Rotation2::new(-fa.angle);
        let r = to_a * (pb - pa);
        // d/dt (R_aᵀ d) = R_aᵀ ḋ − ω_a J r, J the quarter turn.
        let rate = to_a * (vb - va) - Vector2::new(-r.y, r.x) * fa.angular_velocity;
        let (phi, w) = ctx.relative_rotation(self.anchors[1], self.anchors[0]);
        (
            [r.x - self.rest[0], r.y - self.rest[1], phi - self.rest[2]],
            [rate.x, rate.y, w],
            pb,
        )
    }

    /// (f_x, f_y in frame a, τ).
    fn forces(&self, ctx: &ElementContext) -> ([f64; 3], Vector2<f64>) {
        let (s, v, pb) = self.deflection(ctx);
        let f = [0, 1, 2].map(|i| self.stiffness[i] * s[i] + self.damping[i] * v[i]);
        (f, pb)
    }
}

impl ForceElement for PlanarSpringDamper {
    fn name(&self) -> &str {
        &self.name
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        for (i, axis) in ["x", "y", "phi"].iter().enumerate() {
            require_non_negative(
                format_args!("{}.stiffness_{axis}", self.name),
                self.stiffness[i],
            )?;
            require_non_negative(
                format_args!("{}.damping_{axis}", self.name),
                self.damping[i],
            )?;
        }
        for (axis, v) in ["rest_x", "rest_y", "rest_phi"].iter().zip(self.rest) {
            require_finite(Dotted(&self.name, axis), v)?;
        }
        self.anchors = bodies.resolve_pair(&self.name, &self.bodies)?;
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        let ([fx, fy, tau], pb) = self.forces(ctx);
        let (fa, fb) = (ctx.frame(self.anchors[0]), ctx.frame(self.anchors[1]));
        let force = Rotation2::new(fa.angle) * Vector2::new(fx, fy);
        loads.add_at_point(self.anchors[0], &fa, pb, force);
        loads.add_at_point(self.anchors[1], &fb, pb, -force);
        loads.add(self.anchors[0], Vector2::zeros(), tau);
        loads.add(self.anchors[1], Vector2::zeros(), -tau);
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        ["fx", "fy"]
            .iter()
            .map(|c| ChannelSpec::new(format!("{}.{c}", self.name), "N"))
            .chain([ChannelSpec::new(format!("{}.tau", self.name), "N.m")])
            .collect()
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        out.extend(self.forces(ctx).0);
    }
}
