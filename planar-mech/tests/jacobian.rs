//! The Jacobian-vector product stays accurate on wheels that have turned far: the central
//! difference steps in absolute terms, not relative to the largest state
//! (docs/decisions.md §11).

mod common;

use common::*;
use gear_core::{GearContact, StiffnessLaw};
use gear_elasticity::Nonlinear;
use gear_forcing::NoError;
use gear_friction::NoFriction;
use planar_mech::{Dynamics, GearMesh, ModelBuilder};

/// A spur pair 2000 rad down the road, lightly loaded (δ = 1e-7 m on the δ^4/3 branch of the
/// nonlinear law, knee 5 µm): ∂ω̇_A/∂φ_A from the JVP equals −b f'(δ) r_bA² / J_A, the
/// tangent stiffness of the law, within 1 %. (A step relative to the 2000 rad state would
/// perturb the mesh by ≈ 3e-6 m, thirty times δ, and miss it by far more.)
#[test]
fn jvp_sees_the_tangent_stiffness_of_a_far_turned_lightly_loaded_mesh() {
    let law = Nonlinear::new(2e10, 0.0, 5e-6, 4.0 / 3.0).unwrap();
    let p = pair(20, 40, false);
    let (r_a, r_b, a) = (
        p.wheel_a.base_radius,
        p.wheel_b.base_radius,
        p.nominal_centre_distance,
    );
    let (j_a, j_b) = (1e-4, 4e-4);
    let (delta, turned) = (1e-7, 2000.0);
    let contact = GearContact::new(
        p,
        Box::new(NoFriction) as Box<dyn gear_core::FrictionLaw>,
        Box::new(law) as Box<dyn StiffnessLaw>,
        Box::new(NoError) as Box<dyn gear_core::ForcingError>,
    );
    let [body_a, body_b] = spur_bodies(a, j_a, j_b);
    let mut m = ModelBuilder::new();
    m.body(body_a.at(&[turned + delta / r_a]))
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
    assert!(
        (jv[2] / expected - 1.0).abs() < 1e-2,
        "{} vs {expected}",
        jv[2]
    );
}
