//! The hostile-file corpus as a regression test (issue 20): one single-field mutation of a
//! shipped model file per class of failure once found — runaway memory, runs only
//! `max_steps` stopped, the tiny-backlash cliff, breakpoints at the time resolution, silent
//! acceptance — each with its exit code, a fragment of its message and a time limit: an error
//! within 1 s naming the field, a run within 10 s; special and oversized files refused unread
//! within 1 s; `--wall-limit` stopping a long run.

mod common;

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use common::{examples_model, gearsim, temp_dir};
use serde_json::{json, Value};

fn shipped(name: &str) -> Value {
    let path = examples_model(name);
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// One hostile file: a shipped model with the value at a JSON pointer replaced.
struct Case {
    name: &'static str,
    base: &'static str,
    pointer: String,
    value: Value,
    /// Expected exit code.
    code: i32,
    /// Fragments the error message must contain (none for a run that succeeds).
    fragments: &'static [&'static str],
}

const CAR: &str = "tvd_car_fixed_eta.json";
const DIN: &str = "tvd_car_din3990_state_machine.json";
const PAIR: &str = "spur_pair_coulomb.json";
const CONFIG: &str = "/components/0/run/configuration";

fn cases() -> Vec<Case> {
    let case = |name, base, pointer: &str, value, code, fragments| Case {
        name,
        base,
        pointer: pointer.to_string(),
        value,
        code,
        fragments,
    };
    let at = |field: &str| format!("{CONFIG}{field}");
    vec![
        // Runaway memory: the output grid, the simulated time.
        case(
            "grid",
            PAIR,
            "/simulation/output_interval",
            json!(1e-12),
            2,
            &["field `simulation.output_interval`", "exceeds the budget"],
        ),
        case(
            "end_time_1e9",
            PAIR,
            "/simulation/end_time",
            json!(1e9),
            2,
            &["field `simulation.end_time`", "at most 1e5 s"],
        ),
        // Runs that only `max_steps` stopped.
        case(
            "end_time_1e6",
            PAIR,
            "/simulation/end_time",
            json!(1e6),
            2,
            &["field `simulation.end_time`", "at most 1e5 s"],
        ),
        case(
            "damping_2e19",
            CAR,
            &at("/stiffness/damping_per_width"),
            json!(2e19),
            2,
            &["`damping_per_width` = 2e19", "N·s/m²"],
        ),
        case(
            "reference_speed",
            CAR,
            &at("/friction/reference_speed"),
            json!(5e-324),
            2,
            &["`reference_speed` = 5e-324", "m/s"],
        ),
        case(
            "minimum_sum_velocity",
            DIN,
            &at("/friction/minimum_sum_velocity"),
            json!(5e-324),
            2,
            &["`minimum_sum_velocity` = 5e-324", "m/s"],
        ),
        case(
            "motor_torque",
            CAR,
            "/components/0/run/main_motor/height",
            json!(1e12),
            2,
            &["`main_motor.reference.height` = 1000000000000", "N·m"],
        ),
        case(
            "sine_frequency",
            CAR,
            "/components/0/run/diff_motor/terms/3/frequency",
            json!(1e12),
            2,
            &["frequency` = 1000000000000", "Hz"],
        ),
        // The tiny-backlash cliff: below the resolution the mesh is backlash-free.
        case(
            "backlash_tiny",
            CAR,
            &at("/backlash"),
            json!(5e-324),
            0,
            &[],
        ),
        case("backlash_1nm", CAR, &at("/backlash"), json!(1e-9), 0, &[]),
        // The DIN 3990 car under the stick-slip machine, backlash-free: its unloaded
        // superimposing-gear meshes sit at δ ≈ 0 of the nonlinear law (once 30–130 s).
        case("din_backlash_0", DIN, &at("/backlash"), json!(0.0), 0, &[]),
        case(
            "din_backlash_1nm",
            DIN,
            &at("/backlash"),
            json!(1e-9),
            0,
            &[],
        ),
        // Breakpoints at the time resolution.
        case(
            "breakpoint_1e-20",
            PAIR,
            "/elements/1/torque",
            json!({"signal": "step", "height": 1.0, "offset": 5.0, "start_time": 1e-20}),
            0,
            &[],
        ),
        case(
            "breakpoint_5e-324",
            PAIR,
            "/elements/1/torque",
            json!({"signal": "step", "height": 1.0, "offset": 5.0, "start_time": 5e-324}),
            0,
            &[],
        ),
        // Silent acceptance: lists for objects, indices beyond the model, degenerate values.
        case(
            "simulation_list",
            PAIR,
            "/simulation",
            json!([0.1]),
            2,
            &["field `simulation`", "as an object"],
        ),
        case(
            "gears_list",
            CAR,
            "/components/0/drive",
            json!({"spur_train": {"gears": [0.002, 0.3490658503988659, 0.015]}}),
            2,
            &[
                "field `components[0].drive.spur_train.gears`",
                "as an object",
            ],
        ),
        case(
            "signal_list",
            PAIR,
            "/elements/1/torque",
            json!(["constant", 10.0]),
            2,
            &["internally tagged enum", "as an object"],
        ),
        case(
            "damaged_tooth",
            PAIR,
            "/elements/0/stiffness",
            json!({"law": "damaged_tooth", "healthy": {"law": "linear",
                    "stiffness_per_width": 2e10, "damping_per_width": 2e7},
                    "wheel": "a", "tooth": 999, "factor": 0.6}),
            2,
            &["field `elements[0]", "`tooth` = 999", "number of teeth"],
        ),
        case(
            "face_width",
            PAIR,
            "/elements/0/wheel_a/face_width",
            json!(5e-324),
            2,
            &[
                "field `elements[0].wheel_a`",
                "`wheel_a.face_width` = 5e-324",
                "modules",
            ],
        ),
        case(
            "stiffness_0",
            PAIR,
            "/elements/0/stiffness/stiffness_per_width",
            json!(0.0),
            2,
            &["`stiffness_per_width` = 0", "N/m²"],
        ),
        case(
            "rtol_1",
            PAIR,
            "/simulation/rtol",
            json!(1.0),
            2,
            &["field `simulation.rtol`", "in [1e-13, 0.1]"],
        ),
    ]
}

