//! Results carry their provenance: the CSV's sidecar and the MAT file's `provenance` matrix
//! hold the fully resolved model, the crate versions, the options and the statistics;
//! re-running the embedded model gives the same result bit for bit. `channels`, `model` and
//! `plot` read results back; a failed run (a failed simulation or a bad file) leaves no stale
//! result, and a run killed while it writes a CSV or a MAT file leaves the complete previous
//! result or none.

mod common;

use std::os::unix::process::ExitStatusExt;
use std::path::Path;
use std::process::Command;

use common::{examples_model, gearsim, ok, temp_dir};
use gearsim::result::{read_result, Provenance};

#[test]
fn rerunning_the_embedded_model_reproduces_the_result_bit_for_bit() {
    let dir = temp_dir("round_trip");
    let model = examples_model("two_stage_planetary.toml");
    let first = dir.join("first");
    ok(&gearsim(&[
        "run",
        model.to_str().unwrap(),
        "--out",
        first.to_str().unwrap(),
    ]));
    let csv = first.join("two_stage_planetary.csv");
    let record: Provenance = serde_json::from_str(
        &std::fs::read_to_string(first.join("two_stage_planetary.provenance.json")).unwrap(),
    )
    .unwrap();
    assert!(
        record.producer.starts_with("gearsim "),
        "{}",
        record.producer
    );
    for krate in [
        "geardyn-core",
        "geardyn-planar",
        "geardyn-vehicle",
        "gearsim",
    ] {
        assert!(record.crates.contains_key(krate), "{:?}", record.crates);
    }
    // Defaults written out: every solver option, the mesh's default forcing law.
    let s = &record.model.simulation;
    assert!(s.method.is_some() && s.max_steps.is_some() && s.chatter_window.is_some());
    assert_eq!(record.rows, read_result(&csv).unwrap().time.len());
    assert!(record.statistics.steps > 0 && record.events > 0);

    // `gearsim model RESULT` prints the embedded model; running it gives the same CSV.
    let text = ok(&gearsim(&["model", csv.to_str().unwrap()]));
    let again = dir.join("two_stage_planetary.json");
    std::fs::write(&again, text).unwrap();
    let second = dir.join("second");
    ok(&gearsim(&[
        "run",
        again.to_str().unwrap(),
        "--out",
        second.to_str().unwrap(),
    ]));
    let (a, b) = (
        std::fs::read(&csv).unwrap(),
        std::fs::read(second.join("two_stage_planetary.csv")).unwrap(),
    );
    assert!(a == b, "the rerun differs from the original result");
}

#[test]
fn mat_results_hold_the_provenance() {
    let dir = temp_dir("mat");
    let model = examples_model("backlash.json");
    ok(&gearsim(&[
        "run",
        model.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
        "--format",
        "mat",
    ]));
    let bytes = std::fs::read(dir.join("backlash.mat")).unwrap();
    let text = String::from_utf8_lossy(&bytes);
    let start = text.find("{\n  \"producer\"").expect("a provenance matrix");
    let end = text[start..].find("\n}").unwrap() + start + 2;
    let record: Provenance = serde_json::from_str(&text[start..end]).unwrap();
    assert_eq!(record.model.elements.len(), 2);
    assert!(!dir.join("backlash.provenance.json").exists());
}

