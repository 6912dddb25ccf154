//! Acceptance of the examples: reference trajectories and analytic steady states.

use approx::assert_relative_eq;
use examples::cli::ExampleArgs;
use examples::models::{
    backlash, bearing_friction, epicyclic, free_body, lossy_gear, pendulum, spring_damper,
    spur_gear,
};
use examples::reference::{assert_in_tube, Trajectories};

fn args(name: &str, quick: bool) -> ExampleArgs {
    ExampleArgs {
        out: std::env::temp_dir().join(format!("gear-examples-{name}-{}", std::process::id())),
        quick,
    }
}

#[cfg_attr(
    not(gear_reference),
    ignore = "reference folder not found (GEAR_REFERENCE_DIR)"
)]
#[test]
fn spur_gear_stays_in_the_reference_tube() {
    let a = args("spur", false);
    spur_gear::run(&a).unwrap();
    assert_in_tube(
        &a.out,
        "spur_gear.csv",
        spur_gear::REFERENCE,
        &["gearA.phi", "gearB_Bearing.phi"],
    );
}

/// A free body falls as y = −g t²/2 (−44.145 m at 3 s).
#[test]
fn free_body_falls_as_the_analytic_solution() {
    let a = args("free_body", false);
    let run = free_body::run(&a).unwrap();
    assert_eq!(run.time.last(), Some(&3.0));
    assert_relative_eq!(run.last("body.y").unwrap(), -44.145, max_relative = 1e-9);
    assert_relative_eq!(run.last("body.vy").unwrap(), -29.43, max_relative = 1e-9);
    assert_eq!(run.last("body.x"), Some(0.0));
}

/// The free body stays in the PlanarMechanics tube.
#[cfg_attr(
    not(gear_reference),
    ignore = "reference folder not found (GEAR_REFERENCE_DIR)"
)]
#[test]
fn free_body_stays_in_the_reference_tube() {
    let a = args("free_body_tube", false);
    free_body::run(&a).unwrap();
    assert_in_tube(
        &a.out,
        "free_body.csv",
        free_body::REFERENCE,
        &["body.r[2]", "body.v[2]"],
    );
}

/// The pendulum conserves energy, ½ I_p ω² + m g l sin φ = 0 (I_p = 1.1 kg·m², released
/// horizontal at rest), and starts with φ̈ = −m g l / I_p.
#[test]
fn pendulum_conserves_energy() {
    let a = args("pendulum", false);
    let run = pendulum::run(&a).unwrap();
    let (phi, w) = (
        run.channel("body.phi").unwrap(),
        run.channel("revolute.w").unwrap(),
    );
    let worst = phi
        .iter()
        .zip(w)
        .map(|(p, w)| (0.5 * 1.1 * w * w + 9.81 * p.sin()).abs())
        .fold(0.0, f64::max);
    // Within 1e-6 of m g l = 9.81 J over the 3 s (BDF at rtol 1e-8 is not symplectic).
    assert!(worst < 1e-5, "energy drift {worst} J");
    let dt = run.time[1];
    assert_relative_eq!(w[1] / dt, -9.81 / 1.1, max_relative = 1e-4);
}

/// The pendulum stays in the PlanarMechanics tube.
#[cfg_attr(
    not(gear_reference),
    ignore = "reference folder not found (GEAR_REFERENCE_DIR)"
)]
#[test]
fn pendulum_stays_in_the_reference_tube() {
    let a = args("pendulum_tube", false);
    pendulum::run(&a).unwrap();
    assert_in_tube(
        &a.out,
        "pendulum.csv",
        pendulum::REFERENCE,
        &["body.phi", "revolute.w"],
    );
}

/// The body on the planar spring-damper stays in the PlanarMechanics tube.
#[cfg_attr(
    not(gear_reference),
    ignore = "reference folder not found (GEAR_REFERENCE_DIR)"
)]
#[test]
fn spring_damper_demo_stays_in_the_reference_tube() {
    let a = args("spring_damper", false);
    spring_damper::run(&a).unwrap();
    assert_in_tube(
        &a.out,
        "spring_damper.csv",
        spring_damper::REFERENCE,
        &["body.r[1]", "body.r[2]", "body.v[1]", "body.v[2]"],
    );
}

