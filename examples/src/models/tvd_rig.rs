//! The torque vectoring drive on a test rig: the main and differential motors (first-order
//! lag, 1 ms) as torque sources, the two outputs through the nominal driveshafts on wheel
//! inertias (45 kg·m² each: a 1000 kg car on 0.3 m wheels, shared by two wheels) with a
//! viscous road load (2 N·m·s/rad); the paper's maneuver (motor torques of its Fig. 10), one
//! run per Table 1 configuration, each from its model file `examples/models/tvd_rig_<stem>.json`
//! (the `tvd` component and the rig's bodies and elements).
//!
//! Writes `tvd_rig.csv` for *DIN 3990 eta with backlash* and `tvd_rig_fixed_eta.csv`,
//! `tvd_rig_fixed_eta_backlash.csv` for the others: `main_motor.w`, `diff_motor.w`,
//! `wheel_left.w`, `wheel_right.w` (rad/s), `wheel_left.tau`, `wheel_right.tau` (N·m, the
//! driveshaft torques on the wheels), and the friction mode of every contact.

use gearsim::model::{ComponentSpec, LoadedModel};
use planar_mech::{Model, Run};

use crate::cli::ExampleArgs;
use crate::model_files;

/// The Table 1 configurations as (stem, model file in `examples/models`), in the paper's order.
pub const CONFIGURATIONS: [(&str, &str); 3] = [
    ("fixed_eta", "tvd_rig_fixed_eta.json"),
    ("fixed_eta_backlash", "tvd_rig_fixed_eta_backlash.json"),
    ("din3990_backlash", "tvd_rig_din3990_backlash.json"),
];

/// Simulated time with `--quick`, s (the model files run the whole 10 s maneuver).
pub const QUICK_END_TIME: f64 = 0.1;

/// The model file of configuration `stem` (`fixed_eta`, `fixed_eta_backlash`,
/// `din3990_backlash`).
pub fn model_file(stem: &str) -> Result<&'static str, Box<dyn std::error::Error>> {
    CONFIGURATIONS
        .iter()
        .find(|(s, _)| *s == stem)
        .map(|(_, file)| *file)
        .ok_or_else(|| format!("no rig configuration `{stem}`").into())
}

/// The rig with configuration `stem`, built from its model file.
pub fn model(stem: &str) -> Result<Model, Box<dyn std::error::Error>> {
    Ok(model_files::model(model_file(stem)?)?)
}

/// The model file `file`, shortened to `end` seconds if given.
pub fn load(file: &str, end: Option<f64>) -> Result<LoadedModel, Box<dyn std::error::Error>> {
    let mut loaded = model_files::load(file)?;
    if let Some(end) = end {
        loaded.model.simulation.end_time = end;
    }
    Ok(loaded)
}

/// The name of the mesh configuration of a rig model file (its `tvd` component's).
pub fn configuration_name(loaded: &LoadedModel) -> Option<&str> {
    loaded.model.components.iter().find_map(|c| match c {
        ComponentSpec::Tvd(tvd) => Some(tvd.configuration.name.as_str()),
        _ => None,
    })
}

/// Runs a rig model file, derives the wheel torques and writes the rig's CSV as `csv`.
pub fn run_model(
    loaded: &LoadedModel,
    args: &ExampleArgs,
    csv: &str,
) -> Result<Run, Box<dyn std::error::Error>> {
    let mut run = loaded.run()?;
    add_wheel_torques(&mut run)?;
    let columns = output_channels(&run);
    let pairs: Vec<(&str, &str)> = columns.iter().map(|c| (c.as_str(), c.as_str())).collect();
    run.write_csv_channels(&args.out.join(csv), &pairs)?;
    Ok(run)
}

/// One configuration's run: its stem, its configuration's name, the run, the simulated and
/// the wall time (s).
struct ConfigurationRun {
    stem: &'static str,
    name: String,
    run: Run,
    end: f64,
    wall: f64,
}

/// Runs all three configurations through the whole maneuver (10 s, `--quick`: 0.1 s), one
/// thread each, and returns the DIN 3990 run.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let end = args.quick.then_some(QUICK_END_TIME);
    let results: Vec<Result<ConfigurationRun, String>> = std::thread::scope(|s| {
        let handles: Vec<_> = CONFIGURATIONS
            .iter()
            .map(|&(stem, file)| {
                s.spawn(move || {
                    let csv = if stem == "din3990_backlash" {
                        "tvd_rig.csv".to_string()
                    } else {
                        format!("tvd_rig_{stem}.csv")
                    };
                    let loaded = load(file, end).map_err(|e| e.to_string())?;
                    let name = configuration_name(&loaded).unwrap_or(stem).to_string();
                    let started = std::time::Instant::now();
                    let run = run_model(&loaded, args, &csv).map_err(|e| format!("{name}: {e}"))?;
                    let wall = started.elapsed().as_secs_f64();
                    let end = loaded.model.simulation.end_time;
                    Ok(ConfigurationRun {
                        stem,
                        name,
                        run,
                        end,
                        wall,
                    })
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|_| Err("run panicked".into())))
            .collect()
    });
    let mut din = None;
    for result in results {
        let r = result?;
        println!(
            "  {}: {} s in {:.2} s wall (real-time factor {:.3}); {}",
            r.name,
            r.end,
            r.wall,
            r.wall / r.end,
            r.run.statistics
        );
        if r.stem == "din3990_backlash" {
            din = Some(r.run);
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
