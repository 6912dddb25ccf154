//! MSL `Rotational.Examples.LossyGearDemo1` and `LossyGearDemo3` built from our parts: a gear
//! pair with a stiff elastic mesh carrying the demo's loss table ([`LossTable`]).
//!
//! MSL's ratio keeps the direction of rotation; our external pair turns B the other way, so
//! the written signals map the sign: `Inertia2.phi = −φ_B`, `Inertia2.w = −ω_B`, and torques
//! the MSL model applies to Inertia2 are applied to B with the opposite sign. `gear.mode` is
//! the mesh's friction mode (−1 backward, 0 stuck, +1 forward), as in MSL.

use gear_core::{GearContact, PairGeometry, WheelParameters};
use gear_elasticity::Linear;
use gear_forcing::NoError;
use gear_friction::LossTable;
use planar_mech::{
    simulate, AppliedTorque, BodySpec, GearMesh, Joint, Model, ModelBuilder, Run, Signal,
    SimulationOptions, HOUSING,
};

use crate::cli::ExampleArgs;

/// Reference of demo 1 in `shared/reference`.
pub const REFERENCE_DEMO1: &str =
    "msl-4.1.0/Modelica.Mechanics.Rotational.Examples.LossyGearDemo1.csv";
/// Reference of demo 3 in `shared/reference`.
pub const REFERENCE_DEMO3: &str =
    "msl-4.1.0/Modelica.Mechanics.Rotational.Examples.LossyGearDemo3.csv";

/// One demo's data: teeth of A and B (ratio z_B/z_A), inertias, loss table, torques on
/// Inertia1 and Inertia2 (MSL signs), initial speeds of the MSL flanges.
struct Demo {
    teeth: (u32, u32),
    inertias: (f64, f64),
    table: Vec<[f64; 5]>,
    torque_1: Signal,
    torque_2: Signal,
    speeds: (f64, f64),
}

fn model(d: Demo) -> Result<Model, Box<dyn std::error::Error>> {
    let (alpha, module, width) = (20f64.to_radians(), 0.01, 0.02);
    let pair = PairGeometry::new(
        WheelParameters::external(d.teeth.0, module, alpha, width).build("Inertia1")?,
        WheelParameters::external(d.teeth.1, module, alpha, width).build("Inertia2")?,
    )?;
    let a = pair.nominal_centre_distance;
    // A stiff mesh (1e10 N/m, ζ ≈ 0.5) stands in for MSL's rigid gear.
    let law = Linear::new(1e10 / width, 5e5 / width)?;
    let contact = GearContact::new(
        pair,
        Box::new(LossTable::new(d.table)?),
        Box::new(law),
        Box::new(NoError),
    );
    let mirrored = |s: Signal| match s {
        Signal::Constant { value } => Signal::Constant { value: -value },
        Signal::Step {
            height,
            offset,
            start_time,
        } => Signal::Step {
            height: -height,
            offset: -offset,
            start_time,
        },
        Signal::Ramp {
            height,
            duration,
            offset,
            start_time,
        } => Signal::Ramp {
            height: -height,
            duration,
            offset: -offset,
            start_time,
        },
        Signal::Sine {
            amplitude,
            frequency,
            phase,
            offset,
            start_time,
        } => Signal::Sine {
            amplitude: -amplitude,
            frequency,
            phase,
            offset: -offset,
            start_time,
        },
        Signal::Table { points } => Signal::Table {
            points: points.iter().map(|p| [p[0], -p[1]]).collect(),
        },
        s @ Signal::Sum { .. } => s.scaled(-1.0),
    };
    let mut m = ModelBuilder::new();
    m.body(
        BodySpec::new(
            "Inertia1",
            1.0,
            d.inertias.0,
            HOUSING,
            Joint::revolute(0.0, 0.0),
        )
        .moving(&[d.speeds.0]),
    )
    .body(
        BodySpec::new(
            "Inertia2",
            1.0,
            d.inertias.1,
            HOUSING,
            Joint::revolute(a, 0.0),
        )
        .moving(&[-d.speeds.1]),
    )
    .element(GearMesh::new("gear", "Inertia1", "Inertia2", contact))
    .element(AppliedTorque::new("torque1", "Inertia1", d.torque_1))
    .element(AppliedTorque::new(
        "torque2",
        "Inertia2",
        mirrored(d.torque_2),
    ));
    Ok(m.build()?)
}

/// Demo 1: ratio 2, 50 % efficiency both ways; 10 sin(2πt) on Inertia1 (J = 1), a load
/// ramping from −10 by 5 N·m over 2 s on Inertia2 (J = 1.5); stuck ↔ rolling driven by
/// efficiency alone.
pub fn demo1() -> Result<Model, Box<dyn std::error::Error>> {
    model(Demo {
        teeth: (20, 40),
        inertias: (1.0, 1.5),
        table: vec![[0.0, 0.5, 0.5, 0.0, 0.0]],
        torque_1: Signal::Sine {
            amplitude: 10.0,
            frequency: 1.0,
            phase: 0.0,
            offset: 0.0,
            start_time: 0.0,
        },
        torque_2: Signal::Ramp {
            height: 5.0,
            duration: 2.0,
            offset: -10.0,
            start_time: 0.0,
        },
        speeds: (0.0, 0.0),
    })
}

/// Demo 3: ratio 1, 25 % efficiency, bearing friction 0.625 / 2.5 N·m, both inertias 1e-3
/// kg·m² starting at 10 rad/s; a 1 N·m step on Inertia2 at 0.5 s does not break the locked
/// gear loose (the case where the driving side is ambiguous).
pub fn demo3() -> Result<Model, Box<dyn std::error::Error>> {
    model(Demo {
        teeth: (20, 20),
        inertias: (1e-3, 1e-3),
        table: vec![[0.0, 0.25, 0.25, 0.625, 2.5]],
        torque_1: Signal::constant(0.0),
        torque_2: Signal::Step {
            height: 1.0,
            offset: 0.0,
            start_time: 0.5,
        },
        speeds: (10.0, 10.0),
    })
}

fn run_demo(
    model: Model,
    end: f64,
    file: &str,
    args: &ExampleArgs,
) -> Result<Run, Box<dyn std::error::Error>> {
    let options = SimulationOptions {
        rtol: 1e-8,
        atol: 1e-12,
        ..SimulationOptions::new(end, 5e-4)
    };
    let mut run = simulate(model, &options)?;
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

/// Runs demo 1 (0.5 s) and writes `lossy_gear_demo1.csv` with the reference's column names.
pub fn run_demo1(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    run_demo(demo1()?, 0.5, "lossy_gear_demo1.csv", args)
}

/// Runs demo 3 (1 s) and writes `lossy_gear_demo3.csv` with the reference's column names.
pub fn run_demo3(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    run_demo(demo3()?, 1.0, "lossy_gear_demo3.csv", args)
}
