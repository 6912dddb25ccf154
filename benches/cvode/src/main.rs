//! Work–precision of our driver (`planar_mech::simulate`: diffsol's BDF under the hybrid layer)
//! beside native SUNDIALS CVODE (BDF, Newton, dense LU or KLU, root finding) on the identical
//! `Dynamics` right-hand side, guards, mode updates and lock pinning, through the public hybrid
//! layer (docs/studies/cvode_comparison.md). Both record the same channels on the same output
//! grid; the error is against an rtol 1e-10 run of ours.
//!
//!     benches/cvode/setup.sh      # cmake, libclang, BLAS, SuiteSparse (KLU) from Debian
//!     cargo run --release --manifest-path benches/cvode/Cargo.toml -- [--cases a,b] [--repeat 3]

mod cvode;

use std::path::Path;

use clap::Parser;
use gearsim::model::LoadedModel;
use gearsim::source::Format;
use planar_mech::{simulate, Dynamics, Model, SimulationOptions};

use cvode::{Linear, Pattern};

#[derive(Parser)]
#[command(about = "Work–precision of our driver beside native SUNDIALS CVODE")]
struct Args {
    /// Cases to run (epicyclic, backlash, car_fixed_eta, car_din3990_backlash, chain100,
    /// chain10_backlash, chain100_backlash).
    #[arg(long, value_delimiter = ',', default_values_t = CASES.map(String::from))]
    cases: Vec<String>,
    /// Relative tolerances of the compared runs (atol = rtol · the case's atol/rtol ratio).
    #[arg(long, value_delimiter = ',', default_values_t = vec![1e-5, 1e-6, 1e-7, 1e-8])]
    rtol: Vec<f64>,
    /// Runs per point (the median CPU time is reported).
    #[arg(long, default_value_t = 1)]
    repeat: usize,
    /// Shorten every case to at most this end time, s.
    #[arg(long)]
    end_time: Option<f64>,
    /// The reference's relative tolerance (a run of ours; atol scaled alike).
    #[arg(long, default_value_t = 1e-10)]
    reference_rtol: f64,
    /// Also run CVODE with KLU (a numerically probed pattern, coloured differences).
    #[arg(long)]
    klu: bool,
}

const CASES: [&str; 7] = [
    "epicyclic",
    "backlash",
    "car_fixed_eta",
    "car_din3990_backlash",
    "chain100",
    "chain10_backlash",
    "chain100_backlash",
];

/// A case: its model, end time, output grid and the atol/rtol ratio of its file.
struct Case {
    name: String,
    model: Model,
    end: f64,
    interval: f64,
    atol_ratio: f64,
}

fn models_dir() -> &'static Path {
    Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/models"
    ))
}

fn load(name: &str, file: &str) -> Case {
    let loaded = LoadedModel::read(&models_dir().join(file)).unwrap_or_else(|e| panic!("{e}"));
    case(name, &loaded)
}

fn case(name: &str, loaded: &LoadedModel) -> Case {
    let options = loaded.model.simulation.resolve();
    Case {
        name: name.to_string(),
        model: loaded.build().unwrap_or_else(|e| panic!("{e}")),
        end: options.end_time,
        interval: options.output_interval,
        atol_ratio: options.atol / options.rtol,
    }
}

/// A chain of `meshes` spur meshes (wheels of 20 and 30 teeth alternating, module 2 mm, on
/// bearings in a row), paper stiffness 4e8 N/m and 4e5 N·s/m, a smoothed fixed efficiency of
/// 0.98 (no events), 1 N·m on the first wheel and a viscous load on the last, 1 s.
fn chain(meshes: usize) -> Case {
    let teeth = |k: usize| if k.is_multiple_of(2) { 20 } else { 30 };
    let mut bodies = vec![];
    let mut elements = vec![];
    let mut x = 0.0;
    for k in 0..=meshes {
        if k > 0 {
            x += 1e-3 * (teeth(k - 1) + teeth(k)) as f64; // (z_a + z_b) m / 2
        }
        bodies.push(format!(
            r#"{{"name": "w{k}", "mass": 0.5, "inertia": 1e-4, "parent": "housing", "joint": {{"joint": "revolute", "offset": [{x}, 0.0]}}}}"#
        ));
    }
    for k in 0..meshes {
        let wheel = |b: usize| {
            format!(
                r#"{{"body": "w{b}", "teeth": {}, "module": 0.002, "pressure_angle": 0.3490658503988659, "face_width": 0.02}}"#,
                teeth(b)
            )
        };
        elements.push(format!(
            r#"{{"element": "gear_mesh", "name": "m{k}", "wheel_a": {}, "wheel_b": {},
              "friction": {{"law": "smoothed", "base": {{"law": "fixed_efficiency", "efficiency_a_to_b": 0.98, "efficiency_b_to_a": 0.98}}, "reference_speed": 0.001}},
              "stiffness": {{"law": "linear", "stiffness_per_width": 2e10, "damping_per_width": 2e7}}}}"#,
            wheel(k),
            wheel(k + 1)
        ));
    }
    elements.push(
        r#"{"element": "applied_torque", "name": "drive", "body": "w0", "torque": {"signal": "constant", "value": 1.0}}"#
            .to_string(),
    );
    elements.push(format!(
        r#"{{"element": "rotational_spring_damper", "name": "load", "a": "housing", "b": "w{meshes}", "stiffness": 0.0, "damping": 0.01}}"#
    ));
    let text = format!(
        r#"{{"bodies": [{}], "elements": [{}], "simulation": {{"end_time": 1.0, "output_interval": 0.001, "rtol": 1e-6, "atol": 1e-9}}}}"#,
        bodies.join(","),
        elements.join(",")
    );
    let loaded =
        LoadedModel::from_text("chain.json", &text, Format::Json).unwrap_or_else(|e| panic!("{e}"));
    case(&format!("chain{meshes}"), &loaded)
}

