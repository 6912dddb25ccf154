//! MSL `Rotational.Examples.Backlash` built from our parts: two free oscillators, an inertia
//! J = 5 kg·m² started at φ = π/2 and tied to the housing by (a) a spring-damper c = 20e3
//! N·m/rad, d = 50 N·m·s/rad and (b) an elasto-backlash coupling with the same c, d and a total
//! backlash of π/4 (the gear contact's backlash law), from `examples/models/backlash.json`.
//! Reference signals:
//! `elastoBacklash.phi_rel`, `.w_rel`, `springDamper.phi_rel`, `.w_rel`.

use planar_mech::{simulate, Model, Run};

use crate::cli::ExampleArgs;
use crate::model_files;

/// The model file in `examples/models`.
pub const MODEL_FILE: &str = "backlash.json";
/// The reference file in the reference folder.
pub const REFERENCE: &str = "msl-4.1.0/Modelica.Mechanics.Rotational.Examples.Backlash.csv";
/// The reference's signals, which we record under the same names.
pub const SIGNALS: [&str; 4] = [
    "elastoBacklash.phi_rel",
    "elastoBacklash.w_rel",
    "springDamper.phi_rel",
    "springDamper.w_rel",
];

/// Builds the model from its file.
pub fn model() -> Result<Model, Box<dyn std::error::Error>> {
    Ok(model_files::model(MODEL_FILE)?)
}

/// Runs the model file (1 s) and writes `backlash.csv` with the reference's column names.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let file = model_files::load(MODEL_FILE)?;
    let run = simulate(file.build()?, &file.model.simulation.resolve())?;
    let columns: Vec<(&str, &str)> = SIGNALS.iter().map(|s| (*s, *s)).collect();
    run.write_csv_channels(&args.out.join("backlash.csv"), &columns)?;
    Ok(run)
}
