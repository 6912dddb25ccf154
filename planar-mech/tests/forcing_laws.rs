//! Forcing-error laws in a running spur pair: the quasi-static transmission error follows the
//! prescribed error Δ_AB,0 with the opposite sign.
//!
//! Wheel A turns at a slow constant speed, wheel B is free under a small load torque that
//! keeps the drive flank loaded. The deformation ξ = r_bA φ_A + r_bB φ_B + Δ_AB,0 stays at the
//! static value F/k (the wheel speed is far below the mesh natural frequency), so the
//! geometric transmission error r_bA φ_A + r_bB φ_B equals −Δ_AB,0 plus a constant.

mod common;

use std::f64::consts::TAU;

use common::*;
use gear_core::{ForcingError, GearContact, WheelSide};
use gear_elasticity::Linear;
use gear_forcing::{Eccentricity, Fourier, Interpolation, Order, Table};
use gear_friction::NoFriction;
use planar_mech::{
    simulate, AppliedTorque, BodySpec, GearMesh, Joint, ModelBuilder, Motion, Signal,
    SimulationOptions, HOUSING,
};

/// Speed of wheel A, rad/s (one revolution per second).
const SPEED_A: f64 = TAU;
/// Load torque on wheel B, N·m (mesh force about 53 N).
const LOAD: f64 = 2.0;
/// Mesh stiffness, N/m, and damping, N·s/m (damping ratio about 0.9).
const STIFFNESS: f64 = 4e8;
const DAMPING: f64 = 2e4;

/// Samples of a run after the start-up time.
struct Record {
    /// Wheel angles φ_A, φ_B, rad.
    phi_a: Vec<f64>,
    phi_b: Vec<f64>,
    /// Geometric transmission error r_bA φ_A + r_bB φ_B, m.
    transmission_error: Vec<f64>,
    /// Mesh force, N.
    force: Vec<f64>,
}

/// Simulates the 20/40 pair with `forcing` until `end_time` and keeps the samples in
/// [start, end_time) (whole revolutions when the window is).
fn run(forcing: Box<dyn ForcingError>, start: f64, end_time: f64) -> Record {
    let p = pair(20, 40, false);
    let (r_a, r_b) = (p.wheel_a.base_radius, p.wheel_b.base_radius);
    let a = p.nominal_centre_distance;
    // Start in the quasi-static state: ξ = F/k, ξ̇ = 0 (φ_B by fixed-point iteration).
    let c = p.constants;
    let xi_static = LOAD / r_b / STIFFNESS;
    let mut phi_b = 0.0;
    for _ in 0..10 {
        phi_b = (xi_static - forcing.evaluate(0.0, phi_b, &c).distance) / r_b;
    }
    let v = forcing.evaluate(0.0, phi_b, &c);
    let w_b = -(r_a + v.d_angle_a) * SPEED_A / (r_b + v.d_angle_b);

    let law = Linear::new(STIFFNESS / FACE_WIDTH, DAMPING / FACE_WIDTH).unwrap();
    let contact =
        GearContact::<NoFriction, Linear>::new(p, Box::new(NoFriction), Box::new(law), forcing);
    let mut m = ModelBuilder::new();
    m.body(
        BodySpec::new("a", 0.5, 1e-4, HOUSING, Joint::revolute(0.0, 0.0)).driven(Motion::Speed {
            signal: Signal::constant(SPEED_A),
        }),
    )
    .body(
        BodySpec::new("b", 1.0, 4e-4, HOUSING, Joint::revolute(a, 0.0))
            .at(&[phi_b])
            .moving(&[w_b]),
    )
    .element(GearMesh::new("mesh", "a", "b", contact))
    .element(AppliedTorque::new("load", "b", Signal::constant(LOAD)));
    let options = SimulationOptions {
        rtol: 1e-9,
        atol: 1e-12,
        ..SimulationOptions::new(end_time, 1e-3)
    };
    let run = simulate(m.build().unwrap(), &options).unwrap();
    println!("statistics: {}", run.statistics);
    let keep: Vec<usize> = (0..run.time.len())
        .filter(|&i| run.time[i] >= start - 1e-9 && run.time[i] < end_time - 1e-9)
        .collect();
    let pick = |name: &str| -> Vec<f64> {
        let c = run.channel(name).unwrap();
        keep.iter().map(|&i| c[i]).collect()
    };
    let (phi_a, phi_b) = (pick("a.phi"), pick("b.phi"));
    let transmission_error = phi_a
        .iter()
        .zip(&phi_b)
        .map(|(x, y)| r_a * x + r_b * y)
        .collect();
    Record {
        phi_a,
        phi_b,
        transmission_error,
        force: pick("mesh.force"),
    }
}

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

fn centred(x: &[f64]) -> Vec<f64> {
    let m = mean(x);
    x.iter().map(|v| v - m).collect()
}

/// Least-squares amplitude of the sine of `angle` in `signal` (with a constant term; the
/// samples cover whole periods on a uniform grid, so the three basis functions decouple).
fn fitted_amplitude(signal: &[f64], angle: &[f64]) -> f64 {
    let s = centred(signal);
    let n = s.len() as f64;
    let sin: f64 = s.iter().zip(angle).map(|(y, x)| y * x.sin()).sum::<f64>() * 2.0 / n;
    let cos: f64 = s.iter().zip(angle).map(|(y, x)| y * x.cos()).sum::<f64>() * 2.0 / n;
    sin.hypot(cos)
}

