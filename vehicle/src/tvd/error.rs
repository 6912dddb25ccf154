//! Errors of the torque vectoring drive's parameters.

use gear_core::{GearError, InvalidParameter};
use planar_mech::ModelError;
use thiserror::Error;

/// A drive that cannot be built; every variant names the unit and the field.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TvdError {
    /// A numeric parameter is outside its range (or NaN).
    #[error(transparent)]
    InvalidParameter(#[from] InvalidParameter),
    /// A planet's teeth do not fit between its sun and ring (centre distances differ), or
    /// neighbouring planets overlap.
    #[error("{unit}: planet `{field}` does not fit: {detail}")]
    PlanetDoesNotFit {
        /// The unit (`ravigneaux`, `superimposing`).
        unit: &'static str,
        /// The planet's field.
        field: &'static str,
        /// What is wrong, with the numbers.
        detail: String,
    },
    /// Equally spaced planets cannot be assembled with these teeth counts.
    #[error("{unit}: {planets} planet sets cannot be assembled on the carrier: {detail}")]
    CannotAssemble {
        /// The unit.
        unit: &'static str,
        /// The number of planet sets.
        planets: u32,
        /// The assembly condition that fails.
        detail: String,
    },
    /// Invalid gear data.
    #[error("{field}: {source}")]
    Gear {
        /// The wheel or pair.
        field: String,
        /// The gear error.
        #[source]
        source: GearError,
    },
    /// A parameter or scenario file does not parse (unknown or missing field, wrong type).
    #[error("{file}:{line}:{column}: {message}")]
    Parse {
        /// The file.
        file: String,
        /// Line (1-based).
        line: usize,
        /// Column (1-based).
        column: usize,
        /// The parser's message (names the field).
        message: String,
    },
    /// A mesh configuration names a mesh the drive does not have (`forcing`, `meshes` keys).
    #[error("field `{field}`: unknown mesh `{name}`, expected one of {}", known.iter().map(|m| format!("`{m}`")).collect::<Vec<_>>().join(", "))]
    UnknownMesh {
        /// The configuration field, e.g. `forcing.tvd.spur9`.
        field: String,
        /// The unknown name.
        name: String,
        /// The drive's mesh names.
        known: Vec<String>,
    },
    /// The planar model rejected the assembly.
    #[error(transparent)]
    Model(#[from] ModelError),
}

impl TvdError {
    /// Wraps a gear error with the field it belongs to.
    pub fn gear(field: &str) -> impl FnOnce(GearError) -> TvdError + '_ {
        move |source| TvdError::Gear {
            field: field.to_string(),
            source,
        }
    }
}
