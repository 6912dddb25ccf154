//! Every registered stiffness law round-trips by name; the linear law is monotone and finite.
//! (Properties of the other laws: tests/laws.rs.)

use gear_core::catalogue::{stiffness_laws, verify_round_trip};
use gear_core::{Compression, PairGeometry, StiffnessLaw, WheelParameters};
use gear_elasticity::Linear;
use proptest::prelude::*;

fn compression(deformation: f64, rate: f64) -> Compression {
    let w = WheelParameters::external(20, 2e-3, 0.349, 0.02)
        .build("w")
        .unwrap();
    let pair = PairGeometry::new(w.clone(), w).unwrap();
    Compression {
        deformation,
        rate,
        angle_a: 0.0,
        angle_b: 0.0,
        pair: pair.constants,
        geometry: pair
            .at_centre_distance(pair.nominal_centre_distance)
            .unwrap(),
    }
}

#[test]
fn catalogue_defaults_round_trip_by_name() {
    let entries = stiffness_laws();
    for name in [
        "damaged_tooth",
        "linear",
        "mesh_cycle",
        "nonlinear",
        "table",
    ] {
        assert!(entries.iter().any(|e| e.name == name), "{name} missing");
    }
    verify_round_trip(&entries).unwrap();
    let missing = serde_json::from_str::<Box<dyn StiffnessLaw>>(
        r#"{"law":"linear","stiffness_per_width":1}"#,
    )
    .unwrap_err();
    assert!(
        missing.to_string().contains("damping_per_width"),
        "{missing}"
    );
    // A nested law in a file: the damaged tooth wraps the mesh cycle.
    let nested: Box<dyn StiffnessLaw> = serde_json::from_str(
        r#"{"law":"damaged_tooth","wheel":"b","tooth":3,"factor":0.6,
            "healthy":{"law":"mesh_cycle","mean_stiffness_per_width":2e10,
                       "single_to_double":0.7,"damping_per_width":2e7,
                       "smoothing":0.1,"phase":0}}"#,
    )
    .unwrap();
    nested.validate().unwrap();
    let bad: Box<dyn StiffnessLaw> = serde_json::from_str(
        r#"{"law":"table","points":[[0,0],[1e-6,5],[2e-6,4]],"damping_per_width":0}"#,
    )
    .unwrap();
    let e = bad.validate().unwrap_err().to_string();
    assert!(e.contains("points[2].force"), "{e}");
}

#[test]
fn paper_mesh_stiffness_for_20_mm() {
    let f = Linear::default().force(&compression(1e-6, 1e-3));
    assert!((f.elastic - 4e8 * 1e-6).abs() < 1e-9);
    assert!((f.damping - 4e5 * 1e-3).abs() < 1e-9);
}

proptest! {
    #[test]
    fn linear_is_finite_and_monotone(d in 0.0f64..1e-3, dd in 0.0f64..1e-4, rate in -10.0f64..10.0) {
        let law = Linear::default();
        let (f0, f1) = (law.force(&compression(d, rate)), law.force(&compression(d + dd, rate)));
        prop_assert!(f0.elastic.is_finite() && f0.damping.is_finite());
        prop_assert!(f0.elastic >= 0.0);
        prop_assert!(f1.elastic >= f0.elastic);
    }
}
