//! Determinism: every shipped model file, run twice, gives byte-identical CSV results (the
//! figure and rig runs shortened to 0.2 s to keep the suite fast). The thread-count
//! independence of studies (`RAYON_NUM_THREADS=1` against `=2`) is
//! `sweep.rs::the_table_is_the_same_for_any_thread_count_and_failures_are_recorded`.

use std::path::{Path, PathBuf};

use gearsim::model::LoadedModel;
use gearsim::source::{Format, Source};

fn model_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            model_files(&path, out);
        } else if Format::of(&path).is_some() {
            out.push(path);
        }
    }
}

/// The CSV bytes of a run of `model`.
fn csv(model: &LoadedModel, path: &Path) -> Vec<u8> {
    let run = model.run().unwrap_or_else(|e| panic!("{e}"));
    run.write_csv(path).unwrap();
    std::fs::read(path).unwrap()
}

#[test]
fn every_shipped_model_reruns_byte_for_byte() {
    stribeck_friction::link();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/models");
    let mut files = vec![];
    model_files(&dir, &mut files);
    files.sort();
    let out = std::env::temp_dir().join(format!("gearsim-determinism-{}", std::process::id()));
    std::fs::create_dir_all(&out).unwrap();
    for file in &files {
        let source = Source::read(file).unwrap();
        let mut model = LoadedModel::parse(source).unwrap_or_else(|e| panic!("{e}"));
        model.model.simulation.end_time = model.model.simulation.end_time.min(0.2);
        let first = csv(&model, &out.join("first.csv"));
        let second = csv(&model, &out.join("second.csv"));
        assert!(first.len() > 100, "{}", file.display());
        assert!(first == second, "{}: two runs differ", file.display());
    }
}
