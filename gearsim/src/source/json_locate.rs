//! Where a field is in a JSON text: a small scanner that walks a [`FieldPath`] through the
//! text without building values, so errors found after parsing (an unknown body, a duplicate
//! name) can still name their line and column.

use super::path::{FieldPath, Segment};

/// The byte offset of the field at `path`: of its key for an object member, of the value for
/// an array element, of the document for the top level. `None` if the path is not in `text`.
pub fn locate(text: &str, path: &FieldPath) -> Option<usize> {
    let mut s = Scanner {
        bytes: text.as_bytes(),
        at: 0,
    };
    s.skip_space();
    let mut found = s.at;
    for segment in &path.0 {
        match segment {
            Segment::Key(key) => found = s.find_key(key)?,
            Segment::Index(index) => found = s.find_index(*index)?,
        }
    }
    Some(found)
}

struct Scanner<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Scanner<'_> {
    fn peek(&self) -> Option<u8> {
        self.bytes.get(self.at).copied()
    }

    fn skip_space(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\t' | b'\n' | b'\r')) {
            self.at += 1;
        }
    }

    /// Reads a string at the cursor (which is on its `"`), returning its raw contents.
    fn string(&mut self) -> Option<&[u8]> {
        let start = self.at + 1;
        self.at = start;
        loop {
            match self.peek()? {
                b'\\' => self.at += 2,
                b'"' => {
                    self.at += 1;
                    return Some(&self.bytes[start..self.at - 1]);
                }
                _ => self.at += 1,
            }
        }
    }

    /// Skips one value at the cursor.
    fn skip_value(&mut self) -> Option<()> {
        self.skip_space();
        match self.peek()? {
            b'"' => {
                self.string()?;
            }
            open @ (b'{' | b'[') => {
                let close = if open == b'{' { b'}' } else { b']' };
                self.at += 1;
                loop {
                    self.skip_space();
                    match self.peek()? {
                        c if c == close => {
                            self.at += 1;
                            return Some(());
                        }
                        b',' | b':' => self.at += 1,
                        _ => self.skip_value()?,
                    }
                }
            }
            _ => {
                while !matches!(
                    self.peek(),
                    None | Some(b',' | b'}' | b']' | b' ' | b'\t' | b'\n' | b'\r')
                ) {
                    self.at += 1;
                }
            }
        }
        Some(())
    }

    /// With the cursor on an object, moves it to the value of `key`; returns the key's offset.
    fn find_key(&mut self, key: &str) -> Option<usize> {
        self.skip_space();
        if self.peek()? != b'{' {
            return None;
        }
        self.at += 1;
        loop {
            self.skip_space();
            match self.peek()? {
                b'}' => return None,
                b',' => self.at += 1,
                b'"' => {
                    let key_at = self.at;
                    let name = self.string()?;
                    let matches = name == key.as_bytes();
                    self.skip_space();
                    if self.peek()? != b':' {
                        return None;
                    }
                    self.at += 1;
                    self.skip_space();
                    if matches {
                        return Some(key_at);
                    }
                    self.skip_value()?;
                }
                _ => return None,
            }
        }
    }

    /// With the cursor on an array, moves it to element `index`; returns its offset.
    fn find_index(&mut self, index: usize) -> Option<usize> {
        self.skip_space();
        if self.peek()? != b'[' {
            return None;
        }
        self.at += 1;
        let mut n = 0;
        loop {
            self.skip_space();
            match self.peek()? {
                b']' => return None,
                b',' => self.at += 1,
                _ if n == index => return Some(self.at),
                _ => {
                    self.skip_value()?;
                    n += 1;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_keys_and_indices() {
        let text = "{\n  \"a\": \"x\",\n  \"list\": [ {\"name\": \"p\"}, {\"q\": [1, 2], \"name\": \"r\\\"\"} ]\n}";
        let p = FieldPath::root().key("list").index(1).key("name");
        let at = locate(text, &p).unwrap();
        assert!(text[at..].starts_with("\"name\": \"r"));
        let at = locate(text, &FieldPath::root().key("list").index(0)).unwrap();
        assert!(text[at..].starts_with("{\"name\": \"p\"}"));
        assert_eq!(locate(text, &FieldPath::root().key("missing")), None);
        assert_eq!(locate(text, &FieldPath::root().key("list").index(5)), None);
        // A value equal to a key is not taken for the key.
        assert_eq!(locate(text, &FieldPath::root().key("x")), None);
    }
}
