//! `gearsim sweep STUDY --out DIR [--shard I/N] [--quick]` and
//! `gearsim sweep merge DIR… --out DIR`.

use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::error::GearsimError;
use crate::study::{merge as merge_tables, Shard, Study};

/// The file in a study's output directory that names the study file (for `merge`).
const STUDY_LINK: &str = "study.path";

/// Runs the study (or its shard) and reports cases, failures, time and throughput.
pub fn sweep(
    study: &Path,
    out: &Path,
    shard: Option<&str>,
    quick: bool,
) -> Result<String, GearsimError> {
    let input = |m: String| GearsimError::Result(m);
    let shard = match shard {
        Some(s) => Shard::parse(s).map_err(input)?,
        None => Shard::from_environment()
            .map_err(input)?
            .unwrap_or(Shard::ALL),
    };
    let s = Study::read(study)?;
    std::fs::create_dir_all(out).map_err(|source| GearsimError::Write {
        file: out.to_path_buf(),
        source,
    })?;
    let absolute = std::fs::canonicalize(study).unwrap_or_else(|_| study.to_path_buf());
    std::fs::write(out.join(STUDY_LINK), absolute.display().to_string()).map_err(|source| {
        GearsimError::Write {
            file: out.join(STUDY_LINK),
            source,
        }
    })?;
    let started = Instant::now();
    let table = s.run(out, shard, quick)?;
    let wall = started.elapsed().as_secs_f64();
    Ok(report(&s, &table, wall, out))
}

/// Joins shard directories into `out`.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<String, GearsimError> {
    let first = dirs
        .first()
        .ok_or_else(|| GearsimError::Result("no shard directories".to_string()))?;
    let link = first.join(STUDY_LINK);
    let path = std::fs::read_to_string(&link).map_err(|source| GearsimError::Read {
        file: link.clone(),
        source,
    })?;
    let s = Study::read(Path::new(path.trim()))?;
    let table = merge_tables(&s, dirs, out)?;
    std::fs::write(out.join(STUDY_LINK), path).map_err(|source| GearsimError::Write {
        file: out.join(STUDY_LINK),
        source,
    })?;
    Ok(report(&s, &table, 0.0, out))
}

fn report(s: &Study, table: &crate::study::Table, wall: f64, out: &Path) -> String {
    let failed = table
        .results
        .iter()
        .flatten()
        .filter(|r| !r.error.is_empty())
        .count();
    let found = table.results.iter().flatten().count();
    let mut text = String::new();
    let _ = writeln!(
        text,
        "{}: {found} of {} cases (+ {} of {} baselines), {failed} failed",
        s.source.name,
        s.cases.len(),
        table.baselines.iter().flatten().count(),
        s.baselines.len()
    );
    if wall > 0.0 {
        let _ = writeln!(text, "{wall:.1} s wall");
    }
    let _ = writeln!(text, "wrote {}", out.join("table.csv").display());
    text
}
