//! PlanarMechanics `VehicleComponents.Examples.TestDryFrictionWheel` built from our parts.
//!
//! An arm turns about the housing origin (revolute, massless); along its local y axis a
//! prismatic joint carries a body (m = 10 kg, I = 1 kg·m²) starting at s = 1 m, and on the body
//! sits a dry-friction wheel (radius 0.3 m, rolling along the body's x axis, N = 100 N,
//! μ_A = 0.8 at 0.1 m/s, μ_S = 0.4 at 0.3 m/s) whose spin shaft (J = 1 kg·m²) is driven by a
//! constant 2 N·m. No gravity. The wheel spins up, drives the arm round and slides outward
//! (s from 1 to 3.44 m in 20 s). Reference signals: `body.phi`, `inertia.phi`, `inertia.w`,
//! `prismatic.s`, `prismatic.v`, `revolute.w`. The model is
//! `examples/models/dry_friction_wheel.json`.

use planar_mech::{Model, Run};

use crate::cli::ExampleArgs;
use crate::model_files;

/// The model file in `examples/models`.
pub const MODEL_FILE: &str = "dry_friction_wheel.json";
/// The reference file in the reference folder.
pub const REFERENCE: &str =
    "planarmechanics-2.0.0-alpha/PlanarMechanics.VehicleComponents.Examples.TestDryFrictionWheel.csv";

/// The reference signals, all written by [`run`].
pub const SIGNALS: [&str; 6] = [
    "body.phi",
    "inertia.phi",
    "inertia.w",
    "prismatic.s",
    "prismatic.v",
    "revolute.w",
];

/// Builds the model from its file.
pub fn model() -> Result<Model, Box<dyn std::error::Error>> {
    Ok(model_files::model(MODEL_FILE)?)
}

/// Runs the model file (20 s; `--quick` 4 s) and writes `dry_friction_wheel.csv` with the
/// reference's column names.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let mut run = model_files::simulate(MODEL_FILE, args.quick.then_some(4.0))?;
    // The prismatic coordinate and rate: projections on the arm's y axis (−sin φ, cos φ).
    let column = |name: &str| run.channel(name).ok_or(format!("no {name}"));
    let (phi, x, y) = (column("body.phi")?, column("body.x")?, column("body.y")?);
    let (vx, vy) = (column("body.vx")?, column("body.vy")?);
    let along = |i: usize, a: f64, b: f64| -phi[i].sin() * a + phi[i].cos() * b;
    let s: Vec<f64> = (0..phi.len()).map(|i| along(i, x[i], y[i])).collect();
    let v: Vec<f64> = (0..phi.len()).map(|i| along(i, vx[i], vy[i])).collect();
    run.add_channel("prismatic.s", "m", s);
    run.add_channel("prismatic.v", "m/s", v);
    // The arm body is named after the reference's revolute joint: `revolute.w` is its rate.
    let pairs = SIGNALS.map(|s| (s, s));
    run.write_csv_channels(&args.out.join("dry_friction_wheel.csv"), &pairs)?;
    Ok(run)
}
