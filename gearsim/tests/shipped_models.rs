//! Every shipped model file (`examples/models/**/*.json|toml`) parses and builds, and its
//! resolved form (defaults written out) parses and builds to the same channels.

mod common;

use std::path::Path;

use common::model_files;
use gearsim::model::LoadedModel;
use gearsim::source::Format;

#[test]
fn every_shipped_model_file_builds_and_resolves() {
    // Some files use the plugin law of the example plugin crate.
    stribeck_friction::link();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/models");
    let files = model_files(&dir);
    assert!(files.len() >= 12, "{files:?}");
    for file in &files {
        let loaded = LoadedModel::read(file).unwrap_or_else(|e| panic!("{e}"));
        let model = loaded.build().unwrap_or_else(|e| panic!("{e}"));
        let resolved = serde_json::to_string_pretty(&loaded.resolved().unwrap()).unwrap();
        let again = LoadedModel::from_text("resolved.json", &resolved, Format::Json)
            .and_then(|m| m.build())
            .unwrap_or_else(|e| panic!("{}: the resolved model: {e}", file.display()));
        assert_eq!(model.channels(), again.channels(), "{}", file.display());
        println!("{}: {} channels", file.display(), model.channels().len());
    }
}
