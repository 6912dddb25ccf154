//! The friction laws at the worked example of docs/friction.md, their power balance, and bad
//! input.

use approx::assert_relative_eq;
use gear_core::{
    FrictionLaw, GearContact, MeshEvaluation, MeshModes, PairGeometry, WheelParameters, WheelState,
};
use gear_elasticity::Linear;
use gear_forcing::NoError;
use gear_friction::*;
use nalgebra::Vector2;
use proptest::prelude::*;

const K: f64 = 1e9;

/// z 20/40, m 2 mm, 20°, b 20 mm; T₁ = 100 N·m at n₁ = 3000 1/min (wheel A drives).
fn worked(law: Box<dyn FrictionLaw>, torque_a: f64, speed_a: f64) -> MeshEvaluation {
    let sign = if torque_a < 0.0 { -1.0 } else { 1.0 };
    worked_with_load_sign(law, torque_a, speed_a, sign)
}

/// [`worked`] with the modes' load direction `load_sign` (which need not match the torque).
fn worked_with_load_sign(
    law: Box<dyn FrictionLaw>,
    torque_a: f64,
    speed_a: f64,
    load_sign: f64,
) -> MeshEvaluation {
    let alpha = 20f64.to_radians();
    let pair = PairGeometry::new(
        WheelParameters::external(20, 2e-3, alpha, 0.02)
            .build("a")
            .unwrap(),
        WheelParameters::external(40, 2e-3, alpha, 0.02)
            .build("b")
            .unwrap(),
    )
    .unwrap();
    let (r_a, a) = (pair.wheel_a.base_radius, pair.nominal_centre_distance);
    let contact: GearContact<dyn FrictionLaw> = GearContact::new(
        pair,
        law,
        Box::new(Linear::new(K / 0.02, 0.0).unwrap()),
        Box::new(NoError),
    );
    let force = torque_a / r_a;
    let wa = WheelState {
        angle: force / K / r_a,
        angular_velocity: speed_a,
        ..Default::default()
    };
    let wb = WheelState {
        position: Vector2::new(a, 0.0),
        angular_velocity: -speed_a / 2.0,
        ..Default::default()
    };
    contact
        .evaluate(
            &wa,
            &wb,
            MeshModes {
                load_sign,
                ..MeshModes::default()
            },
        )
        .unwrap()
}

fn omega() -> f64 {
    3000.0 * std::f64::consts::PI / 30.0
}

/// P_out / P_in from the mesh torques at a rigid kinematic state.
fn efficiency(e: &MeshEvaluation, w_a: f64) -> f64 {
    let (p_a, p_b) = (-e.wheel_a.torque * w_a, e.wheel_b.torque * (-w_a / 2.0));
    if p_a > 0.0 {
        p_b / p_a
    } else {
        -p_a / -p_b
    }
}

#[test]
fn din3990_worked_example() {
    let law = Din3990::default();
    let e = worked(Box::new(law), 100.0, omega());
    assert_relative_eq!(e.mesh.sum_velocity, 4.298, max_relative = 1e-3);
    let mu = law.coefficient(&e.mesh);
    assert_relative_eq!(mu, 0.0845, max_relative = 1e-3);
    let eta = 1.0 - mu * e.kinematics.geometry.loss_factor;
    assert_relative_eq!(eta, 0.98597, epsilon = 1e-4);
    assert_relative_eq!(efficiency(&e, omega()), eta, epsilon = 1e-12);
}

#[test]
fn niemann_winter_worked_example() {
    let law = NiemannWinter::default();
    let e = worked(Box::new(law), 100.0, omega());
    let mu = law.coefficient(&e.mesh);
    assert_relative_eq!(mu, 0.0606, max_relative = 1e-3);
    let eta = 1.0 - mu * e.kinematics.geometry.loss_factor;
    assert_relative_eq!(eta, 0.98994, epsilon = 1e-4);
    assert_relative_eq!(efficiency(&e, omega()), eta, epsilon = 1e-12);
}

#[test]
fn din3990_clamps_load_and_holds_low_speed() {
    let law = Din3990::default();
    let light = worked(Box::new(law), 1.0, omega());
    let heavier = worked(Box::new(law), 40.0, omega());
    // Below w_Bt = 150 N/mm the load is clamped: same μ.
    assert_relative_eq!(
        law.coefficient(&light.mesh),
        law.coefficient(&heavier.mesh),
        max_relative = 1e-12
    );
    let slow = worked(Box::new(law), 100.0, 1e-3);
    let held = law.coefficient(&slow.mesh);
    assert!(
        held.is_finite() && held > law.coefficient(&worked(Box::new(law), 100.0, omega()).mesh)
    );
    let stuck = law.static_force(&slow.mesh, 1.0).unwrap();
    assert_relative_eq!(stuck, law.sliding_force(&slow.mesh), max_relative = 1e-12);
}

