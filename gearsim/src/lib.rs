//! # gearsim
//!
//! Models from files: any topology of the gear-dynamics crates — bodies on a kinematic tree,
//! gear meshes with their three laws by catalogue name, gear sets, bearing friction,
//! spring-dampers, elasto-backlash couplings, motors, loads, tyres, and composite components
//! (the torque vectoring drive, the planar vehicle, the paper's car) — described in JSON or
//! TOML without Rust ([`model`]), built with errors that name the file, line, column and field
//! ([`source`]), run, and written with their provenance ([`result`]). The `gearsim` command
//! ([`cli`]) is a thin layer over this library; sweeps, Python bindings and FMU export use
//! the same API.
//!
//! ```
//! use gearsim::model::LoadedModel;
//! use gearsim::source::Format;
//!
//! let text = r#"{
//!   "bodies": [{"name": "shaft", "mass": 0.0, "inertia": 2.0, "parent": "housing",
//!               "joint": {"joint": "revolute", "offset": [0.0, 0.0]}}],
//!   "elements": [{"element": "applied_torque", "name": "drive", "body": "shaft",
//!                 "torque": {"signal": "constant", "value": 4.0}}],
//!   "simulation": {"end_time": 1.0}
//! }"#;
//! let run = LoadedModel::from_text("spin.json", text, Format::Json)?.run()?;
//! // ω = (τ / J) t = 2 rad/s after 1 s.
//! assert!((run.last("shaft.w").unwrap() - 2.0).abs() < 1e-6);
//! # Ok::<(), gearsim::GearsimError>(())
//! ```
#![deny(missing_docs)]

pub mod analysis;
pub mod catalogue;
pub mod cli;
pub mod error;
pub mod fmu;
pub mod fuzz;
pub mod model;
pub mod plot;
pub mod result;
pub mod source;
pub mod study;

pub use error::{FileError, GearsimError};

// Name the law crates once so their registrations (typetag, catalogue) are linked into every
// program that uses gearsim.
use gear_elasticity as _;
use gear_forcing as _;
use gear_friction as _;
