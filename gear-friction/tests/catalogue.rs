//! Every registered friction law round-trips by name, from its catalogue default.

use gear_core::catalogue::{friction_laws, verify_round_trip};
use gear_core::FrictionLaw;
// Name the crate so its registrations are linked (an unreferenced rlib is dropped).
use gear_friction as _;

#[test]
fn catalogue_defaults_round_trip_by_name() {
    let entries = friction_laws();
    assert!(entries.iter().any(|e| e.name == "none"));
    verify_round_trip(&entries).unwrap();
    let unknown =
        serde_json::from_str::<Box<dyn FrictionLaw>>(r#"{"law":"no_such_law"}"#).unwrap_err();
    assert!(unknown.to_string().contains("no_such_law"), "{unknown}");
}