/// A static limit at v_static = v_hold / 2⁵ is twice the held sliding μ (μ ∝ v_Σ^−0.2), and
/// the static force follows it; sliding friction is unchanged.
#[test]
fn din3990_static_limit_at_a_lower_sum_velocity() {
    let standard = Din3990::default();
    let law = Din3990 {
        static_sum_velocity: Some(standard.minimum_sum_velocity / 32.0),
        ..standard
    };
    let slow = worked(Box::new(law), 100.0, 1e-3);
    let held = law.coefficient(&slow.mesh);
    assert_relative_eq!(
        standard.static_coefficient(&slow.mesh),
        held,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        law.static_coefficient(&slow.mesh),
        2.0 * held,
        max_relative = 1e-12
    );
    assert_relative_eq!(held, standard.coefficient(&slow.mesh), max_relative = 1e-12);
    let (stuck, sliding) = (
        law.static_force(&slow.mesh, 1.0).unwrap(),
        law.sliding_force(&slow.mesh),
    );
    // F = μ H_V F_n / (1 − μ H_V)-type conversion: more than twice the force, not less.
    assert!(stuck > 1.99 * sliding, "{stuck} vs {sliding}");
    let bad = Din3990 {
        static_sum_velocity: Some(0.0),
        ..standard
    };
    let e = bad.validate().unwrap_err().to_string();
    assert!(e.contains("static_sum_velocity"), "{e}");
}

#[test]
fn fixed_efficiency_both_power_directions() {
    for (torque, w) in [
        (50.0, 100.0),
        (-50.0, -100.0),
        (50.0, -100.0),
        (-50.0, 100.0),
    ] {
        let law = FixedEfficiency::new(0.97, 0.9).unwrap();
        let e = worked(Box::new(law), torque, w);
        let a_drives = torque * w > 0.0;
        let expect = if a_drives { 0.97 } else { 0.9 };
        assert_relative_eq!(efficiency(&e, w), expect, epsilon = 1e-12);
        assert!(e.loss_power > 0.0);
    }
}

#[test]
fn loss_table_reproduces_lossy_gear_quadrants() {
    // τ_loss = (1 − η_mf1) τ_a + τ_bf1 when A drives: output referred to A = η τ_a − τ_bf1.
    // (the EventFree mode sees s·F, s = tanh(F/F_s): at F ≈ 1 kN within 1e-9 of F.)
    let law = LossTable::new(vec![[0.0, 0.8, 0.7, 0.5, 0.3]]).unwrap();
    let e = worked(Box::new(law.clone()), 20.0, 10.0);
    let (t_in, t_out) = (-e.wheel_a.torque, e.wheel_b.torque / -2.0);
    assert_relative_eq!(t_out, 0.8 * t_in - 0.5, max_relative = 1e-9);
    // B drives (A brakes): torque arriving at A = η_mf2 (τ_b/i − τ_bf2).
    let e = worked(Box::new(law), -20.0, 10.0);
    let (t_from_b, t_at_a) = (-e.wheel_b.torque / -2.0, e.wheel_a.torque);
    assert_relative_eq!(t_at_a, 0.7 * (t_from_b - 0.3), max_relative = 1e-9);
}

#[test]
fn event_free_laws_have_no_stiction() {
    let e = worked(Box::new(NoFriction), 10.0, 1.0);
    for law in [
        Box::new(NoFriction) as Box<dyn FrictionLaw>,
        Box::new(Viscous::default()),
        Box::new(Regularized::default()),
        Box::new(Smoothed::default()),
    ] {
        assert!(law.static_force(&e.mesh, 1.0).is_none());
    }
    for law in [
        Box::new(Coulomb::default()) as Box<dyn FrictionLaw>,
        Box::new(FixedEfficiency::default()),
        Box::new(Din3990::default()),
        Box::new(NiemannWinter::default()),
        Box::new(LossTable::default()),
    ] {
        assert!(law.static_force(&e.mesh, 1.0).is_some());
    }
}

/// Smoothed(base): the base law's sliding force times tanh(|v_g|/v0) — the base force at
/// speed, tanh(1) of it at v_g = v0, zero at standstill; with base = Coulomb(μ) it is the
/// paper's Eq. (1), the `regularized` law.
#[test]
fn smoothed_fades_the_base_law_out_below_the_reference_speed() {
    let base = FixedEfficiency::new(0.97, 0.97).unwrap();
    let fast = worked(Box::new(base), 100.0, omega());
    let slow_base = worked(Box::new(base), 100.0, 1e-3 * omega());
    let v0 = slow_base.mesh.sliding_speed.abs(); // the sliding speed at 1e-3 × ω_A
    let smoothed = |base: Box<dyn FrictionLaw>| Box::new(Smoothed::new(base, v0).unwrap());
    let at_speed = worked(smoothed(Box::new(base)), 100.0, omega());
    assert_relative_eq!(
        at_speed.friction_force,
        fast.friction_force,
        max_relative = 1e-12
    );
    let slow = worked(smoothed(Box::new(base)), 100.0, 1e-3 * omega());
    assert_relative_eq!(
        slow.friction_force,
        slow_base.friction_force * 1f64.tanh(),
        max_relative = 1e-9
    );
    assert_eq!(
        worked(smoothed(Box::new(base)), 100.0, 0.0).friction_force,
        0.0
    );
    let coulomb = worked(
        smoothed(Box::new(Coulomb::new(0.05, 1.0).unwrap())),
        100.0,
        1e-3 * omega(),
    );
    let eq1 = worked(
        Box::new(Regularized::new(0.05, v0).unwrap()),
        100.0,
        1e-3 * omega(),
    );
    assert_relative_eq!(
        coulomb.friction_force,
        eq1.friction_force,
        max_relative = 1e-12
    );
    let e = Smoothed::new(Box::new(base), -1.0).unwrap_err().to_string();
    assert!(e.contains("reference_speed") && e.contains("-1"), "{e}");
    let e = Smoothed::new(
        Box::new(Coulomb {
            mu: -0.1,
            ..Coulomb::default()
        }),
        1e-3,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("mu"), "{e}");
}

