//! PlanarMechanics `Examples.FreeBody` built from our parts.
//!
//! A body of m = 1 kg and I = 0.1 kg·m² on a planar joint (x, y, φ free) falls from rest at
//! the origin under gravity 9.81 m/s² along −y: y = −g t²/2 (−44.145 m at 3 s), v_y = −g t,
//! x and φ stay 0. Reference signals: `body.r[1]`, `body.r[2]`, `body.v[1]`, `body.v[2]`,
//! `body.phi`, `body.w`. The model is `examples/models/free_body.json`.

use planar_mech::{Model, Run};

use crate::cli::ExampleArgs;
use crate::model_files;

/// The model file in `examples/models`.
pub const MODEL_FILE: &str = "free_body.json";
/// The reference file in the reference folder.
pub const REFERENCE: &str = "planarmechanics-2.0.0-alpha/PlanarMechanics.Examples.FreeBody.csv";

/// Builds the model from its file.
pub fn model() -> Result<Model, Box<dyn std::error::Error>> {
    Ok(model_files::model(MODEL_FILE)?)
}

/// Runs the model file (3 s, as the reference; `--quick` 0.5 s) and writes `free_body.csv` with
/// the reference's column names.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let run = model_files::simulate(MODEL_FILE, args.quick.then_some(0.5))?;
    run.write_csv_channels(
        &args.out.join("free_body.csv"),
        &[
            ("body.phi", "body.phi"),
            ("body.x", "body.r[1]"),
            ("body.y", "body.r[2]"),
            ("body.vx", "body.v[1]"),
            ("body.vy", "body.v[2]"),
            ("body.w", "body.w"),
        ],
    )?;
    Ok(run)
}
