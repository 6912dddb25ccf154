//! The bearing-friction unit test of `ModelicaTest.Rotational.TestFriction`: an inertia
//! (J = 1 kg·m², at rest) on a grounded bearing with MSL's default friction table
//! (τ = 1 N·m Coulomb, peak 1), driven by 10 sin(2πt) N·m. Reference signals: `inertia.phi`,
//! `inertia.w`, `bearingFriction.mode`.

use planar_mech::{
    simulate, AppliedTorque, BearingFriction, BodySpec, Model, ModelBuilder, Run, Signal,
    SimulationOptions, HOUSING,
};

use crate::cli::ExampleArgs;

/// The reference file in `shared/reference`.
pub const REFERENCE: &str = "msl-4.1.0/ModelicaTest.Rotational.TestFriction.csv";
/// The reference's signals of this unit test.
pub const SIGNALS: [&str; 3] = ["inertia.phi", "inertia.w", "bearingFriction.mode"];

/// Builds the model.
pub fn model() -> Result<Model, Box<dyn std::error::Error>> {
    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("inertia", 1.0))
        .element(BearingFriction::new(
            "bearingFriction",
            "inertia",
            HOUSING,
            vec![[0.0, 1.0]],
            1.0,
        ))
        .element(AppliedTorque::new(
            "torque",
            "inertia",
            Signal::Sine {
                amplitude: 10.0,
                frequency: 1.0,
                phase: 0.0,
                offset: 0.0,
                start_time: 0.0,
            },
        ));
    Ok(m.build()?)
}

/// Runs 1.1 s and writes `bearing_friction.csv` with the reference's column names.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let options = SimulationOptions {
        rtol: 1e-9,
        atol: 1e-12,
        ..SimulationOptions::new(1.1, 2.2e-4)
    };
    let run = simulate(model()?, &options)?;
    let columns: Vec<(&str, &str)> = SIGNALS.iter().map(|s| (*s, *s)).collect();
    run.write_csv_channels(&args.out.join("bearing_friction.csv"), &columns)?;
    Ok(run)
}
