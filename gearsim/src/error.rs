//! What can go wrong in `gearsim`, and the exit code each gives: 2 for wrong input (a model
//! file that does not parse or describes no valid model, a law name), 1 for a simulation that
//! fails or results that cannot be read or written.

use std::fmt;
use std::path::PathBuf;

use super::catalogue::LawKind;

/// Exit code of wrong input: a bad model file, an unknown law name (clap uses 2 for bad
/// arguments too).
pub const EXIT_INPUT: u8 = 2;
/// Exit code of a simulation error, or results that cannot be read or written.
pub const EXIT_RUN: u8 = 1;

/// A model file that does not parse or describes no valid model: where (file, line,
/// column, field) and what.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FileError {
    /// The file as given on the command line.
    pub file: String,
    /// Line, 1-based.
    pub line: usize,
    /// Column, 1-based.
    pub column: usize,
    /// The path of the field in the file (`elements[2].friction.law`); empty for the top
    /// level.
    pub field: String,
    /// What is wrong (serde's message names the unknown variant or field, the missing field,
    /// the expected type; the model's checks name the body, element or value).
    pub message: String,
}

impl fmt::Display for FileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}: ", self.file, self.line, self.column)?;
        if self.field.is_empty() {
            write!(f, "at the top level: ")?;
        } else {
            write!(f, "field `{}`: ", self.field)?;
        }
        write!(f, "{}", self.message)
    }
}

impl std::error::Error for FileError {}

/// An error of a `gearsim` command.
#[derive(Debug)]
pub enum GearsimError {
    /// A file cannot be read (exit code 2).
    Read {
        /// The file.
        file: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A file's name has neither of the extensions `.json` and `.toml` (exit code 2).
    UnknownFormat {
        /// The file.
        file: PathBuf,
    },
    /// A model file does not parse or describes no valid model (exit code 2).
    File(FileError),
    /// A result file cannot be read or has no such channel (exit code 2).
    Result(String),
    /// No law of that name is linked in (exit code 2).
    UnknownLaw {
        /// The name asked for.
        name: String,
        /// The kind asked for, if any.
        kind: Option<LawKind>,
        /// The known names, by kind.
        known: String,
    },
    /// Several kinds have a law of that name (exit code 2).
    AmbiguousLaw {
        /// The name asked for.
        name: String,
        /// The kinds that have it.
        kinds: Vec<LawKind>,
    },
    /// The simulation fails (exit code 1).
    Simulation(String),
    /// A linear analysis cannot be made: an unknown input or output or a bad option (exit
    /// code 2), or a failed run or eigen-decomposition (exit code 1).
    Linear(planar_mech::LinearError),
    /// A catalogued law's default cannot be serialised (exit code 1; a bug of that law).
    Catalogue(String),
    /// An FMU cannot be made: its binary is missing, its description cannot be written
    /// (exit code 1).
    Fmu(String),
    /// The results cannot be written (exit code 1).
    Write {
        /// The file.
        file: PathBuf,
        /// Why.
        source: std::io::Error,
    },
}

impl GearsimError {
    /// The process exit code: [`EXIT_INPUT`] (2) for wrong input, [`EXIT_RUN`] (1) otherwise.
    pub fn exit_code(&self) -> u8 {
        match self {
            GearsimError::Read { .. }
            | GearsimError::UnknownFormat { .. }
            | GearsimError::File(_)
            | GearsimError::Result(_)
            | GearsimError::UnknownLaw { .. }
            | GearsimError::AmbiguousLaw { .. } => EXIT_INPUT,
            GearsimError::Linear(e) => match e {
                planar_mech::LinearError::UnknownInput { .. }
                | planar_mech::LinearError::UnknownOutput { .. }
                | planar_mech::LinearError::InvalidOption { .. } => EXIT_INPUT,
                _ => EXIT_RUN,
            },
            GearsimError::Simulation(_)
            | GearsimError::Catalogue(_)
            | GearsimError::Fmu(_)
            | GearsimError::Write { .. } => EXIT_RUN,
        }
    }
}

impl fmt::Display for GearsimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GearsimError::Read { file, source } => {
                write!(f, "cannot read {}: {source}", file.display())
            }
            GearsimError::UnknownFormat { file } => write!(
                f,
                "{}: unknown file format: the name must end in `.json` or `.toml`",
                file.display()
            ),
            GearsimError::File(e) => write!(f, "{e}"),
            GearsimError::Result(message) => write!(f, "{message}"),
            GearsimError::UnknownLaw { name, kind, known } => {
                let kind = kind.map(|k| format!("{} ", k.name())).unwrap_or_default();
                write!(f, "unknown {kind}law `{name}`; known laws: {known}")
            }
            GearsimError::AmbiguousLaw { name, kinds } => {
                let kinds: Vec<&str> = kinds.iter().map(|k| k.name()).collect();
                write!(
                    f,
                    "`{name}` is a {} law: choose one with --kind {}",
                    kinds.join(" and a "),
                    kinds.join("|")
                )
            }
            GearsimError::Simulation(message)
            | GearsimError::Catalogue(message)
            | GearsimError::Fmu(message) => {
                write!(f, "{message}")
            }
            GearsimError::Write { file, source } => {
                write!(f, "cannot write {}: {source}", file.display())
            }
            GearsimError::Linear(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for GearsimError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            GearsimError::Read { source, .. } | GearsimError::Write { source, .. } => Some(source),
            GearsimError::File(e) => Some(e),
            _ => None,
        }
    }
}

impl From<planar_mech::LinearError> for GearsimError {
    fn from(e: planar_mech::LinearError) -> Self {
        GearsimError::Linear(e)
    }
}

impl From<FileError> for GearsimError {
    fn from(e: FileError) -> Self {
        GearsimError::File(e)
    }
}
