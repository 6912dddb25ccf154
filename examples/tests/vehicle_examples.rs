//! Acceptance of the vehicle examples: the PlanarMechanics TestDryFrictionWheel and
//! TwoTrackWithDifferentialGear references, every signal inside the 2e-3 tube.

use examples::cli::ExampleArgs;
use examples::models::{dry_friction_wheel, two_track};
use examples::reference::assert_in_tube;

fn args(name: &str) -> ExampleArgs {
    ExampleArgs {
        out: std::env::temp_dir().join(format!("gear-vehicle-{name}-{}", std::process::id())),
        quick: false,
    }
}

#[cfg_attr(
    not(gear_reference),
    ignore = "reference folder not found (GEAR_REFERENCE_DIR)"
)]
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

#[cfg_attr(
    not(gear_reference),
    ignore = "reference folder not found (GEAR_REFERENCE_DIR)"
)]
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
