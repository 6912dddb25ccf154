//! Linearisation and modes against analytic results: a gear pair on bearings, a free
//! three-inertia torsional chain, a damped single-degree-of-freedom oscillator (modes and Bode),
//! a pair locked by a stuck bearing friction, and operating points taken during a run.

mod common;

use std::f64::consts::TAU;

use approx::assert_relative_eq;
use common::*;
use nalgebra::Complex;
use planar_mech::linear::{ModalOptions, ModeKind};
use planar_mech::{
    operating_points, simulate, AppliedTorque, BearingFriction, BodySpec, Joint, Model,
    ModelBuilder, OperatingPoint, RotationalSpringDamper, Signal, SimulationOptions, HOUSING,
};

fn wheel(name: &str, inertia: f64) -> BodySpec {
    BodySpec::new(name, 0.0, inertia, HOUSING, Joint::revolute(0.0, 0.0))
}

/// J (kg·m²) on a bearing, held by a spring k (N·m/rad) and damper d (N·m·s/rad) to the
/// housing, driven by the torque `drive.tau`.
fn oscillator(j: f64, k: f64, d: f64) -> Model {
    let mut m = ModelBuilder::new();
    m.body(wheel("body", j))
        .element(RotationalSpringDamper::new("spring", "body", HOUSING, k, d))
        .element(AppliedTorque::new("drive", "body", Signal::constant(0.0)));
    m.build().unwrap()
}

#[test]
fn the_mesh_mode_of_a_gear_pair_on_bearings_is_the_base_circle_oscillator() {
    let (k, j_a, j_b) = (4e8, 2e-4, 1.5e-3);
    let p = pair(20, 40, false);
    let (r_a, r_b) = (p.wheel_a.base_radius, p.wheel_b.base_radius);
    let [a, b] = spur_bodies(p.nominal_centre_distance, j_a, j_b);
    let mut m = ModelBuilder::new();
    m.body(a).body(b).element(mesh(contact(p, k, 0.0)));
    let modes = OperatingPoint::initial(m.build().unwrap())
        .modes(&ModalOptions::default())
        .unwrap();
    let expected = (k * (r_a * r_a / j_a + r_b * r_b / j_b)).sqrt() / TAU;
    let vibration: Vec<_> = modes.oscillatory().collect();
    assert_eq!(vibration.len(), 1, "{modes:#?}");
    assert_relative_eq!(
        vibration[0].natural_frequency,
        expected,
        max_relative = 1e-6
    );
    assert_eq!(vibration[0].strain_energy[0].0, "mesh");
    assert_relative_eq!(vibration[0].strain_energy[0].1, 1.0, epsilon = 1e-9);
    // Kinetic energies J_A φ̇_A² : J_B φ̇_B² with r_bA φ_A = −r_bB φ_B × (J_A/r_bA²)/(J_B/r_bB²)…
    // of equal momentum about the contact: E_A / E_B = m_eB / m_eA.
    let share = |body: &str| {
        vibration[0]
            .kinetic_energy
            .iter()
            .find(|(b, _)| b == body)
            .unwrap()
            .1
    };
    let (m_a, m_b) = (j_a / (r_a * r_a), j_b / (r_b * r_b));
    assert_relative_eq!(share("a") / share("b"), m_b / m_a, max_relative = 1e-6);
    // The free rotation of the pair is a rigid mode.
    assert!(modes.modes.iter().any(|m| m.kind == ModeKind::Rigid));
}

#[test]
fn a_free_three_inertia_chain_has_its_analytic_eigenvalues() {
    let (j1, j2, j3, k1, k2) = (0.2, 0.05, 0.8, 3e3, 1.2e4);
    let mut m = ModelBuilder::new();
    m.body(wheel("j1", j1))
        .body(wheel("j2", j2))
        .body(wheel("j3", j3))
        .element(RotationalSpringDamper::new("k1", "j1", "j2", k1, 0.0))
        .element(RotationalSpringDamper::new("k2", "j2", "j3", k2, 0.0));
    let modes = OperatingPoint::initial(m.build().unwrap())
        .modes(&ModalOptions::default())
        .unwrap();
    // ω⁴ − ω² (k1/J1 + k1/J2 + k2/J2 + k2/J3) + k1 k2 (J1 + J2 + J3)/(J1 J2 J3) = 0.
    let s = k1 / j1 + k1 / j2 + k2 / j2 + k2 / j3;
    let p = k1 * k2 * (j1 + j2 + j3) / (j1 * j2 * j3);
    let root = (s * s / 4.0 - p).sqrt();
    let expected = [(s / 2.0 - root).sqrt() / TAU, (s / 2.0 + root).sqrt() / TAU];
    let found: Vec<f64> = modes.oscillatory().map(|m| m.natural_frequency).collect();
    assert_eq!(found.len(), 2, "{modes:#?}");
    for (f, e) in found.iter().zip(expected) {
        assert_relative_eq!(*f, e, max_relative = 1e-9);
    }
    assert_eq!(
        modes
            .modes
            .iter()
            .filter(|m| m.kind == ModeKind::Rigid)
            .count(),
        2,
        "the free rotation: a double zero eigenvalue"
    );
    // The upper mode lives mostly in the stiffer spring k2 and the light middle inertia.
    let upper = modes.oscillatory().last().unwrap();
    assert_eq!(upper.strain_energy[0].0, "k2");
    let total: f64 = upper.kinetic_energy.iter().map(|(_, e)| e).sum();
    assert_relative_eq!(total, 1.0, epsilon = 1e-12);
}

