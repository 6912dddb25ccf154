//! Objects tagged by their first field (`{"element": "gear_mesh", ...}`), read as they stream.
//!
//! serde reads an internally tagged enum (`#[serde(tag = "...")]`) into a buffer before it
//! knows the variant, and errors found in the buffer lose their place: the file's position
//! becomes the end of the object and the field path stops at it. Reading the tag first and
//! handing the rest of the object to the variant's struct keeps both — the reason laws and
//! the tagged objects of model files put their tag first.

use serde::de::{Error, MapAccess};
use serde::Deserialize;

/// Reads the first entry of `map`, which must be `tag`, and returns its value (the variant
/// name as the enum `K` of variant names reads it). The rest of `map` is the variant's fields.
pub fn read_tag<'de, A, K>(map: &mut A, tag: &'static str, what: &str) -> Result<K, A::Error>
where
    A: MapAccess<'de>,
    K: Deserialize<'de>,
{
    match map.next_key::<String>()? {
        Some(key) if key == tag => map.next_value(),
        Some(key) => Err(A::Error::custom(format!(
            "the first field of {what} must be `{tag}`, found `{key}`"
        ))),
        None => Err(A::Error::missing_field(tag)),
    }
}