#[test]
fn every_class_of_hostile_file_fails_fast_or_runs_in_time() {
    let dir = temp_dir("corpus");
    let mut failures = vec![];
    for c in cases() {
        let mut model = shipped(c.base);
        let (parent, key) = c.pointer.rsplit_once('/').unwrap();
        match model.pointer_mut(parent).unwrap() {
            Value::Object(fields) => {
                fields.insert(key.to_string(), c.value.clone());
            }
            Value::Array(items) => items[key.parse::<usize>().unwrap()] = c.value.clone(),
            _ => panic!("{}: {parent} holds no fields", c.name),
        }
        let path = dir.join(format!("{}.json", c.name));
        std::fs::write(&path, serde_json::to_string_pretty(&model).unwrap()).unwrap();
        let started = Instant::now();
        let o = gearsim(&[
            "run",
            path.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ]);
        let wall = started.elapsed().as_secs_f64();
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        let limit = if c.code == 0 { 10.0 } else { 1.0 };
        let located = c.code != 2 || err.starts_with(&format!("gearsim: {}:", path.display()));
        let fragments = c.fragments.iter().all(|f| err.contains(f));
        println!("{}: exit {:?} in {wall:.3} s", c.name, o.status.code());
        if o.status.code() != Some(c.code) || !located || !fragments || wall > limit {
            failures.push(format!(
                "{}: exit {:?} (expected {}) in {wall:.2} s (limit {limit} s): {err}",
                c.name,
                o.status.code(),
                c.code
            ));
        }
        assert!(!err.contains("panicked"), "{}: {err}", c.name);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn special_and_oversized_files_are_refused_unread_within_a_second() {
    let dir = temp_dir("special");
    let path = |name: &str| {
        let p = dir.join(name);
        let _ = std::fs::remove_file(&p);
        p
    };
    // A device that never ends, with a model's extension (it took 2 GB before failing).
    let zero = path("zero.json");
    std::os::unix::fs::symlink("/dev/zero", &zero).unwrap();
    // A pipe no one writes to (it blocked forever), as a model and as a study.
    let fifo = path("fifo.json");
    let study = path("study-fifo.json");
    for f in [&fifo, &study] {
        assert!(Command::new("mkfifo").arg(f).status().unwrap().success());
    }
    // A folder and a file one byte over the limit.
    let folder = dir.join("folder.json");
    std::fs::create_dir_all(&folder).unwrap();
    let big = path("big.json");
    std::fs::write(
        &big,
        vec![b' '; (gearsim::source::MAX_FILE_SIZE + 1) as usize],
    )
    .unwrap();
    let cases: [(&str, &Path, &str); 5] = [
        ("run", &zero, "not a regular file"),
        ("run", &fifo, "not a regular file"),
        ("sweep", &study, "not a regular file"),
        ("run", &folder, "not a regular file"),
        ("run", &big, "larger than the limit of 16 MiB"),
    ];
    for (command, file, fragment) in cases {
        let started = Instant::now();
        let o = gearsim(&[
            command,
            file.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ]);
        let wall = started.elapsed().as_secs_f64();
        let err = String::from_utf8_lossy(&o.stderr);
        println!(
            "{command} {}: exit {:?} in {wall:.3} s",
            file.display(),
            o.status.code()
        );
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(
            err.contains(&file.display().to_string()) && err.contains(fragment),
            "{err}"
        );
        assert!(wall < 1.0, "{}: {wall} s", file.display());
    }
}

#[test]
fn the_wall_clock_limit_stops_a_long_run_and_leaves_no_result() {
    let dir = temp_dir("wall");
    let mut model = shipped(DIN);
    model["simulation"]["end_time"] = json!(20.0);
    let path = dir.join("long.json");
    std::fs::write(&path, model.to_string()).unwrap();
    let started = Instant::now();
    let o = gearsim(&[
        "run",
        path.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
        "--wall-limit",
        "0.5",
    ]);
    let wall = started.elapsed().as_secs_f64();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("wall-clock limit of 0.5 s"), "{err}");
    assert!(wall < 3.0, "{wall} s");
    assert!(!dir.join("long.csv").exists());
    let o = gearsim(&["run", path.to_str().unwrap(), "--wall-limit=-1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("no wall-clock limit"));
}

/// One progress line `gearsim: NAME: t = T s of END s (P %), W s wall` as (T, END, P, W).
fn progress_line(line: &str, name: &str) -> Option<(f64, f64, f64, f64)> {
    let rest = line.strip_prefix(&format!("gearsim: {name}: t = "))?;
    let (t, rest) = rest.split_once(" s of ")?;
    let (end, rest) = rest.split_once(" s (")?;
    let (percent, rest) = rest.split_once(" %), ")?;
    let wall = rest.strip_suffix(" s wall")?;
    Some((
        t.parse().ok()?,
        end.parse().ok()?,
        percent.parse().ok()?,
        wall.parse().ok()?,
    ))
}

#[test]
fn progress_lines_report_the_time_reached_at_the_set_interval() {
    let dir = temp_dir("progress");
    let mut model = shipped(DIN);
    model["simulation"]["end_time"] = json!(0.5);
    let path = dir.join("progress.json");
    std::fs::write(&path, model.to_string()).unwrap();
    let (file, out) = (path.to_str().unwrap(), dir.to_str().unwrap());
    // stderr is a pipe, no terminal: lines, no bar.
    let started = Instant::now();
    let o = gearsim(&["run", file, "--out", out, "--progress-interval", "0.05"]);
    let wall = started.elapsed().as_secs_f64();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{err}");
    let lines: Vec<_> = err
        .lines()
        .map(|l| progress_line(l, "progress").unwrap_or_else(|| panic!("not progress: {l}")))
        .collect();
    println!("{} progress lines in {wall:.2} s:\n{err}", lines.len());
    assert!(lines.len() >= 2, "{err}");
    let mut previous = (0.0, 0.0);
    for &(t, end, percent, line_wall) in &lines {
        // The simulated time reached never falls and stays within the run, the share is
        // t / end, the wall time since the start rises by at least the interval (printed
        // to 1 ms) and stays within the run's.
        assert_eq!(end, 0.5);
        assert!(t >= previous.0 && t <= end, "{t} after {}", previous.0);
        assert!(
            (percent - 100.0 * t / end).abs() <= 0.05 + 1e-9,
            "{percent} at {t}"
        );
        assert!(
            line_wall - previous.1 >= 0.05 - 1e-3,
            "{line_wall} after {}",
            previous.1
        );
        assert!(line_wall <= wall, "{line_wall} > {wall}");
        previous = (t, line_wall);
    }
    // The default interval (10 s) prints nothing in a run this short; a bad interval is
    // refused.
    let started = Instant::now();
    let o = gearsim(&["run", file, "--out", out]);
    assert_eq!(o.status.code(), Some(0));
    if started.elapsed().as_secs_f64() < 10.0 {
        assert!(
            o.stderr.is_empty(),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    for bad in ["0", "-1", "inf", "1e300"] {
        let o = gearsim(&["run", file, &format!("--progress-interval={bad}")]);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains("no progress interval"),
            "{bad}"
        );
    }
}
