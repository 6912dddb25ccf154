//! MSL `Rotational.Examples.LossyGearDemo1` and `LossyGearDemo3` built from our parts: a gear
//! pair with a stiff elastic mesh carrying the demo's loss table (`gear_friction::LossTable`),
//! from `examples/models/lossy_gear_demo1.json` and `lossy_gear_demo3.json`.
//!
//! MSL's ratio keeps the direction of rotation; our external pair turns B the other way, so
//! the written signals map the sign: `Inertia2.phi = −φ_B`, `Inertia2.w = −ω_B`, and torques
//! the MSL model applies to Inertia2 are applied to B with the opposite sign (the files hold
//! the mirrored torques and initial speeds). `gear.mode` is the mesh's friction mode
//! (−1 backward, 0 stuck, +1 forward), as in MSL.

use planar_mech::{Model, Run};

use crate::cli::ExampleArgs;
use crate::model_files;

/// The model file of demo 1 in `examples/models`.
pub const MODEL_FILE_DEMO1: &str = "lossy_gear_demo1.json";
/// The model file of demo 3 in `examples/models`.
pub const MODEL_FILE_DEMO3: &str = "lossy_gear_demo3.json";
/// Reference of demo 1 in the reference folder.
pub const REFERENCE_DEMO1: &str =
    "msl-4.1.0/Modelica.Mechanics.Rotational.Examples.LossyGearDemo1.csv";
/// Reference of demo 3 in the reference folder.
pub const REFERENCE_DEMO3: &str =
    "msl-4.1.0/Modelica.Mechanics.Rotational.Examples.LossyGearDemo3.csv";

/// Demo 1 from its file: ratio 2, 50 % efficiency both ways; 10 sin(2πt) on Inertia1 (J = 1),
/// a load ramping from −10 by 5 N·m over 2 s on Inertia2 (J = 1.5); stuck ↔ rolling driven
/// by efficiency alone.
pub fn demo1() -> Result<Model, Box<dyn std::error::Error>> {
    Ok(model_files::model(MODEL_FILE_DEMO1)?)
}

/// Demo 3 from its file: ratio 1, 25 % efficiency, bearing friction 0.625 / 2.5 N·m, both
/// inertias 1e-3 kg·m² starting at 10 rad/s; a 1 N·m step on Inertia2 at 0.5 s does not break
/// the locked gear loose (the case where the driving side is ambiguous).
pub fn demo3() -> Result<Model, Box<dyn std::error::Error>> {
    Ok(model_files::model(MODEL_FILE_DEMO3)?)
}

/// Runs `model_file` and writes `file` with the reference's column names and signs.
fn run_demo(
    model_file: &str,
    file: &str,
    args: &ExampleArgs,
) -> Result<Run, Box<dyn std::error::Error>> {
    let mut run = model_files::simulate(model_file, None)?;
    for (name, ours) in [
        ("Inertia2.phi", "Inertia2.phi"),
        ("Inertia2.w", "Inertia2.w"),
    ] {
        let mirrored: Vec<f64> = run
            .channel(ours)
            .ok_or("missing channel")?
            .iter()
            .map(|v| -v)
            .collect();
        run.add_channel(
            &format!("msl.{name}"),
            if name.ends_with("phi") {
                "rad"
            } else {
                "rad/s"
            },
            mirrored,
        );
    }
    run.write_csv_channels(
        &args.out.join(file),
        &[
            ("msl.Inertia2.phi", "Inertia2.phi"),
            ("msl.Inertia2.w", "Inertia2.w"),
            ("gear.mode", "gear.mode"),
        ],
    )?;
    Ok(run)
}

/// Runs demo 1's model file (0.5 s) and writes `lossy_gear_demo1.csv` with the reference's
/// column names.
pub fn run_demo1(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    run_demo(MODEL_FILE_DEMO1, "lossy_gear_demo1.csv", args)
}

/// Runs demo 3's model file (1 s) and writes `lossy_gear_demo3.csv` with the reference's
/// column names.
pub fn run_demo3(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    run_demo(MODEL_FILE_DEMO3, "lossy_gear_demo3.csv", args)
}

#[cfg(test)]
mod tests {
    use gear_core::PairGeometry;
    use gearsim::model::ElementSpec;

    use super::*;

    /// In both files wheel B sits at the pair's nominal centre distance from wheel A, and the
    /// wheels are the 20° ones of module 10 mm, face width 20 mm.
    #[test]
    fn the_model_files_place_the_wheels_at_the_centre_distance() {
        for name in [MODEL_FILE_DEMO1, MODEL_FILE_DEMO3] {
            let file = model_files::load(name).unwrap().model;
            let Some(ElementSpec::GearMesh(mesh)) =
                file.elements.iter().find(|e| e.name() == "gear")
            else {
                panic!("{name}: no gear mesh `gear`");
            };
            for w in [&mesh.wheel_a, &mesh.wheel_b] {
                let geometry = (w.module, w.pressure_angle, w.face_width);
                assert_eq!(geometry, (0.01, 20f64.to_radians(), 0.02), "{name}");
            }
            let pair = PairGeometry::new(
                mesh.wheel_a.parameters().build("Inertia1").unwrap(),
                mesh.wheel_b.parameters().build("Inertia2").unwrap(),
            )
            .unwrap();
            let body = |n: &str| file.bodies.iter().find(|b| b.name == n).unwrap();
            assert_eq!(body("Inertia1").joint.offset().norm(), 0.0, "{name}");
            assert_eq!(
                body("Inertia2").joint.offset().x,
                pair.nominal_centre_distance,
                "{name}"
            );
        }
    }
}
