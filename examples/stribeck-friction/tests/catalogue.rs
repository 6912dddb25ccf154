//! The plugin's law is in the catalogue, round-trips through its typetag name, and deserialises
//! from a scenario-style JSON object.

use gear_core::catalogue::{friction_laws, verify_round_trip};
use gear_core::FrictionLaw;
use stribeck_friction::{Stribeck, NAME};

#[test]
fn catalogue_lists_the_plugin_law_and_round_trips() {
    stribeck_friction::link();
    let laws = friction_laws();
    let ours: Vec<_> = laws
        .iter()
        .copied()
        .filter(|e| e.name.starts_with("stribeck_friction::"))
        .collect();
    assert_eq!(
        ours.len(),
        1,
        "{:?}",
        ours.iter().map(|e| e.name).collect::<Vec<_>>()
    );
    assert_eq!(ours[0].name, NAME);
    assert!(!ours[0].summary.is_empty());
    verify_round_trip(&ours).unwrap();
    // The whole catalogue (the library's laws, linked through gear-friction, and ours).
    verify_round_trip(&laws).unwrap();
    assert!(laws.iter().any(|e| e.name == "coulomb"));
    println!(
        "friction laws: {}",
        laws.iter().map(|e| e.name).collect::<Vec<_>>().join(", ")
    );
}

#[test]
fn deserialises_from_its_namespaced_name() {
    let json = r#"{"law": "stribeck_friction::Stribeck", "mu_static": 0.12, "mu_coulomb": 0.04, "stribeck_speed": 0.02}"#;
    let law: Box<dyn FrictionLaw> = serde_json::from_str(json).unwrap();
    law.validate().unwrap();
    let value = serde_json::to_value(&law).unwrap();
    assert_eq!(value["law"], NAME);
    assert_eq!(value["mu_static"], 0.12);
    let mut fields = value;
    fields.as_object_mut().unwrap().remove("law");
    let back: Stribeck = serde_json::from_value(fields).unwrap();
    assert_eq!(back, Stribeck::new(0.12, 0.04, 0.02).unwrap());
    // Unknown fields are rejected; invalid values fail validation with field and value.
    let typo = r#"{"law": "stribeck_friction::Stribeck", "mu_static": 0.1, "mu_coulomb": 0.05, "stribeck_sped": 0.01}"#;
    assert!(serde_json::from_str::<Box<dyn FrictionLaw>>(typo).is_err());
    let bad = r#"{"law": "stribeck_friction::Stribeck", "mu_static": 0.01, "mu_coulomb": 0.05, "stribeck_speed": 0.01}"#;
    let err = serde_json::from_str::<Box<dyn FrictionLaw>>(bad)
        .unwrap()
        .validate()
        .unwrap_err()
        .to_string();
    assert!(err.contains("mu_static") && err.contains("0.01"), "{err}");
}
