//! Determinism: every shipped model file gives byte-identical CSV results when run twice on
//! one thread and once on two (each run inside a rayon pool of that many threads, as
//! `RAYON_NUM_THREADS` sets the global one). The runs are shortened to at most 0.05 s of
//! simulated time (the figure and rig runs last 2–34 s) to keep the suite fast. The studies,
//! whose cases do run in parallel, are run by `gearsim sweep` with `RAYON_NUM_THREADS=1` and
//! `=2` in `sweep.rs`.

mod common;

use std::path::Path;

use common::model_files;
use gearsim::model::LoadedModel;
use gearsim::source::Source;

/// The CSV bytes of a run of `model` on a pool of `threads` threads.
fn csv(model: &LoadedModel, threads: usize, path: &Path) -> Vec<u8> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let run = pool
        .install(|| model.run())
        .unwrap_or_else(|e| panic!("{e}"));
    run.write_csv(path).unwrap();
    std::fs::read(path).unwrap()
}

#[test]
fn every_shipped_model_reruns_byte_for_byte_on_one_and_two_threads() {
    stribeck_friction::link();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/models");
    let files = model_files(&dir);
    assert!(files.len() >= 30, "{files:?}");
    let out = std::env::temp_dir().join(format!("gearsim-determinism-{}", std::process::id()));
    std::fs::create_dir_all(&out).unwrap();
    for file in &files {
        let source = Source::read(file).unwrap();
        let mut model = LoadedModel::parse(source).unwrap_or_else(|e| panic!("{e}"));
        model.model.simulation.end_time = model.model.simulation.end_time.min(0.05);
        let first = csv(&model, 1, &out.join("first.csv"));
        let second = csv(&model, 1, &out.join("second.csv"));
        let two = csv(&model, 2, &out.join("two.csv"));
        assert!(first.len() > 100, "{}", file.display());
        assert!(first == second, "{}: two runs differ", file.display());
        assert!(
            first == two,
            "{}: one and two threads differ",
            file.display()
        );
    }
}
