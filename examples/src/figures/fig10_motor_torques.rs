//! The paper's Fig. 10: the main and the differential motor torques of the maneuver
//! (`vehicle::tvd::paper_maneuver`), 0–10 s (`--quick`: 0–2 s).
//!
//! The curves are the motors' air-gap torques, not only their references: each reference
//! drives a planar-mech [`Motor`](planar_mech::Motor) with the vehicle's 1 ms first-order lag
//! ([`MotorParameters::default`]) on its own rotor shaft (main rotor 5e-3 kg·m², differential
//! rotor 1e-3 kg·m², as in the TVD), loaded by a viscous drag to the housing so the speeds
//! stay bounded. The lag does not depend on the shaft, so the torques are exactly those the
//! motors put into the full vehicle model.
//!
//! Writes `fig10_motor_torques.csv` (`time [s]`, `main_motor.tau [N.m]`,
//! `diff_motor.tau [N.m]`), `.png` and `.svg`.

use planar_mech::{
    simulate, BodySpec, Model, ModelBuilder, RotationalSpringDamper, Run, SimulationOptions,
    HOUSING,
};
use vehicle::tvd::paper_maneuver::{diff_motor_torque, main_motor_torque};
use vehicle::MotorParameters;

use crate::cli::ExampleArgs;
use gearsim::plot::{draw, Axis, Figure, Panel, Series};

/// The example's name: the stem of its files.
pub const NAME: &str = "fig10_motor_torques";
/// The channels written to the CSV, after `time`.
pub const CHANNELS: [&str; 2] = ["main_motor.tau", "diff_motor.tau"];
/// The legends, as in the paper's Fig. 10.
pub const LEGENDS: [&str; 2] = ["main motor", "differential motor"];
/// Rotor inertias (main, differential), kg·m².
pub const ROTOR_INERTIAS: (f64, f64) = (5e-3, 1e-3);
/// Viscous drag of the rotor loads (main, differential), N·m·s/rad: steady speeds of
/// 750 rad/s at 15 N·m and ±500 rad/s at 5 N·m.
pub const LOAD_DAMPING: (f64, f64) = (0.02, 0.01);
/// Output interval, s.
pub const OUTPUT_INTERVAL: f64 = 1e-3;

/// The two motors on their shafts.
pub fn model() -> Result<Model, Box<dyn std::error::Error>> {
    let motors = MotorParameters::default();
    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("main_rotor", ROTOR_INERTIAS.0))
        .body(BodySpec::shaft("diff_rotor", ROTOR_INERTIAS.1))
        .element(motors.motor("main_motor", "main_rotor", main_motor_torque()))
        .element(motors.motor("diff_motor", "diff_rotor", diff_motor_torque()))
        .element(RotationalSpringDamper::new(
            "main_load",
            "main_rotor",
            HOUSING,
            0.0,
            LOAD_DAMPING.0,
        ))
        .element(RotationalSpringDamper::new(
            "diff_load",
            "diff_rotor",
            HOUSING,
            0.0,
            LOAD_DAMPING.1,
        ));
    Ok(m.build()?)
}

/// Runs the motors over the maneuver and writes the CSV, PNG and SVG.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let end = if args.quick { 2.0 } else { 10.0 };
    let run = simulate(
        model()?,
        &SimulationOptions {
            rtol: 1e-8,
            atol: 1e-10,
            ..SimulationOptions::new(end, OUTPUT_INTERVAL)
        },
    )?;
    let columns: Vec<(&str, &str)> = CHANNELS.iter().map(|n| (*n, *n)).collect();
    run.write_csv_channels(&args.out.join(format!("{NAME}.csv")), &columns)?;
    let mut panel = Panel::new(
        Axis::new("time", "s").with_range(0.0, end),
        Axis::new("motor torque", "N·m").with_range(-7.5, 20.0),
    );
    for (channel, legend) in CHANNELS.iter().zip(LEGENDS) {
        let values = run
            .channel(channel)
            .ok_or_else(|| format!("{NAME}: no channel `{channel}`"))?;
        let points = run.time.iter().copied().zip(values.iter().copied());
        panel = panel.with_series(Series::new(legend, points.collect()));
    }
    let figure = Figure::new("Fig. 10: motor torques of the maneuver (1 ms lag)", panel);
    draw(&figure, &args.out, NAME)?;
    Ok(run)
}
