//! Link-time catalogue of the laws: every crate that implements a law submits an entry with
//! `inventory::submit!`, so tools can list every law that is linked in — including a user's.
//!
//! A crate whose items are never named by the final binary is not linked, and its entries
//! (and typetag names) are then missing: name it once, e.g. `use my_laws as _;`.

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::laws::{ForcingError, FrictionLaw, StiffnessLaw};

/// One registered law: its serialisation name, a one-line summary and a default instance.
pub struct LawEntry<L: ?Sized + 'static> {
    /// The typetag name used in scenario files (`{"law": NAME, ...}`).
    pub name: &'static str,
    /// One-line description, shown by `gearsim laws`.
    pub summary: &'static str,
    /// Builds a default instance (used for templates and tests).
    pub default: fn() -> Box<L>,
}

/// Catalogue entry of a friction law.
pub type FrictionLawEntry = LawEntry<dyn FrictionLaw>;
/// Catalogue entry of a stiffness law.
pub type StiffnessLawEntry = LawEntry<dyn StiffnessLaw>;
/// Catalogue entry of a forcing-error law.
pub type ForcingErrorEntry = LawEntry<dyn ForcingError>;

inventory::collect!(FrictionLawEntry);
inventory::collect!(StiffnessLawEntry);
inventory::collect!(ForcingErrorEntry);

fn sorted<L: ?Sized>(mut v: Vec<&'static LawEntry<L>>) -> Vec<&'static LawEntry<L>> {
    v.sort_by_key(|e| e.name);
    v
}

/// Every linked friction law, sorted by name.
pub fn friction_laws() -> Vec<&'static FrictionLawEntry> {
    sorted(inventory::iter::<FrictionLawEntry>.into_iter().collect())
}

/// Every linked stiffness law, sorted by name.
pub fn stiffness_laws() -> Vec<&'static StiffnessLawEntry> {
    sorted(inventory::iter::<StiffnessLawEntry>.into_iter().collect())
}

/// Every linked forcing-error law, sorted by name.
pub fn forcing_errors() -> Vec<&'static ForcingErrorEntry> {
    sorted(inventory::iter::<ForcingErrorEntry>.into_iter().collect())
}

/// Checks that every entry's default serialises as `{"law": NAME, ...}` and deserialises back
/// to the same value, and that the list is not empty (an unlinked crate gives an empty list).
/// Plugin authors call it in a test with their crate named (`use my_laws as _;`).
pub fn verify_round_trip<L: ?Sized>(entries: &[&'static LawEntry<L>]) -> Result<(), String>
where
    Box<L>: Serialize + DeserializeOwned,
{
    if entries.is_empty() {
        return Err(
            "the catalogue is empty: is the law crate linked (`use my_laws as _;`)?".into(),
        );
    }
    for e in entries {
        let json =
            serde_json::to_value((e.default)()).map_err(|err| format!("{}: {err}", e.name))?;
        if json["law"] != e.name {
            return Err(format!("{}: serialises with tag {}", e.name, json["law"]));
        }
        let back: Box<L> =
            serde_json::from_value(json.clone()).map_err(|err| format!("{}: {err}", e.name))?;
        let again = serde_json::to_value(back).map_err(|err| format!("{}: {err}", e.name))?;
        if again != json {
            return Err(format!("{}: {json} came back as {again}", e.name));
        }
        if e.summary.is_empty() {
            return Err(format!("{}: empty summary", e.name));
        }
    }
    Ok(())
}
