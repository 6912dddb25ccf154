//! `gearsim sweep`: the same table for any thread count (also for the shipped studies, in
//! miniature) and for shards run as separate processes and merged; a failing case is recorded and the study finishes; re-running skips
//! finished cases; bad study files are placed errors with exit code 2.

mod common;

use common::{empty_temp_dir, gearsim_on_threads, ok};
use std::path::{Path, PathBuf};
use std::process::Command;

/// A mass on a spring-damper to the housing, released from 0.1 rad.
const OSCILLATOR: &str = r#"{
  "bodies": [{"name": "m", "mass": 0.0, "inertia": 1.0, "parent": "housing",
              "joint": {"joint": "revolute", "offset": [0.0, 0.0]}, "initial_position": [0.1]}],
  "elements": [{"element": "rotational_spring_damper", "name": "k", "a": "housing", "b": "m",
                "stiffness": 400.0, "damping": 2.0}],
  "simulation": {"end_time": 1.0, "output_interval": 1e-3}
}"#;

/// Stiffness × damping, 3 × 3 cases; stiffness −1 makes case 6–8 fail.
const STUDY: &str = r#"{
  "base": "oscillator.json",
  "axes": [
    {"name": "stiffness", "paths": ["/elements/0/stiffness"], "values": {"list": [100.0, 400.0, -1.0]}},
    {"name": "damping", "paths": ["/elements/0/damping"], "values": {"log": {"from": 0.5, "to": 8.0, "count": 3}}}
  ],
  "measures": [
    {"name": "final_angle", "value": {"measure": "final", "channel": "m.phi"}},
    {"name": "rms_speed", "value": {"measure": "rms", "channel": "m.w", "from": 0.1}},
    {"name": "peak", "value": {"measure": "max", "channel": "k.tau"}, "relative": true}
  ],
  "baseline": {"name": "stiff", "set": [{"path": "/elements/0/stiffness", "value": 1000.0}], "axes": ["damping"]},
  "classes": [{"label": "lively", "when": [{"column": "rms_speed", "above": 0.2}]}, {"label": "calm"}],
  "plots": [
    {"plot": "heat_map", "name": "map", "title": "rms speed", "x": ["damping"], "y": "stiffness", "value": "rms_speed"},
    {"plot": "line", "name": "lines", "title": "rms speed", "x": "damping", "y": ["rms_speed"], "series": "stiffness"}
  ]
}"#;

fn setup(name: &str) -> (PathBuf, PathBuf) {
    let dir = empty_temp_dir(name);
    std::fs::write(dir.join("oscillator.json"), OSCILLATOR).unwrap();
    std::fs::write(dir.join("study.json"), STUDY).unwrap();
    (dir.join("study.json"), dir)
}

