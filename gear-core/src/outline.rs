//! The transverse outline of an involute spur wheel, from its [`Wheel`] data (for drawings,
//! e.g. the paper's Fig. 5): both
//! involute flanks of every tooth, the tip arcs and the root arcs (teeth inwards for a ring).
//!
//! Tooth thickness at the reference circle s = π m / 2 + 2 x m tan α. At a radius ρ ≥ r_b the
//! involute flank lies at the angle ±β(ρ) from the tooth's centre line, with
//! inv φ = tan φ − φ and α_ρ = acos(r_b / ρ):
//! - external tooth: β(ρ) = s / (2r) + inv α − inv α_ρ (thinner outwards);
//! - ring tooth: β(ρ) = s / (2r) − inv α + inv α_ρ (thicker outwards, towards its root; the
//!   tooth space is the shape of an external tooth).
//!
//! Below the base circle (an external wheel with r_f < r_b) the flank continues radially to
//! the root circle — a simple stand-in for the generated fillet.

use std::f64::consts::PI;

use thiserror::Error;

use crate::pair::involute;
use crate::wheel::{Toothing, Wheel};

/// Why a wheel has no drawable outline.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum OutlineError {
    /// The teeth are pointed inside the tip circle (β(r_a) ≤ 0).
    #[error("the teeth are pointed inside the tip circle r_a = {tip_radius} m (tip half angle {half_angle} rad)")]
    PointedTeeth {
        /// Tip radius r_a, m.
        tip_radius: f64,
        /// Half the tooth's angular thickness there, rad.
        half_angle: f64,
    },
    /// The teeth leave no space at the root circle.
    #[error("no tooth space left at the root circle r_f = {root_radius} m (tooth half angle {half_angle} rad against half a pitch {half_pitch} rad)")]
    NoToothSpace {
        /// Root radius r_f, m.
        root_radius: f64,
        /// Half the tooth's angular thickness there, rad.
        half_angle: f64,
        /// Half the angular pitch π / z, rad.
        half_pitch: f64,
    },
}

/// Tooth thickness s at the reference circle, m: π m / 2 + 2 x m tan α.
pub fn reference_tooth_thickness(wheel: &Wheel) -> f64 {
    let p = &wheel.parameters;
    0.5 * PI * p.module + 2.0 * p.profile_shift * p.module * p.pressure_angle.tan()
}

/// Half the angular thickness β(ρ) of a tooth at radius ρ (rad), for ρ ≥ r_b; below the base
/// circle the value at r_b (a radial flank).
pub fn half_thickness_angle(wheel: &Wheel, radius: f64) -> f64 {
    let alpha = wheel.parameters.pressure_angle;
    let alpha_rho = (wheel.base_radius / radius.max(wheel.base_radius)).acos();
    let half = reference_tooth_thickness(wheel) / (2.0 * wheel.reference_radius);
    match wheel.toothing() {
        Toothing::External => half + involute(alpha) - involute(alpha_rho),
        Toothing::Internal => half - involute(alpha) + involute(alpha_rho),
    }
}

/// Points (polar: radius, angle from the tooth centre line) of one flank from radius `from`
/// to `to`, on the side `side` (+1: counter-clockwise side, −1: clockwise side), sampled
/// evenly in the involute's roll angle (dense near the base circle, where it bends most).
fn flank(wheel: &Wheel, from: f64, to: f64, side: f64, n: usize) -> Vec<(f64, f64)> {
    let r_b = wheel.base_radius;
    let roll = |rho: f64| ((rho / r_b).powi(2) - 1.0).max(0.0).sqrt();
    let mut out = Vec::with_capacity(n + 1);
    let (lo, hi) = (from.max(r_b), to.max(r_b));
    if from < r_b {
        out.push((from, side * half_thickness_angle(wheel, r_b)));
    }
    let (u0, u1) = (roll(lo), roll(hi));
    for i in 0..n {
        let u = u0 + (u1 - u0) * i as f64 / (n - 1) as f64;
        let rho = r_b * (1.0 + u * u).sqrt();
        out.push((rho, side * half_thickness_angle(wheel, rho)));
    }
    if to < r_b {
        out.push((to, side * half_thickness_angle(wheel, r_b)));
    }
    out
}

/// Angles of an arc from `a0` to `a1` (rad), at most 0.5° apart, end points included.
fn arc(a0: f64, a1: f64) -> impl Iterator<Item = f64> {
    let n = (((a1 - a0).abs() / 0.5f64.to_radians()).ceil() as usize).max(1);
    (0..=n).map(move |i| a0 + (a1 - a0) * i as f64 / n as f64)
}

