//! The FMI variables of a model file: its `fmu` section checked against the built model and
//! numbered (value references 0, 1, …: inputs, then outputs, then parameters).

use planar_mech::OperatingPoint;
use serde_json::Value;

use crate::error::GearsimError;
use crate::model::LoadedModel;
use crate::source::FieldPath;

/// What a variable is bound to.
#[derive(Debug, Clone, PartialEq)]
pub enum VariableKind {
    /// An element input: its index among the model's inputs
    /// ([`OperatingPoint::inputs`]).
    Input(usize),
    /// A channel: its index among the model's channels ([`planar_mech::Model::channels`]).
    Output(usize),
    /// A number of the model file at this JSON pointer.
    Parameter(String),
}

/// One FMI variable (all are `Real`).
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name in the FMU.
    pub name: String,
    /// Its unit.
    pub unit: String,
    /// What it is bound to.
    pub kind: VariableKind,
    /// Start value: 0 for an input (no offset), the file's value for a parameter; none for
    /// an output (calculated).
    pub start: Option<f64>,
    /// What it is.
    pub description: String,
}

/// The variables of a model's FMU, in value-reference order.
#[derive(Debug, Clone, PartialEq)]
pub struct Interface {
    /// The variables; a variable's value reference is its index.
    pub variables: Vec<Variable>,
}

impl Interface {
    /// The interface of `loaded`'s `fmu` section, checked against the model it builds: an
    /// unknown input or channel, a parameter field that is not a number of the file or a
    /// duplicate name is an error placed at its entry of the section.
    pub fn of(loaded: &LoadedModel) -> Result<Self, GearsimError> {
        let spec = loaded.model.fmu.clone().ok_or_else(|| {
            loaded.error(
                &FieldPath::root(),
                "the model file has no `fmu` section (inputs, outputs, parameters): docs/fmu.md",
            )
        })?;
        let at = |key: &str, i: usize| FieldPath::root().key("fmu").key(key).index(i);
        let model = loaded.build()?;
        let channels = model.channels();
        let point = OperatingPoint::initial(model);
        let inputs = point.inputs();
        let mut variables = vec![];
        for (i, name) in spec.inputs.iter().enumerate() {
            let k = inputs.iter().position(|(n, _)| n == name).ok_or_else(|| {
                let known: Vec<&str> = inputs.iter().map(|(n, _)| n.as_str()).collect();
                loaded.error(
                    &at("inputs", i),
                    format!(
                        "the model has no input `{name}`; its inputs: {}",
                        known.join(", ")
                    ),
                )
            })?;
            variables.push(Variable {
                name: name.clone(),
                unit: inputs[k].1.to_string(),
                kind: VariableKind::Input(k),
                start: Some(0.0),
                description: "offset added to the element's signal in the model file".into(),
            });
        }
        let (outputs, key) = if spec.outputs.is_empty() {
            (&loaded.model.output.channels, "output")
        } else {
            (&spec.outputs, "outputs")
        };
        for (i, name) in outputs.iter().enumerate() {
            let k = channels
                .iter()
                .position(|(n, _)| n == name)
                .ok_or_else(|| {
                    let path = if key == "output" {
                        FieldPath::root().key("output").key("channels").index(i)
                    } else {
                        at("outputs", i)
                    };
                    loaded.error(&path, format!("the model has no channel `{name}`"))
                })?;
            variables.push(Variable {
                name: name.clone(),
                unit: channels[k].1.to_string(),
                kind: VariableKind::Output(k),
                start: None,
                description: "channel of the model".into(),
            });
        }
        let file = super::parameters::file_value(loaded)?;
        for (i, p) in spec.parameters.iter().enumerate() {
            let value = file
                .pointer(&p.field)
                .and_then(Value::as_f64)
                .ok_or_else(|| {
                    loaded.error(
                        &at("parameters", i).key("field"),
                        format!(
                            "`{}` is not a number of the model file (a JSON pointer such as \
                         `/components/0/run/driveshaft/stiffness`)",
                            p.field
                        ),
                    )
                })?;
            variables.push(Variable {
                name: p.name.clone(),
                unit: p.unit.clone(),
                kind: VariableKind::Parameter(p.field.clone()),
                start: Some(value),
                description: if p.description.is_empty() {
                    format!("the model file's {}", p.field)
                } else {
                    p.description.clone()
                },
            });
        }
        if outputs.is_empty() {
            return Err(loaded.error(
                &FieldPath::root().key("fmu").key("outputs"),
                "an FMU needs at least one output: list channels in `fmu.outputs`",
            ));
        }
        for (i, v) in variables.iter().enumerate() {
            if variables[..i].iter().any(|w| w.name == v.name) {
                return Err(loaded.error(
                    &FieldPath::root().key("fmu"),
                    format!("the FMU variable name `{}` is given twice", v.name),
                ));
            }
        }
        Ok(Self { variables })
    }

    /// The variables bound to `kind`'s variant, with their value references.
    pub fn of_kind<'a>(
        &'a self,
        matches: impl Fn(&VariableKind) -> bool + 'a,
    ) -> impl Iterator<Item = (usize, &'a Variable)> + 'a {
        self.variables
            .iter()
            .enumerate()
            .filter(move |(_, v)| matches(&v.kind))
    }
}
