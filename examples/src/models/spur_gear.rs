//! PlanarMechanics `GearComponents.Examples.SpurGear` built from our parts.
//!
//! Two bodies (m = 1 kg, I = 1e-3 kg·m²) on bearings at (0, 0) and (2, 0) m mesh with pitch
//! radii 1 m (100 teeth, module 20 mm, 20°); gear A turns at a prescribed 1 rad/s and gear B
//! carries a constant 10 N·m. The reference uses a rigid lossless contact; we use a stiff
//! elastic mesh (k = 1e8 N/m, near-critical damping 700 N·s/m, static deflection ~1e-7 rad).
//! Reference signals: `gearA.phi`, `gearB_Bearing.phi` (= −φ_B, the bearing angle of the
//! reference, which is mounted the other way round) and `gearwheelExternal.phi_gear` (the
//! centre-line angle, constant 0). The model is `examples/models/spur_gear.json`.

use planar_mech::{Model, Run};

use crate::cli::ExampleArgs;
use crate::model_files;

/// The model file in `examples/models`.
pub const MODEL_FILE: &str = "spur_gear.json";
/// The reference file in the reference folder.
pub const REFERENCE: &str =
    "planarmechanics-2.0.0-alpha/PlanarMechanics.GearComponents.Examples.SpurGear.csv";

/// Builds the model from its file.
pub fn model() -> Result<Model, Box<dyn std::error::Error>> {
    Ok(model_files::model(MODEL_FILE)?)
}

/// Runs the model file (10 s; `--quick` 1 s) and writes `spur_gear.csv` with the reference's
/// column names.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let mut run = model_files::simulate(MODEL_FILE, args.quick.then_some(1.0))?;
    let bearing: Vec<f64> = run
        .channel("gearB.phi")
        .ok_or("no gearB.phi")?
        .iter()
        .map(|p| -p)
        .collect();
    run.add_channel("gearB_Bearing.phi", "rad", bearing);
    let theta = run
        .channel("gearwheelExternal.centre_line_angle")
        .ok_or("no centre line")?;
    let phi_gear: Vec<f64> = theta.iter().map(|t| t - theta[0]).collect();
    run.add_channel("gearwheelExternal.phi_gear", "rad", phi_gear);
    run.write_csv_channels(
        &args.out.join("spur_gear.csv"),
        &[
            ("gearA.phi", "gearA.phi"),
            ("gearB_Bearing.phi", "gearB_Bearing.phi"),
            ("gearwheelExternal.phi_gear", "gearwheelExternal.phi_gear"),
            ("gearwheelExternal.force", "gearwheelExternal.force"),
        ],
    )?;
    Ok(run)
}