/// The table without its wall-time column (the one column that varies between runs).
fn table(dir: &Path) -> String {
    let text = std::fs::read_to_string(dir.join("table.csv")).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let wall = header.iter().position(|c| *c == "wall_time").unwrap();
    text.lines()
        .map(|l| {
            l.split(',')
                .enumerate()
                .filter(|(i, _)| *i != wall)
                .map(|(_, c)| c)
                .collect::<Vec<_>>()
                .join(",")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_table_is_the_same_for_any_thread_count_and_failures_are_recorded() {
    let (study, dir) = setup("threads");
    let (one, two) = (dir.join("one"), dir.join("two"));
    let report = ok(&gearsim_on_threads(
        &[
            "sweep",
            study.to_str().unwrap(),
            "--out",
            one.to_str().unwrap(),
        ],
        Some(1),
    ));
    assert!(
        report.contains("9 of 9 cases (+ 3 of 3 baselines), 3 failed"),
        "{report}"
    );
    ok(&gearsim_on_threads(
        &[
            "sweep",
            study.to_str().unwrap(),
            "--out",
            two.to_str().unwrap(),
        ],
        Some(2),
    ));
    let t = table(&one);
    assert_eq!(t, table(&two));
    let rows: Vec<Vec<&str>> = t.lines().map(|l| l.split(',').collect()).collect();
    assert_eq!(
        rows[0],
        [
            "case",
            "stiffness",
            "damping",
            "final_angle",
            "rms_speed",
            "peak",
            "peak_relative",
            "class",
            "status",
            "steps",
            "events",
            "error"
        ]
    );
    assert_eq!(rows.len(), 10);
    // Log-spaced damping: 0.5, 2, 8; the grid's first axis varies slowest.
    assert_eq!((rows[1][1], rows[1][2]), ("100", "0.5"));
    assert_eq!((rows[2][1], rows[2][2]), ("100", "2"));
    assert_eq!((rows[9][1], rows[9][2]), ("-1", "8"));
    for r in &rows[7..] {
        assert_eq!((r[7], r[8]), ("failed", "failed"), "{r:?}");
        assert!(
            r[11].contains("stiffness"),
            "the error names the field: {r:?}"
        );
    }
    for r in &rows[1..7] {
        assert_eq!(r[8], "ok", "{r:?}");
        // The relative peak is the case's over the stiff baseline at the same damping.
        let (peak, relative): (f64, f64) = (r[5].parse().unwrap(), r[6].parse().unwrap());
        assert!(relative > 0.0 && relative < 1.0 && peak > 0.0, "{r:?}");
    }
    // More damping: less motion after 0.1 s; lighter damping is `lively`.
    let rms = |row: usize| rows[row][4].parse::<f64>().unwrap();
    assert!(rms(1) > rms(2) && rms(2) > rms(3));
    assert_eq!(rows[1][7], "lively");
    assert!(one.join("map.png").exists() && one.join("lines.svg").exists());

    // Re-running into the same directory runs nothing and writes the same table.
    let again = ok(&gearsim_on_threads(
        &[
            "sweep",
            study.to_str().unwrap(),
            "--out",
            one.to_str().unwrap(),
        ],
        None,
    ));
    assert!(again.contains("9 of 9 cases"), "{again}");
    assert_eq!(table(&one), t);
}

#[test]
fn shards_run_as_separate_processes_merge_to_the_single_run() {
    let (study, dir) = setup("shards");
    let whole = dir.join("whole");
    ok(&gearsim_on_threads(
        &[
            "sweep",
            study.to_str().unwrap(),
            "--out",
            whole.to_str().unwrap(),
        ],
        None,
    ));
    let shards: Vec<PathBuf> = (0..3).map(|i| dir.join(format!("shard{i}"))).collect();
    let children: Vec<_> = shards
        .iter()
        .enumerate()
        .map(|(i, out)| {
            Command::new(env!("CARGO_BIN_EXE_gearsim"))
                .args([
                    "sweep",
                    study.to_str().unwrap(),
                    "--out",
                    out.to_str().unwrap(),
                ])
                .env("SLURM_ARRAY_TASK_ID", i.to_string())
                .env("SLURM_ARRAY_TASK_COUNT", "3")
                .spawn()
                .unwrap()
        })
        .collect();
    for mut c in children {
        assert!(c.wait().unwrap().success());
    }
    let first = std::fs::read_to_string(shards[0].join("table.csv")).unwrap();
    assert_eq!(
        first.lines().count(),
        1 + 3,
        "shard 0 has cases 0, 3, 6:\n{first}"
    );
    let merged = dir.join("merged");
    let mut args = vec!["sweep", "merge"];
    args.extend(shards.iter().map(|s| s.to_str().unwrap()));
    args.extend(["--out", merged.to_str().unwrap()]);
    ok(&gearsim_on_threads(&args, None));
    assert_eq!(table(&merged), table(&whole));
    assert!(merged.join("map.png").exists());
}

fn bad(study: &str, line: usize, field: &str, message: &str) {
    let (path, _) = setup("bad");
    std::fs::write(&path, study).unwrap();
    let out = path.with_file_name("out");
    let o = gearsim_on_threads(
        &[
            "sweep",
            path.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        None,
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    let prefix = format!("gearsim: {}:{line}:", path.display());
    assert!(err.starts_with(&prefix), "expected {prefix}…, got {err}");
    assert!(
        err.contains(&format!("field `{field}`")) && err.contains(message),
        "{err}"
    );
}

#[test]
fn bad_study_files_name_the_field() {
    bad(
        &STUDY.replace(
            "/elements/0/stiffness\"], \"values\"",
            "/elements/0/stifness\"], \"values\"",
        ),
        4,
        "axes[0].paths[0]",
        "the base model has no field `/elements/0/stifness`",
    );
    bad(
        &STUDY.replace("[100.0, 400.0, -1.0]", "[]"),
        4,
        "axes[0].values",
        "the axis has no values",
    );
    bad(
        &STUDY.replace("\"measure\": \"rms\"", "\"measure\": \"rmss\""),
        9,
        "measures[1].value.measure",
        "unknown variant `rmss`",
    );
    bad(
        &STUDY.replace("\"column\": \"rms_speed\"", "\"column\": \"rms\""),
        13,
        "classes[0].when[0].column",
        "no measure `rms`",
    );
}

#[test]
fn every_shipped_study_gives_the_same_table_on_one_and_two_threads() {
    let studies = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/studies");
    let dir = empty_temp_dir("shipped");
    for entry in std::fs::read_dir(&studies).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        let mut study: serde_json::Value = serde_json::from_str(&text).unwrap();
        // The same study in miniature: two values per axis, 0.1 s runs.
        let base = studies.join(study["base"].as_str().unwrap());
        study["base"] = serde_json::json!(base.canonicalize().unwrap());
        study["quick_end_time"] = serde_json::json!(0.1);
        for axis in study["axes"].as_array_mut().unwrap() {
            let values = axis
                .pointer_mut("/values/list")
                .and_then(|v| v.as_array_mut());
            values.expect("an axis of listed values").truncate(2);
            if let Some(labels) = axis.get_mut("labels").and_then(|v| v.as_array_mut()) {
                labels.truncate(2);
            }
        }
        let name = path.file_name().unwrap();
        let file = dir.join(name);
        std::fs::write(&file, study.to_string()).unwrap();
        let out = |n: usize| dir.join(format!("{}-{n}", name.to_string_lossy()));
        for n in [1, 2] {
            let args = ["sweep", file.to_str().unwrap(), "--quick", "--out"];
            let target = out(n);
            let mut args = args.to_vec();
            args.push(target.to_str().unwrap());
            ok(&gearsim_on_threads(&args, Some(n)));
        }
        assert_eq!(table(&out(1)), table(&out(2)), "{}", path.display());
    }
}
