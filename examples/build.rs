//! Decides at build time whether the reference-trajectory tests run: they need the published
//! Modelica results (`$GEAR_REFERENCE_DIR`, else `../shared/reference` beside the workspace).
//! Where the folder is found — or `GEAR_REQUIRE_REFERENCE=1` demands it (CI) — the cfg
//! `gear_reference` is set and the tests run (and fail if it is missing); otherwise they are
//! marked ignored, so `cargo test` reports them as ignored, not as passed.

use std::path::PathBuf;

fn main() {
    println!("cargo::rustc-check-cfg=cfg(gear_reference)");
    println!("cargo::rerun-if-env-changed=GEAR_REFERENCE_DIR");
    println!("cargo::rerun-if-env-changed=GEAR_REQUIRE_REFERENCE");
    let dir = std::env::var_os("GEAR_REFERENCE_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").unwrap_or_default())
                .join("../../shared/reference")
        });
    println!("cargo::rerun-if-changed={}", dir.display());
    let required = std::env::var("GEAR_REQUIRE_REFERENCE").is_ok_and(|v| v == "1");
    if dir.is_dir() || required {
        println!("cargo::rustc-cfg=gear_reference");
    }
}
