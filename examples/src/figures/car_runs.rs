//! The simulations behind Fig. 11–16 and the stick-slip study: every run of one of the car
//! scenarios — the paper's and the examples' own studies ([`SCENARIOS`]) — on the full model
//! (vehicle + TVD + driveshafts + motors), each from its model file
//! `examples/models/figures/<scenario>/<run>.json` (a `tvd_car` component), the runs of a
//! scenario in parallel threads.
//!
//! Two figures show each scenario (wheel torque and differential-motor speed), so the runs are
//! kept for the process: the second figure of a pair reuses them.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Instant;

use gearsim::model::{ComponentSpec, LoadedModel};
use planar_mech::{Run, Signal, Statistics};

use crate::model_files;

/// The grid the figures resample the runs to (their CSV), s: the run files' output interval.
pub const OUTPUT_INTERVAL: f64 = 1e-3;
/// Simulated time with `--quick`, s.
pub const QUICK_END_TIME: f64 = 0.3;

/// One run of a car scenario: its legend and its model file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CarRunFile {
    /// The legend: the paper's name of the run (the label of the file's `tvd_car` run).
    pub label: &'static str,
    /// The model file, relative to `examples/models`.
    pub file: &'static str,
}

impl CarRunFile {
    /// Reads and parses the model file (with the plugin laws of `stribeck-friction` linked).
    pub fn load(&self) -> Result<LoadedModel, Box<dyn std::error::Error>> {
        stribeck_friction::link();
        Ok(model_files::load(self.file)?)
    }
}

/// A car scenario: the runs one pair of figures compares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CarScenario {
    /// Its name (`nominal_driveshafts`, …): the folder of its run files under
    /// `examples/models/figures`.
    pub stem: &'static str,
    /// What it shows.
    pub title: &'static str,
    /// The runs, in the legends' order.
    pub runs: &'static [CarRunFile],
}

const fn run(label: &'static str, file: &'static str) -> CarRunFile {
    CarRunFile { label, file }
}

/// The car scenarios: the paper's (nominal driveshafts: Fig. 11/12, stiff driveshafts: Fig.
/// 13/14, eccentricity: Fig. 15/16) and the examples' own studies (the stick-slip study, whose
/// laws come from the plugin crate `stribeck-friction`).
pub const SCENARIOS: [CarScenario; 4] = [
    CarScenario {
        stem: "nominal_driveshafts",
        title: "Nominal driveshafts (paper Fig. 11 and 12)",
        runs: &[
            run("Fixed eta", "figures/nominal_driveshafts/fixed_eta.json"),
            run(
                "Fixed eta with backlash",
                "figures/nominal_driveshafts/fixed_eta_backlash.json",
            ),
            run(
                "DIN 3990 eta with backlash",
                "figures/nominal_driveshafts/din3990_backlash.json",
            ),
        ],
    },
    CarScenario {
        stem: "stiff_driveshafts",
        title: "Ten times stiffer and more damped driveshafts (paper Fig. 13 and 14)",
        runs: &[
            run("Fixed eta", "figures/stiff_driveshafts/fixed_eta.json"),
            run(
                "Fixed eta with backlash",
                "figures/stiff_driveshafts/fixed_eta_backlash.json",
            ),
            run(
                "DIN 3990 eta with backlash",
                "figures/stiff_driveshafts/din3990_backlash.json",
            ),
        ],
    },
    CarScenario {
        stem: "eccentricity",
        title: "Eccentricity of 10 µm on both wheels of the first spur stage (paper Fig. 15 and 16)",
        runs: &[
            run(
                "without eccentricity",
                "figures/eccentricity/without_eccentricity.json",
            ),
            run(
                "eccentricity, nominal driveshaft stiffness",
                "figures/eccentricity/eccentricity_nominal_driveshafts.json",
            ),
            run(
                "eccentricity, increased driveshaft stiffness",
                "figures/eccentricity/eccentricity_stiff_driveshafts.json",
            ),
        ],
    },
    CarScenario {
        stem: "stick_slip_study",
        title: "Stick-slip study: Stribeck tooth friction in every mesh, state machine (not a paper figure)",
        runs: &[
            run(
                "Coulomb mu 0.05, nominal driveshafts",
                "figures/stick_slip_study/coulomb_nominal_driveshafts.json",
            ),
            run(
                "Stribeck mu_S 0.2, nominal driveshafts",
                "figures/stick_slip_study/stribeck_nominal_driveshafts.json",
            ),
            run(
                "Stribeck mu_S 0.2, stiff driveshafts",
                "figures/stick_slip_study/stribeck_stiff_driveshafts.json",
            ),
        ],
    },
];

/// One simulated configuration of a scenario.
#[derive(Debug, Clone)]
pub struct CarRun {
    /// The legend: the paper's name of the run.
    pub label: String,
    /// The recorded run (the channels its file's `output` names).
    pub run: Run,
    /// Wall time of the simulation, s.
    pub wall: f64,
    /// The differential motor's reference torque T_d(t), N·m, from the model file.
    pub diff_motor: Signal,
    /// Teeth (z1, z2) of the drive's first spur stage, from the model's resolved drive
    /// parameters.
    pub first_stage: (u32, u32),
}

