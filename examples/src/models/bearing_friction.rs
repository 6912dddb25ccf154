//! The bearing-friction unit test of `ModelicaTest.Rotational.TestFriction`: an inertia
//! (J = 1 kg·m², at rest) on a grounded bearing with MSL's default friction table
//! (τ = 1 N·m Coulomb, peak 1), driven by 10 sin(2πt) N·m. Reference signals: `inertia.phi`,
//! `inertia.w`, `bearingFriction.mode`. The model is `examples/models/bearing_friction.json`.

use planar_mech::{Model, Run};

use crate::cli::ExampleArgs;
use crate::model_files;

/// The model file in `examples/models`.
pub const MODEL_FILE: &str = "bearing_friction.json";
/// The reference file in the reference folder.
pub const REFERENCE: &str = "msl-4.1.0/ModelicaTest.Rotational.TestFriction.csv";
/// The reference's signals of this unit test.
pub const SIGNALS: [&str; 3] = ["inertia.phi", "inertia.w", "bearingFriction.mode"];

/// Builds the model from its file.
pub fn model() -> Result<Model, Box<dyn std::error::Error>> {
    Ok(model_files::model(MODEL_FILE)?)
}

/// Runs the model file (1.1 s) and writes `bearing_friction.csv` with the reference's column
/// names.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let run = model_files::simulate(MODEL_FILE, None)?;
    let columns: Vec<(&str, &str)> = SIGNALS.iter().map(|s| (*s, *s)).collect();
    run.write_csv_channels(&args.out.join("bearing_friction.csv"), &columns)?;
    Ok(run)
}
