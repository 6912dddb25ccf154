//! What can go wrong in `gearsim`, and the exit code each gives: 2 for wrong input (the
//! scenario file, a law name), 1 for a model that cannot be built or simulated or results
//! that cannot be written.

use std::fmt;
use std::path::PathBuf;

use super::catalogue::LawKind;

/// Exit code of wrong input: a bad scenario file, an unknown law name (clap uses 2 for bad
/// arguments too).
pub const EXIT_INPUT: u8 = 2;
/// Exit code of a model or simulation error, or results that cannot be written.
pub const EXIT_RUN: u8 = 1;

/// A scenario file that does not parse: where (file, line, column, field) and what.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ScenarioError {
    /// The file as given on the command line.
    pub file: String,
    /// Line, 1-based.
    pub line: usize,
    /// Column, 1-based.
    pub column: usize,
    /// The dotted path of the field in the file (`configuration.friction.law`); empty for the
    /// top level.
    pub field: String,
    /// What is wrong (serde's message: names the unknown variant or field, the missing field,
    /// the expected type).
    pub message: String,
}

impl fmt::Display for ScenarioError {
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

impl std::error::Error for ScenarioError {}

/// An error of a `gearsim` command.
#[derive(Debug)]
pub enum GearsimError {
    /// The scenario file cannot be read (exit code 2).
    Read {
        /// The file.
        file: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The scenario file does not parse (exit code 2).
    Scenario(ScenarioError),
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
    /// The model cannot be built or simulated (exit code 1).
    Model(String),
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
            | GearsimError::Scenario(_)
            | GearsimError::UnknownLaw { .. }
            | GearsimError::AmbiguousLaw { .. } => EXIT_INPUT,
            GearsimError::Model(_) | GearsimError::Write { .. } => EXIT_RUN,
        }
    }
}

impl fmt::Display for GearsimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GearsimError::Read { file, source } => {
                write!(f, "cannot read {}: {source}", file.display())
            }
            GearsimError::Scenario(e) => write!(f, "{e}"),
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
            GearsimError::Model(message) => write!(f, "{message}"),
            GearsimError::Write { file, source } => {
                write!(f, "cannot write {}: {source}", file.display())
            }
        }
    }
}

impl std::error::Error for GearsimError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            GearsimError::Read { source, .. } | GearsimError::Write { source, .. } => Some(source),
            GearsimError::Scenario(e) => Some(e),
            _ => None,
        }
    }
}

impl From<ScenarioError> for GearsimError {
    fn from(e: ScenarioError) -> Self {
        GearsimError::Scenario(e)
    }
}
