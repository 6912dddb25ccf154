//! `gearsim laws`: the law catalogue as text, grouped by kind and sorted by name.

use std::fmt::Write;

use crate::catalogue::{entries_of, LawKind};

/// The listing: per kind a heading with the count, then one line per law, `NAME  SUMMARY`.
/// Laws of linked user crates appear like the library's (namespaced names, `crate::Type`).
pub fn listing() -> String {
    let groups: Vec<_> = LawKind::ALL
        .into_iter()
        .map(|kind| (kind, entries_of(kind)))
        .collect();
    let width = groups
        .iter()
        .flat_map(|(_, entries)| entries.iter().map(|e| e.name().chars().count()))
        .max()
        .unwrap_or(0);
    let mut text = String::new();
    for (i, (kind, entries)) in groups.iter().enumerate() {
        if i > 0 {
            text.push('\n');
        }
        let _ = writeln!(text, "{} — {}:", kind.heading(), entries.len());
        for e in entries {
            let _ = writeln!(text, "  {:width$}  {}", e.name(), e.summary());
        }
    }
    text.push_str(
        "\nUse a law in a model file as {\"law\": NAME, ...}; `gearsim template NAME` prints its defaults.\n",
    );
    text
}
