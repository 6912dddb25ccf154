//! The torque vectoring drive on a test rig: the main and differential motors (first-order
//! lag, 1 ms) as torque sources, the two outputs through the nominal driveshafts on wheel
//! inertias (45 kg·m² each: a 1000 kg car on 0.3 m wheels, shared by two wheels) with a
//! viscous road load (2 N·m·s/rad); the paper's maneuver (motor torques of its Fig. 10), one
//! run per Table 1 configuration (`vehicle/data/*.json`).
//!
//! Writes `tvd_rig.csv` for *DIN 3990 eta with backlash* and `tvd_rig_fixed_eta.csv`,
//! `tvd_rig_fixed_eta_backlash.csv` for the others: `main_motor.w`, `diff_motor.w`,
//! `wheel_left.w`, `wheel_right.w` (rad/s), `wheel_left.tau`, `wheel_right.tau` (N·m, the
//! driveshaft torques on the wheels), and the friction mode of every contact.

use planar_mech::{
    simulate, BodySpec, Model, ModelBuilder, Motor, RotationalSpringDamper, Run, SimulationOptions,
    HOUSING,
};
use vehicle::tvd::{add_tvd, paper_maneuver, table1, MeshConfiguration, TvdParameters};
use vehicle::Driveshaft;

use crate::cli::ExampleArgs;

/// Equivalent inertia of each wheel, kg·m².
pub const WHEEL_INERTIA: f64 = 45.0;
/// Viscous road load per wheel, N·m·s/rad.
pub const ROAD_DAMPING: f64 = 2.0;

/// The rig with configuration `config`.
pub fn model(config: &MeshConfiguration) -> Result<Model, Box<dyn std::error::Error>> {
    let parameters = TvdParameters::shipped()?;
    let mut m = ModelBuilder::new();
    let ports = add_tvd(&mut m, &parameters, config, "tvd")?;
    let shaft = Driveshaft::NOMINAL;
    m.body(BodySpec::shaft("wheel_left", WHEEL_INERTIA))
        .body(BodySpec::shaft("wheel_right", WHEEL_INERTIA))
        .element(RotationalSpringDamper::new(
            "driveshaft_left",
            &ports.left_output,
            "wheel_left",
            shaft.stiffness,
            shaft.damping,
        ))
        .element(RotationalSpringDamper::new(
            "driveshaft_right",
            &ports.right_output,
            "wheel_right",
            shaft.stiffness,
            shaft.damping,
        ))
        .element(RotationalSpringDamper::new(
            "road_left",
            HOUSING,
            "wheel_left",
            0.0,
            ROAD_DAMPING,
        ))
        .element(RotationalSpringDamper::new(
            "road_right",
            HOUSING,
            "wheel_right",
            0.0,
            ROAD_DAMPING,
        ))
        .element(Motor::new(
            "main_motor",
            &ports.main_motor_shaft,
            HOUSING,
            paper_maneuver::main_motor_torque(),
            1e-3,
        ))
        .element(Motor::new(
            "diff_motor",
            &ports.diff_motor_shaft,
            HOUSING,
            paper_maneuver::diff_motor_torque(),
            1e-3,
        ));
    Ok(m.build()?)
}

/// Runs configuration `config` for `end` seconds and writes its CSV as `file`.
pub fn run_configuration(
    config: &MeshConfiguration,
    end: f64,
    args: &ExampleArgs,
    file: &str,
) -> Result<Run, Box<dyn std::error::Error>> {
    let options = SimulationOptions {
        rtol: 1e-6,
        atol: 1e-9,
        ..SimulationOptions::new(end, 1e-3)
    };
    let mut run = simulate(model(config)?, &options)?;
    add_wheel_torques(&mut run)?;
    let columns = output_channels(&run);
    let pairs: Vec<(&str, &str)> = columns.iter().map(|c| (c.as_str(), c.as_str())).collect();
    run.write_csv_channels(&args.out.join(file), &pairs)?;
    Ok(run)
}

/// Runs all three configurations through the whole maneuver (10 s, `--quick`: 0.1 s), one
/// thread each, and returns the DIN 3990 run.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let end = if args.quick { 0.1 } else { 10.0 };
    let configurations = table1()?;
    let results: Vec<Result<(String, Run, f64), String>> = std::thread::scope(|s| {
        let handles: Vec<_> = configurations
            .iter()
            .map(|(stem, config)| {
                s.spawn(move || {
                    let file = if *stem == "din3990_backlash" {
                        "tvd_rig.csv".to_string()
                    } else {
                        format!("tvd_rig_{stem}.csv")
                    };
                    let started = std::time::Instant::now();
                    let run = run_configuration(config, end, args, &file)
                        .map_err(|e| format!("{}: {e}", config.name))?;
                    Ok((stem.to_string(), run, started.elapsed().as_secs_f64()))
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|_| Err("run panicked".into())))
            .collect()
    });
    let mut din = None;
    for ((_, config), result) in configurations.iter().zip(results) {
        let (stem, run, wall) = result?;
        println!(
            "  {}: {end} s in {wall:.2} s wall (real-time factor {:.3}); {}",
            config.name,
            wall / end,
            run.statistics
        );
        if stem == "din3990_backlash" {
            din = Some(run);
        }
    }
    din.ok_or_else(|| "no DIN 3990 configuration".into())
}

/// Adds the channels `wheel_left.tau` and `wheel_right.tau` (N·m): the driveshaft torques on
/// the wheels (a driveshaft's `tau` acts −τ on its second body, the wheel).
pub fn add_wheel_torques(run: &mut Run) -> Result<(), Box<dyn std::error::Error>> {
    for side in ["left", "right"] {
        let tau: Vec<f64> = run
            .channel(&format!("driveshaft_{side}.tau"))
            .ok_or("no driveshaft torque")?
            .iter()
            .map(|t| -t)
            .collect();
        run.add_channel(&format!("wheel_{side}.tau"), "N.m", tau);
    }
    Ok(())
}

/// The channels of the rig's result files, in order: the motor and wheel speeds, the wheel
/// torques (after [`add_wheel_torques`]), the motor torques and the friction mode of every
/// contact (`tvd.<mesh>.mode`).
pub fn output_channels(run: &Run) -> Vec<String> {
    let mut columns: Vec<String> = [
        "main_motor.w",
        "diff_motor.w",
        "wheel_left.w",
        "wheel_right.w",
        "wheel_left.tau",
        "wheel_right.tau",
        "main_motor.tau",
        "diff_motor.tau",
    ]
    .map(String::from)
    .into();
    columns.extend(
        run.channels
            .iter()
            .filter(|(n, _)| n.starts_with("tvd.") && n.ends_with(".mode"))
            .map(|(n, _)| n.clone()),
    );
    columns
}
