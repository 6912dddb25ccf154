//! PlanarMechanics `Examples.Pendulum` built from our parts.
//!
//! A revolute joint at the origin carries a massless rod; at its end, 1 m along the rod, sits
//! a body of m = 1 kg and I = 0.1 kg·m² (a rigid child of the rod). Gravity 9.81 m/s² along
//! −y; released horizontal at rest. The pivot inertia is I + m l² = 1.1 kg·m², so the start
//! acceleration is −m g l / 1.1 = −8.918 rad/s² and the swing is a large-amplitude nonlinear
//! pendulum. Reference signals: `body.phi` (the body's angle) and `revolute.w` (the joint
//! rate). The model is `examples/models/pendulum.json`.

use planar_mech::{Model, Run};

use crate::cli::ExampleArgs;
use crate::model_files;

/// The model file in `examples/models`.
pub const MODEL_FILE: &str = "pendulum.json";
/// The reference file in the reference folder.
pub const REFERENCE: &str = "planarmechanics-2.0.0-alpha/PlanarMechanics.Examples.Pendulum.csv";

/// Builds the model from its file.
pub fn model() -> Result<Model, Box<dyn std::error::Error>> {
    Ok(model_files::model(MODEL_FILE)?)
}

/// Runs the model file (3 s, as the reference; `--quick` 0.5 s) and writes `pendulum.csv`.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let run = model_files::simulate(MODEL_FILE, args.quick.then_some(0.5))?;
    run.write_csv_channels(
        &args.out.join("pendulum.csv"),
        &[
            ("body.phi", "body.phi"),
            ("revolute.w", "revolute.w"),
            ("body.x", "body.r[1]"),
            ("body.y", "body.r[2]"),
        ],
    )?;
    Ok(run)
}
