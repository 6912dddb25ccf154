//! The example registry and the example binaries agree: every registered example has its
//! binary `src/bin/<name>.rs` and every binary but the runner is a registered example.

use std::path::Path;

use examples::registry::{example, EXAMPLES};

#[test]
fn every_example_has_its_binary_and_every_binary_its_example() {
    let bin = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/bin");
    for (name, _) in EXAMPLES {
        assert!(
            bin.join(format!("{name}.rs")).is_file(),
            "no binary for `{name}`"
        );
    }
    for entry in std::fs::read_dir(&bin).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_stem().unwrap().to_str().unwrap().to_string();
        if name != "paper-figures" {
            assert!(
                example(&name).is_some(),
                "binary `{name}` is not in the registry"
            );
        }
    }
    let mut names: Vec<&str> = EXAMPLES.iter().map(|(n, _)| *n).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), EXAMPLES.len(), "a name is registered twice");
}
