//! Located events: a backlash gap closed at constant speed, restart continuity, statistics.

mod common;

use approx::assert_relative_eq;
use common::*;
use planar_mech::{simulate, BodySpec, Joint, ModelBuilder, SimulationOptions, HOUSING};

/// Wheel A spins freely towards wheel B across half the backlash: contact at t = s/v exactly.
#[test]
fn gap_closing_time_is_located() {
    let p = pair(20, 40, false);
    let (r_a, a) = (p.wheel_a.base_radius, p.nominal_centre_distance);
    let backlash = 100e-6;
    let w_a = 2.0;
    let c = contact(p, 1e7, 0.0).with_backlash(backlash).unwrap();
    let mut m = ModelBuilder::new();
    m.body(BodySpec::new("a", 0.5, 1e-4, HOUSING, Joint::revolute(0.0, 0.0)).moving(&[w_a]))
        .body(BodySpec::new(
            "b",
            1.0,
            4e-4,
            HOUSING,
            Joint::revolute(a, 0.0),
        ))
        .element(mesh(c));
    let expected = 0.5 * backlash / (r_a * w_a);
    let options = SimulationOptions {
        rtol: 1e-8,
        atol: 1e-12,
        ..SimulationOptions::new(2.0 * expected, expected / 10.0)
    };
    let run = simulate(m.build().unwrap(), &options).unwrap();
    let first = &run.events[0];
    println!(
        "expected {expected:e}, located {:e}, stats {}",
        first.time, run.statistics
    );
    assert_eq!(first.element, "mesh");
    assert_eq!(first.mode, "drive flank");
    assert_relative_eq!(first.time, expected, max_relative = 1e-9);
    // Before and after rows at the event: same state, force continuous (zero) at first contact.
    let i = run.time.iter().position(|&t| t == first.time).unwrap();
    assert_eq!(run.time[i + 1], first.time);
    for c in ["a.phi", "a.w", "b.phi", "b.w", "mesh.force"] {
        let v = run.channel(c).unwrap();
        assert!(
            (v[i] - v[i + 1]).abs() <= 1e-12 * v[i].abs().max(1e-9),
            "{c}: {} vs {}",
            v[i],
            v[i + 1]
        );
    }
    assert!(run.channel("mesh.force").unwrap()[i + 1].abs() < 1e-6);
    assert_eq!(run.channel("mesh.flank").unwrap()[i], 0.0);
    assert_eq!(run.channel("mesh.flank").unwrap()[i + 1], 1.0);
    // Free flight: B did not move before the contact.
    assert_eq!(run.channel("b.w").unwrap()[i], 0.0);
    assert_eq!(
        run.statistics.events_per_element,
        vec![("mesh".to_string(), run.events.len())]
    );
    assert!(
        run.statistics.steps > 0
            && run.statistics.rhs_evaluations > 0
            && run.statistics.jacobian_evaluations > 0
    );
}

/// A lossless elastic pair with backlash rattles; between impacts kinetic energy is constant
/// and over impacts the total (kinetic + elastic) energy is conserved.
#[test]
fn rattling_conserves_energy() {
    let p = pair(20, 40, false);
    let (r_a, a) = (p.wheel_a.base_radius, p.nominal_centre_distance);
    let (j_a, j_b, k) = (1e-4, 4e-4, 1e7);
    let c = contact(p, k, 0.0).with_backlash(50e-6).unwrap();
    let mut m = ModelBuilder::new();
    m.body(BodySpec::new("a", 0.5, j_a, HOUSING, Joint::revolute(0.0, 0.0)).moving(&[2.0]))
        .body(BodySpec::new(
            "b",
            1.0,
            j_b,
            HOUSING,
            Joint::revolute(a, 0.0),
        ))
        .element(mesh(c));
    let options = SimulationOptions {
        rtol: 1e-10,
        atol: 1e-16,
        ..SimulationOptions::new(0.005, 1e-6)
    };
    let run = simulate(m.build().unwrap(), &options).unwrap();
    assert!(run.events.len() >= 4, "events: {}", run.events.len());
    let (wa, wb, f) = (
        run.channel("a.w").unwrap(),
        run.channel("b.w").unwrap(),
        run.channel("mesh.force").unwrap(),
    );
    let e0 = 0.5 * j_a * 4.0;
    let worst = (0..run.time.len())
        .map(|i| {
            (0.5 * j_a * wa[i] * wa[i] + 0.5 * j_b * wb[i] * wb[i] + 0.5 * f[i] * f[i] / k - e0)
                .abs()
                / e0
        })
        .fold(0.0, f64::max);
    println!(
        "events {}, worst energy error {worst:e}, r_a {r_a}",
        run.events.len()
    );
    assert!(worst < 1e-6, "{worst}");
}
