//! The 20/40 spur pair of the unit tests (m 2 mm, 20°, b 20 mm) at its nominal centre distance.

use gear_core::{Compression, MeshGeometry, PairGeometry, WheelParameters};

fn pair() -> PairGeometry {
    let a = WheelParameters::external(20, 2e-3, 20f64.to_radians(), 0.02)
        .build("a")
        .unwrap();
    let b = WheelParameters::external(40, 2e-3, 20f64.to_radians(), 0.02)
        .build("b")
        .unwrap();
    PairGeometry::new(a, b).unwrap()
}

/// Working geometry of the pair (ε_α ≈ 1.635, ε_B ≈ 0.857).
pub fn geometry() -> MeshGeometry {
    let p = pair();
    p.at_centre_distance(p.nominal_centre_distance).unwrap()
}

/// Compression δ (m), rate (m/s) at the wheel angles relative to the centre line (rad).
pub fn compression(deformation: f64, rate: f64, angle_a: f64, angle_b: f64) -> Compression {
    Compression {
        deformation,
        rate,
        angle_a,
        angle_b,
        pair: pair().constants,
        geometry: geometry(),
    }
}
