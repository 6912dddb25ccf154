//! PlanarMechanics `Examples.SpringDamperDemo` built from our parts.
//!
//! A body of m = 0.5 kg and I = 0.1 kg·m² on a planar joint starts at rest at (1, 1) m; a
//! planar spring-damper (c_x = c_y = 5 N/m, d_x = d_y = 1 N·s/m, no rotational part,
//! unstretched at zero length) ties it to the fixed point (−1, 0); gravity 9.81 m/s² along
//! −y. It swings in and settles where the spring carries its weight, (−1, −m g / c) =
//! (−1, −0.981) m. Reference signals: `body.r[1]`, `body.r[2]`, `body.v[1]`, `body.v[2]`.
//! The model is `examples/models/spring_damper.json`.

use planar_mech::{Model, Run};

use crate::cli::ExampleArgs;
use crate::model_files;

/// The model file in `examples/models`.
pub const MODEL_FILE: &str = "spring_damper.json";
/// The reference file in the reference folder.
pub const REFERENCE: &str =
    "planarmechanics-2.0.0-alpha/PlanarMechanics.Examples.SpringDamperDemo.csv";

/// Builds the model from its file.
pub fn model() -> Result<Model, Box<dyn std::error::Error>> {
    Ok(model_files::model(MODEL_FILE)?)
}

/// Runs the model file (5 s, as the reference; `--quick` 1 s) and writes `spring_damper.csv`
/// with the reference's column names.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let run = model_files::simulate(MODEL_FILE, args.quick.then_some(1.0))?;
    run.write_csv_channels(
        &args.out.join("spring_damper.csv"),
        &[
            ("body.phi", "body.phi"),
            ("body.x", "body.r[1]"),
            ("body.y", "body.r[2]"),
            ("body.vx", "body.v[1]"),
            ("body.vy", "body.v[2]"),
            ("body.w", "body.w"),
            ("springDamper.fx", "springDamper.fx"),
            ("springDamper.fy", "springDamper.fy"),
        ],
    )?;
    Ok(run)
}
