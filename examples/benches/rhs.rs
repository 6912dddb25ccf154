//! Benchmark: one gear-contact evaluation (static and dynamic dispatch), one RHS evaluation
//! and one Jacobian-vector product of the `epicyclic` model and of the paper's full car
//! (vehicle + TVD, *DIN 3990 with backlash*, state machine). Prints a table (ns per call).
//!
//! Run with `cargo bench -p geardyn-examples --bench rhs`.

use std::hint::black_box;
use std::time::Instant;

use gear_core::{
    ForcingError, FrictionLaw, GearContact, MeshModes, PairGeometry, StiffnessLaw, WheelParameters,
    WheelState,
};
use gear_elasticity::Linear;
use gear_forcing::NoError;
use gear_friction::NoFriction;
use nalgebra::Vector2;

fn time_per_call(mut f: impl FnMut()) -> f64 {
    for _ in 0..1000 {
        f();
    }
    let mut iterations = 1000u64;
    loop {
        let start = Instant::now();
        for _ in 0..iterations {
            f();
        }
        let elapsed = start.elapsed().as_secs_f64();
        if elapsed > 0.5 {
            return elapsed / iterations as f64 * 1e9;
        }
        iterations *= 4;
    }
}

fn main() {
    let alpha = 20f64.to_radians();
    let pair = PairGeometry::new(
        WheelParameters::external(24, 2e-3, alpha, 0.02)
            .build("sun")
            .unwrap(),
        WheelParameters::external(18, 2e-3, alpha, 0.02)
            .build("planet")
            .unwrap(),
    )
    .unwrap();
    let a = pair.nominal_centre_distance;
    let sun = WheelState {
        angular_velocity: 10.0,
        ..Default::default()
    };
    let planet = WheelState {
        position: Vector2::new(a, 0.0),
        angle: 1e-4,
        angular_velocity: -13.3,
        ..Default::default()
    };
    let static_contact = GearContact::new(
        pair.clone(),
        Box::new(NoFriction),
        Box::new(Linear::default()),
        Box::new(NoError),
    );
    let dyn_contact: GearContact = GearContact::new(
        pair,
        Box::new(NoFriction) as Box<dyn FrictionLaw>,
        Box::new(Linear::default()) as Box<dyn StiffnessLaw>,
        Box::new(NoError) as Box<dyn ForcingError>,
    );
    let contact_static = time_per_call(|| {
        black_box(
            static_contact
                .evaluate(black_box(&sun), black_box(&planet), MeshModes::default())
                .unwrap(),
        );
    });
    let contact_dyn = time_per_call(|| {
        black_box(
            dyn_contact
                .evaluate(black_box(&sun), black_box(&planet), MeshModes::default())
                .unwrap(),
        );
    });
    let (states, rhs, jvp) = rhs_and_jvp(examples::models::epicyclic::model().unwrap());
    let (car_states, car_rhs, car_jvp) =
        rhs_and_jvp(examples::models::rolling_car::din3990_state_machine_car().unwrap());
    println!("| quantity | ns per call |");
    println!("|---|---|");
    println!("| gear contact evaluation, static laws | {contact_static:.0} |");
    println!("| gear contact evaluation, dyn laws | {contact_dyn:.0} |");
    println!("| epicyclic RHS ({states} states) | {rhs:.0} |");
    println!("| epicyclic JVP (central difference: 2 RHS) | {jvp:.0} |");
    println!("| full car RHS ({car_states} states, ten meshes) | {car_rhs:.0} |");
    println!("| full car JVP | {car_jvp:.0} |");
}

/// The states of `model` and the time (ns) of one RHS and one JVP at its initial state.
fn rhs_and_jvp(model: planar_mech::Model) -> (usize, f64, f64) {
    let mut dynamics = planar_mech::Dynamics::new(model);
    let x = dynamics.initial_state();
    let mut dx = vec![0.0; x.len()];
    let rhs = time_per_call(|| dynamics.derivative(black_box(0.1), black_box(&x), &mut dx));
    let v: Vec<f64> = (0..x.len()).map(|i| (i as f64).sin()).collect();
    let jvp =
        time_per_call(|| dynamics.jacobian_vector(black_box(0.1), black_box(&x), &v, &mut dx));
    (x.len(), rhs, jvp)
}
