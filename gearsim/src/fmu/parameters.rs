//! Parameter values set through the FMU: numbers of the model file, addressed by JSON pointer,
//! written into the file's JSON and the model rebuilt, so that every check of the model file
//! applies to them and an error names the field.

use planar_mech::Model;
use serde_json::{Number, Value};

use crate::error::GearsimError;
use crate::model::LoadedModel;
use crate::source::{FieldPath, Format};

/// The model file as JSON: a JSON file's text parsed, a TOML file converted.
pub fn file_value(loaded: &LoadedModel) -> Result<Value, GearsimError> {
    let source = &loaded.source;
    match source.format {
        Format::Json => serde_json::from_str(&source.text).map_err(|e| e.to_string()),
        Format::Toml => toml::from_str(&source.text).map_err(|e| e.to_string()),
    }
    .map_err(|e| loaded.error(&FieldPath::root(), e))
}

/// The model of the JSON model file `text` (reported as `name`) with the numbers at the JSON
/// pointers of `values` replaced, parsed and built (the file and its model): a value the model refuses (out of its
/// bounds, a wheel pair that no longer meshes) is the model file's error, naming the field.
/// A field holding an integer takes an integral value as an integer.
pub fn with_parameters(
    name: &str,
    text: &str,
    values: &[(&str, f64)],
) -> Result<(LoadedModel, Model), GearsimError> {
    let original = LoadedModel::from_text(name, text, Format::Json)?;
    let mut file = file_value(&original)?;
    for &(pointer, value) in values {
        let slot = file.pointer_mut(pointer).filter(|v| v.is_number());
        let Some(slot) = slot else {
            return Err(original.error(
                &FieldPath::root(),
                format!("`{pointer}` is not a number of the model file"),
            ));
        };
        let integral = slot.is_i64() || slot.is_u64();
        *slot = if integral && value.fract() == 0.0 && value.abs() < 9.0e15 {
            Value::from(value as i64)
        } else {
            let number = Number::from_f64(value).ok_or_else(|| {
                original.error(
                    &FieldPath::root(),
                    format!("`{pointer}`: {value} is not a finite number"),
                )
            })?;
            Value::Number(number)
        };
    }
    let text = serde_json::to_string_pretty(&file)
        .map_err(|e| original.error(&FieldPath::root(), e.to_string()))?;
    // The rewritten text is only parsed: errors are placed in the file the user has.
    let in_original = |e: GearsimError| match e {
        GearsimError::File(e) => original.error(&FieldPath::parse(&e.field), e.message),
        other => other,
    };
    let rewritten = LoadedModel::from_text(name, &text, Format::Json).map_err(in_original)?;
    let loaded = LoadedModel {
        source: original.source.clone(),
        model: rewritten.model,
    };
    let model = loaded.build()?;
    Ok((loaded, model))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The spur pair of the examples, written compactly (one wheel to a line).
    const FILE: &str = include_str!("../../../examples/models/spur_gear.json");
    const STIFFNESS: &str = "/elements/0/stiffness/stiffness_per_width";

    #[test]
    fn a_refused_value_is_placed_in_the_file_as_written() {
        let (loaded, _) = with_parameters("m.json", FILE, &[(STIFFNESS, 4e9)]).unwrap();
        assert!(serde_json::to_string(&loaded.model)
            .unwrap()
            .contains("4000000000"));
        let err = with_parameters("m.json", FILE, &[(STIFFNESS, -1.0)])
            .unwrap_err()
            .to_string();
        // Line 11, where the mesh element starts in this file (in the rewritten,
        // pretty-printed text it starts on another line).
        assert!(err.starts_with("m.json:11:5: field `elements[0]`"), "{err}");
        assert!(err.contains("stiffness_per_width"), "{err}");
    }
}
