//! Every registered forcing error round-trips by name, from its catalogue default.

use gear_core::catalogue::forcing_errors;
use gear_core::ForcingError;
// Name the crate so its registrations are linked (an unreferenced rlib is dropped).
use gear_forcing as _;

#[test]
fn catalogue_defaults_round_trip_by_name() {
    let entries = forcing_errors();
    assert!(
        entries.iter().any(|e| e.name == "none"),
        "catalogue is empty or misses `none`"
    );
    for e in entries {
        let law = (e.default)();
        let json = serde_json::to_value(&law).unwrap();
        assert_eq!(json["law"], e.name, "{}", e.name);
        let back: Box<dyn ForcingError> = serde_json::from_value(json.clone()).unwrap();
        assert_eq!(serde_json::to_value(&back).unwrap(), json);
        let v = back.evaluate(0.3, -1.2);
        assert!(v.distance.is_finite() && v.d_angle_a.is_finite() && v.d_angle_b.is_finite());
    }
}
