//! Link-time catalogue of the tyre laws (like `gear_core::catalogue`): every crate that
//! implements a [`TyreLaw`] submits a [`TyreLawEntry`] with `inventory::submit!`.
//!
//! A crate whose items are never named by the final binary is not linked, and its entries
//! (and typetag names) are then missing: name it once, e.g. `use my_tyres as _;`.

use crate::tyre::TyreLaw;

/// One registered tyre law: its serialisation name, a one-line summary and a default instance.
pub struct TyreLawEntry {
    /// The typetag name used in scenario files (`{"law": NAME, ...}`).
    pub name: &'static str,
    /// One-line description.
    pub summary: &'static str,
    /// Builds a default instance (templates and tests).
    pub default: fn() -> Box<dyn TyreLaw>,
}

inventory::collect!(TyreLawEntry);

/// Every linked tyre law, sorted by name.
pub fn tyre_laws() -> Vec<&'static TyreLawEntry> {
    let mut v: Vec<&'static TyreLawEntry> = inventory::iter::<TyreLawEntry>.into_iter().collect();
    v.sort_by_key(|e| e.name);
    v
}

/// Checks that every entry's default serialises as `{"law": NAME, ...}`, deserialises back to
/// the same value and validates, and that the list is not empty (an unlinked crate gives an
/// empty list). Plugin authors call it in a test with their crate named.
pub fn verify_round_trip(entries: &[&'static TyreLawEntry]) -> Result<(), String> {
    if entries.is_empty() {
        return Err("the tyre catalogue is empty: is the law crate linked?".into());
    }
    for e in entries {
        let law = (e.default)();
        law.validate().map_err(|err| format!("{}: {err}", e.name))?;
        let json = serde_json::to_value(&law).map_err(|err| format!("{}: {err}", e.name))?;
        if json["law"] != e.name {
            return Err(format!("{}: serialises with tag {}", e.name, json["law"]));
        }
        let back: Box<dyn TyreLaw> =
            serde_json::from_value(json.clone()).map_err(|err| format!("{}: {err}", e.name))?;
        let again = serde_json::to_value(&back).map_err(|err| format!("{}: {err}", e.name))?;
        if again != json {
            return Err(format!("{}: {json} came back as {again}", e.name));
        }
        if e.summary.is_empty() {
            return Err(format!("{}: empty summary", e.name));
        }
    }
    Ok(())
}
