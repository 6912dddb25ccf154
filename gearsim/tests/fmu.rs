//! `gearsim fmu` (docs/fmu.md): the archive's three parts, the model description read back
//! with the FMI 2.0 schema types, and located errors for a model file whose `fmu` section
//! does not fit its model. The FMU in an importer is tested by FMPy (fmu/tests/).

mod common;

use std::io::Read;
use std::path::Path;

use common::{gearsim, repo, temp_dir};
use fmi_schema::fmi2::{Causality, Fmi2ModelDescription, ScalarVariableElement};

/// The entry `name` of the zip archive `fmu`.
fn entry(fmu: &Path, name: &str) -> Vec<u8> {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut file = archive.by_name(name).unwrap();
    let mut bytes = vec![];
    file.read_to_end(&mut bytes).unwrap();
    bytes
}

#[test]
fn the_car_fmu_holds_its_description_binary_and_model() {
    let dir = temp_dir("car");
    let (model, binary, fmu) = (
        repo().join("examples/models/fmu/tvd_car.json"),
        dir.join("lib.so"),
        dir.join("tvd car.fmu"),
    );
    std::fs::write(&binary, b"the cdylib").unwrap();
    let out = gearsim(&[
        "fmu",
        model.to_str().unwrap(),
        "--out",
        fmu.to_str().unwrap(),
        "--binary",
        binary.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // The model identifier is the file stem made a C identifier; the binary is copied as is.
    assert_eq!(entry(&fmu, "binaries/linux64/tvd_car.so"), b"the cdylib");
    let text = std::fs::read_to_string(&model).unwrap();
    assert_eq!(entry(&fmu, "resources/model.json"), text.as_bytes());
    let xml = String::from_utf8(entry(&fmu, "modelDescription.xml")).unwrap();
    let md: Fmi2ModelDescription = fmi_schema::deserialize(&xml).unwrap();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.guid, gearsim::fmu::guid(&text));
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.model_identifier, "tvd_car");
    assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
    // Value references 0, 1, …: the inputs, the outputs, the parameters, each with its unit.
    let variables = &md.model_variables.variables;
    let unit = |name: &str| {
        let v = variables.iter().find(|v| v.name == name).unwrap();
        let ScalarVariableElement::Real(real) = &v.elem else {
            panic!("{name} is not Real")
        };
        let declared = real.declared_type.clone().unwrap();
        let types = &md.type_definitions.as_ref().unwrap().types;
        let t = types.iter().find(|t| t.name == declared).unwrap();
        let fmi_schema::fmi2::SimpleTypeElement::Real(attributes) = &t.elem else {
            panic!("{declared} is not Real")
        };
        (
            v.value_reference,
            v.causality.clone(),
            attributes.unit.clone().unwrap(),
            real.start,
        )
    };
    assert_eq!(
        unit("diff_motor.tau_ref"),
        (0, Causality::Input, "N.m".into(), Some(0.0))
    );
    assert_eq!(unit("chassis.vx").1, Causality::Output);
    assert_eq!(unit("chassis.vx").2, "m/s");
    assert_eq!(
        unit("driveshaft_stiffness"),
        (11, Causality::Parameter, "N.m/rad".into(), Some(1.0e4))
    );
    assert_eq!(variables.len(), 2 + 9 + 2);
    // Every output is listed in the model structure (1-based indices).
    let outputs: Vec<u32> = md
        .model_structure
        .outputs
        .unknowns
        .iter()
        .map(|u| u.index)
        .collect();
    assert_eq!(outputs, (3..=11).collect::<Vec<u32>>());
    std::fs::remove_dir_all(dir).unwrap();
}

/// `gearsim fmu` of the car file with `edit` applied to its JSON: the exit code and stderr.
fn export_edited(name: &str, edit: impl FnOnce(&mut serde_json::Value)) -> (i32, String) {
    let dir = temp_dir(name);
    let text = std::fs::read_to_string(repo().join("examples/models/fmu/tvd_car.json")).unwrap();
    let mut value: serde_json::Value = serde_json::from_str(&text).unwrap();
    edit(&mut value);
    let model = dir.join("car.json");
    std::fs::write(&model, serde_json::to_string_pretty(&value).unwrap()).unwrap();
    let binary = dir.join("lib.so");
    std::fs::write(&binary, b"x").unwrap();
    let out = gearsim(&[
        "fmu",
        model.to_str().unwrap(),
        "--out",
        dir.join("car.fmu").to_str().unwrap(),
        "--binary",
        binary.to_str().unwrap(),
    ]);
    assert!(!dir.join("car.fmu").exists());
    std::fs::remove_dir_all(dir).unwrap();
    (
        out.status.code().unwrap(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_section_that_does_not_fit_the_model_is_a_located_error() {
    let (code, message) = export_edited("no-section", |v| {
        v.as_object_mut().unwrap().remove("fmu");
    });
    assert_eq!(code, 2);
    assert!(message.contains("no `fmu` section"), "{message}");

    let (code, message) = export_edited("input", |v| {
        v["fmu"]["inputs"][1] = "main_motor.tau".into();
    });
    assert_eq!(code, 2);
    assert!(message.contains("fmu.inputs[1]"), "{message}");
    assert!(message.contains("no input `main_motor.tau`"), "{message}");
    assert!(message.contains("main_motor.tau_ref"), "{message}");

    let (code, message) = export_edited("output", |v| {
        v["fmu"]["outputs"][0] = "chassis.speed".into();
    });
    assert_eq!(code, 2);
    assert!(message.contains("fmu.outputs[0]"), "{message}");
    assert!(message.contains("no channel `chassis.speed`"), "{message}");

    let (code, message) = export_edited("parameter", |v| {
        v["fmu"]["parameters"][1]["field"] = "/components/0/run/label".into();
    });
    assert_eq!(code, 2);
    assert!(message.contains("fmu.parameters[1].field"), "{message}");
    assert!(
        message.contains("not a number of the model file"),
        "{message}"
    );

    let (code, message) = export_edited("twice", |v| {
        v["fmu"]["parameters"][1]["name"] = "chassis.w".into();
    });
    assert_eq!(code, 2);
    assert!(message.contains("`chassis.w` is given twice"), "{message}");
}

#[test]
fn a_missing_binary_is_named() {
    // A --binary that cannot be read is wrong input (exit code 2).
    let dir = temp_dir("binary");
    let model = repo().join("examples/models/fmu/spur_gear.json");
    let missing = dir.join("missing.so");
    let out = gearsim(&[
        "fmu",
        model.to_str().unwrap(),
        "--out",
        dir.join("spur.fmu").to_str().unwrap(),
        "--binary",
        missing.to_str().unwrap(),
    ]);
    let message = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{message}");
    assert!(message.contains("missing.so"), "{message}");
    assert!(!dir.join("spur.fmu").exists());
    std::fs::remove_dir_all(dir).unwrap();
}
