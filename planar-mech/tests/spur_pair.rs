//! A spur pair on fixed bearings: natural frequency, energy conservation, ratio, bearing forces.

mod common;

use approx::assert_relative_eq;
use common::*;
use planar_mech::{
    simulate, AppliedTorque, BodySpec, Joint, Method, ModelBuilder, Motion, Signal,
    SimulationOptions, HOUSING,
};

/// Free vibration of an undamped linear mesh: ω = √(k/m_e), m_e = J_A J_B/(J_A r_bB² + J_B r_bA²).
/// Returns (analytic period, measured period, maximum relative energy error).
fn free_vibration(method: Method, rtol: f64, atol: f64) -> (f64, f64, f64) {
    let p = pair(20, 40, false);
    let (r_a, r_b) = (p.wheel_a.base_radius, p.wheel_b.base_radius);
    let a = p.nominal_centre_distance;
    let (j_a, j_b, k) = (1e-4, 4e-4, 1e7);
    let m_e = j_a * j_b / (j_a * r_b * r_b + j_b * r_a * r_a);
    let omega = (k / m_e).sqrt();
    let period = 2.0 * std::f64::consts::PI / omega;
    let delta0 = 1e-6;
    let [body_a, body_b] = spur_bodies(a, j_a, j_b);
    let mut m = ModelBuilder::new();
    m.body(body_a.at(&[delta0 / r_a]))
        .body(body_b)
        .element(mesh(contact(p, k, 0.0)));
    let options = SimulationOptions {
        rtol,
        atol,
        method,
        ..SimulationOptions::new(100.0 * period, period / 64.0)
    };
    let run = simulate(m.build().unwrap(), &options).unwrap();
    let xi = run.channel("mesh.deformation").unwrap();
    let t = &run.time;
    // Zero crossings by linear interpolation.
    let mut crossings = vec![];
    for i in 1..xi.len() {
        if xi[i - 1] > 0.0 && xi[i] <= 0.0 || xi[i - 1] < 0.0 && xi[i] >= 0.0 {
            crossings.push(t[i - 1] + (t[i] - t[i - 1]) * xi[i - 1] / (xi[i - 1] - xi[i]));
        }
    }
    let half_periods = (crossings.len() - 1) as f64;
    let measured = 2.0 * (crossings[crossings.len() - 1] - crossings[0]) / half_periods;
    println!(
        "{method:?} rtol {rtol:e}: period {period:e}, measured {measured:e}, stats {}",
        run.statistics
    );
    let (wa, wb) = (run.channel("a.w").unwrap(), run.channel("b.w").unwrap());
    let energy: Vec<f64> = (0..t.len())
        .map(|i| 0.5 * j_a * wa[i] * wa[i] + 0.5 * j_b * wb[i] * wb[i] + 0.5 * k * xi[i] * xi[i])
        .collect();
    let e0 = 0.5 * k * delta0 * delta0;
    let drift = energy
        .iter()
        .map(|e| (e - e0).abs() / e0)
        .fold(0.0, f64::max);
    println!("max relative energy error {drift:e}");
    (period, measured, drift)
}

/// TR-BDF2 barely damps: energy within 1e-6 over 100 periods at rtol 1e-9.
#[test]
fn natural_frequency_and_energy_conservation_tr_bdf2() {
    let (period, measured, drift) = free_vibration(Method::TrBdf2, 1e-9, 1e-14);
    assert_relative_eq!(measured, period, max_relative = 1e-4);
    assert!(drift < 1e-6, "energy drift {drift}");
}

/// BDF damps numerically (1.1e-6 at rtol 1e-9); at rtol 1e-10 it conserves energy to 2e-7.
#[test]
fn natural_frequency_and_energy_conservation_bdf() {
    let (period, measured, drift) = free_vibration(Method::Bdf, 1e-10, 1e-16);
    assert_relative_eq!(measured, period, max_relative = 1e-4);
    assert!(drift < 1e-6, "energy drift {drift}");
}

/// Wheel A driven at constant speed, wheel B loaded: steady ratio, mesh force and bearing forces.
fn steady_state(internal: bool) {
    let (z_a, z_b) = if internal { (18, 60) } else { (20, 40) };
    let p = pair(z_a, z_b, internal);
    let (r_a, r_b) = (p.wheel_a.base_radius, p.wheel_b.base_radius);
    let a = p.nominal_centre_distance;
    let load = 20.0;
    let w_a = 10.0;
    let ratio = if internal {
        z_a as f64 / z_b as f64
    } else {
        -(z_a as f64) / z_b as f64
    };
    let mut m = ModelBuilder::new();
    m.body(
        BodySpec::new("a", 0.5, 1e-4, HOUSING, Joint::revolute(0.0, 0.0)).driven(Motion::Speed {
            signal: Signal::constant(w_a),
        }),
    )
    .body(
        BodySpec::new(
            "b",
            1.0,
            4e-4,
            HOUSING,
            Joint::revolute(if internal { -a } else { a }, 0.0),
        )
        .moving(&[ratio * w_a]),
    )
    .element(mesh(contact(p, 4e8, 4e5)))
    .element(AppliedTorque::new(
        "load",
        "b",
        Signal::constant(-load * ratio.signum()),
    ));
    let options = SimulationOptions {
        rtol: 1e-9,
        atol: 1e-12,
        ..SimulationOptions::new(0.05, 1e-3)
    };
    let run = simulate(m.build().unwrap(), &options).unwrap();
    let w_b = run.last("b.w").unwrap();
    assert_relative_eq!(w_b / w_a, ratio, max_relative = 1e-6);
    let force = run.last("mesh.force").unwrap();
    let tau_a = run.last("mesh.tau_a").unwrap();
    let tau_b = run.last("mesh.tau_b").unwrap();
    // Torque balance of B and the lever of A.
    assert_relative_eq!(tau_b, load * ratio.signum(), max_relative = 1e-6);
    assert_relative_eq!(force.abs(), (tau_a / r_a).abs(), max_relative = 1e-9);
    assert_relative_eq!(
        tau_a / tau_b,
        r_a / r_b * if internal { -1.0 } else { 1.0 },
        max_relative = 1e-6
    );
    for body in ["a", "b"] {
        let fx = run.last(&format!("{body}.bearing.fx")).unwrap();
        let fy = run.last(&format!("{body}.bearing.fy")).unwrap();
        assert_relative_eq!(fx.hypot(fy), (tau_a / r_a).abs(), max_relative = 1e-6);
    }
}

#[test]
fn external_pair_steady_rotation_under_load() {
    steady_state(false);
}

#[test]
fn internal_pair_steady_rotation_under_load() {
    steady_state(true);
}
