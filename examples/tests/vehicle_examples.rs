//! Acceptance of the vehicle examples: the PlanarMechanics TestDryFrictionWheel and
//! TwoTrackWithDifferentialGear references, every signal inside the 2e-3 tube.

use examples::cli::ExampleArgs;
use examples::models::{dry_friction_wheel, two_track};
use examples::reference::{reference_dir, tube_compare, Trajectories};

fn args(name: &str) -> ExampleArgs {
    ExampleArgs {
        out: std::env::temp_dir().join(format!("gear-vehicle-{name}-{}", std::process::id())),
        quick: false,
    }
}

/// Compares every `signals` of `file` written into `out` with the reference `reference`.
fn assert_in_tube(out: &std::path::Path, file: &str, reference: &str, signals: &[&str]) {
    let Some(dir) = reference_dir() else {
        eprintln!("SKIPPED: reference folder not found (set GEAR_REFERENCE_DIR or place shared/ beside the workspace)");
        return;
    };
    let reference = Trajectories::read(&dir.join(reference)).unwrap();
    let ours = Trajectories::read(&out.join(file)).unwrap();
    let mut failed = vec![];
    for signal in signals {
        let r = tube_compare(&reference, &ours, signal, signal, 2e-3).unwrap();
        println!("{r:?}");
        if r.outside > 0 {
            failed.push(r);
        }
    }
    assert!(failed.is_empty(), "outside the tube: {failed:?}");
}

#[test]
fn dry_friction_wheel_stays_in_the_reference_tube() {
    let a = args("dry-friction-wheel");
    let run = dry_friction_wheel::run(&a).unwrap();
    println!("{}", run.statistics);
    assert_in_tube(
        &a.out,
        "dry_friction_wheel.csv",
        dry_friction_wheel::REFERENCE,
        &dry_friction_wheel::SIGNALS,
    );
}

#[test]
fn two_track_stays_in_the_reference_tube() {
    let a = args("two-track");
    let run = two_track::run(&a).unwrap();
    println!("{}", run.statistics);
    assert_in_tube(
        &a.out,
        "two_track.csv",
        two_track::REFERENCE,
        &two_track::SIGNALS,
    );
}
