//! The friction laws in simulation: efficiency by quadrant, stiction and break-away, the
//! regularised law's convergence, energy balance, chattering detection.

mod common;

use approx::assert_relative_eq;
use common::*;
use gear_core::{FrictionLaw, GearContact};
use gear_friction::{Coulomb, FixedEfficiency, Regularized};
use planar_mech::{
    simulate, AppliedTorque, BodySpec, GearMesh, Joint, Model, ModelBuilder, Motion, Run, Signal,
    SimulationError, SimulationOptions, HOUSING,
};

const K: f64 = 1e8;
const D: f64 = 2e3;

fn friction_contact(law: Box<dyn FrictionLaw>, k: f64, d: f64) -> GearContact {
    lossy_contact(pair(20, 40, false), law, k, d)
}

fn run(model: Model, end: f64, dt: f64) -> Run {
    simulate(
        model,
        &SimulationOptions {
            rtol: 1e-9,
            atol: 1e-12,
            ..SimulationOptions::new(end, dt)
        },
    )
    .unwrap()
}

/// A at a prescribed speed, a load torque on B; P_out/P_in = η of the flow's direction.
#[test]
fn fixed_efficiency_in_all_four_quadrants() {
    let (eta_ab, eta_ba) = (0.97, 0.93);
    for (w_a, load) in [(10.0, 20.0), (-10.0, -20.0), (10.0, -20.0), (-10.0, 20.0)] {
        let a = pair(20, 40, false).nominal_centre_distance;
        let mut m = ModelBuilder::new();
        m.body(
            BodySpec::new("a", 0.5, 1e-4, HOUSING, Joint::revolute(0.0, 0.0)).driven(
                Motion::Speed {
                    signal: Signal::constant(w_a),
                },
            ),
        )
        .body(BodySpec::new("b", 1.0, 4e-4, HOUSING, Joint::revolute(a, 0.0)).moving(&[-w_a / 2.0]))
        .element(GearMesh::new(
            "mesh",
            "a",
            "b",
            friction_contact(
                Box::new(FixedEfficiency::new(eta_ab, eta_ba).unwrap()),
                4e8,
                4e5,
            ),
        ))
        // Load on B: opposes B's rotation (A drives) when load·w_a > 0.
        .element(AppliedTorque::new("load", "b", Signal::constant(load)));
        let r = run(m.build().unwrap(), 0.05, 1e-3);
        let w = |n: &str| r.last(n).unwrap();
        let (tau_a, tau_b, w_b) = (w("mesh.tau_a"), w("mesh.tau_b"), w("b.w"));
        let (p_from_a, p_into_b) = (-tau_a * w_a, tau_b * w_b);
        let (eta, expect) = if p_from_a > 0.0 {
            (p_into_b / p_from_a, eta_ab)
        } else {
            (-p_from_a / -p_into_b, eta_ba)
        };
        println!("w_a {w_a}, load {load}: η = {eta}");
        assert_relative_eq!(eta, expect, epsilon = 1e-4);
        assert_eq!(r.last("mesh.mode").unwrap(), w_a.signum());
    }
}

/// Torques on both wheels that balance through the mesh up to a small remainder: the
/// Coulomb-held pair stays stuck. A ramp then breaks it away at the analytic instant.
mod stiction {
    use super::*;

    const TAU_A: f64 = 10.0;
    const MU: f64 = 0.1;

    /// Model with τ_A on A and τ_B(t) on B, started in static equilibrium.
    fn model(tau_b: Signal) -> Model {
        let p = pair(20, 40, false);
        let (r_a, r_b, a) = (
            p.wheel_a.base_radius,
            p.wheel_b.base_radius,
            p.nominal_centre_distance,
        );
        let force = (TAU_A + tau_b.value(0.0)) / (r_a + r_b);
        let mut m = ModelBuilder::new();
        m.body(
            BodySpec::new("a", 0.5, 1e-4, HOUSING, Joint::revolute(0.0, 0.0))
                .at(&[force / K / r_a]),
        )
        .body(BodySpec::new(
            "b",
            1.0,
            4e-4,
            HOUSING,
            Joint::revolute(a, 0.0),
        ))
        .element(GearMesh::new(
            "mesh",
            "a",
            "b",
            friction_contact(Box::new(Coulomb::new(MU, 1.0).unwrap()), K, D),
        ))
        .element(AppliedTorque::new("drive", "a", Signal::constant(TAU_A)))
        .element(AppliedTorque::new("hold", "b", tau_b));
        m.build().unwrap()
    }

    /// The B torque at which the lock moment (2τ_A − τ_B)/3 reaches the static limit
    /// c (τ_A + τ_B)/3 with c = (1 − η)/(η + r_bA/r_bB), η = 1 − μ H_V (A drives forward).
    fn breakaway_torque() -> f64 {
        let p = pair(20, 40, false);
        let h_v = p
            .at_centre_distance(p.nominal_centre_distance)
            .unwrap()
            .loss_factor;
        let eta = 1.0 - MU * h_v;
        let c = (1.0 - eta) / (eta + p.wheel_a.base_radius / p.wheel_b.base_radius);
        TAU_A * (2.0 - c) / (1.0 + c)
    }

