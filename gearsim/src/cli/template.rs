//! `gearsim template LAW`: a law's default instance in the scenario format.

use crate::catalogue::{entries, find, LawKind};
use crate::error::GearsimError;

/// The default instance of the law `name` as pretty JSON (`{"law": NAME, ...}`), searched in
/// all four catalogues (or only in `kind`'s). An unknown name is an error listing the known
/// names; a name that several kinds use (`none`, `table`) needs `kind`.
pub fn template(name: &str, kind: Option<LawKind>) -> Result<String, GearsimError> {
    let found = find(name, kind);
    match found.as_slice() {
        [entry] => {
            let text = entry.template().map_err(|e| {
                GearsimError::Catalogue(format!("cannot serialise the default of {entry:?}: {e}"))
            })?;
            Ok(text + "\n")
        }
        [] => Err(GearsimError::UnknownLaw {
            name: name.to_string(),
            kind,
            known: known_names(kind),
        }),
        several => Err(GearsimError::AmbiguousLaw {
            name: name.to_string(),
            kinds: several.iter().map(|e| e.kind()).collect(),
        }),
    }
}

/// The known names (of `kind`, or all), grouped by kind: `friction: a, b; stiffness: …`.
fn known_names(kind: Option<LawKind>) -> String {
    let all = entries();
    LawKind::ALL
        .into_iter()
        .filter(|k| kind.is_none_or(|only| only == *k))
        .map(|k| {
            let names: Vec<&str> = all
                .iter()
                .filter(|e| e.kind() == k)
                .map(|e| e.name())
                .collect();
            format!("{}: {}", k.name(), names.join(", "))
        })
        .collect::<Vec<_>>()
        .join("; ")
}
