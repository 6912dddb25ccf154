//! The inputs the fuzz targets found (`fuzz/regressions/<target>/`, docs/reliability.md),
//! replayed through the same harness: none may panic, and no law may return a non-finite
//! value. The shipped model files go through the model-file harness too.

use std::path::Path;

fn inputs(target: &str) -> Vec<Vec<u8>> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../fuzz/regressions")
        .join(target);
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return vec![];
    };
    let mut files: Vec<_> = entries.map(|e| e.unwrap().path()).collect();
    files.sort();
    files.iter().map(|f| std::fs::read(f).unwrap()).collect()
}

#[test]
fn model_file_inputs_never_panic() {
    stribeck_friction::link();
    let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/models");
    let mut cases = inputs("model_file");
    for name in ["spur_pair_coulomb.json", "tvd_car_fixed_eta.json"] {
        let mut seed = vec![0];
        seed.extend(std::fs::read(models.join(name)).unwrap());
        cases.push(seed);
    }
    let mut toml = vec![1];
    toml.extend(std::fs::read(models.join("two_stage_planetary.toml")).unwrap());
    cases.push(toml);
    for data in &cases {
        gearsim::fuzz::model_file(data);
    }
}

#[test]
fn law_evaluation_inputs_give_finite_values() {
    stribeck_friction::link();
    let mut cases = inputs("law_evaluation");
    // Every kind and catalogue index once, with default parameters and mid-range inputs.
    for kind in 0..3u8 {
        for index in 0..16u8 {
            let mut data = vec![kind, index, index];
            data.extend([0u8; 16]);
            data.extend([0x80u8; 32]);
            cases.push(data);
        }
    }
    for data in &cases {
        if let Err(e) = gearsim::fuzz::law_evaluation(data) {
            panic!("{data:?}: {e}");
        }
    }
}
