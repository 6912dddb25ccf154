//! `link()` alone is enough: this test names nothing else from the crate, yet the law is
//! registered with typetag and in the catalogue.

#[test]
fn link_registers_the_law() {
    stribeck_friction::link();
    let names: Vec<&str> = gear_core::catalogue::friction_laws()
        .iter()
        .map(|e| e.name)
        .collect();
    assert!(names.contains(&"stribeck_friction::Stribeck"), "{names:?}");
    let law: Box<dyn gear_core::FrictionLaw> =
        serde_json::from_str(r#"{"law": "stribeck_friction::Stribeck", "mu_static": 0.1, "mu_coulomb": 0.05, "stribeck_speed": 0.01}"#)
            .unwrap();
    assert!(law.validate().is_ok());
}
