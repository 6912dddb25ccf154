//! Where a field is in a TOML text: the path walked through toml_edit's span-keeping
//! document (the TOML counterpart of [`super::json_locate`]).

use toml_edit::{ArrayOfTables, ImDocument, InlineTable, Item, Table, Value};

use super::path::{FieldPath, Segment};

/// The byte offset of the field at `path` (its key for a table member, the element for an
/// array element), or `None` if the path is not in `text` or the text does not parse.
pub fn locate(text: &str, path: &FieldPath) -> Option<usize> {
    let doc = ImDocument::parse(text.to_string()).ok()?;
    let mut node = Node::Table(doc.as_table());
    let mut found = 0;
    for segment in &path.0 {
        let (next, at) = match segment {
            Segment::Key(key) => node.member(key)?,
            Segment::Index(index) => node.element(*index)?,
        };
        node = next;
        if let Some(at) = at {
            found = at;
        }
    }
    Some(found)
}

#[derive(Clone, Copy)]
enum Node<'a> {
    Table(&'a Table),
    Inline(&'a InlineTable),
    Tables(&'a ArrayOfTables),
    Value(&'a Value),
}

impl<'a> Node<'a> {
    fn of_item(item: &'a Item) -> Option<Self> {
        match item {
            Item::Table(t) => Some(Node::Table(t)),
            Item::ArrayOfTables(a) => Some(Node::Tables(a)),
            Item::Value(v) => Some(Node::of_value(v)),
            Item::None => None,
        }
    }

    fn of_value(value: &'a Value) -> Self {
        match value {
            Value::InlineTable(t) => Node::Inline(t),
            v => Node::Value(v),
        }
    }

    /// The member `key` of a table, and the offset of its key.
    fn member(self, key: &str) -> Option<(Node<'a>, Option<usize>)> {
        match self {
            Node::Table(t) => {
                let item = t.get(key)?;
                let at = t.key(key).and_then(|k| k.span()).map(|s| s.start);
                Some((Node::of_item(item)?, at.or(item.span().map(|s| s.start))))
            }
            Node::Inline(t) => {
                let value = t.get(key)?;
                let at = t.key(key).and_then(|k| k.span()).map(|s| s.start);
                Some((Node::of_value(value), at.or(value.span().map(|s| s.start))))
            }
            _ => None,
        }
    }

    /// Element `index` of an array, and its offset.
    fn element(self, index: usize) -> Option<(Node<'a>, Option<usize>)> {
        match self {
            Node::Tables(a) => {
                let t = a.get(index)?;
                Some((Node::Table(t), t.span().map(|s| s.start)))
            }
            Node::Value(Value::Array(a)) => {
                let v = a.get(index)?;
                Some((Node::of_value(v), v.span().map(|s| s.start)))
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_keys_and_indices() {
        let text = "title = \"x\"\n\n[[bodies]]\nname = \"a\"\n\n[[bodies]]\nname = \"b\"\njoint = { joint = \"revolute\", offset = [0.0, 1.0] }\n";
        let at = locate(text, &FieldPath::root().key("bodies").index(1).key("name")).unwrap();
        assert!(text[at..].starts_with("name = \"b\""));
        let p = FieldPath::root()
            .key("bodies")
            .index(1)
            .key("joint")
            .key("offset")
            .index(1);
        let at = locate(text, &p).unwrap();
        assert!(text[at..].starts_with("1.0"));
        assert_eq!(locate(text, &FieldPath::root().key("nothing")), None);
    }
}
