//! Result files: CSV (with a JSON provenance sidecar) or MAT v4 (with the provenance as a
//! text matrix), written atomically; and reading them back (docs/results.md).

mod provenance;
mod read;

use std::io::Write;
use std::path::{Path, PathBuf};

use planar_mech::Run;

pub use provenance::{crate_versions, Provenance};
pub use read::{read_result, ResultFile};

/// The result file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Format {
    /// CSV: header `time [s]`, `name [unit]`, …; full precision (`Run::write_csv`), and the
    /// provenance in `<stem>.provenance.json`.
    #[default]
    Csv,
    /// MAT v4 in the Dymola / OpenModelica trajectory layout (`Run::write_mat`), with the
    /// provenance as the text matrix `provenance`.
    Mat,
}

impl Format {
    /// The file extension.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Csv => "csv",
            Format::Mat => "mat",
        }
    }
}

/// The provenance sidecar of a CSV result `dir/<stem>.csv`.
pub fn sidecar(csv: &Path) -> PathBuf {
    csv.with_extension("provenance.json")
}

/// Writes `run` as `dir/<stem>.<csv|mat>` with its provenance (creating `dir`) and returns
/// the path. Each file is written to a temporary file in `dir` and renamed into place, so a
/// reader sees the previous file or the complete new one, never a part.
pub fn write(
    run: &Run,
    provenance: &Provenance,
    dir: &Path,
    stem: &str,
    format: Format,
) -> std::io::Result<PathBuf> {
    std::fs::create_dir_all(dir)?;
    let path = dir.join(format!("{stem}.{}", format.extension()));
    let record = serde_json::to_string_pretty(provenance).map_err(std::io::Error::other)?;
    match format {
        Format::Csv => {
            // The previous sidecar goes before the new CSV comes: a new CSV never stands
            // beside an old provenance (a kill between the renames leaves a CSV without one).
            let side = sidecar(&path);
            atomic(&path, |tmp| {
                run.write_csv(tmp)?;
                remove_if_present(&side)
            })?;
            atomic(&side, |tmp| std::fs::write(tmp, record.as_bytes()))?;
        }
        Format::Mat => atomic(&path, |tmp| {
            let mut w = std::io::BufWriter::new(std::fs::File::create(tmp)?);
            run.write_mat_with_text(&mut w, &[("provenance", &record)])?;
            w.flush()
        })?,
    }
    Ok(path)
}

/// Removes the result `dir/<stem>.<csv|mat>` (and a CSV's sidecar) if there is one: what a
/// failed run does, so that no stale result of its name looks current.
pub fn remove(dir: &Path, stem: &str, format: Format) -> std::io::Result<()> {
    let path = dir.join(format!("{stem}.{}", format.extension()));
    remove_if_present(&path)?;
    match format {
        Format::Csv => remove_if_present(&sidecar(&path)),
        Format::Mat => Ok(()),
    }
}

fn remove_if_present(path: &Path) -> std::io::Result<()> {
    match std::fs::remove_file(path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        result => result,
    }
}

/// Writes `path` through `write` on a temporary sibling, then renames it into place (a
/// reader sees the previous file or the complete new one).
pub fn atomic(
    path: &Path,
    write: impl FnOnce(&Path) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let result = write(&tmp).and_then(|()| std::fs::rename(&tmp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
