//! MSL `Rotational.Examples.Backlash` built from our parts: two free oscillators, an inertia
//! J = 5 kg·m² started at φ = π/2 and tied to the housing by (a) a spring-damper c = 20e3
//! N·m/rad, d = 50 N·m·s/rad and (b) an elasto-backlash coupling with the same c, d and a total
//! backlash of π/4 (the gear contact's backlash law). Reference signals:
//! `elastoBacklash.phi_rel`, `.w_rel`, `springDamper.phi_rel`, `.w_rel`.

use planar_mech::{
    simulate, BodySpec, Model, ModelBuilder, RotationalElastoBacklash, RotationalSpringDamper, Run,
    SimulationOptions, HOUSING,
};

use crate::cli::ExampleArgs;

/// The reference file in `shared/reference`.
pub const REFERENCE: &str = "msl-4.1.0/Modelica.Mechanics.Rotational.Examples.Backlash.csv";
/// The reference's signals, which we record under the same names.
pub const SIGNALS: [&str; 4] = [
    "elastoBacklash.phi_rel",
    "elastoBacklash.w_rel",
    "springDamper.phi_rel",
    "springDamper.w_rel",
];

/// Builds the model.
pub fn model() -> Result<Model, Box<dyn std::error::Error>> {
    let start = std::f64::consts::FRAC_PI_2;
    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("inertia1", 5.0).at(&[start]))
        .body(BodySpec::shaft("inertia2", 5.0).at(&[start]))
        .element(RotationalSpringDamper::new(
            "springDamper",
            HOUSING,
            "inertia1",
            20e3,
            50.0,
        ))
        .element(RotationalElastoBacklash::new(
            "elastoBacklash",
            HOUSING,
            "inertia2",
            20e3,
            50.0,
            std::f64::consts::FRAC_PI_4,
        ));
    Ok(m.build()?)
}

/// Runs 1 s and writes `backlash.csv` with the reference's column names.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let options = SimulationOptions {
        rtol: 1e-8,
        atol: 1e-10,
        ..SimulationOptions::new(1.0, 5e-4)
    };
    let run = simulate(model()?, &options)?;
    let columns: Vec<(&str, &str)> = SIGNALS.iter().map(|s| (*s, *s)).collect();
    run.write_csv_channels(&args.out.join("backlash.csv"), &columns)?;
    Ok(run)
}