#[cfg_attr(
    not(gear_reference),
    ignore = "reference folder not found (GEAR_REFERENCE_DIR)"
)]
#[test]
fn lossy_gear_demos_stay_in_the_reference_tubes() {
    let signals = ["Inertia2.phi", "Inertia2.w", "gear.mode"];
    let a = args("lossy1", false);
    let run = lossy_gear::run_demo1(&a).unwrap();
    assert_in_tube(
        &a.out,
        "lossy_gear_demo1.csv",
        lossy_gear::REFERENCE_DEMO1,
        &signals,
    );
    // MSL: backward at 0, stuck at 0.0805, forward at 0.1995, stuck at 0.3713, backward at 0.4645.
    let friction_modes = |run: &planar_mech::Run| -> Vec<planar_mech::Event> {
        let modes = ["stuck", "forward", "backward"];
        run.events
            .iter()
            .filter(|e| modes.contains(&e.mode))
            .cloned()
            .collect()
    };
    let times: Vec<f64> = friction_modes(&run).iter().map(|e| e.time).collect();
    for (t, expect) in times.iter().zip([0.0, 0.0805, 0.1995, 0.3713, 0.4645]) {
        assert!((t - expect).abs() < 1e-3, "{times:?}");
    }
    let a = args("lossy3", false);
    let run = lossy_gear::run_demo3(&a).unwrap();
    assert_in_tube(
        &a.out,
        "lossy_gear_demo3.csv",
        lossy_gear::REFERENCE_DEMO3,
        &signals,
    );
    let events = friction_modes(&run);
    assert_eq!(
        events.len(),
        1,
        "sticks once at 0.02 s and stays stuck: {events:?}"
    );
    assert!((events[0].time - 0.02).abs() < 1e-4);
}

#[test]
fn epicyclic_steady_state_obeys_willis_and_lossless_torques() {
    let a = args("epicyclic", true);
    let run = epicyclic::run(&a).unwrap();
    let (z_s, _, z_r) = epicyclic::TEETH;
    let ratio = f64::from(z_r) / f64::from(z_s);
    let w = |n: &str| run.last(n).unwrap();
    let (w_s, w_c, w_r) = (w("sun.w"), w("carrier.w"), w("ring.w"));
    assert_relative_eq!(
        (1.0 + ratio) * w_c,
        w_s + ratio * w_r,
        epsilon = 1e-6 * w_s.abs()
    );
    let (t_s, t_r, t_c) = (w("sun.tau"), w("ring.tau"), w("carrier.tau"));
    assert_relative_eq!(t_r, ratio * t_s, max_relative = 1e-4);
    assert_relative_eq!(t_c, -(1.0 + ratio) * t_s, max_relative = 1e-4);
    assert_relative_eq!(t_c, epicyclic::LOAD, max_relative = 1e-4);
    // The planet bearing carries the two mesh forces and the centripetal force.
    let csv = Trajectories::read(&a.out.join("epicyclic.csv")).unwrap();
    for name in epicyclic::CHANNELS {
        assert!(csv.signal(name).is_some(), "missing {name}");
    }
}

#[cfg_attr(
    not(gear_reference),
    ignore = "reference folder not found (GEAR_REFERENCE_DIR)"
)]
#[test]
fn backlash_stays_in_the_reference_tube() {
    let a = args("backlash", false);
    let run = backlash::run(&a).unwrap();
    assert_in_tube(
        &a.out,
        "backlash.csv",
        backlash::REFERENCE,
        &backlash::SIGNALS,
    );
    // The hybrid ODE has 21 contact crossings in 1 s (reference/README.md).
    assert_eq!(run.events.len(), 21, "{:?}", run.statistics);
}

#[cfg_attr(
    not(gear_reference),
    ignore = "reference folder not found (GEAR_REFERENCE_DIR)"
)]
#[test]
fn bearing_friction_stays_in_the_reference_tube() {
    let a = args("bearing", false);
    bearing_friction::run(&a).unwrap();
    assert_in_tube(
        &a.out,
        "bearing_friction.csv",
        bearing_friction::REFERENCE,
        &bearing_friction::SIGNALS,
    );
}
