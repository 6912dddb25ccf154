//! Drawing helpers for the gear figures: circles and placing a wheel's outline
//! (`gear_core::outline`) in the world.

use std::f64::consts::PI;

/// Points of a circle of radius `radius` around `centre`, 1° apart, closed.
pub fn circle(centre: (f64, f64), radius: f64) -> Vec<(f64, f64)> {
    (0..=360)
        .map(|degree| f64::from(degree) * PI / 180.0)
        .map(|a| (centre.0 + radius * a.cos(), centre.1 + radius * a.sin()))
        .collect()
}

/// `points` (in a body frame) rotated by `angle` and moved to `centre`: world coordinates.
pub fn place(points: &[(f64, f64)], centre: (f64, f64), angle: f64) -> Vec<(f64, f64)> {
    let (s, c) = angle.sin_cos();
    points
        .iter()
        .map(|&(x, y)| (centre.0 + c * x - s * y, centre.1 + s * x + c * y))
        .collect()
}