/// max |(TE + Δ₀) − mean| / max |Δ₀ − mean(Δ₀)|: how far the transmission error is from −Δ₀.
fn relative_deviation(r: &Record, forcing: &dyn ForcingError) -> f64 {
    let c = pair(20, 40, false).constants;
    let delta: Vec<f64> = r
        .phi_a
        .iter()
        .zip(&r.phi_b)
        .map(|(a, b)| forcing.evaluate(*a, *b, &c).distance)
        .collect();
    let sum: Vec<f64> = r
        .transmission_error
        .iter()
        .zip(&delta)
        .map(|(t, d)| t + d)
        .collect();
    let max_abs = |x: &[f64]| x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    max_abs(&centred(&sum)) / max_abs(&centred(&delta))
}

fn assert_loaded(r: &Record) {
    let f_min = r.force.iter().cloned().fold(f64::INFINITY, f64::min);
    let f_max = r.force.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    println!("mesh force {f_min:.4} … {f_max:.4} N");
    assert!(f_min > 0.0, "the mesh unloads: minimum force {f_min} N");
}

/// A 10 µm eccentricity of wheel A gives a once-per-revolution transmission error of 10 µm.
#[test]
fn eccentricity_gives_its_amplitude_at_the_rotation_frequency() {
    let e = 10e-6;
    let law = Eccentricity::new(WheelSide::A, e, 0.0).unwrap();
    let r = run(Box::new(law), 1.0, 3.0);
    assert_loaded(&r);
    let fitted = fitted_amplitude(&r.transmission_error, &r.phi_a);
    let te = &r.transmission_error;
    let peak = 0.5
        * (te.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
            - te.iter().cloned().fold(f64::INFINITY, f64::min));
    println!(
        "eccentricity {e:e} m: fitted amplitude {fitted:e} m (error {:.2e}), (max − min)/2 \
         {peak:e} m (error {:.2e})",
        fitted / e - 1.0,
        peak / e - 1.0
    );
    assert!((fitted / e - 1.0).abs() < 1e-2, "fitted amplitude {fitted}");
    assert!((peak / e - 1.0).abs() < 1e-2, "peak amplitude {peak}");
    // Sign: TE = −Δ₀ + const, i.e. TE ∝ −sin(φ_A + ψ).
    let psi = law.line_of_action_angle;
    let n = te.len() as f64;
    let projection: f64 = centred(te)
        .iter()
        .zip(&r.phi_a)
        .map(|(y, x)| y * (x + psi).sin())
        .sum::<f64>()
        * 2.0
        / n;
    assert!(
        (projection / e + 1.0).abs() < 1e-2,
        "projection {projection}"
    );
}

/// Two mesh-order harmonics of wheel A appear in the transmission error as −Δ₀.
#[test]
fn fourier_error_is_reproduced_quasi_statically() {
    let law = Fourier::new(
        WheelSide::A,
        Order::Mesh,
        vec![2e-6, 0.5e-6],
        vec![0.4, -1.2],
    )
    .unwrap();
    let r = run(Box::new(law.clone()), 0.5, 2.5);
    assert_loaded(&r);
    let deviation = relative_deviation(&r, &law);
    println!("fourier: max |TE + Δ₀ − mean| / max |Δ₀| = {deviation:.3e}");
    assert!(deviation < 1e-3, "deviation {deviation}");
}

/// 12 irregular points over one revolution (Δ₀ from −5 µm to 4.5 µm).
fn table_points() -> Vec<[f64; 2]> {
    let values = [
        0.0, 2.0, 4.5, 3.0, 1.0, -1.5, -4.0, -5.0, -2.5, 0.5, 1.5, -0.5,
    ];
    values
        .iter()
        .enumerate()
        .map(|(i, y)| [(i as f64 + 0.3 * (i % 3) as f64) * TAU / 12.0, y * 1e-6])
        .collect()
}

/// A cubic table on wheel B: the transmission error is −Δ₀.
#[test]
fn cubic_table_error_is_reproduced_quasi_statically() {
    let law = Table::new(WheelSide::B, table_points(), Interpolation::Cubic).unwrap();
    // Wheel B turns once in 2 s.
    let r = run(Box::new(law.clone()), 0.5, 4.5);
    assert_loaded(&r);
    let deviation = relative_deviation(&r, &law);
    println!("table (cubic, wheel B): max |TE + Δ₀ − mean| / max |Δ₀| = {deviation:.3e}");
    assert!(deviation < 1e-3, "deviation {deviation}");
}

/// A linear table on wheel A: the kinks excite the mesh briefly, the error is still −Δ₀.
#[test]
fn linear_table_error_is_reproduced_quasi_statically() {
    let law = Table::new(WheelSide::A, table_points(), Interpolation::Linear).unwrap();
    let r = run(Box::new(law.clone()), 0.5, 2.5);
    assert_loaded(&r);
    let deviation = relative_deviation(&r, &law);
    println!("table (linear, wheel A): max |TE + Δ₀ − mean| / max |Δ₀| = {deviation:.3e}");
    assert!(deviation < 1e-3, "deviation {deviation}");
}