/// The car's T_d signal and first spur stage of a model file's `tvd_car` component.
fn car_data(file: &LoadedModel) -> Result<(Signal, (u32, u32)), String> {
    let resolved = file.resolved().map_err(|e| e.to_string())?;
    let car = resolved.components.iter().find_map(|c| match c {
        ComponentSpec::TvdCar(car) => Some(car),
        _ => None,
    });
    let car = car.ok_or("the model file has no tvd_car component")?;
    let teeth = &car.drive["spur_train"]["teeth"];
    let tooth = |i: usize| teeth[i].as_u64().and_then(|z| u32::try_from(z).ok());
    let stage = tooth(0)
        .zip(tooth(1))
        .ok_or("no spur_train.teeth in the drive")?;
    Ok((car.run.diff_motor.clone(), stage))
}

/// All runs of one scenario.
#[derive(Debug, Clone)]
pub struct ScenarioRuns {
    /// The scenario's name (`nominal_driveshafts`, `stiff_driveshafts`, `eccentricity`,
    /// `stick_slip_study`).
    pub stem: String,
    /// Simulated time, s.
    pub end_time: f64,
    /// The runs, in the scenario's order.
    pub runs: Vec<CarRun>,
}

impl ScenarioRuns {
    /// The integrator statistics of all runs added up (events per element concatenated).
    pub fn statistics(&self) -> Statistics {
        let mut total = Statistics::default();
        for r in &self.runs {
            let s = &r.run.statistics;
            total.steps += s.steps;
            total.rejected_steps += s.rejected_steps;
            total.nonlinear_failures += s.nonlinear_failures;
            total.rhs_evaluations += s.rhs_evaluations;
            total.jacobian_vector_products += s.jacobian_vector_products;
            total.jacobian_evaluations += s.jacobian_evaluations;
            total.restarts += s.restarts;
            total
                .events_per_element
                .extend(s.events_per_element.iter().cloned());
        }
        total
    }
}

/// The car scenario `stem` ([`SCENARIOS`]).
pub fn car_scenario(stem: &str) -> Result<&'static CarScenario, Box<dyn std::error::Error>> {
    SCENARIOS
        .iter()
        .find(|s| s.stem == stem)
        .ok_or_else(|| format!("no car scenario `{stem}`").into())
}

type Cache = Mutex<HashMap<(String, bool), Arc<ScenarioRuns>>>;

fn cache() -> &'static Cache {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    CACHE.get_or_init(Default::default)
}

/// The runs of the car scenario `stem` ([`car_scenario`]), simulated for their files' end
/// time (`quick`: [`QUICK_END_TIME`]) on first use, then taken from the process' cache.
pub fn scenario_runs(
    stem: &str,
    quick: bool,
) -> Result<Arc<ScenarioRuns>, Box<dyn std::error::Error>> {
    let key = (stem.to_string(), quick);
    if let Some(runs) = cache().lock().map_err(|_| "cache poisoned")?.get(&key) {
        return Ok(runs.clone());
    }
    let scenario = car_scenario(stem)?;
    let mut end = None;
    for r in scenario.runs {
        let e = r.load()?.model.simulation.end_time;
        if end.is_some_and(|end| end != e) {
            return Err(format!("{stem}: the runs' end times differ ({})", r.file).into());
        }
        end = Some(e);
    }
    let end = end.ok_or_else(|| format!("{stem}: no runs"))?;
    let end = if quick { QUICK_END_TIME.min(end) } else { end };
    let runs = Arc::new(ScenarioRuns {
        stem: stem.to_string(),
        end_time: end,
        runs: simulate_all(scenario.runs, Some(end))?,
    });
    cache()
        .lock()
        .map_err(|_| "cache poisoned")?
        .insert(key, runs.clone());
    Ok(runs)
}

/// Simulates the model files of `runs`, for `end` seconds if given (else each for its
/// file's end time), one thread per run; each run keeps its file's output channels.
pub fn simulate_all(
    runs: &[CarRunFile],
    end: Option<f64>,
) -> Result<Vec<CarRun>, Box<dyn std::error::Error>> {
    let results: Vec<Result<CarRun, String>> = std::thread::scope(|s| {
        let handles: Vec<_> = runs
            .iter()
            .map(|r| {
                s.spawn(move || {
                    let fail = |e: &dyn std::fmt::Display| format!("{}: {e}", r.file);
                    let mut file = r.load().map_err(|e| fail(&e))?;
                    if let Some(end) = end {
                        file.model.simulation.end_time = end;
                    }
                    let (diff_motor, first_stage) = car_data(&file).map_err(|e| fail(&e))?;
                    let started = Instant::now();
                    let run = file.run().map_err(|e| fail(&e))?;
                    Ok(CarRun {
                        label: r.label.to_string(),
                        run,
                        wall: started.elapsed().as_secs_f64(),
                        diff_motor,
                        first_stage,
                    })
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|_| Err("run panicked".into())))
            .collect()
    });
    results.into_iter().map(|r| r.map_err(Into::into)).collect()
}
