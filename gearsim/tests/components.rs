//! Composite components from model files: the drive with per-unit and per-mesh law
//! overrides, drive and vehicle parameter overrides, and their errors placed in the file.

use gearsim::model::{ComponentSpec, LoadedModel};
use gearsim::source::Format;
use gearsim::GearsimError;

const FIXED_ETA: &str =
    r#"{"law": "fixed_efficiency", "efficiency_a_to_b": 0.97, "efficiency_b_to_a": 0.97}"#;
const LINEAR: &str = r#"{"law": "linear", "stiffness_per_width": 2e10, "damping_per_width": 2e7}"#;

fn tvd(drive: &str, extra: &str) -> String {
    format!(
        r#"{{"components": [{{"component": "tvd",
  "drive": {drive},
  "configuration": {{"name": "mixed", "friction": {FIXED_ETA}, "stiffness": {LINEAR}{extra}}}}}],
 "simulation": {{"end_time": 0.01}}}}"#
    )
}

fn load(text: &str) -> Result<LoadedModel, GearsimError> {
    LoadedModel::from_text("tvd.json", text, Format::Json)
}

#[test]
fn a_mesh_override_gives_that_mesh_alone_its_backlash() {
    let text = tvd("{}", r#", "meshes": {"tvd.spur1": {"backlash": 5e-5}}"#);
    let model = load(&text).unwrap().build().unwrap();
    let channels: Vec<String> = model.channels().into_iter().map(|(n, _)| n).collect();
    assert!(channels.contains(&"tvd.spur1.flank".to_string()));
    assert!(!channels.contains(&"tvd.spur2.flank".to_string()));
    assert!(!channels
        .iter()
        .any(|c| c.starts_with("tvd.rav.") && c.ends_with(".flank")));
}

#[test]
fn a_unit_override_changes_the_losses_of_its_meshes_only() {
    // Lossless Ravigneaux: the drive's loss power shrinks by the differential's share.
    let lossless = r#"{"law": "none"}"#;
    let with = tvd(
        "{}",
        &format!(r#", "units": {{"ravigneaux": {{"friction": {lossless}}}}}"#),
    );
    let text = with.replace(
        r#""simulation": {"end_time": 0.01}"#,
        r#""bodies": [], "elements": [
            {"element": "motor", "name": "m", "rotor": "tvd.main_pinion", "time_constant": 0.001,
             "reference": {"signal": "constant", "value": 10.0}}],
          "simulation": {"end_time": 0.05}"#,
    );
    let run = load(&text).unwrap().run().unwrap();
    let last = |c: &str| run.last(c).unwrap();
    for mesh in ["sl_pl", "pl_r", "ss_ps", "ps_pl"] {
        assert_eq!(last(&format!("tvd.rav.{mesh}.loss_power")), 0.0, "{mesh}");
    }
    assert!(
        last("tvd.spur1.loss_power") > 0.1,
        "the spur train keeps its losses"
    );
}

#[test]
fn unknown_mesh_names_are_placed_in_the_file() {
    let text = tvd("{}", r#", "meshes": {"tvd.spur9": {"backlash": 5e-5}}"#);
    let err = load(&text).unwrap().build().unwrap_err().to_string();
    assert!(
        err.starts_with("tvd.json:3:")
            && err.contains("field `components[0].configuration.meshes.tvd.spur9`")
            && err.contains("unknown mesh `tvd.spur9`")
            && err.contains("`tvd.rav.pl_r`"),
        "{err}"
    );
}

#[test]
fn drive_overrides_change_only_their_fields_and_are_resolved_in_full() {
    let text = tvd(r#"{"spur_train": {"motor_inertia": 0.01}}"#, "");
    let loaded = load(&text).unwrap();
    let resolved = loaded.resolved().unwrap();
    let ComponentSpec::Tvd(t) = &resolved.components[0] else {
        panic!("not a tvd")
    };
    assert_eq!(t.drive["spur_train"]["motor_inertia"], 0.01);
    assert_eq!(
        t.drive["spur_train"]["teeth"],
        serde_json::json!([17, 51, 17, 55])
    );
    assert_eq!(t.drive["ravigneaux"]["ring"], 84);
    // The overridden inertia is in the model: the motor shaft, 0.005 kg·m² heavier, spins up
    // more slowly under the same torque.
    let spin_up = |drive: &str| {
        let text = tvd(drive, "").replace(
            r#""simulation": {"end_time": 0.01}"#,
            r#""elements": [{"element": "applied_torque", "name": "t", "body": "tvd.main_pinion",
                 "torque": {"signal": "constant", "value": 1.0}}],
               "simulation": {"end_time": 0.01}"#,
        );
        load(&text)
            .unwrap()
            .run()
            .unwrap()
            .last("tvd.main_pinion.w")
            .unwrap()
    };
    let (stock, heavy) = (
        spin_up("{}"),
        spin_up(r#"{"spur_train": {"motor_inertia": 0.01}}"#),
    );
    assert!(heavy > 0.0 && heavy < 0.8 * stock, "{stock} {heavy}");

    let bad = tvd(r#"{"spur_train": {"motor_inertia": -1.0}}"#, "");
    let err = load(&bad).unwrap().build().unwrap_err().to_string();
    assert!(
        err.contains("field `components[0].drive.spur_train.motor_inertia`") && err.contains("-1"),
        "{err}"
    );
    let typo = tvd(r#"{"spur_train": {"motor_inertai": 0.01}}"#, "");
    let err = load(&typo).unwrap().build().unwrap_err().to_string();
    assert!(err.contains("unknown field `motor_inertai`"), "{err}");
}

#[test]
fn vehicle_parameters_default_field_by_field() {
    let text = r#"{"components": [{"component": "vehicle", "parameters": {"mass": 1200.0},
       "maneuver": {"drive": {"drive": "two_motors",
          "left": {"signal": "constant", "value": 100.0}, "right": {"signal": "constant", "value": 100.0}}}}],
     "simulation": {"end_time": 0.5, "output_interval": 0.01},
     "output": {"channels": ["vehicle.vx"]}}"#;
    let heavy = load(text)
        .unwrap()
        .run()
        .unwrap()
        .last("vehicle.vx")
        .unwrap();
    let light = load(&text.replace("1200.0", "1000.0"))
        .unwrap()
        .run()
        .unwrap()
        .last("vehicle.vx")
        .unwrap();
    assert!(heavy > 0.0 && light > heavy, "{light} {heavy}");
    let err = load(&text.replace("1200.0", "-5.0"))
        .unwrap()
        .run()
        .unwrap_err()
        .to_string();
    assert!(err.contains("components[0].parameters.mass"), "{err}");
}