    #[test]
    fn stays_stuck_below_the_static_limit() {
        let tau_b = 0.5 * (breakaway_torque() + 2.0 * TAU_A);
        let r = run(model(Signal::constant(tau_b)), 1.0, 1e-3);
        let worst = r
            .channel("a.w")
            .unwrap()
            .iter()
            .chain(r.channel("b.w").unwrap())
            .fold(0.0f64, |m, w| m.max(w.abs()));
        println!(
            "max speed while stuck {worst:e}, events {:?}, {}",
            r.events, r.statistics
        );
        assert!(worst <= 1e-9, "{worst}");
        assert!(r.events.len() <= 2);
        assert!(r.channel("mesh.mode").unwrap().iter().all(|&m| m == 0.0));
    }

    #[test]
    fn breaks_away_at_the_analytic_instant() {
        let (start, rate) = (2.0 * TAU_A - 0.05, 1.0);
        let expected = (start - breakaway_torque()) / rate;
        let r = run(
            model(Signal::Ramp {
                height: -1.0,
                duration: 1.0 / rate,
                offset: start,
                start_time: 0.0,
            }),
            1.0,
            1e-3,
        );
        let breakaway = r
            .events
            .iter()
            .find(|e| e.mode == "forward")
            .expect("no break-away")
            .time;
        println!(
            "break-away at {breakaway}, analytic {expected}, Δ = {:e}",
            breakaway - expected
        );
        assert!((breakaway - expected).abs() < 1e-6);
    }
}

/// Wheels of 1e-3 and 4e-3 kg·m², a mesh with damping `d`, 5 sin(4πt) N·m on A and 1 N·m on B.
fn sine_driven_pair(law: Box<dyn FrictionLaw>, d: f64) -> Model {
    let a = pair(20, 40, false).nominal_centre_distance;
    let sine = Signal::Sine {
        amplitude: 5.0,
        frequency: 2.0,
        phase: 0.0,
        offset: 0.0,
        start_time: 0.0,
    };
    let mut m = ModelBuilder::new();
    m.body(BodySpec::new(
        "a",
        0.5,
        1e-3,
        HOUSING,
        Joint::revolute(0.0, 0.0),
    ))
    .body(BodySpec::new(
        "b",
        1.0,
        4e-3,
        HOUSING,
        Joint::revolute(a, 0.0),
    ))
    .element(GearMesh::new("mesh", "a", "b", friction_contact(law, K, d)))
    .element(AppliedTorque::new("drive", "a", sine))
    .element(AppliedTorque::new("load", "b", Signal::constant(1.0)));
    m.build().unwrap()
}

/// A sine-driven pair with a light load: the regularised law approaches the state machine as
/// v0 shrinks, and produces no events.
#[test]
fn regularized_approaches_coulomb() {
    let build = |law: Box<dyn FrictionLaw>| sine_driven_pair(law, 2e4);
    let reference = run(build(Box::new(Coulomb::new(0.3, 1.0).unwrap())), 0.5, 1e-3);
    assert!(
        !reference.events.is_empty(),
        "the Coulomb run should stick and slip"
    );
    println!("coulomb: {}", reference.statistics);
    let error = |v0: f64| {
        let r = run(
            build(Box::new(Regularized::new(0.3, v0).unwrap())),
            0.5,
            1e-3,
        );
        assert!(r.events.is_empty(), "regularised law produced events");
        let (wr, w) = (reference.channel("b.w").unwrap(), r.channel("b.w").unwrap());
        // Compare on the grid rows (event rows of the reference are extra, skip by time match).
        let mut worst = 0.0f64;
        for (i, t) in r.time.iter().enumerate() {
            let j = reference.time.iter().position(|s| s == t).unwrap();
            worst = worst.max((w[i] - wr[j]).abs());
        }
        worst
    };
    let (coarse, fine) = (error(1e-2), error(1e-3));
    println!("max |Δω_B|: v0 = 1e-2 → {coarse:e} rad/s, v0 = 1e-3 → {fine:e} rad/s");
    assert!(fine < coarse);
}