/// An event-free law on a coast-loaded mesh (F < 0) sees the load |F| whatever the modes'
/// load direction says: its friction opposes the sliding and dissipates.
#[test]
fn event_free_laws_dissipate_on_the_coast_flank() {
    for law in [
        Box::new(Regularized::default()) as Box<dyn FrictionLaw>,
        Box::new(Smoothed::default()),
        Box::new(Smoothed::new(Box::new(Din3990::default()), 1e-3).unwrap()),
    ] {
        let e = worked_with_load_sign(law, -100.0, omega(), 1.0);
        assert!(
            e.normal_force < 0.0 && e.mesh.friction_load > 0.0,
            "{:?}",
            e.mesh
        );
        assert!(e.loss_power > 0.0, "{:?}", e);
    }
}

#[test]
fn bad_input_names_field_and_value() {
    let err = |r: Result<(), gear_core::GearError>| r.unwrap_err().to_string();
    let e = err(FixedEfficiency::new(1.2, 0.9).map(|_| ()));
    assert!(e.contains("efficiency_a_to_b") && e.contains("1.2"), "{e}");
    let e = err(FixedEfficiency::new(0.9, 0.0).map(|_| ()));
    assert!(e.contains("efficiency_b_to_a"), "{e}");
    let e = err(Coulomb::new(-0.1, 1.0).map(|_| ()));
    assert!(e.contains("mu") && e.contains("-0.1"), "{e}");
    let e = err(Coulomb::new(0.1, 0.5).map(|_| ()));
    assert!(e.contains("peak"), "{e}");
    let e = err(Viscous::new(-1.0, ViscousSpeed::Sliding).map(|_| ()));
    assert!(e.contains("coefficient"), "{e}");
    let e = err(Din3990::new(-0.01, 0.5e-6, Lubricant::Mineral).map(|_| ()));
    assert!(e.contains("viscosity"), "{e}");
    let e = err(Din3990::new(0.01, -1.0, Lubricant::Mineral).map(|_| ()));
    assert!(e.contains("roughness"), "{e}");
    let e = err(Din3990::new(0.01, 0.5e-6, Lubricant::Factor(0.0)).map(|_| ()));
    assert!(e.contains("lubricant"), "{e}");
    let e = err(NiemannWinter::new(0.01, 0.5e-6, -0.8).map(|_| ()));
    assert!(e.contains("lubricant_factor"), "{e}");
    let e = err(Regularized::new(0.05, 0.0).map(|_| ()));
    assert!(e.contains("reference_speed"), "{e}");
    let e = err(Regularized::new(f64::NAN, 1e-3).map(|_| ()));
    assert!(e.contains("mu") && e.contains("NaN"), "{e}");
    let e = err(LossTable::new(vec![[0.0, 0.5, 1.5, 0.0, 0.0]]).map(|_| ()));
    assert!(e.contains("rows[0].eta_mf2") && e.contains("1.5"), "{e}");
    // A law read from a file is validated when its mesh is built.
    let law: Box<dyn FrictionLaw> = serde_json::from_str(r#"{"law":"coulomb","mu":-1}"#).unwrap();
    assert!(law.validate().unwrap_err().to_string().contains("mu"));
}

fn all_laws() -> Vec<Box<dyn FrictionLaw>> {
    gear_core::catalogue::friction_laws()
        .iter()
        .map(|e| (e.default)())
        .collect()
}

proptest! {
    /// Finite output, and the friction never adds energy (F_t ≥ 0 against the sliding direction).
    #[test]
    fn finite_and_dissipative(torque in -500.0f64..500.0, speed in -500.0f64..500.0) {
        for law in all_laws() {
            let e = worked(law, torque, speed);
            prop_assert!(e.friction_force.is_finite() && e.loss_power.is_finite());
            prop_assert!(e.loss_power >= 0.0, "{:?}", e);
        }
    }

    /// The regularised law is continuous through zero sliding speed.
    #[test]
    fn regularized_is_continuous(speed in -1e-3f64..1e-3) {
        let law = Regularized::default();
        let (f0, f1) = (worked(Box::new(law), 50.0, speed), worked(Box::new(law), 50.0, speed + 1e-9));
        prop_assert!((f0.friction_force - f1.friction_force).abs() < 1e-3 * f0.mesh.friction_load.max(1.0));
    }
}
