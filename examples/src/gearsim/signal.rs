//! Reading a [`Signal`] from a scenario file with exact error positions.
//!
//! `planar_mech::Signal` is an internally tagged serde enum (`{"signal": "ramp", ...}`);
//! serde buffers such an object before it knows the variant, so an error in one of its fields
//! (`"height": "ten"`) would name neither the field nor its place. Here the tag is read first
//! (the `"signal"` key written first, as the shipped scenarios do) and the rest of the object
//! is streamed into the variant's fields, so serde_json keeps the line and column and the
//! error names the field (`drive.height`). An object whose tag is not first, or whose tag this
//! reader does not know, is handed to `Signal`'s own deserializer as it stands (it accepts
//! the same objects, with coarser errors).

use std::fmt;

use planar_mech::Signal;
use serde::de::value::MapAccessDeserializer;
use serde::de::{Error as _, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use serde_json::{Map, Value};

/// The tag key of a signal object.
pub const TAG: &str = "signal";

/// A [`Signal`] read tag-first (see the module documentation); serialises as the signal.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalField(pub Signal);

impl Serialize for SignalField {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.0.serialize(serializer)
    }
}

impl<'de> Deserialize<'de> for SignalField {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(SignalVisitor).map(SignalField)
    }
}

/// For `#[serde(deserialize_with = "...")]` on a [`Signal`] field.
pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Signal, D::Error> {
    SignalField::deserialize(deserializer).map(|s| s.0)
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Constant {
    value: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Step {
    height: f64,
    #[serde(default)]
    offset: f64,
    #[serde(default)]
    start_time: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Ramp {
    height: f64,
    duration: f64,
    #[serde(default)]
    offset: f64,
    #[serde(default)]
    start_time: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Sine {
    amplitude: f64,
    frequency: f64,
    #[serde(default)]
    phase: f64,
    #[serde(default)]
    offset: f64,
    #[serde(default)]
    start_time: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Table {
    points: Vec<[f64; 2]>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Sum {
    terms: Vec<SignalField>,
}

struct SignalVisitor;

impl<'de> Visitor<'de> for SignalVisitor {
    type Value = Signal;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a signal object, {\"signal\": \"constant\" | \"step\" | \"ramp\" | ..., ...}")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Signal, A::Error> {
        let Some(first) = map.next_key::<String>()? else {
            return Err(A::Error::missing_field(TAG));
        };
        let mut buffered = Map::new();
        if first != TAG {
            let value: Value = map.next_value()?;
            buffered.insert(first, value);
            return by_signal(buffered, map);
        }
        let kind: String = map.next_value()?;
        Ok(match kind.as_str() {
            "constant" => {
                let Constant { value } = Constant::deserialize(MapAccessDeserializer::new(map))?;
                Signal::Constant { value }
            }
            "step" => {
                let Step {
                    height,
                    offset,
                    start_time,
                } = Step::deserialize(MapAccessDeserializer::new(map))?;
                Signal::Step {
                    height,
                    offset,
                    start_time,
                }
            }
            "ramp" => {
                let Ramp {
                    height,
                    duration,
                    offset,
                    start_time,
                } = Ramp::deserialize(MapAccessDeserializer::new(map))?;
                Signal::Ramp {
                    height,
                    duration,
                    offset,
                    start_time,
                }
            }
            "sine" => {
                let Sine {
                    amplitude,
                    frequency,
                    phase,
                    offset,
                    start_time,
                } = Sine::deserialize(MapAccessDeserializer::new(map))?;
                Signal::Sine {
                    amplitude,
                    frequency,
                    phase,
                    offset,
                    start_time,
                }
            }
            "table" => Signal::Table {
                points: Table::deserialize(MapAccessDeserializer::new(map))?.points,
            },
            "sum" => Signal::Sum {
                terms: Sum::deserialize(MapAccessDeserializer::new(map))?
                    .terms
                    .into_iter()
                    .map(|t| t.0)
                    .collect(),
            },
            _ => {
                buffered.insert(TAG.to_string(), Value::String(kind));
                return by_signal(buffered, map);
            }
        })
    }
}

/// Reads the rest of the object into `buffered` and lets `Signal`'s own deserializer decide.
fn by_signal<'de, A: MapAccess<'de>>(
    mut buffered: Map<String, Value>,
    mut map: A,
) -> Result<Signal, A::Error> {
    while let Some((key, value)) = map.next_entry::<String, Value>()? {
        buffered.insert(key, value);
    }
    Signal::deserialize(Value::Object(buffered)).map_err(A::Error::custom)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every variant, defaults included, reads as `Signal`'s own deserializer reads it, with
    /// the tag first or last.
    #[test]
    fn agrees_with_signal() {
        for json in [
            r#"{"signal": "constant", "value": 2.5}"#,
            r#"{"signal": "step", "height": 1.0}"#,
            r#"{"signal": "step", "height": 1.0, "offset": -1.0, "start_time": 0.5}"#,
            r#"{"signal": "ramp", "height": 15.0, "duration": 1.0}"#,
            r#"{"signal": "ramp", "height": 1.0, "duration": 2.0, "offset": 3.0, "start_time": 4.0}"#,
            r#"{"signal": "sine", "amplitude": 5.0, "frequency": 0.5}"#,
            r#"{"signal": "sine", "amplitude": 5.0, "frequency": 0.5, "phase": 1.0, "offset": 2.0, "start_time": 6.0}"#,
            r#"{"signal": "table", "points": [[0.0, 0.0], [1.0, 2.0]]}"#,
            r#"{"signal": "sum", "terms": [{"signal": "constant", "value": 1.0}, {"value": 2.0, "signal": "constant"}]}"#,
            r#"{"height": 1.0, "signal": "step"}"#,
        ] {
            let expected: Signal = serde_json::from_str(json).unwrap();
            let ours: SignalField = serde_json::from_str(json).unwrap();
            assert_eq!(ours.0, expected, "{json}");
            assert_eq!(
                serde_json::to_value(&ours).unwrap(),
                serde_json::to_value(&expected).unwrap()
            );
        }
    }

    #[test]
    fn errors_name_the_field_and_its_place() {
        let json = "{\"signal\": \"ramp\",\n \"height\": \"ten\", \"duration\": 1.0}";
        let mut de = serde_json::Deserializer::from_str(json);
        let err = serde_path_to_error::deserialize::<_, SignalField>(&mut de).unwrap_err();
        assert_eq!(err.path().to_string(), "height");
        assert_eq!((err.inner().line(), err.inner().column()), (2, 16));
        for bad in [
            r#"{"signal": "ramp", "height": 1.0}"#,
            r#"{"signal": "ramp", "height": 1.0, "duration": 1.0, "hight": 2.0}"#,
            r#"{"signal": "rump", "height": 1.0}"#,
            r#"{"height": 1.0}"#,
            r#"{}"#,
        ] {
            assert!(serde_json::from_str::<SignalField>(bad).is_err(), "{bad}");
        }
    }
}
