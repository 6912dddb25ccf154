//! Any catalogued law with arbitrary parameters and finite inputs: finite values or a
//! validation error (`gearsim::fuzz::law_evaluation`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    stribeck_friction::link();
    if let Err(e) = gearsim::fuzz::law_evaluation(data) {
        panic!("{e}");
    }
});
