//! The Jacobian-vector product stays accurate on wheels that have turned far and on flanks
//! that barely touch: the central difference steps 1e-9 in absolute terms, not relative to
//! the largest state (docs/decisions.md §11, §42).

mod common;

use common::*;
use gear_core::{GearContact, StiffnessLaw};
use gear_elasticity::Nonlinear;
use gear_forcing::NoError;
use gear_friction::NoFriction;
use planar_mech::{Dynamics, GearMesh, ModelBuilder};

/// A spur pair (20 : 40 teeth, J_A = 1e-4, J_B = 4e-4 kg·m²) on the nonlinear law without
/// damping, `turned` rad down the road, its (drive) flank compressed by `delta` beyond half
/// of `backlash`: (∂ω̇_A/∂φ_A from the JVP, −b f'(δ) r_bA² / J_A from the law's tangent).
fn jvp_and_tangent_stiffness(backlash: f64, delta: f64, turned: f64) -> (f64, f64) {
    let law = Nonlinear::new(2e10, 0.0, 5e-6, 4.0 / 3.0).unwrap();
    let p = pair(20, 40, false);
    let (r_a, r_b, a) = (
        p.wheel_a.base_radius,
        p.wheel_b.base_radius,
        p.nominal_centre_distance,
    );
    let (j_a, j_b) = (1e-4, 4e-4);
    let contact = GearContact::new(
        p,
        Box::new(NoFriction) as Box<dyn gear_core::FrictionLaw>,
        Box::new(law) as Box<dyn StiffnessLaw>,
        Box::new(NoError) as Box<dyn gear_core::ForcingError>,
    )
    .with_backlash(backlash)
    .unwrap();
    let [body_a, body_b] = spur_bodies(a, j_a, j_b);
    let mut m = ModelBuilder::new();
    m.body(body_a.at(&[turned + (0.5 * backlash + delta) / r_a]))
        .body(body_b.at(&[-turned * r_a / r_b]))
        .element(GearMesh::new("mesh", "a", "b", contact));
    let mut dynamics = Dynamics::new(m.build().unwrap());
    let x = dynamics.initial_state();
    let mut v = vec![0.0; x.len()];
    v[0] = 1.0; // φ_A
    let mut jv = vec![0.0; x.len()];
    dynamics.jacobian_vector(0.0, &x, &v, &mut jv);
    let expected = -FACE_WIDTH * law.tangent_stiffness_per_width(delta) * r_a * r_a / j_a;
    println!("∂ω̇_A/∂φ_A = {:e} (tangent stiffness: {expected:e})", jv[2]);
    (jv[2], expected)
}

/// A backlash-free spur pair 2000 rad down the road, lightly loaded (δ = 1e-7 m on the
/// δ^4/3 branch of the nonlinear law, knee 5 µm): the JVP gives the law's tangent stiffness
/// within 1 %. (A step relative to the 2000 rad state would perturb the mesh by ≈ 3e-6 m,
/// thirty times δ, and miss it by far more.)
#[test]
fn jvp_sees_the_tangent_stiffness_of_a_far_turned_lightly_loaded_mesh() {
    let (jv, expected) = jvp_and_tangent_stiffness(0.0, 1e-7, 2000.0);
    assert!((jv / expected - 1.0).abs() < 1e-2, "{jv} vs {expected}");
}

/// A pair with 0.1 mm backlash, 1000 rad down the road, its drive flank touching by
/// δ = 5e-11 m (a load of ≈ 1.6 mN on the nonlinear law's cubic below 10 nm): the JVP gives
/// the tangent stiffness within 1e-3 (the round-off of a mesh position 19 m of arc down the
/// road). The step of 1e-9 rad moves the mesh by 1.9e-11 m, less than δ; √ε_mach = 1.5e-8 rad
/// moved it by 2.8e-10 m, past the flank's first contact, and gave 0.59 of the stiffness
/// (docs/decisions.md §42).
#[test]
fn jvp_sees_the_tangent_stiffness_of_a_flank_touching_by_a_fraction_of_a_nanometre() {
    let (jv, expected) = jvp_and_tangent_stiffness(1e-4, 5e-11, 1000.0);
    assert!((jv / expected - 1.0).abs() < 1e-3, "{jv} vs {expected}");
}

/// The step is 1e-9 for states of order one and grows with the state above 4.4e3, so that
/// x ± ε is exact to 1e-3 of ε (2¹⁰ ulps of x).
#[test]
fn the_jacobian_step_is_absolute_and_keeps_a_thousand_ulps_of_the_state() {
    assert_eq!(planar_mech::jacobian_step(0.0), 1e-9);
    assert_eq!(planar_mech::jacobian_step(1e3), 1e-9);
    for x in [1e4, 1e5, 1e6] {
        let step = planar_mech::jacobian_step(x);
        assert!(step > 1e-9, "{x}: {step}");
        let represented = (x + step) - x;
        assert!(
            (represented / step - 1.0).abs() <= 1e-3,
            "{x}: step {step}, represented {represented}"
        );
    }
}
