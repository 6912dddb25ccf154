//! `modelDescription.xml` of an FMI 2.0 Co-Simulation FMU, written with the FMI 2.0 schema
//! types of `fmi-schema` (rust-fmi).

use fmi_schema::fmi2::{
    Category, Causality, CoSimulation, DefaultExperiment, Fmi2ModelDescription, Fmi2Unit,
    Fmi2VariableDependency, Initial, InitialUnknowns, LogCategories, ModelStructure,
    ModelVariables, Outputs, Real, RealAttributes, ScalarVariable, ScalarVariableElement,
    SimpleType, SimpleTypeElement, TypeDefinitions, UnitDefinitions, Variability,
};

use super::interface::{Interface, VariableKind};
use crate::error::GearsimError;

/// The log categories the FMU reports under (FMI 2.0 §2.2.4).
pub const LOG_CATEGORIES: [(&str, &str); 2] = [
    (
        "logStatusError",
        "errors: a refused parameter value, a failed step",
    ),
    ("logEvents", "events located inside a communication step"),
];

/// The model description of an FMU of `interface` named `model_name`, with binary
/// `identifier` (`binaries/linux64/<identifier>.so`) and fingerprint `guid`; `end_time` and
/// `rtol` are the default experiment, `step` its communication step.
pub fn model_description(
    interface: &Interface,
    model_name: &str,
    description: &str,
    identifier: &str,
    guid: &str,
    (end_time, rtol, step): (f64, f64, f64),
) -> Result<String, GearsimError> {
    let mut units: Vec<&str> = vec![];
    for v in &interface.variables {
        if !units.contains(&v.unit.as_str()) {
            units.push(&v.unit);
        }
    }
    let variables = scalar_variables(interface);
    // ScalarVariable indices are 1-based (FMI 2.0 §2.2.8).
    // The outputs, which are also the initial unknowns of a co-simulation FMU.
    let output_dependencies = || -> Vec<Fmi2VariableDependency> {
        interface
            .of_kind(|k| matches!(k, VariableKind::Output(_)))
            .map(|(vr, _)| Fmi2VariableDependency {
                index: vr as u32 + 1,
                dependencies: vec![],
                dependencies_kind: vec![],
            })
            .collect()
    };
    let outputs = output_dependencies();
    let initial_unknowns = output_dependencies();
    let log_categories = LogCategories {
        categories: LOG_CATEGORIES
            .iter()
            .map(|(name, description)| Category {
                name: (*name).into(),
                description: Some((*description).into()),
            })
            .collect(),
    };
    let experiment = DefaultExperiment {
        start_time: Some(0.0),
        stop_time: Some(end_time),
        tolerance: Some(rtol),
        step_size: Some(step),
    };
    let md = Fmi2ModelDescription {
        fmi_version: "2.0".into(),
        model_name: model_name.into(),
        guid: guid.into(),
        description: Some(description.into()).filter(|d: &String| !d.is_empty()),
        version: Some(env!("CARGO_PKG_VERSION").into()),
        license: Some("MIT OR Apache-2.0".into()),
        generation_tool: Some(format!("gearsim {}", env!("CARGO_PKG_VERSION"))),
        variable_naming_convention: Some("flat".into()),
        co_simulation: Some(CoSimulation {
            model_identifier: identifier.into(),
            can_handle_variable_communication_step_size: Some(true),
            can_get_and_set_fmu_state: Some(true),
            can_not_use_memory_management_functions: Some(true),
            ..CoSimulation::default()
        }),
        unit_definitions: Some(unit_definitions(&units)),
        type_definitions: Some(type_definitions(&units)),
        model_variables: ModelVariables { variables },
        model_structure: ModelStructure {
            outputs: Outputs { unknowns: outputs },
            initial_unknowns: InitialUnknowns {
                unknowns: initial_unknowns,
            },
            ..ModelStructure::default()
        },
        ..Fmi2ModelDescription::default()
    };
    in_schema_order(&md, &log_categories, &experiment)
}

/// The name of the simple type of `unit`'s real variables.
fn type_name(unit: &str) -> String {
    format!("Real_{unit}")
}

/// The scalar variables of `interface`, value references in its order.
fn scalar_variables(interface: &Interface) -> Vec<ScalarVariable> {
    interface
        .variables
        .iter()
        .enumerate()
        .map(|(vr, v)| {
            let (causality, variability, initial) = match v.kind {
                VariableKind::Input(_) => (Causality::Input, Variability::Continuous, None),
                VariableKind::Output(_) => (
                    Causality::Output,
                    Variability::Continuous,
                    Some(Initial::Calculated),
                ),
                VariableKind::Parameter(_) => (
                    Causality::Parameter,
                    Variability::Fixed,
                    Some(Initial::Exact),
                ),
            };
            ScalarVariable {
                name: v.name.clone(),
                value_reference: vr as u32,
                description: Some(v.description.clone()),
                causality,
                variability: Some(variability),
                initial,
                elem: ScalarVariableElement::Real(Real {
                    declared_type: Some(type_name(&v.unit)),
                    start: v.start,
                    derivative: None,
                    reinit: None,
                }),
            }
        })
        .collect()
}

/// One unit definition per unit.
fn unit_definitions(units: &[&str]) -> UnitDefinitions {
    UnitDefinitions {
        units: units
            .iter()
            .map(|u| Fmi2Unit {
                name: (*u).into(),
                ..Fmi2Unit::default()
            })
            .collect(),
    }
}

/// One real simple type per unit ([`type_name`]).
fn type_definitions(units: &[&str]) -> TypeDefinitions {
    TypeDefinitions {
        types: units
            .iter()
            .map(|u| SimpleType {
                name: type_name(u),
                description: None,
                elem: SimpleTypeElement::Real(RealAttributes {
                    unit: Some((*u).into()),
                    ..RealAttributes::default()
                }),
            })
            .collect(),
    }
}

/// `md` as XML with `log_categories` and `experiment` where the FMI 2.0 schema orders them.
fn in_schema_order(
    md: &Fmi2ModelDescription,
    log_categories: &LogCategories,
    experiment: &DefaultExperiment,
) -> Result<String, GearsimError> {
    let error = |e: fmi_schema::Error| GearsimError::Fmu(format!("modelDescription.xml: {e}"));
    // fmi-schema writes `LogCategories` and `DefaultExperiment` before `UnitDefinitions` and
    // `TypeDefinitions`, which the FMI 2.0 schema orders first: they are written alone and
    // placed where the schema has them, before `ModelVariables`; and it writes an empty
    // `<Derivatives/>`, which the schema forbids (a co-simulation FMU without exposed states
    // has none): it is left out (docs/decisions.md §24).
    let mut xml =
        fmi_schema::serialize(md, false)
            .map_err(error)?
            .replacen("<Derivatives/>", "", 1);
    let at = xml
        .find("<ModelVariables")
        .ok_or_else(|| GearsimError::Fmu("modelDescription.xml without ModelVariables".into()))?;
    let placed = fmi_schema::serialize(log_categories, true).map_err(error)?
        + &fmi_schema::serialize(experiment, true).map_err(error)?;
    xml.insert_str(at, &placed);
    Ok(xml)
}
