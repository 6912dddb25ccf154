//! Model and study files as read: JSON or TOML by extension, parsed into serde types with
//! errors that name the file, the line and column and the field ([`FileError`]); errors found
//! after parsing are placed by their field's path ([`Source::error_at`]).

mod json_locate;
mod path;
pub mod strict;
pub mod tagged;
mod toml_locate;

use std::io::Read;
use std::path::Path;

use serde::de::DeserializeOwned;

pub use path::{FieldPath, Segment};
pub use strict::Strict;

use crate::error::{FileError, GearsimError};

/// The largest model or study file read, bytes (16 MiB: a model of thousands of meshes is a
/// few MiB).
pub const MAX_FILE_SIZE: u64 = 16 << 20;

/// The syntax of a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// JSON (`.json`).
    Json,
    /// TOML (`.toml`).
    Toml,
}

impl Format {
    /// The format of a file name's extension (`json` or `toml`, any case).
    pub fn of(path: &Path) -> Option<Format> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "json" => Some(Format::Json),
            "toml" => Some(Format::Toml),
            _ => None,
        }
    }
}

/// A file's text, the name it is reported under and its format.
#[derive(Debug, Clone)]
pub struct Source {
    /// The file as given (used in error messages).
    pub name: String,
    /// The text.
    pub text: String,
    /// Its syntax.
    pub format: Format,
}

impl Source {
    /// A source from text.
    pub fn new(name: &str, text: &str, format: Format) -> Self {
        Self {
            name: name.to_string(),
            text: text.to_string(),
            format,
        }
    }

    /// Reads a file; its format comes from the extension (`.json` or `.toml`). Only a regular
    /// file of at most [`MAX_FILE_SIZE`] bytes is read (a device or a pipe could block or never
    /// end).
    pub fn read(path: &Path) -> Result<Self, GearsimError> {
        let format = Format::of(path).ok_or_else(|| GearsimError::UnknownFormat {
            file: path.to_path_buf(),
        })?;
        let refuse = |why: String| GearsimError::Read {
            file: path.to_path_buf(),
            source: std::io::Error::new(std::io::ErrorKind::InvalidInput, why),
        };
        let read = |source| GearsimError::Read {
            file: path.to_path_buf(),
            source,
        };
        let meta = std::fs::metadata(path).map_err(read)?;
        if !meta.is_file() {
            return Err(refuse("not a regular file".to_string()));
        }
        let mut bytes = vec![];
        std::fs::File::open(path)
            .and_then(|f| f.take(MAX_FILE_SIZE + 1).read_to_end(&mut bytes))
            .map_err(read)?;
        if bytes.len() as u64 > MAX_FILE_SIZE {
            return Err(refuse(format!(
                "larger than the limit of {} MiB for a model or study file",
                MAX_FILE_SIZE >> 20
            )));
        }
        let text = String::from_utf8(bytes).map_err(|e| refuse(format!("not UTF-8 text: {e}")))?;
        Ok(Self::new(&path.display().to_string(), &text, format))
    }

    /// Parses the text into `T`, every struct from an object ([`Strict`]); an error names the
    /// line, column and field.
    pub fn parse<T: DeserializeOwned>(&self) -> Result<T, FileError> {
        match self.format {
            Format::Json => {
                let mut de = serde_json::Deserializer::from_str(&self.text);
                let value: T = serde_path_to_error::deserialize(Strict(&mut de)).map_err(|e| {
                    let path = FieldPath::parse(&e.path().to_string());
                    self.json_error(path, e.inner())
                })?;
                de.end()
                    .map_err(|e| self.json_error(FieldPath::root(), &e))?;
                Ok(value)
            }
            Format::Toml => {
                let de = toml::Deserializer::new(&self.text);
                serde_path_to_error::deserialize(Strict(de)).map_err(|e| {
                    let path = FieldPath::parse(&e.path().to_string());
                    let inner = e.into_inner();
                    let offset = inner
                        .span()
                        .map(|s| s.start)
                        .or_else(|| toml_locate::locate(&self.text, &path));
                    self.error_at_offset(offset, path, inner.message().to_string())
                })
            }
        }
    }

    /// An error about the field at `path` (found after parsing), placed at that field — or at
    /// the nearest enclosing field the file has (a default filled in is not in the file).
    pub fn error_at(&self, path: &FieldPath, message: impl Into<String>) -> FileError {
        let mut at = path.clone();
        let offset = loop {
            let found = match self.format {
                Format::Json => json_locate::locate(&self.text, &at),
                Format::Toml => toml_locate::locate(&self.text, &at),
            };
            if found.is_some() || at.is_root() {
                break found;
            }
            at = at.parent();
        };
        self.error_at_offset(offset, path.clone(), message.into())
    }

    fn error_at_offset(
        &self,
        offset: Option<usize>,
        path: FieldPath,
        message: String,
    ) -> FileError {
        let (line, column) = offset.map_or((1, 1), |o| line_column(&self.text, o));
        FileError {
            file: self.name.clone(),
            line,
            column,
            field: path.to_string(),
            message,
        }
    }

    fn json_error(&self, path: FieldPath, e: &serde_json::Error) -> FileError {
        let message = e.to_string();
        let suffix = format!(" at line {} column {}", e.line(), e.column());
        let message = message
            .strip_suffix(&suffix)
            .map(str::to_string)
            .unwrap_or(message);
        FileError {
            file: self.name.clone(),
            line: e.line().max(1),
            column: e.column().max(1),
            field: path.to_string(),
            message,
        }
    }
}

/// Line and column (1-based; the column in characters) of byte `offset` in `text`.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[start..].chars().count() + 1)
}
