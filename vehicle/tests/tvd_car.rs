//! The paper's full model (vehicle + TVD + motors, free steering) from the figure scenarios.

use planar_mech::{simulate, SimulationOptions};
use vehicle::tvd::{paper_figures, TvdParameters};

#[test]
fn figure_scenarios_load_and_build() {
    let drive = TvdParameters::shipped().unwrap();
    let scenarios = paper_figures().unwrap();
    assert_eq!(scenarios.len(), 3);
    for (stem, s) in &scenarios {
        assert_eq!(s.end_time, 10.0, "{stem}");
        assert_eq!(s.runs.len(), 3, "{stem}");
        for run in &s.runs {
            let (model, ports) = run.model(&drive).unwrap();
            assert_eq!(ports.meshes.len(), 10);
            assert!(model.body_names().contains(&"chassis"));
        }
    }
    let ecc = &scenarios
        .iter()
        .find(|(stem, _)| *stem == "eccentricity")
        .unwrap()
        .1;
    assert!(ecc.runs[1].configuration.forcing.contains_key("tvd.spur1"));
}

/// The car starts from rest under the main motor's torque ramp and drives straight: the
/// wheels turn (nearly) equally, the differential motor stands, the car accelerates forwards.
#[test]
fn the_car_accelerates_straight_with_the_drive() {
    let drive = TvdParameters::shipped().unwrap();
    let (_, nominal) = paper_figures().unwrap().remove(0);
    let (model, _) = nominal.runs[0].model(&drive).unwrap();
    let run = simulate(model, &SimulationOptions::new(0.2, 1e-3)).unwrap();
    let (vx, yaw) = (
        run.last("chassis.vx").unwrap(),
        run.last("chassis.w").unwrap(),
    );
    let (left, right) = (
        run.last("wheel_rl.w").unwrap(),
        run.last("wheel_rr.w").unwrap(),
    );
    println!(
        "v = {vx} m/s, yaw rate {yaw}, wheels {left} / {right}, {}",
        run.statistics
    );
    assert!(vx > 0.0 && vx.is_finite());
    // The lossy differential splits nearly evenly (its friction biases the split slightly).
    assert!(
        (left - right).abs() < 2e-2 * left.abs().max(1e-9),
        "{left} vs {right}"
    );
    assert!(yaw.abs() < 1e-3, "yaw rate {yaw}");
    assert!(
        run.last("diff_motor.w").unwrap().abs() < 1e-2 * run.last("main_motor.w").unwrap().abs()
    );
}

/// Through the main motor's torque ramp (0–1 s, the figure tolerances) BDF's Newton iteration
/// converges: with the forward-difference Jacobian it diverged on every other step here (12 350
/// failures in 22 254 steps, order 1, h ≈ 3e-5 s — docs/decisions.md §14); the central
/// difference leaves a handful.
#[test]
fn newton_converges_through_the_torque_ramp() {
    let drive = TvdParameters::shipped().unwrap();
    let (_, nominal) = paper_figures().unwrap().remove(0);
    let (model, _) = nominal.runs[0].model(&drive).unwrap();
    let options = SimulationOptions {
        rtol: 1e-6,
        atol: 1e-9,
        ..SimulationOptions::new(1.0, 1e-3)
    };
    let s = simulate(model, &options).unwrap().statistics;
    println!("{s}");
    assert!(s.steps < 2000, "{} steps", s.steps);
    assert!(
        s.nonlinear_failures * 50 < s.steps,
        "{} Newton failures in {} steps",
        s.nonlinear_failures,
        s.steps
    );
}