/// The project's event bench chain (`examples::models::scaling::chain`: fixed efficiency
/// under the Forward / Stuck / Backward machine, 0.1 mm backlash on every mesh) with the
/// default options: 1 s, output every 1 ms, rtol 1e-6, atol 1e-9.
fn backlash_chain(meshes: usize) -> Case {
    let options = SimulationOptions::default();
    Case {
        name: format!("chain{meshes}_backlash"),
        model: examples::models::scaling::chain(meshes, 1e-4).unwrap_or_else(|e| panic!("{e}")),
        end: options.end_time,
        interval: options.output_interval,
        atol_ratio: options.atol / options.rtol,
    }
}

fn build(name: &str) -> Case {
    match name {
        "epicyclic" => load(name, "epicyclic.json"),
        "backlash" => load(name, "backlash.json"),
        "car_fixed_eta" => load(name, "figures/nominal_driveshafts/fixed_eta.json"),
        "car_din3990_backlash" => load(name, "figures/nominal_driveshafts/din3990_backlash.json"),
        "chain100" => chain(100),
        "chain10_backlash" => backlash_chain(10),
        "chain100_backlash" => backlash_chain(100),
        other => panic!("unknown case {other} (known: {})", CASES.join(", ")),
    }
}

/// CPU time of this thread, s (the machine is shared: wall time would count the others).
fn cpu_time() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + 1e-9 * ts.tv_nsec as f64
}

/// The compared channels: every body's angle and speed, sampled on the grid.
struct Samples {
    columns: Vec<usize>,
    values: Vec<Vec<f64>>,
    /// The rows the driver recorded (ours: the grid and two rows per event).
    rows: usize,
}

impl Samples {
    fn new(model: &Model) -> Self {
        let channels = model.channels();
        let columns = model
            .body_names()
            .iter()
            .flat_map(|b| [format!("{b}.phi"), format!("{b}.w")])
            .map(|c| channels.iter().position(|(n, _)| *n == c).unwrap())
            .collect();
        Self {
            columns,
            values: vec![],
            rows: 0,
        }
    }

    /// Our run's rows at the grid times (events add rows between them).
    fn from_run(model: &Model, run: &planar_mech::Run, end: f64, interval: f64) -> Self {
        let mut s = Self::new(model);
        s.rows = run.time.len();
        let count = (end / interval).round() as usize;
        for k in 0..=count {
            let t = if k >= count { end } else { k as f64 * interval };
            let i = run.time.partition_point(|&r| r <= t) - 1;
            assert!((run.time[i] - t).abs() < 1e-9, "grid time {t}");
            s.values
                .push(s.columns.iter().map(|&c| run.columns[c][i]).collect());
        }
        s
    }

    /// The largest error of any channel relative to its largest magnitude in `reference`.
    fn error(&self, reference: &Samples) -> f64 {
        (0..self.columns.len())
            .map(|c| {
                let scale = reference
                    .values
                    .iter()
                    .fold(1e-12f64, |m, r| m.max(r[c].abs()));
                self.values
                    .iter()
                    .zip(&reference.values)
                    .fold(0.0f64, |m, (a, r)| m.max((a[c] - r[c]).abs()))
                    / scale
            })
            .fold(0.0, f64::max)
    }
}