/// The closed outline of `wheel` in its own frame (m), counter-clockwise, the first point
/// repeated at the end. Tooth k's centre line (for a ring: the centre line of the ring's
/// tooth k, pointing inwards) lies at the angle `phase + 2πk/z`. Each flank has
/// `points_per_flank` (≥ 2) involute points.
///
/// Errors: teeth pointed inside the tip circle (β(r_a) ≤ 0), or no tooth space left at the
/// root circle.
pub fn tooth_outline(
    wheel: &Wheel,
    phase: f64,
    points_per_flank: usize,
) -> Result<Vec<(f64, f64)>, OutlineError> {
    let n = points_per_flank.max(2);
    let z = wheel.parameters.teeth as usize;
    let pitch = 2.0 * PI / z as f64;
    let (r_a, r_f) = (wheel.tip_radius, wheel.root_radius);
    let (tip, root) = (
        half_thickness_angle(wheel, r_a),
        half_thickness_angle(wheel, r_f),
    );
    if tip <= 0.0 {
        return Err(OutlineError::PointedTeeth {
            tip_radius: r_a,
            half_angle: tip,
        });
    }
    if root >= 0.5 * pitch {
        return Err(OutlineError::NoToothSpace {
            root_radius: r_f,
            half_angle: root,
            half_pitch: 0.5 * pitch,
        });
    }
    let mut polar: Vec<(f64, f64)> = vec![];
    for k in 0..z {
        let c = phase + pitch * k as f64;
        let shift = |pts: Vec<(f64, f64)>| pts.into_iter().map(move |(r, a)| (r, c + a));
        match wheel.toothing() {
            Toothing::External => {
                // Clockwise flank up, tip arc, counter-clockwise flank down, root arc.
                polar.extend(shift(flank(wheel, r_f, r_a, -1.0, n)));
                polar.extend(arc(c - tip, c + tip).map(|a| (r_a, a)));
                polar.extend(shift(flank(wheel, r_a, r_f, 1.0, n)));
                polar.extend(arc(c + root, c + pitch - root).map(|a| (r_f, a)));
            }
            Toothing::Internal => {
                // Tip arc (inner), counter-clockwise flank out, root arc (outer), the next
                // tooth's clockwise flank in.
                polar.extend(arc(c - tip, c + tip).map(|a| (r_a, a)));
                polar.extend(shift(flank(wheel, r_a, r_f, 1.0, n)));
                polar.extend(arc(c + root, c + pitch - root).map(|a| (r_f, a)));
                let next = c + pitch;
                let back = flank(wheel, r_f, r_a, -1.0, n);
                polar.extend(back.into_iter().map(|(r, a)| (r, next + a)));
            }
        }
    }
    let mut points: Vec<(f64, f64)> = polar
        .into_iter()
        .map(|(r, a)| (r * a.cos(), r * a.sin()))
        .collect();
    points.dedup();
    if let Some(&first) = points.first() {
        points.push(first);
    }
    Ok(points)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wheel::WheelParameters;

    fn wheel(z: u32, internal: bool) -> Wheel {
        let p = if internal {
            WheelParameters::internal(z, 2e-3, 20f64.to_radians(), 0.02)
        } else {
            WheelParameters::external(z, 2e-3, 20f64.to_radians(), 0.02)
        };
        p.build("w").unwrap()
    }

    #[test]
    fn thickness_at_the_reference_circle_is_half_a_pitch() {
        for w in [wheel(24, false), wheel(60, true)] {
            let beta = half_thickness_angle(&w, w.reference_radius);
            assert!((2.0 * beta * w.reference_radius - PI * 1e-3).abs() < 1e-15);
        }
    }

    #[test]
    fn outline_points_lie_between_root_and_tip() {
        for w in [wheel(18, false), wheel(24, false), wheel(60, true)] {
            let pts = tooth_outline(&w, 0.1, 12).unwrap();
            let (lo, hi) = (
                w.tip_radius.min(w.root_radius),
                w.tip_radius.max(w.root_radius),
            );
            for (x, y) in &pts {
                let r = x.hypot(*y);
                assert!(r > lo - 1e-12 && r < hi + 1e-12, "{r}");
            }
            assert_eq!(pts.first(), pts.last());
        }
    }

    #[test]
    fn involute_flank_is_normal_to_the_base_tangent() {
        // The involute's normal at ρ is tangent to the base circle: check by finite differences.
        let w = wheel(24, false);
        let pt = |rho: f64| {
            let b = half_thickness_angle(&w, rho);
            (rho * b.cos(), rho * b.sin())
        };
        let rho = 0.5 * (w.base_radius + w.tip_radius);
        let (p0, p1) = (pt(rho - 1e-7), pt(rho + 1e-7));
        let (tx, ty) = (p1.0 - p0.0, p1.1 - p0.1);
        let p = pt(rho);
        // Distance from the centre to the normal line through p equals r_b.
        let norm = tx.hypot(ty);
        let d = (p.0 * tx + p.1 * ty).abs() / norm;
        assert!((d - w.base_radius).abs() < 1e-8, "{d} vs {}", w.base_radius);
    }

    #[test]
    fn pointed_teeth_are_an_error() {
        let mut p = WheelParameters::external(8, 2e-3, 20f64.to_radians(), 0.02);
        p.addendum = 2.0;
        let w = p.build("w").unwrap();
        assert!(tooth_outline(&w, 0.0, 8).is_err());
    }
}
