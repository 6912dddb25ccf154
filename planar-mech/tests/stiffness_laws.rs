//! System tests of the gear-elasticity stiffness laws in a simulated spur pair.
//!
//! 20/40 pair (module 2 mm, 20°, b = 20 mm) on fixed bearings: wheel A driven at a constant
//! 5 rad/s, wheel B loaded by a constant torque. B carries a flywheel (J_B chosen so the
//! mesh mode is at ω_m/5, ω_m = z_A ω_A the mesh frequency), as a drive line does whose
//! torsional modes lie far below the mesh frequency: B cannot follow the mesh cycle, the
//! deformation stays near its mean δ̄ and the mesh force ripple is the stiffness ripple
//! c(x) b δ̄ (parametric excitation). The mesh damping gives ζ = 0.5 for that mode, so the
//! start transient dies out within a few mesh periods.

mod common;

use std::f64::consts::{PI, TAU};

use common::{pair, FACE_WIDTH};
use gear_core::{GearContact, StiffnessLaw, WheelSide};
use gear_elasticity::{DamagedTooth, MeshCycle};
use gear_forcing::NoError;
use gear_friction::NoFriction;
use planar_mech::{
    simulate, AppliedTorque, BodySpec, GearMesh, Joint, ModelBuilder, Motion, Run, Signal,
    SimulationOptions, HOUSING,
};

const SPEED_A: f64 = 5.0;
const LOAD: f64 = 20.0;
const MEAN_STIFFNESS: f64 = 2e10;
const Z_A: f64 = 20.0;
const Z_B: f64 = 40.0;

/// Mesh angular frequency ω_m = z_A ω_A, rad/s.
fn mesh_frequency() -> f64 {
    Z_A * SPEED_A
}

/// Mesh period T_m = 2π / (z_A ω_A), s.
fn mesh_period() -> f64 {
    TAU / mesh_frequency()
}

fn cycle_law() -> MeshCycle {
    // Damping per width for ζ = 0.5 of the flywheel mode: d b = 2 ζ √(k m_e).
    let (k, m_e) = (MEAN_STIFFNESS * FACE_WIDTH, flywheel_mass());
    let damping = (k * m_e).sqrt() / FACE_WIDTH;
    MeshCycle::new(MEAN_STIFFNESS, 0.7, damping, 0.05).unwrap()
}

/// Line-of-action mass of B that puts the mesh mode at ω_m/5: m_e = k (5/ω_m)², kg.
fn flywheel_mass() -> f64 {
    MEAN_STIFFNESS * FACE_WIDTH * (5.0 / mesh_frequency()).powi(2)
}

/// Simulates the loaded pair with `law` until `end` (s), output every `interval` (s).
fn run(law: Box<dyn StiffnessLaw>, end: f64, interval: f64) -> Run {
    let p = pair(Z_A as u32, Z_B as u32, false);
    let (a, r_b) = (p.nominal_centre_distance, p.wheel_b.base_radius);
    let ratio = -Z_A / Z_B;
    let j_b = flywheel_mass() * r_b * r_b;
    // Start B at the mean deformation δ̄ = F/(c_γα b) and the rigid-mesh speed.
    let delta = LOAD / r_b / (MEAN_STIFFNESS * FACE_WIDTH);
    let contact: GearContact<NoFriction, dyn StiffnessLaw, NoError> =
        GearContact::new(p, Box::new(NoFriction), law, Box::new(NoError));
    let mut m = ModelBuilder::new();
    m.body(
        BodySpec::new("a", 0.5, 1e-4, HOUSING, Joint::revolute(0.0, 0.0)).driven(Motion::Speed {
            signal: Signal::constant(SPEED_A),
        }),
    )
    .body(
        BodySpec::new("b", 1.0, j_b, HOUSING, Joint::revolute(a, 0.0))
            .at(&[delta / r_b])
            .moving(&[ratio * SPEED_A]),
    )
    .element(GearMesh::new("mesh", "a", "b", contact))
    .element(AppliedTorque::new("load", "b", Signal::constant(LOAD)));
    let options = SimulationOptions {
        rtol: 1e-9,
        atol: 1e-12,
        ..SimulationOptions::new(end, interval)
    };
    let run = simulate(m.build().unwrap(), &options).unwrap();
    println!("{}", run.statistics);
    run
}

/// Rows with t ≥ `from` (s), at most `count`; checks the output grid is uniform there.
fn window(run: &Run, from: f64, count: usize, interval: f64) -> std::ops::Range<usize> {
    let start = run
        .time
        .iter()
        .position(|&t| t >= from - 1e-9 * interval)
        .unwrap();
    let range = start..start + count;
    for w in run.time[range.clone()].windows(2) {
        assert!(((w[1] - w[0]) / interval - 1.0).abs() < 1e-6, "grid {w:?}");
    }
    range
}

/// |DFT| of `x` at bins 0..=n/2.
fn dft_magnitudes(x: &[f64]) -> Vec<f64> {
    let n = x.len();
    (0..=n / 2)
        .map(|k| {
            let (mut re, mut im) = (0.0, 0.0);
            for (i, v) in x.iter().enumerate() {
                let phase = TAU * (k * i) as f64 / n as f64;
                re += v * phase.cos();
                im -= v * phase.sin();
            }
            re.hypot(im) / n as f64
        })
        .collect()
}

