//! A field's place in a model file: a path of object keys and array indices.

use std::fmt;

/// One step of a [`FieldPath`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Segment {
    /// An object key.
    Key(String),
    /// An array index (0-based).
    Index(usize),
}

/// The path of a field from the top of a file, e.g. `elements[3].wheel_a.body`.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct FieldPath(pub Vec<Segment>);

impl FieldPath {
    /// The top level.
    pub fn root() -> Self {
        Self::default()
    }

    /// This path followed by object key `key`.
    pub fn key(&self, key: &str) -> Self {
        let mut p = self.clone();
        p.0.push(Segment::Key(key.to_string()));
        p
    }

    /// This path followed by array index `index`.
    pub fn index(&self, index: usize) -> Self {
        let mut p = self.clone();
        p.0.push(Segment::Index(index));
        p
    }

    /// This path followed by `tail`.
    pub fn join(&self, tail: &FieldPath) -> Self {
        let mut p = self.clone();
        p.0.extend(tail.0.iter().cloned());
        p
    }

    /// Parses serde_path_to_error's rendering (`a.b[2].c`; `?` for an unknown key).
    pub fn parse(text: &str) -> Self {
        let mut segments = vec![];
        for part in text.split('.') {
            let (key, mut rest) = match part.find('[') {
                Some(i) => (&part[..i], &part[i..]),
                None => (part, ""),
            };
            if !key.is_empty() && key != "?" {
                segments.push(Segment::Key(key.to_string()));
            }
            // Index groups `[n]`; any other text (a key with brackets in it) ends the part.
            while let Some(inner) = rest.strip_prefix('[') {
                let Some(end) = inner.find(']') else { break };
                if let Ok(i) = inner[..end].parse() {
                    segments.push(Segment::Index(i));
                }
                rest = &inner[end + 1..];
            }
        }
        Self(segments)
    }

    /// Whether this is the top level.
    pub fn is_root(&self) -> bool {
        self.0.is_empty()
    }

    /// The path without its last segment (the top level stays the top level).
    pub fn parent(&self) -> Self {
        let mut p = self.clone();
        p.0.pop();
        p
    }
}

impl fmt::Display for FieldPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, s) in self.0.iter().enumerate() {
            match s {
                Segment::Key(k) if i == 0 => write!(f, "{k}")?,
                Segment::Key(k) => write!(f, ".{k}")?,
                Segment::Index(n) => write!(f, "[{n}]")?,
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_round_trip_through_text() {
        let p = FieldPath::root()
            .key("elements")
            .index(3)
            .key("wheel_a")
            .key("body");
        assert_eq!(p.to_string(), "elements[3].wheel_a.body");
        assert_eq!(FieldPath::parse(&p.to_string()), p);
        assert_eq!(FieldPath::parse("a.?"), FieldPath::root().key("a"));
        assert_eq!(FieldPath::parse("."), FieldPath::root());
        assert_eq!(
            FieldPath::parse("m[0][1]"),
            FieldPath::root().key("m").index(0).index(1)
        );
        // Keys with brackets (from a file) never panic (found by the fuzzer).
        assert_eq!(
            FieldPath::parse("a[0]]x"),
            FieldPath::root().key("a").index(0)
        );
        assert_eq!(FieldPath::parse("]]"), FieldPath::root().key("]]"));
        assert_eq!(FieldPath::parse("x[1"), FieldPath::root().key("x"));
    }
}
