//! Every registered forcing error round-trips by name, from its catalogue default.

use gear_core::catalogue::{forcing_errors, verify_round_trip};
// Name the crate so its registrations are linked (an unreferenced rlib is dropped).
use gear_forcing as _;

#[test]
fn catalogue_defaults_round_trip_by_name() {
    let entries = forcing_errors();
    assert!(entries.iter().any(|e| e.name == "none"));
    verify_round_trip(&entries).unwrap();
    let w = gear_core::WheelParameters::external(20, 2e-3, 0.349, 0.02)
        .build("w")
        .unwrap();
    let pair = gear_core::PairGeometry::new(w.clone(), w).unwrap();
    for e in entries {
        let v = (e.default)().evaluate(0.3, -1.2, &pair.constants);
        assert!(v.distance.is_finite() && v.d_angle_a.is_finite() && v.d_angle_b.is_finite());
    }
}