#[test]
fn mesh_cycle_ripple_is_at_the_mesh_frequency_and_keeps_the_mean_stiffness() {
    let (periods, per_period) = (16, 64);
    let (t_m, dt) = (mesh_period(), mesh_period() / per_period as f64);
    let law = cycle_law();
    let r = run(Box::new(law), 2.0 * periods as f64 * t_m + dt, dt);
    let rows = window(&r, periods as f64 * t_m, periods * per_period, dt);
    let force = &r.channel("mesh.force").unwrap()[rows.clone()];
    let deformation = &r.channel("mesh.deformation").unwrap()[rows.clone()];
    let n = force.len() as f64;

    // Spectrum: bin k is k/(periods T_m); the mesh frequency z_A ω_A/2π is bin `periods`.
    let spectrum = dft_magnitudes(force);
    let (peak, amplitude) =
        spectrum.iter().enumerate().skip(1).fold(
            (0, 0.0),
            |best, (k, &a)| if a > best.1 { (k, a) } else { best },
        );
    let peak_frequency = peak as f64 / (periods as f64 * t_m);
    let second = spectrum
        .iter()
        .enumerate()
        .skip(1)
        .filter(|(k, _)| *k != peak)
        .fold(0.0f64, |m, (_, &a)| m.max(a));
    let mean_force = force.iter().sum::<f64>() / n;
    let mean_deformation = deformation.iter().sum::<f64>() / n;
    println!(
        "mesh frequency {:.4} Hz; largest non-DC DFT bin {peak} at {peak_frequency:.4} Hz, \
         amplitude {amplitude:.3} N (next largest {second:.3} N); mean force {mean_force:.3} N",
        mesh_frequency() / TAU
    );
    assert_eq!(peak, periods);
    assert!((peak_frequency / (Z_A * SPEED_A / (2.0 * PI)) - 1.0).abs() < 1e-9);

    // Mean stiffness over whole mesh periods: mean force / mean deformation = c_γα b.
    let measured = mean_force / mean_deformation / FACE_WIDTH;
    // And the law sampled at the simulated roll positions (θ = 0 on fixed bearings).
    let g = pair(20, 40, false).at_centre_distance(0.06).unwrap();
    let phi_a = &r.channel("a.phi").unwrap()[rows];
    let sampled = phi_a
        .iter()
        .map(|&phi| law.stiffness_per_width_at((Z_A * phi / TAU).rem_euclid(1.0), &g))
        .sum::<f64>()
        / n;
    println!(
        "mean force / mean deformation {measured:.6e} N/m² ({:+.4} %), law at the simulated \
         roll positions {sampled:.6e} N/m² ({:+.2e} %)",
        100.0 * (measured / MEAN_STIFFNESS - 1.0),
        100.0 * (sampled / MEAN_STIFFNESS - 1.0)
    );
    assert!((measured / MEAN_STIFFNESS - 1.0).abs() < 0.01);
    // (64 samples per period of a law with 3-sample blends: a sampling error of ~1e-4.)
    assert!((sampled / MEAN_STIFFNESS - 1.0).abs() < 1e-3);
    // Steady state: the mean force balances the load on B.
    let r_b = pair(20, 40, false).wheel_b.base_radius;
    assert!((mean_force * r_b / LOAD - 1.0).abs() < 1e-3);
}

#[test]
fn damaged_tooth_ripple_repeats_once_per_revolution_of_its_wheel() {
    let t_m = mesh_period();
    let dt = t_m / 32.0;
    let revolution_b = TAU / (SPEED_A * Z_A / Z_B);
    // Tooth 35 of B first meets the pitch point after 5 mesh periods (B turns backwards).
    let damaged = DamagedTooth::new(Box::new(cycle_law()), WheelSide::B, 35, 0.6).unwrap();
    let end = 3.3 * revolution_b;
    let healthy = run(Box::new(cycle_law()), end, dt);
    let cracked = run(Box::new(damaged), end, dt);
    assert_eq!(healthy.time.len(), cracked.time.len());
    let (f0, f1) = (
        healthy.channel("mesh.force").unwrap(),
        cracked.channel("mesh.force").unwrap(),
    );
    let diff: Vec<f64> = f1.iter().zip(f0).map(|(a, b)| a - b).collect();
    let peak = diff.iter().fold(0.0f64, |m, d| m.max(d.abs()));
    // Bursts: |ΔF| above 5 % of its peak after at least ten quiet mesh periods.
    let threshold = 0.05 * peak;
    let mut onsets: Vec<f64> = vec![];
    let mut last_loud = f64::NEG_INFINITY;
    for (t, d) in healthy.time.iter().zip(&diff) {
        if d.abs() > threshold {
            if *t - last_loud > 10.0 * t_m {
                onsets.push(*t);
            }
            last_loud = *t;
        }
    }
    let spacing: Vec<f64> = onsets.windows(2).map(|w| w[1] - w[0]).collect();
    println!(
        "peak |ΔF| {peak:.2} N; bursts at {onsets:.4?} s, spacing {spacing:.4?} s, \
         revolution of B {revolution_b:.4} s"
    );
    assert_eq!(onsets.len(), 4, "one burst per revolution of B");
    for s in &spacing {
        assert!((s / revolution_b - 1.0).abs() < 0.02, "{s} s");
    }
    // Quiet in between: half a revolution after each onset the difference has died out.
    for &t0 in &onsets[..3] {
        let quiet = healthy
            .time
            .iter()
            .zip(&diff)
            .filter(|(t, _)| (**t - t0 - 0.5 * revolution_b).abs() < 5.0 * t_m)
            .fold(0.0f64, |m, (_, d)| m.max(d.abs()));
        assert!(quiet < 1e-3 * peak, "after {t0} s: {quiet} N");
    }
    // The damaged tooth is in mesh (reduced force) at the start of each burst.
    let f_mean = LOAD / pair(20, 40, false).wheel_b.base_radius;
    assert!(
        peak > 0.2 * f_mean,
        "peak {peak} N vs mean force {f_mean} N"
    );
}
