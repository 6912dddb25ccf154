//! `gearsim fmu MODEL --out NAME.fmu [--binary LIB]`: an FMI 2.0 Co-Simulation FMU of a model
//! file with an `fmu` section (docs/fmu.md).

use std::fmt::Write;
use std::path::{Path, PathBuf};

use crate::error::GearsimError;
use crate::fmu::{guid, model_description, package, Interface, VariableKind};
use crate::model::LoadedModel;
use crate::source::Format;

/// The file name of the `gearsim-fmu` cdylib, looked for beside the `gearsim` executable
/// (cargo puts both into `target/<profile>/`).
pub const FMU_LIBRARY: &str = "libgearsim_fmu.so";

/// The FMU's model identifier: the output file's stem with every character that is not a
/// letter, digit or `_` replaced by `_` (a C identifier, the binary's name).
fn identifier(out: &Path) -> String {
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut id: String = stem
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if !id.starts_with(|c: char| c.is_ascii_alphabetic()) {
        id.insert_str(0, "fmu_");
    }
    id
}

/// The cdylib: `binary` if given, else [`FMU_LIBRARY`] beside the running executable.
fn library(binary: Option<&Path>) -> Result<PathBuf, GearsimError> {
    if let Some(b) = binary {
        return Ok(b.to_path_buf());
    }
    let exe = std::env::current_exe().map_err(|e| GearsimError::Fmu(e.to_string()))?;
    let path = exe.with_file_name(FMU_LIBRARY);
    if path.is_file() {
        Ok(path)
    } else {
        Err(GearsimError::Fmu(format!(
            "the FMU binary {} is missing: build it with `cargo build -p gearsim-fmu` (the same \
             profile as gearsim) or give it with --binary",
            path.display()
        )))
    }
}

/// Exports `model` as the FMU `out` and returns the report: its variables and files.
pub fn fmu(model: &Path, out: &Path, binary: Option<&Path>) -> Result<String, GearsimError> {
    let loaded = LoadedModel::read(model)?;
    let interface = Interface::of(&loaded)?;
    let text = match loaded.source.format {
        Format::Json => loaded.source.text.clone(),
        Format::Toml => serde_json::to_string_pretty(&crate::fmu::file_value(&loaded)?)
            .map_err(|e| GearsimError::Fmu(e.to_string()))?,
    };
    let id = identifier(out);
    let options = loaded.model.simulation.resolve();
    let name = model
        .file_stem()
        .map_or_else(|| id.clone(), |s| s.to_string_lossy().into_owned());
    let xml = model_description(
        &interface,
        &name,
        &loaded.model.description,
        &id,
        &guid(&text),
        (options.end_time, options.rtol, options.output_interval),
    )?;
    let library = library(binary)?;
    package(out, &xml, &library, &id, &text)?;
    let count = |f: fn(&VariableKind) -> bool| interface.of_kind(f).count();
    let mut report = String::new();
    let _ = writeln!(
        report,
        "{}: FMI 2.0 Co-Simulation, model identifier {id}, {} inputs, {} outputs, {} parameters \
         (binary {})",
        out.display(),
        count(|k| matches!(k, VariableKind::Input(_))),
        count(|k| matches!(k, VariableKind::Output(_))),
        count(|k| matches!(k, VariableKind::Parameter(_))),
        library.display()
    );
    Ok(report)
}
