//! # gearsim-fmu
//!
//! The binary inside every FMU `gearsim fmu` writes (docs/fmu.md): the FMI 2.0 Co-Simulation
//! C functions ([`exports`]) over an [`instance::Instance`], which reads the model file from
//! the FMU's `resources/`, resolves the same variables as the model description
//! ([`gearsim::fmu::Interface`]) and steps the hybrid engine
//! ([`planar_mech::OperatingPoint::advance`]). No panic crosses the C interface: every
//! exported function catches it and returns `fmi2Fatal`.
//!
//! The C types are those of the FMI 2.0 headers ([`types`]), declared here: `fmi-sys`
//! (rust-fmi) generates them with bindgen for the importing side (docs/decisions.md §24).
#![deny(missing_docs)]

pub mod exports;
pub mod instance;
pub mod logger;
pub mod resource;
pub mod types;