#[test]
fn channels_and_plot_read_a_result() {
    let dir = temp_dir("inspect");
    let model = examples_model("backlash.json");
    ok(&gearsim(&[
        "run",
        model.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]));
    let csv = dir.join("backlash.csv");
    let listing = ok(&gearsim(&["channels", csv.to_str().unwrap()]));
    assert!(
        listing.contains("springDamper.phi_rel [rad]\n"),
        "{listing}"
    );
    assert!(listing.contains("4 channels, "), "{listing}");
    let fig = dir.join("fig.png");
    ok(&gearsim(&[
        "plot",
        csv.to_str().unwrap(),
        "--channels",
        "springDamper.phi_rel,elastoBacklash.phi_rel,springDamper.w_rel",
        "--from",
        "0.1",
        "--to",
        "0.5",
        "--out",
        fig.to_str().unwrap(),
    ]));
    assert!(std::fs::metadata(&fig).unwrap().len() > 10_000);
    assert!(std::fs::metadata(dir.join("fig.svg")).unwrap().len() > 1_000);
    let o = gearsim(&[
        "plot",
        csv.to_str().unwrap(),
        "--channels",
        "nothing",
        "--out",
        fig.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("no channel `nothing`"));
}

#[test]
fn a_failed_run_removes_the_stale_result() {
    let dir = temp_dir("stale");
    let model = dir.join("spin.json");
    let write = |max_steps: usize| {
        std::fs::write(
            &model,
            format!(
                r#"{{"bodies": [{{"name": "s", "mass": 0.0, "inertia": 1.0, "parent": "housing",
                   "joint": {{"joint": "revolute", "offset": [0.0, 0.0]}}}}],
                 "elements": [{{"element": "rotational_spring_damper", "name": "k", "a": "housing",
                   "b": "s", "stiffness": 1e6, "damping": 1.0}}],
                 "simulation": {{"end_time": 1.0, "max_steps": {max_steps}}}}}"#
            ),
        )
        .unwrap()
    };
    write(1_000_000);
    ok(&gearsim(&[
        "run",
        model.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]));
    assert!(dir.join("spin.csv").exists() && dir.join("spin.provenance.json").exists());
    write(5);
    let o = gearsim(&[
        "run",
        model.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(!dir.join("spin.csv").exists() && !dir.join("spin.provenance.json").exists());
    // A file that no longer parses removes the result of its name too.
    write(1_000_000);
    ok(&gearsim(&[
        "run",
        model.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]));
    std::fs::write(&model, "{\"bodies\": [").unwrap();
    let o = gearsim(&[
        "run",
        model.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!dir.join("spin.csv").exists() && !dir.join("spin.provenance.json").exists());
}

/// Runs `gearsim run` of a 10 MB result in `format` to completion once, then starts it again
/// and kills it (SIGKILL) `delays.len()` times, each time that long after its temporary file
/// appeared, i.e. while it writes: under the final name there must be the complete previous
/// result, or none — never a part (or, where the run finished before the kill, the complete
/// new one). Returns how many kills caught the run writing.
fn kill_while_writing(format: &str, delays_ms: &[u64]) -> usize {
    let dir = temp_dir(&format!("killed-{format}"));
    let model = dir.join("long.json");
    // 200 001 rows of a shaft on a spring: a result of about 10 MB, written for tens of ms.
    std::fs::write(
        &model,
        r#"{"bodies": [{"name": "s", "mass": 0.0, "inertia": 1.0, "parent": "housing",
             "joint": {"joint": "revolute", "offset": [0.0, 0.0]}, "initial_speed": [1.0]}],
           "elements": [{"element": "rotational_spring_damper", "name": "k", "a": "housing",
             "b": "s", "stiffness": 10.0, "damping": 0.1}],
           "simulation": {"end_time": 20.0, "output_interval": 1e-4}}"#,
    )
    .unwrap();
    let args = [
        "run",
        model.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
        "--format",
        format,
    ];
    ok(&gearsim(&args));
    let result = dir.join(format!("long.{format}"));
    let side = dir.join("long.provenance.json");
    let mut previous = std::fs::read(&result).unwrap();
    let mut previous_side = std::fs::read(&side).ok();
    assert!(previous.len() > 5_000_000, "{}", previous.len());
    let temporary = |dir: &Path| {
        std::fs::read_dir(dir)
            .unwrap()
            .any(|e| e.unwrap().file_name().to_string_lossy().ends_with(".tmp"))
    };
    let mut killed_while_writing = 0;
    for &delay in delays_ms {
        let mut child = Command::new(env!("CARGO_BIN_EXE_gearsim"))
            .args(args)
            .stdout(std::process::Stdio::null())
            .spawn()
            .unwrap();
        while !temporary(&dir) && child.try_wait().unwrap().is_none() {
            std::thread::yield_now();
        }
        std::thread::sleep(std::time::Duration::from_millis(delay));
        let writing = child.try_wait().unwrap().is_none() && temporary(&dir);
        child.kill().unwrap();
        let status = child.wait().unwrap();
        if status.success() {
            // It finished before the kill: the complete new result — the same CSV bytes, a MAT
            // file of the same size to within its embedded provenance's new wall time.
            let new = std::fs::read(&result).unwrap();
            match format {
                "csv" => assert!(new == previous),
                _ => assert!(new.len().abs_diff(previous.len()) < 64, "{}", new.len()),
            }
            previous = new;
            previous_side = std::fs::read(&side).ok();
            continue;
        }
        assert_eq!(status.signal(), Some(9), "{status:?}");
        killed_while_writing += usize::from(writing);
        // The previous result, none, or — killed after its rename, before it exited — the
        // complete new one (a MAT file differs from the previous only by the wall time in its
        // embedded provenance); never a torn one.
        match std::fs::read(&result) {
            Ok(now) if now == previous => {}
            Ok(now) => {
                assert!(
                    format == "mat" && complete_like(&now, &previous),
                    "{format}: a torn result ({} bytes, the previous {})",
                    now.len(),
                    previous.len()
                );
                previous = now;
            }
            Err(e) => assert_eq!(e.kind(), std::io::ErrorKind::NotFound),
        }
        // A CSV's provenance is the previous one, none, or a complete new one.
        if let Ok(now) = std::fs::read(&side) {
            if Some(&now) != previous_side.as_ref() {
                serde_json::from_slice::<serde_json::Value>(&now)
                    .unwrap_or_else(|e| panic!("{format}: a torn sidecar: {e}"));
                previous_side = Some(now);
            }
        }
        for e in std::fs::read_dir(&dir).unwrap() {
            let name = e.unwrap().file_name();
            if name.to_string_lossy().ends_with(".tmp") {
                std::fs::remove_file(dir.join(name)).unwrap();
            }
        }
    }
    killed_while_writing
}

/// A MAT result as long as `previous` to within its provenance's new wall time and with the
/// same bytes before its provenance matrix (header, names, data): the complete result of the
/// same run. The provenance matrix starts with a 20-byte MAT v4 header (type, rows, columns,
/// imaginary flag, name length) whose column count is the text's length, so it is left out.
fn complete_like(now: &[u8], previous: &[u8]) -> bool {
    const MATRIX_HEADER: usize = 20;
    let marker = b"provenance\0";
    let Some(name) = previous.windows(marker.len()).rposition(|w| w == marker) else {
        return false;
    };
    let data = name.saturating_sub(MATRIX_HEADER);
    now.len().abs_diff(previous.len()) < 64 && now.len() > name && now[..data] == previous[..data]
}

#[test]
fn a_run_killed_while_writing_leaves_the_previous_result_whole() {
    let delays = [0, 0, 1, 2, 5, 10, 20];
    for format in ["csv", "mat"] {
        let caught = kill_while_writing(format, &delays);
        println!(
            "{format}: {caught} of {} kills caught the run writing",
            delays.len()
        );
        assert!(caught > 0, "{format}: no run was caught writing");
    }
}
