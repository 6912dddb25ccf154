//! Bad input gives typed errors that name the field and the value; never a panic.

mod common;

use common::*;
use gear_core::{GearError, WheelParameters};
use planar_mech::{
    simulate, AppliedTorque, BodySpec, Joint, ModelBuilder, ModelError, RotationalSpringDamper,
    Signal, SimulationError, SimulationOptions, HOUSING,
};

#[test]
fn unknown_parent() {
    let mut m = ModelBuilder::new();
    m.body(BodySpec::new(
        "planet",
        1.0,
        1e-3,
        "carrier",
        Joint::revolute(0.04, 0.0),
    ));
    let e = m.build().unwrap_err();
    assert_eq!(
        e,
        ModelError::UnknownBody {
            owner: "planet.joint".into(),
            name: "carrier".into()
        }
    );
    assert!(e.to_string().contains("carrier"));
}

#[test]
fn cycle_in_the_joint_tree() {
    let mut m = ModelBuilder::new();
    m.body(BodySpec::new(
        "a",
        1.0,
        1e-3,
        "b",
        Joint::revolute(0.0, 0.0),
    ))
    .body(BodySpec::new(
        "b",
        1.0,
        1e-3,
        "a",
        Joint::revolute(0.0, 0.0),
    ));
    match m.build().unwrap_err() {
        ModelError::Cycle(bodies) => assert_eq!(bodies.len(), 2),
        e => panic!("{e}"),
    }
}

#[test]
fn a_taken_element_name_is_a_duplicate_element_not_a_duplicate_body() {
    let spring = |name: &str| RotationalSpringDamper::new(name, HOUSING, "s", 1e3, 1.0);
    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("s", 1.0))
        .element(spring("c"))
        .element(spring("c"));
    assert_eq!(
        m.build().unwrap_err(),
        ModelError::DuplicateElement("c".into())
    );
    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("s", 1.0)).element(spring("s"));
    let e = m.build().unwrap_err();
    assert_eq!(e, ModelError::DuplicateElement("s".into()));
    assert_eq!(
        e.to_string(),
        "duplicate element name `s`: another element or a body has it"
    );
    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("s", 1.0))
        .body(BodySpec::shaft("s", 1.0));
    assert_eq!(
        m.build().unwrap_err(),
        ModelError::DuplicateBody("s".into())
    );
}

#[test]
fn unknown_element_body_and_negative_values() {
    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("s", 1.0))
        .element(AppliedTorque::new("drive", "motor", Signal::constant(1.0)));
    let e = m.build().unwrap_err().to_string();
    assert!(e.contains("drive") && e.contains("motor"), "{e}");

    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("s", 1.0))
        .element(RotationalSpringDamper::new("c", HOUSING, "s", -1e7, 1e5));
    let e = m.build().unwrap_err().to_string();
    assert!(e.contains("c.stiffness") && e.contains("-10000000"), "{e}");

    let mut m = ModelBuilder::new();
    m.body(BodySpec::new(
        "s",
        -1.0,
        1.0,
        HOUSING,
        Joint::revolute(0.0, 0.0),
    ));
    assert!(m.build().unwrap_err().to_string().contains("s.mass"));

    let mut m = ModelBuilder::new();
    m.body(BodySpec::new(
        "s",
        1.0,
        f64::NAN,
        HOUSING,
        Joint::revolute(0.0, 0.0),
    ));
    let e = m.build().unwrap_err().to_string();
    assert!(e.contains("s.inertia") && e.contains("NaN"), "{e}");

    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("s", 1.0).at(&[f64::NAN]));
    assert!(m
        .build()
        .unwrap_err()
        .to_string()
        .contains("s.initial_position[0]"));

    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("s", 0.0));
    assert!(m.build().unwrap_err().to_string().contains("s.inertia"));
}

#[test]
fn external_pair_too_close_together() {
    let p = pair(20, 40, false);
    let limit = p.wheel_a.base_radius + p.wheel_b.base_radius;
    let [a, b] = spur_bodies(0.99 * limit, 1e-4, 4e-4);
    let mut m = ModelBuilder::new();
    m.body(a).body(b).element(mesh(contact(p, 1e7, 0.0)));
    match m.build().unwrap_err() {
        ModelError::Gear {
            element,
            source: GearError::CentreDistance { distance, limit: l },
        } => {
            assert_eq!(element, "mesh");
            assert!(distance < l);
        }
        e => panic!("{e}"),
    }
}

#[test]
fn gear_parameters() {
    let e = WheelParameters::external(0, 2e-3, 0.35, 0.02)
        .build("sun")
        .unwrap_err()
        .to_string();
    assert!(e.contains("sun.teeth") && e.contains('0'), "{e}");
    let e = WheelParameters::external(20, 0.0, 0.35, 0.02)
        .build("sun")
        .unwrap_err()
        .to_string();
    assert!(e.contains("sun.module"), "{e}");
    let e = WheelParameters::external(20, 2e-3, 0.35, -0.02)
        .build("sun")
        .unwrap_err()
        .to_string();
    assert!(e.contains("sun.face_width") && e.contains("-0.02"), "{e}");
    let e = gear_elasticity::Linear::per_mm(-20e6, 20e3)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("stiffness_per_width") && e.contains("-20000000000"),
        "{e}"
    );
    let e = contact(pair(20, 40, false), 1e7, 0.0)
        .with_backlash(-1e-6)
        .unwrap_err()
        .to_string();
    assert!(e.contains("backlash") && e.contains("-1e-6"), "{e}");
}

#[test]
fn invalid_options() {
    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("s", 1.0));
    let e = simulate(
        m.build().unwrap(),
        &SimulationOptions {
            rtol: -1.0,
            ..SimulationOptions::default()
        },
    )
    .unwrap_err();
    assert!(
        matches!(e, SimulationError::InvalidOption { field: "rtol", .. }),
        "{e}"
    );
}
