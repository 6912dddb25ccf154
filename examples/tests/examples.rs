//! Acceptance of the examples: reference trajectories and analytic steady states.

use approx::assert_relative_eq;
use examples::cli::ExampleArgs;
use examples::models::{epicyclic, spur_gear};
use examples::reference::{reference_dir, tube_compare, Trajectories};

fn args(name: &str, quick: bool) -> ExampleArgs {
    ExampleArgs {
        out: std::env::temp_dir().join(format!("gear-examples-{name}-{}", std::process::id())),
        quick,
    }
}

#[test]
fn spur_gear_stays_in_the_reference_tube() {
    let a = args("spur", false);
    spur_gear::run(&a).unwrap();
    let Some(dir) = reference_dir() else {
        eprintln!("SKIPPED: reference folder not found (set GEAR_REFERENCE_DIR or place shared/ beside the workspace)");
        return;
    };
    let reference = Trajectories::read(&dir.join(spur_gear::REFERENCE)).unwrap();
    let ours = Trajectories::read(&a.out.join("spur_gear.csv")).unwrap();
    for signal in ["gearA.phi", "gearB_Bearing.phi"] {
        let r = tube_compare(&reference, &ours, signal, signal, 2e-3).unwrap();
        println!("{r:?}");
        assert_eq!(r.outside, 0, "{r:?}");
    }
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
