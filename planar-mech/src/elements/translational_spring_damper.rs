//! Translational spring-damper between points of two bodies (or a body and the housing).

use gear_core::{require_non_negative, Dotted};
use nalgebra::Vector2;

use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::tree::{Anchor, BodyTable};

/// Linear spring-damper along the line between two points:
/// f = c (s − s_0) + d ṡ (tension positive), s = |p_b − p_a|, pulling the points together.
/// Points are fixed in their bodies' frames.
#[derive(Debug, Clone)]
pub struct TranslationalSpringDamper {
    name: String,
    bodies: [String; 2],
    points: [Vector2<f64>; 2],
    stiffness: f64,
    damping: f64,
    rest_length: f64,
    anchors: [Anchor; 2],
}

impl TranslationalSpringDamper {
    /// Spring `name` from `point_a` on body `a` to `point_b` on body `b` (body frames, m),
    /// stiffness c (N/m), damping d (N·s/m), unstretched length s_0 (m).
    pub fn new(
        name: &str,
        (a, point_a): (&str, [f64; 2]),
        (b, point_b): (&str, [f64; 2]),
        stiffness: f64,
        damping: f64,
        rest_length: f64,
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
            rest_length,
            anchors: [Anchor::Housing; 2],
        }
    }

    /// (length, rate, unit direction a→b, points) at this instant.
    fn state(&self, ctx: &ElementContext) -> (f64, f64, Vector2<f64>, [Vector2<f64>; 2]) {
        let (fa, fb) = (ctx.frame(self.anchors[0]), ctx.frame(self.anchors[1]));
        let (pa, va) = fa.point(self.points[0]);
        let (pb, vb) = fb.point(self.points[1]);
        let d = pb - pa;
        let s = d.norm();
        let e = if s > 0.0 { d / s } else { Vector2::zeros() };
        (s, e.dot(&(vb - va)), e, [pa, pb])
    }
}

impl ForceElement for TranslationalSpringDamper {
    fn name(&self) -> &str {
        &self.name
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        for (field, v) in [
            ("stiffness", self.stiffness),
            ("damping", self.damping),
            ("rest_length", self.rest_length),
        ] {
            require_non_negative(Dotted(&self.name, field), v)?;
        }
        self.anchors = bodies.resolve_pair(&self.name, &self.bodies)?;
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        let (s, rate, e, [pa, pb]) = self.state(ctx);
        let tension = self.stiffness * (s - self.rest_length) + self.damping * rate;
        let (fa, fb) = (ctx.frame(self.anchors[0]), ctx.frame(self.anchors[1]));
        loads.add_at_point(self.anchors[0], &fa, pa, e * tension);
        loads.add_at_point(self.anchors[1], &fb, pb, -e * tension);
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        vec![
            ChannelSpec::new(format!("{}.s", self.name), "m"),
            ChannelSpec::new(format!("{}.f", self.name), "N"),
        ]
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        let (s, rate, _, _) = self.state(ctx);
        out.extend([
            s,
            self.stiffness * (s - self.rest_length) + self.damping * rate,
        ]);
    }
}
