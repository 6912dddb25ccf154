//! The FMU archive (FMI 2.0 §2.4): `modelDescription.xml`, the binary as
//! `binaries/linux64/<modelIdentifier>.so` and the model file in `resources/`.

use std::io::Write;
use std::path::Path;

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

use crate::error::GearsimError;

/// The model file's name in the FMU's `resources/` folder (JSON).
pub const MODEL_RESOURCE: &str = "model.json";

/// The FMU's fingerprint of the model file text: FNV-1a (128 bit) as a GUID
/// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`. The binary recomputes it from its resources and
/// refuses an instantiation with another (FMI 2.0 `fmi2Instantiate`, argument `fmuGUID`).
pub fn guid(text: &str) -> String {
    let mut hash: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
    for byte in text.bytes() {
        hash ^= u128::from(byte);
        hash = hash.wrapping_mul(0x0000_0000_0100_0000_0000_0000_0000_013b);
    }
    let h = format!("{hash:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

/// Writes the FMU `out` (through a temporary file renamed into place): the description
/// `xml`, the binary read from `binary` as `binaries/linux64/<identifier>.so` and the JSON
/// model file `model` as `resources/model.json`.
pub fn package(
    out: &Path,
    xml: &str,
    binary: &Path,
    identifier: &str,
    model: &str,
) -> Result<(), GearsimError> {
    let so = std::fs::read(binary).map_err(|source| GearsimError::Read {
        file: binary.to_path_buf(),
        source,
    })?;
    let write_error = |source: std::io::Error| GearsimError::Write {
        file: out.to_path_buf(),
        source,
    };
    let zip_error = |e: zip::result::ZipError| write_error(std::io::Error::other(e));
    let partial = out.with_extension("fmu.partial");
    let file = std::fs::File::create(&partial).map_err(write_error)?;
    let mut zip = ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
    let entries: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/linux64/{identifier}.so"), &so),
        (format!("resources/{MODEL_RESOURCE}"), model.as_bytes()),
    ];
    for (name, bytes) in entries {
        zip.start_file(name, options).map_err(zip_error)?;
        zip.write_all(bytes).map_err(write_error)?;
    }
    zip.finish().map_err(zip_error)?;
    std::fs::rename(&partial, out).map_err(write_error)
}