/// Input work = Δ kinetic + Δ elastic energy + friction and damping losses, with stuck phases.
#[test]
fn energy_balance_with_friction() {
    let (j_a, j_b) = (1e-3, 4e-3);
    let model = sine_driven_pair(Box::new(Coulomb::new(0.3, 1.2).unwrap()), 2e3);
    let r = simulate(
        model,
        &SimulationOptions {
            rtol: 1e-10,
            atol: 1e-13,
            ..SimulationOptions::new(0.5, 2e-5)
        },
    )
    .unwrap();
    let c = |n: &str| r.channel(n).unwrap();
    let (t, wa, wb, xi, drive, load, loss, damping) = (
        &r.time,
        c("a.w"),
        c("b.w"),
        c("mesh.deformation"),
        c("drive.tau"),
        c("load.tau"),
        c("mesh.loss_power"),
        c("mesh.damping_power"),
    );
    let energy =
        |i: usize| 0.5 * j_a * wa[i] * wa[i] + 0.5 * j_b * wb[i] * wb[i] + 0.5 * K * xi[i] * xi[i];
    let (mut input, mut dissipated) = (0.0, 0.0);
    for i in 1..t.len() {
        let h = t[i] - t[i - 1];
        input += 0.5
            * h
            * (drive[i] * wa[i]
                + load[i] * wb[i]
                + drive[i - 1] * wa[i - 1]
                + load[i - 1] * wb[i - 1]);
        dissipated += 0.5 * h * (loss[i] + damping[i] + loss[i - 1] + damping[i - 1]);
    }
    let stored = energy(t.len() - 1) - energy(0);
    let scale = input.abs().max(dissipated);
    println!("input {input:e} J, stored {stored:e} J, dissipated {dissipated:e} J, relative imbalance {:e}, events {}", (input - stored - dissipated) / scale, r.events.len());
    assert!(r.events.len() >= 2, "no stick-slip");
    assert!(
        (input - stored - dissipated).abs() < 1e-5 * scale,
        "imbalance {:e}",
        input - stored - dissipated
    );
}

/// An element switching more often than the limit stops the run with a named error.
#[test]
fn chattering_is_detected_and_named() {
    let p = pair(20, 40, false);
    let a = p.nominal_centre_distance;
    let c = contact(p, 1e7, 0.0).with_backlash(50e-6).unwrap();
    let mut m = ModelBuilder::new();
    m.body(BodySpec::new("a", 0.5, 1e-4, HOUSING, Joint::revolute(0.0, 0.0)).moving(&[2.0]))
        .body(BodySpec::new(
            "b",
            1.0,
            4e-4,
            HOUSING,
            Joint::revolute(a, 0.0),
        ))
        .element(mesh(c));
    let options = SimulationOptions {
        chatter_events: 3,
        chatter_window: 0.01,
        ..SimulationOptions::new(0.005, 1e-5)
    };
    match simulate(m.build().unwrap(), &options).unwrap_err() {
        SimulationError::Chattering {
            element,
            count,
            from,
            to,
        } => {
            println!("{element}: {count} events in [{from}, {to}]");
            assert_eq!(element, "mesh");
            assert!(count > 3 && from < to && to - from <= 0.01);
        }
        e => panic!("{e}"),
    }
}

/// Bearing friction on both wheels and a stuck Coulomb mesh: three locks on two coordinates
/// (dependent) hold the pair at rest; a larger torque breaks all of them loose together.
#[test]
fn coupled_stuck_elements() {
    let build = |torque: f64| {
        let a = pair(20, 40, false).nominal_centre_distance;
        let mut m = ModelBuilder::new();
        m.body(BodySpec::new(
            "a",
            0.5,
            1e-3,
            HOUSING,
            Joint::revolute(0.0, 0.0),
        ))
        .body(BodySpec::new(
            "b",
            1.0,
            4e-3,
            HOUSING,
            Joint::revolute(a, 0.0),
        ))
        .element(GearMesh::new(
            "mesh",
            "a",
            "b",
            friction_contact(Box::new(Coulomb::new(0.1, 1.0).unwrap()), K, D),
        ))
        .element(planar_mech::BearingFriction::new(
            "bearing_a",
            "a",
            HOUSING,
            vec![[0.0, 0.5]],
            1.2,
        ))
        .element(planar_mech::BearingFriction::new(
            "bearing_b",
            "b",
            HOUSING,
            vec![[0.0, 0.5]],
            1.2,
        ))
        .element(AppliedTorque::new(
            "drive",
            "a",
            Signal::Ramp {
                height: torque,
                duration: 0.1,
                offset: 0.0,
                start_time: 0.0,
            },
        ));
        run(m.build().unwrap(), 0.3, 1e-3)
    };
    let held = build(0.5);
    let worst = held
        .channel("a.w")
        .unwrap()
        .iter()
        .fold(0.0f64, |m, w| m.max(w.abs()));
    println!("held: max speed {worst:e}, events {:?}", held.events);
    assert!(worst < 1e-9, "{worst}");
    assert!(held
        .channel("bearing_a.tau")
        .unwrap()
        .iter()
        .all(|t| t.is_finite()));
    let moving = build(5.0);
    println!("driven: events {:?}", moving.events);
    assert!(moving.last("a.w").unwrap() > 1.0);
    assert_eq!(moving.last("bearing_a.mode").unwrap(), 1.0);
}