/// One point of the table.
struct Point {
    solver: &'static str,
    rtol: f64,
    error: f64,
    cpu: f64,
    steps: i64,
    rejected: i64,
    rhs: usize,
    jacobians: i64,
    events: usize,
    /// RHS time: rhs × the mean cost of one, s.
    rhs_time: f64,
    /// The solver's own time, CPU − RHS time − sampling (sampling = rows × the mean cost of
    /// one sample), s. The overhead is solver / RHS time; per step it is the solver's cost of
    /// a step, which a driver that saves right-hand sides is not charged for.
    solver_time: f64,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Mean CPU costs of one right-hand side and of one output sample (`channel_values`, as
/// both drivers record), s, at states along the trajectory: a CVODE run (dense, rtol 1e-6)
/// keeps its system, modes included, at 64 output times, and each state is timed warm, one
/// after the other (the caches then hold it, as they hold the one system a driver calls:
/// the lower bound of a call's cost, so the overhead is not flattered). At the initial
/// state alone the car's right-hand side costs less than along the run: its wheels at rest
/// take the cheap branches.
fn unit_costs(case: &Case) -> (f64, f64) {
    const STATES: usize = 64;
    let rows = (case.end / case.interval).round() as usize + 1;
    let stride = rows.div_ceil(STATES).max(1);
    let mut snapshots: Vec<(Dynamics, f64, Vec<f64>)> = vec![];
    let mut row = 0usize;
    cvode::run(
        case.model.clone(),
        case.end,
        case.interval,
        (1e-6, 1e-6 * case.atol_ratio),
        Linear::Dense,
        None,
        &mut |d, t, x| {
            if row.is_multiple_of(stride) {
                snapshots.push((d.clone(), t, x.to_vec()));
            }
            row += 1;
        },
    )
    .unwrap_or_else(|e| panic!("{}: {e}", case.name));
    let mut dx = vec![0.0; snapshots[0].2.len()];
    let mut values = vec![];
    let mut mean = |f: &mut dyn FnMut(&mut Dynamics, f64, &[f64])| {
        let (mut calls, mut time) = (0usize, 0.0);
        for (d, t, x) in snapshots.iter_mut() {
            f(d, *t, x);
            let start = cpu_time();
            while cpu_time() - start < 0.2 / STATES as f64 {
                for _ in 0..10 {
                    f(d, *t, x);
                }
                calls += 10;
            }
            time += cpu_time() - start;
        }
        time / calls as f64
    };
    let rhs = mean(&mut |d, t, x| d.derivative(t, x, &mut dx));
    let sample = mean(&mut |d, t, x| d.channel_values(t, x, &mut values));
    (rhs, sample)
}

fn ours(case: &Case, rtol: f64, repeat: usize) -> (Samples, planar_mech::Statistics, usize, f64) {
    let options = SimulationOptions {
        rtol,
        atol: rtol * case.atol_ratio,
        ..SimulationOptions::new(case.end, case.interval)
    };
    let mut times = vec![];
    let mut last = None;
    for _ in 0..repeat {
        let start = cpu_time();
        let run = simulate(case.model.clone(), &options).unwrap_or_else(|e| panic!("{e}"));
        times.push(cpu_time() - start);
        last = Some(run);
    }
    let run = last.unwrap();
    let samples = Samples::from_run(&case.model, &run, case.end, case.interval);
    let restarts = run.events.len() + run.statistics.restarts;
    (samples, run.statistics.clone(), restarts, median(times))
}

fn sundials(
    case: &Case,
    rtol: f64,
    linear: Linear,
    repeat: usize,
) -> (Samples, cvode::Counts, usize, f64) {
    let mut times = vec![];
    let mut result = None;
    for _ in 0..repeat {
        let mut samples = Samples::new(&case.model);
        let mut row = vec![];
        let pattern = (linear == Linear::Klu).then(|| {
            let mut d = Dynamics::new(case.model.clone());
            let mut x = d.initial_state();
            d.update_modes(0.0, &mut x);
            let shaken: Vec<f64> = x.iter().map(|v| v * 1.001 + 1e-6).collect();
            Pattern::probe(&mut d, 1e-3, &[x, shaken])
        });
        let start = cpu_time();
        let counts = cvode::run(
            case.model.clone(),
            case.end,
            case.interval,
            (rtol, rtol * case.atol_ratio),
            linear,
            pattern,
            &mut |d, t, x| {
                d.channel_values(t, x, &mut row);
                samples
                    .values
                    .push(samples.columns.iter().map(|&c| row[c]).collect());
            },
        )
        .unwrap_or_else(|e| panic!("{}: {e}", case.name));
        times.push(cpu_time() - start);
        result = Some((samples, counts));
    }
    let (mut samples, counts) = result.unwrap();
    samples.rows = samples.values.len();
    (samples, counts, counts.restarts, median(times))
}

fn main() {
    let args = Args::parse();
    println!(
        "SUNDIALS {} (vendored by sundials-sys, CMake Release: -O3); thread CPU time, median of {}",
        String::from_utf8_lossy(&sundials_sys::SUNDIALS_VERSION[..5]),
        args.repeat
    );
    for name in &args.cases {
        let mut case = build(name);
        if let Some(end) = args.end_time {
            case.end = case.end.min(end);
        }
        let states = Dynamics::new(case.model.clone()).state_count();
        let (cost, sample_cost) = unit_costs(&case);
        let (reference, ..) = ours(&case, args.reference_rtol, 1);
        println!(
            "\n## {} (reference rtol {:.0e}, {} states, {} guards, {} s, output every {} s; one RHS {:.2} µs, one sample {:.2} µs)\n",
            case.name,
            args.reference_rtol,
            states,
            Dynamics::new(case.model.clone()).guard_count(),
            case.end,
            case.interval,
            cost * 1e6,
            sample_cost * 1e6
        );
        let mut points = vec![];
        for &rtol in &args.rtol {
            let (s, stats, events, cpu) = ours(&case, rtol, args.repeat);
            let rhs_time = stats.rhs_evaluations as f64 * cost;
            let sampling = s.rows as f64 * sample_cost;
            points.push(Point {
                solver: "ours (diffsol BDF)",
                rtol,
                error: s.error(&reference),
                cpu,
                steps: stats.steps as i64,
                rejected: stats.rejected_steps as i64,
                rhs: stats.rhs_evaluations,
                jacobians: stats.jacobian_evaluations as i64,
                events,
                rhs_time,
                solver_time: cpu - rhs_time - sampling,
            });
            let mut solvers = vec![(Linear::Dense, "CVODE dense")];
            if args.klu {
                solvers.push((Linear::Klu, "CVODE KLU"));
            }
            for (linear, label) in solvers {
                let (s, counts, restarts, cpu) = sundials(&case, rtol, linear, args.repeat);
                let rhs_time = counts.rhs as f64 * cost;
                let sampling = s.rows as f64 * sample_cost;
                points.push(Point {
                    solver: label,
                    rtol,
                    error: s.error(&reference),
                    cpu,
                    steps: counts.steps,
                    rejected: counts.rejected,
                    rhs: counts.rhs,
                    jacobians: counts.jacobians,
                    events: restarts,
                    rhs_time,
                    solver_time: cpu - rhs_time - sampling,
                });
            }
        }
        print_table(&points);
    }
}

/// Prints the points and, for each of ours, each CVODE variant's CPU time at the same error
/// (log–log interpolation between its points; outside their range: none) divided by ours.
fn print_table(points: &[Point]) {
    let variants = ["CVODE dense", "CVODE KLU"];
    let curves: Vec<Vec<(f64, f64)>> = variants
        .iter()
        .map(|v| {
            let mut c: Vec<(f64, f64)> = points
                .iter()
                .filter(|p| p.solver == *v)
                .map(|p| (p.error.ln(), p.cpu.ln()))
                .collect();
            c.sort_by(|a, b| a.0.total_cmp(&b.0));
            c
        })
        .collect();
    println!("| solver | rtol | error | CPU ms | steps | rejected | RHS | Jacobians | restarts | overhead | solver µs / step | dense ÷ ours | KLU ÷ ours |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for p in points {
        let ratio = |curve: &Vec<(f64, f64)>| {
            if !p.solver.starts_with("ours") {
                return String::new();
            }
            let e = p.error.ln();
            curve
                .windows(2)
                .find(|w| w[0].0 <= e && e <= w[1].0)
                .map(|w| {
                    let s = (e - w[0].0) / (w[1].0 - w[0].0).max(1e-300);
                    format!("{:.2}", (w[0].1 + s * (w[1].1 - w[0].1)).exp() / p.cpu)
                })
                .unwrap_or_else(|| "–".into())
        };
        println!(
            "| {} | {:.0e} | {:.2e} | {:.1} | {} | {} | {} | {} | {} | {:.2} | {:.2} | {} | {} |",
            p.solver,
            p.rtol,
            p.error,
            p.cpu * 1e3,
            p.steps,
            p.rejected,
            p.rhs,
            p.jacobians,
            p.events,
            p.solver_time / p.rhs_time,
            p.solver_time / p.steps as f64 * 1e6,
            ratio(&curves[0]),
            ratio(&curves[1])
        );
    }
}
