//! Tyre laws: catalogue and serde round trips by name, the published curve points, and
//! properties (bounded by μ F_N, opposing the slip, finite at zero speed).

use approx::assert_relative_eq;
use proptest::prelude::*;
use vehicle::catalogue::verify_round_trip;
use vehicle::{tyre_laws, DryFriction, MagicFormula, SlipBased, TyreInput, TyreLaw};

fn input(slip_long: f64, slip_lat: f64, speed_long: f64, normal_load: f64) -> TyreInput {
    TyreInput {
        slip_long,
        slip_lat,
        speed_long,
        rolling_speed: speed_long - slip_long,
        normal_load,
    }
}

#[test]
fn catalogue_lists_the_laws_sorted_and_they_round_trip() {
    let entries = tyre_laws();
    let names: Vec<&str> = entries.iter().map(|e| e.name).collect();
    println!("{names:?}");
    for name in ["dry_friction", "magic_formula", "slip_based"] {
        assert!(names.contains(&name), "{name} missing");
    }
    assert!(
        names.windows(2).all(|w| w[0] < w[1]),
        "not sorted: {names:?}"
    );
    verify_round_trip(&entries).unwrap();
}

#[test]
fn laws_deserialise_by_name_and_report_missing_fields() {
    let law: Box<dyn TyreLaw> = serde_json::from_str(
        r#"{"law":"dry_friction","mu_adhesion":1,"mu_slide":0.7,"v_adhesion":0.1,"v_slide":0.3}"#,
    )
    .unwrap();
    law.validate().unwrap();
    assert_eq!(law.peak_friction(), 1.0);
    let back = serde_json::to_string(&law).unwrap();
    assert!(back.contains(r#""law":"dry_friction""#), "{back}");
    let e = serde_json::from_str::<Box<dyn TyreLaw>>(r#"{"law":"slip_based","mu_adhesion":1}"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("mu_slide"), "{e}");
    let e = serde_json::from_str::<Box<dyn TyreLaw>>(r#"{"law":"pacejka96"}"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("pacejka96"), "{e}");
    let mf: Box<dyn TyreLaw> = Box::new(MagicFormula::default());
    let json = serde_json::to_value(&mf).unwrap();
    assert_eq!(json["law"], "magic_formula");
    assert_eq!(json["longitudinal"]["shape"], 1.9);
    let mf: Box<dyn TyreLaw> = serde_json::from_value(json).unwrap();
    let clone = mf.clone();
    assert_eq!(
        serde_json::to_value(&clone).unwrap(),
        serde_json::to_value(&mf).unwrap()
    );
}

/// PlanarMechanics curve points: μ_A F_N at v_slip = v_Adh, μ_S F_N beyond v_Sl, initial slope
/// 1.5 μ_A F_N / v_Adh; the slip-based law scales the velocities with |r ω|.
#[test]
fn triple_s_laws_hit_their_published_points() {
    let dry = DryFriction::default();
    let n = 100.0;
    // v_slip = |v_s| + 1e-4 reaches v_Adh = 0.1 m/s at |v_s| = 0.1 − 1e-4.
    // The components are F v_s/v_slip: slightly less than F itself.
    let f = dry.force(&input(0.1 - 1e-4, 0.0, 0.0, n));
    assert_relative_eq!(
        f.magnitude(),
        0.8 * n * (0.1 - 1e-4) / 0.1,
        max_relative = 1e-12
    );
    assert!(f.longitudinal < 0.0);
    let f = dry.force(&input(0.0, -2.0, 0.0, n));
    assert_relative_eq!(
        f.lateral,
        0.4 * n * 2.0 / (2.0 + 1e-4),
        max_relative = 1e-12
    );
    let slip = SlipBased::default();
    let w = 20.0; // rolling at 20 m/s: v_Adh = 0.04·20 = 0.8 m/s, v_Sl = 2.4 m/s
    let f = slip.force(&input(0.8 - 1e-4, 0.0, w + 0.8 - 1e-4, n));
    assert_relative_eq!(
        f.longitudinal,
        -0.8 * n * (0.8 - 1e-4) / 0.8,
        max_relative = 1e-9
    );
    let f = slip.force(&input(3.0, 0.0, w + 3.0, n));
    assert_relative_eq!(
        f.longitudinal,
        -0.4 * n * 3.0 / (3.0 + 1e-4),
        max_relative = 1e-12
    );
    // Longitudinal slip stiffness 1.5 μ_A F_N / s_Adh per unit slip.
    let ds = 1e-4 * w;
    let f = slip.force(&input(ds, 0.0, w + ds, n));
    let stiffness = -f.longitudinal / (ds / w);
    assert_relative_eq!(stiffness, 1.5 * 0.8 * n / 0.04, max_relative = 2e-3);
    // At standstill it is dry friction with the minimum velocities.
    let f = slip.force(&input(0.05 - 1e-4, 0.0, 0.05 - 1e-4, n));
    assert_relative_eq!(
        f.longitudinal,
        -0.8 * n * (0.05 - 1e-4) / 0.05,
        max_relative = 1e-9
    );
}

/// Magic Formula: slope B C D F_N at zero slip, peak D F_N, combined slip inside the circle.
#[test]
fn magic_formula_slope_peak_and_combined_slip() {
    let mf = MagicFormula::default();
    let n = 3000.0;
    let v = 20.0;
    let tiny = 1e-6 * v;
    let f = mf.force(&input(-tiny, 0.0, v, n));
    assert_relative_eq!(
        f.longitudinal / (tiny / (v + tiny)),
        10.0 * 1.9 * n,
        max_relative = 1e-4
    );
    let peak = (1..2000)
        .map(|i| {
            let s = i as f64 * 1e-3 * v;
            -mf.force(&input(s, 0.0, v, n)).longitudinal
        })
        .fold(0.0f64, f64::max);
    assert_relative_eq!(peak, n, max_relative = 1e-4);
    let pure = mf.force(&input(0.1 * v, 0.0, v, n)).longitudinal;
    let combined = mf.force(&input(0.1 * v, 0.05 * v, v, n));
    assert!(combined.longitudinal.abs() < pure.abs());
    assert!(combined.lateral < 0.0);
    assert!(combined.magnitude() <= n);
}

fn laws() -> Vec<Box<dyn TyreLaw>> {
    vec![
        Box::new(DryFriction::default()),
        Box::new(SlipBased::default()),
        Box::new(SlipBased::car_dry()),
        Box::new(MagicFormula::default()),
    ]
}

#[test]
fn zero_speed_and_zero_load_give_zero_force() {
    for law in laws() {
        let f = law.force(&TyreInput::default());
        assert_eq!((f.longitudinal, f.lateral), (0.0, 0.0), "{law:?}");
        let f = law.force(&TyreInput {
            normal_load: 2000.0,
            ..TyreInput::default()
        });
        assert_eq!((f.longitudinal, f.lateral), (0.0, 0.0), "{law:?}");
        let f = law.force(&input(3.0, 1.0, 10.0, 0.0));
        assert_eq!((f.longitudinal, f.lateral), (0.0, 0.0), "{law:?}");
    }
}

proptest! {
    /// Bounded by μ_max F_N, opposing the slip (no power delivered), finite — including
    /// standstill, locked wheels, spinning wheels and reversing.
    #[test]
    fn forces_are_bounded_dissipative_and_finite(
        slip_long in prop_oneof![Just(0.0), -30.0f64..30.0, -1e-3f64..1e-3],
        slip_lat in prop_oneof![Just(0.0), -10.0f64..10.0, -1e-3f64..1e-3],
        speed_long in prop_oneof![Just(0.0), -40.0f64..40.0, -1e-2f64..1e-2],
        normal_load in 0.0f64..1e4,
    ) {
        for law in laws() {
            let i = input(slip_long, slip_lat, speed_long, normal_load);
            let f = law.force(&i);
            prop_assert!(f.longitudinal.is_finite() && f.lateral.is_finite());
            prop_assert!(f.magnitude() <= law.peak_friction() * normal_load * (1.0 + 1e-12) + 1e-12);
            prop_assert!(f.loss_power(&i) >= -1e-12 * (1.0 + normal_load));
            // Each component opposes its slip component (or vanishes).
            prop_assert!(f.longitudinal * slip_long <= 1e-12 && f.lateral * slip_lat <= 1e-12);
        }
    }
}
