//! Test support shared by the integration tests.

pub mod mat_reader;
