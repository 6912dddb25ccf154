//! Helpers shared by the unit tests of the laws.

use gear_core::{ForcingError, PairConstants, PairGeometry, WheelParameters};

/// Constants of the 20/40 spur pair (module 2 mm, 20°, face width 20 mm).
pub fn pair() -> PairConstants {
    let alpha = 20f64.to_radians();
    let a = WheelParameters::external(20, 2e-3, alpha, 0.02)
        .build("a")
        .unwrap();
    let b = WheelParameters::external(40, 2e-3, alpha, 0.02)
        .build("b")
        .unwrap();
    PairGeometry::new(a, b).unwrap().constants
}

/// Central finite differences (∂Δ₀/∂φ_A, ∂Δ₀/∂φ_B) with step h.
pub fn central_difference(law: &dyn ForcingError, a: f64, b: f64, h: f64) -> (f64, f64) {
    let p = pair();
    let d = |x: f64, y: f64| law.evaluate(x, y, &p).distance;
    (
        (d(a + h, b) - d(a - h, b)) / (2.0 * h),
        (d(a, b + h) - d(a, b - h)) / (2.0 * h),
    )
}
