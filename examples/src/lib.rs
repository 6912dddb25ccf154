//! # examples
//!
//! Runnable examples: each reproduces a published reference model or a figure of
//! van der Linden & Tobolář (2015) from the library's parts. Every example binary takes
//! `--out DIR` (default `out/`) and `--quick`, writes `DIR/<example>.csv` and prints solver
//! statistics; the models are model files run by the `gearsim` library (`docs/scenarios.md`).
#![deny(missing_docs)]

pub mod cli;
pub mod figures;
pub mod model_files;
pub mod models;
pub mod reference;
pub mod registry;

// Name the law crates once so their registrations (typetag, catalogue) are linked.
use gear_elasticity as _;
use gear_forcing as _;
use gear_friction as _;