#[test]
fn a_damped_oscillator_has_its_natural_frequency_and_damping_ratio() {
    let (j, k, d) = (0.3, 2e3, 4.0);
    let modes = OperatingPoint::initial(oscillator(j, k, d))
        .modes(&ModalOptions::default())
        .unwrap();
    let mode = modes.oscillatory().next().unwrap();
    let omega = (k / j).sqrt();
    let zeta = d / (2.0 * (k * j).sqrt());
    assert_relative_eq!(mode.natural_frequency, omega / TAU, max_relative = 1e-9);
    assert_relative_eq!(mode.damping_ratio, zeta, max_relative = 1e-9);
    assert_relative_eq!(
        mode.damped_frequency,
        omega * (1.0 - zeta * zeta).sqrt() / TAU,
        max_relative = 1e-9
    );
}

#[test]
fn the_bode_response_of_a_spring_mass_damper_is_its_transfer_function() {
    let (j, k, d) = (0.3, 2e3, 4.0);
    let lin = OperatingPoint::initial(oscillator(j, k, d))
        .linearise(&["drive.tau"], &["body.phi", "body.w"])
        .unwrap();
    let frequencies: Vec<f64> = (0..200).map(|i| 0.1 * 1.05f64.powi(i)).collect();
    let bode = lin
        .frequency_response("drive.tau", "body.phi", &frequencies)
        .unwrap();
    for (i, &f) in frequencies.iter().enumerate() {
        let w = TAU * f;
        // φ/τ = 1 / (k − J ω² + j d ω)
        let g = Complex::new(1.0, 0.0) / Complex::new(k - j * w * w, d * w);
        assert_relative_eq!(bode.magnitude[i], g.norm(), max_relative = 1e-9);
        assert!(
            (bode.phase[i] - g.arg().to_degrees()).abs() < 1e-7,
            "{f} Hz"
        );
    }
    // The speed responds with jω times the angle.
    let speed = lin
        .frequency_response("drive.tau", "body.w", &[10.0])
        .unwrap();
    let angle = lin
        .frequency_response("drive.tau", "body.phi", &[10.0])
        .unwrap();
    assert_relative_eq!(
        speed.magnitude[0],
        TAU * 10.0 * angle.magnitude[0],
        max_relative = 1e-9
    );
    assert!(lin
        .frequency_response("nothing", "body.phi", &[1.0])
        .is_err());
}

#[test]
fn a_stuck_bearing_friction_locks_its_pair_and_the_mode_is_the_constrained_one() {
    // J1 —k— J2, and J2 held to J3 by a bearing friction at rest (stuck): the chain is
    // J1 —k— (J2 + J3).
    let (j1, j2, j3, k) = (0.2, 0.05, 0.8, 3e3);
    let mut m = ModelBuilder::new();
    m.body(wheel("j1", j1))
        .body(wheel("j2", j2))
        .body(wheel("j3", j3))
        .element(RotationalSpringDamper::new("k", "j1", "j2", k, 0.0))
        .element(BearingFriction::new(
            "clutch",
            "j2",
            "j3",
            vec![[0.0, 50.0]],
            1.2,
        ));
    let point = OperatingPoint::initial(m.build().unwrap());
    let modes = point.modes(&ModalOptions::default()).unwrap();
    let found: Vec<f64> = modes.oscillatory().map(|m| m.natural_frequency).collect();
    let expected = (k * (1.0 / j1 + 1.0 / (j2 + j3))).sqrt() / TAU;
    assert_eq!(found.len(), 1, "{modes:#?}");
    assert_relative_eq!(found[0], expected, max_relative = 1e-9);
    // Rigid: the free rotation (2) and the locked relative rotation (2).
    assert_eq!(
        modes
            .modes
            .iter()
            .filter(|m| m.kind == ModeKind::Rigid)
            .count(),
        4
    );
}

#[test]
fn operating_points_copy_the_run_where_they_are_taken() {
    let (j, k, d) = (0.3, 2e3, 4.0);
    let mut m = ModelBuilder::new();
    m.body(wheel("body", j))
        .element(RotationalSpringDamper::new("spring", "body", HOUSING, k, d))
        .element(AppliedTorque::new("drive", "body", Signal::constant(10.0)));
    let options = SimulationOptions::new(1.0, 1e-3);
    let plain = simulate(m.build().unwrap(), &options).unwrap();
    let mut m = ModelBuilder::new();
    m.body(wheel("body", j))
        .element(RotationalSpringDamper::new("spring", "body", HOUSING, k, d))
        .element(AppliedTorque::new("drive", "body", Signal::constant(10.0)));
    let (run, points) = operating_points(m.build().unwrap(), &options, &[0.5, 0.0, 2.0]).unwrap();
    let times: Vec<f64> = points.iter().map(|p| p.time()).collect();
    assert_eq!(times, [0.0, 0.5, 1.0]);
    let phi = run.channel("body.phi").unwrap();
    let plain_phi = plain.channel("body.phi").unwrap();
    for (a, b) in phi.iter().zip(plain_phi) {
        assert!((a - b).abs() < 1e-6 * 10.0 / k, "{a} vs {b}");
    }
    let at_half = run.time.iter().position(|&t| t == 0.5).unwrap();
    assert_relative_eq!(points[1].state()[0], phi[at_half], max_relative = 1e-12);
    // The static deflection τ/k at the end, within the transient left (e^(−ζω·1 s) = 1.5e-3).
    assert_relative_eq!(points[2].state()[0], 10.0 / k, max_relative = 2e-3);
    assert_relative_eq!(
        points[2].state()[0],
        phi[phi.len() - 1],
        max_relative = 1e-12
    );
}
