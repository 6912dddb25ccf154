//! A model file (JSON, or TOML when the first byte is odd) through parse, resolve and build:
//! no input may panic (`gearsim::fuzz::model_file`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    stribeck_friction::link();
    gearsim::fuzz::model_file(data);
});
