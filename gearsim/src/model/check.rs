//! The checks of a model file's names that serde cannot make: unique body and element names,
//! parents and element bodies that exist, a joint tree without cycles — each error placed at
//! the field that is wrong.

use std::collections::{HashMap, HashSet};

use planar_mech::{ModelBuilder, HOUSING};

use super::{ComponentSpec, ModelFile};
use crate::source::FieldPath;

/// A name error: where and what.
pub type NameError = (FieldPath, String);

/// Checks the file's bodies and elements against each other and against the bodies and
/// elements the components added to `builder`.
pub fn names(m: &ModelFile, builder: &ModelBuilder) -> Result<(), NameError> {
    let component_bodies: HashSet<&str> = builder.body_names().collect();
    let component_elements: HashSet<&str> = builder.element_names().collect();
    let bodies = FieldPath::root().key("bodies");
    let mut declared: HashMap<&str, usize> = HashMap::new();
    for (j, b) in m.bodies.iter().enumerate() {
        let at = bodies.index(j).key("name");
        if b.name == HOUSING {
            return Err((
                at,
                format!("`{HOUSING}` is the reserved name of the fixed frame"),
            ));
        }
        if component_bodies.contains(b.name.as_str()) {
            return Err((
                at,
                format!("duplicate body name `{}`: a component has it", b.name),
            ));
        }
        if let Some(&k) = declared.get(b.name.as_str()) {
            let first = &m.bodies[k];
            return Err(if first.parent != b.parent {
                (
                    bodies.index(j).key("parent"),
                    format!(
                        "body `{}` is given two parents: `{}` (bodies[{k}]) and `{}`",
                        b.name, first.parent, b.parent
                    ),
                )
            } else {
                (
                    at,
                    format!("duplicate body name `{}` (also bodies[{k}])", b.name),
                )
            });
        }
        declared.insert(&b.name, j);
    }
    let known = |name: &str| {
        name == HOUSING || declared.contains_key(name) || component_bodies.contains(name)
    };
    for (j, b) in m.bodies.iter().enumerate() {
        if !known(&b.parent) {
            return Err((
                bodies.index(j).key("parent"),
                format!("unknown body `{}` as the parent of `{}`", b.parent, b.name),
            ));
        }
    }
    check_cycles(m, &declared)?;
    let elements = FieldPath::root().key("elements");
    let mut element_names: HashMap<&str, usize> = HashMap::new();
    for (i, e) in m.elements.iter().enumerate() {
        let at = elements.index(i).key("name");
        let name = e.name();
        if let Some(k) = element_names.get(name) {
            return Err((
                at,
                format!("duplicate element name `{name}` (also elements[{k}])"),
            ));
        }
        if component_elements.contains(name) {
            return Err((
                at,
                format!("duplicate element name `{name}`: a component has it"),
            ));
        }
        if known(name) {
            return Err((at, format!("element name `{name}` is a body's name")));
        }
        element_names.insert(name, i);
        for (field, body) in e.bodies() {
            if !known(body) {
                return Err((
                    elements.index(i).join(&field),
                    format!("unknown body `{body}` in element `{name}`"),
                ));
            }
        }
    }
    Ok(())
}

/// A parent chain of the file's own bodies that comes back to where it started.
fn check_cycles(m: &ModelFile, declared: &HashMap<&str, usize>) -> Result<(), NameError> {
    for (j, b) in m.bodies.iter().enumerate() {
        let mut chain = vec![b.name.as_str()];
        let mut parent = b.parent.as_str();
        while let Some(&k) = declared.get(parent) {
            if k == j {
                chain.push(&b.name);
                return Err((
                    FieldPath::root().key("bodies").index(j).key("parent"),
                    format!("the joint tree has a cycle: {}", chain.join(" → ")),
                ));
            }
            if chain.len() > m.bodies.len() {
                break;
            }
            chain.push(parent);
            parent = m.bodies[k].parent.as_str();
        }
    }
    Ok(())
}

/// The place in the file of a name planar-mech reports (an element, a body, or a dotted
/// parameter such as `planet.mass`): the element or body it begins with, and the rest of the
/// name as fields below it; else the component whose prefix it carries; else the top level.
pub fn place_of(m: &ModelFile, owner: &str) -> FieldPath {
    let parts: Vec<&str> = owner.split('.').collect();
    for n in (1..=parts.len()).rev() {
        let head = parts[..n].join(".");
        let below = |at: FieldPath| parts[n..].iter().fold(at, |p, k| p.key(k));
        if let Some(i) = m.elements.iter().position(|e| e.name() == head) {
            return below(FieldPath::root().key("elements").index(i));
        }
        if let Some(j) = m.bodies.iter().position(|b| b.name == head) {
            return below(FieldPath::root().key("bodies").index(j));
        }
    }
    let component = m.components.iter().position(|c| match c {
        ComponentSpec::Tvd(t) => owner.starts_with(&format!("{}.", t.prefix)),
        ComponentSpec::TvdCar(_) | ComponentSpec::Vehicle(_) => true,
    });
    component.map_or(FieldPath::root(), |i| {
        FieldPath::root().key("components").index(i)
    })
}
