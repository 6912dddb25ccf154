//! Field paths from Python: a JSON pointer (`/simulation/end_time`, as study files use) or
//! the dotted form errors print (`simulation.end_time`, `elements[2].friction.law`).

use gearsim::source::{FieldPath, Segment};

/// The JSON pointer of `path` (either form).
pub fn pointer(path: &str) -> String {
    if path.is_empty() || path.starts_with('/') {
        return path.to_string();
    }
    FieldPath::parse(path)
        .0
        .iter()
        .map(|s| match s {
            Segment::Key(k) => format!("/{}", k.replace('~', "~0").replace('/', "~1")),
            Segment::Index(i) => format!("/{i}"),
        })
        .collect()
}
