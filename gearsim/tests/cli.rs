//! The `gearsim` command, run as the built binary: `laws` lists every catalogue, `template`
//! prints defaults that parse back, `check` and `run` work on model files in JSON and TOML,
//! and every kind of bad model file gives exit code 2 with `file:line:column: field …`.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use gear_core::FrictionLaw;
// Link the law crates, whose typetag registrations the templates are parsed back with.
use common::{gearsim, stderr, stdout, temp_dir};
use gear_forcing as _;
use gear_friction as _;

/// A 20/40 spur pair on bearings (module 2 mm: a₀ = 60 mm), a drive torque on the pinion and
/// a viscous load on the wheel.
const SPUR_PAIR: &str = r#"{
  "description": "spur pair",
  "bodies": [
    {"name": "pinion", "mass": 0.2, "inertia": 4e-5, "parent": "housing",
     "joint": {"joint": "revolute", "offset": [0.0, 0.0]}},
    {"name": "wheel", "mass": 0.8, "inertia": 6e-4, "parent": "housing",
     "joint": {"joint": "revolute", "offset": [0.06, 0.0]}}
  ],
  "elements": [
    {"element": "gear_mesh", "name": "mesh",
     "wheel_a": {"body": "pinion", "teeth": 20, "module": 0.002, "pressure_angle": 0.3490658503988659, "face_width": 0.02},
     "wheel_b": {"body": "wheel", "teeth": 40, "module": 0.002, "pressure_angle": 0.3490658503988659, "face_width": 0.02},
     "friction": {"law": "coulomb", "mu": 0.05},
     "stiffness": {"law": "linear", "stiffness_per_width": 2e10, "damping_per_width": 2e7}},
    {"element": "applied_torque", "name": "drive", "body": "pinion",
     "torque": {"signal": "ramp", "height": 1.0, "duration": 0.01}},
    {"element": "rotational_spring_damper", "name": "load", "a": "housing", "b": "wheel",
     "stiffness": 0.0, "damping": 0.01}
  ],
  "simulation": {"end_time": 0.05, "output_interval": 1e-3},
  "output": {"channels": ["pinion.w", "wheel.w", "mesh.force", "mesh.loss_power"]}
}
"#;

/// The same model in TOML.
const SPUR_PAIR_TOML: &str = r#"description = "spur pair"

[simulation]
end_time = 0.05
output_interval = 1e-3

[output]
channels = ["pinion.w", "wheel.w", "mesh.force", "mesh.loss_power"]

[[bodies]]
name = "pinion"
mass = 0.2
inertia = 4e-5
parent = "housing"
joint = { joint = "revolute", offset = [0.0, 0.0] }

[[bodies]]
name = "wheel"
mass = 0.8
inertia = 6e-4
parent = "housing"
joint = { joint = "revolute", offset = [0.06, 0.0] }

[[elements]]
element = "gear_mesh"
name = "mesh"
wheel_a = { body = "pinion", teeth = 20, module = 0.002, pressure_angle = 0.3490658503988659, face_width = 0.02 }
wheel_b = { body = "wheel", teeth = 40, module = 0.002, pressure_angle = 0.3490658503988659, face_width = 0.02 }
friction = { law = "coulomb", mu = 0.05 }
stiffness = { law = "linear", stiffness_per_width = 2e10, damping_per_width = 2e7 }

[[elements]]
element = "applied_torque"
name = "drive"
body = "pinion"
torque = { signal = "ramp", height = 1.0, duration = 0.01 }

[[elements]]
element = "rotational_spring_damper"
name = "load"
a = "housing"
b = "wheel"
stiffness = 0.0
damping = 0.01
"#;

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn run_ok(model: &Path, out: &Path, format: &str) -> PathBuf {
    let o = gearsim(&[
        "run",
        model.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--format",
        format,
    ]);
    assert!(o.status.success(), "{}: {}", model.display(), stderr(&o));
    assert!(
        stdout(&o).contains("solver statistics: steps"),
        "{}",
        stdout(&o)
    );
    let stem = model.file_stem().unwrap().to_str().unwrap();
    out.join(format!("{stem}.{format}"))
}

#[test]
fn laws_lists_every_catalogue() {
    let o = gearsim(&["laws"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    for heading in [
        "friction laws",
        "stiffness laws",
        "forcing errors",
        "tyre laws",
    ] {
        assert!(text.contains(heading), "no {heading}:\n{text}");
    }
    for name in [
        "din3990",
        "coulomb",
        "mesh_cycle",
        "linear",
        "eccentricity",
        "slip_based",
    ] {
        let line = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("{name} not listed:\n{text}"));
        assert!(
            line.trim().len() > name.len() + 10,
            "{name} without a summary"
        );
    }
}

#[test]
fn templates_parse_back_and_unknown_names_are_input_errors() {
    for name in ["din3990", "coulomb", "fixed_efficiency"] {
        let o = gearsim(&["template", name]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let law: Box<dyn FrictionLaw> = serde_json::from_str(&stdout(&o)).unwrap();
        law.validate().unwrap();
    }
    let o = gearsim(&["template", "none", "--kind", "forcing"]);
    let law: Box<dyn gear_core::ForcingError> = serde_json::from_str(&stdout(&o)).unwrap();
    law.validate().unwrap();
    let o = gearsim(&["template", "din3991"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("unknown law `din3991`"),
        "{}",
        stderr(&o)
    );
    let o = gearsim(&["template", "none"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--kind"), "{}", stderr(&o));
}

#[test]
fn json_and_toml_describe_the_same_model() {
    let dir = temp_dir("formats");
    let json = run_ok(
        &write(&dir, "pair.json", SPUR_PAIR),
        &dir.join("json"),
        "csv",
    );
    let toml = run_ok(
        &write(&dir, "pair.toml", SPUR_PAIR_TOML),
        &dir.join("toml"),
        "csv",
    );
    let (a, b) = (std::fs::read(&json).unwrap(), std::fs::read(&toml).unwrap());
    assert_eq!(a, b, "the CSVs differ");
    let text = String::from_utf8(a).unwrap();
    assert!(
        text.starts_with(
            "time [s],pinion.w [rad/s],wheel.w [rad/s],mesh.force [N],mesh.loss_power [W]\n"
        ),
        "{}",
        text.lines().next().unwrap()
    );
    // The pair turns at its ratio.
    let last: Vec<f64> = text
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!((last[2] / last[1] + 0.5).abs() < 1e-3, "{last:?}");
}

#[test]
fn check_describes_the_model() {
    let dir = temp_dir("check");
    let o = gearsim(&[
        "check",
        write(&dir, "pair.json", SPUR_PAIR).to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(
        text.contains("2 bodies (2 degrees of freedom), 3 elements"),
        "{text}"
    );
    assert!(text.contains("mesh.force [N]"), "{text}");
}

/// Runs a bad variant of the spur pair and returns the error line, after checking exit code 2,
/// no panic and the `file:line:column: field `…`` form.
fn bad(name: &str, text: &str, line: usize, field: &str) -> String {
    let dir = temp_dir("bad");
    let path = write(&dir, name, text);
    let o = gearsim(&[
        "run",
        path.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{name}: {err}");
    assert!(!err.contains("panicked"), "{err}");
    let prefix = format!("gearsim: {}:{line}:", path.display());
    assert!(
        err.starts_with(&prefix),
        "{name}: expected {prefix}…, got {err}"
    );
    assert!(err.contains(&format!("field `{field}`")), "{name}: {err}");
    err
}

#[test]
fn an_unknown_body_is_named_where_it_is_used() {
    let text = SPUR_PAIR.replace(
        r#""name": "drive", "body": "pinion""#,
        r#""name": "drive", "body": "pinon""#,
    );
    let err = bad("unknown_body.json", &text, 15, "elements[1].body");
    assert!(err.contains("unknown body `pinon`"), "{err}");
}

#[test]
fn a_joint_cycle_is_an_error() {
    let text = SPUR_PAIR
        .replace(
            r#""name": "pinion", "mass": 0.2, "inertia": 4e-5, "parent": "housing""#,
            r#""name": "pinion", "mass": 0.2, "inertia": 4e-5, "parent": "wheel""#,
        )
        .replace(
            r#""name": "wheel", "mass": 0.8, "inertia": 6e-4, "parent": "housing""#,
            r#""name": "wheel", "mass": 0.8, "inertia": 6e-4, "parent": "pinion""#,
        );
    let err = bad("cycle.json", &text, 4, "bodies[0].parent");
    assert!(err.contains("cycle: pinion → wheel → pinion"), "{err}");
}

#[test]
fn a_body_with_two_parents_is_an_error() {
    let text = SPUR_PAIR.replace(
        r#"  ],
  "elements""#,
        r#",
    {"name": "wheel", "mass": 0.8, "inertia": 6e-4, "parent": "pinion",
     "joint": {"joint": "revolute", "offset": [0.06, 0.0]}}
  ],
  "elements""#,
    );
    let err = bad("two_parents.json", &text, 9, "bodies[2].parent");
    assert!(
        err.contains("two parents: `housing` (bodies[1]) and `pinion`"),
        "{err}"
    );
}

#[test]
fn a_mesh_whose_wheels_do_not_fit_is_an_error() {
    // 59 mm apart: closer than a₀ = 60 mm, the teeth would overlap.
    let text = SPUR_PAIR.replace("[0.06, 0.0]", "[0.059, 0.0]");
    let err = bad("misfit.json", &text, 10, "elements[0]");
    assert!(err.contains("nominal centre distance a₀ = 0.06"), "{err}");
    assert!(err.contains("overlap"), "{err}");
    // 70 mm apart: the contact ratio is below 1.
    let text = SPUR_PAIR.replace("[0.06, 0.0]", "[0.07, 0.0]");
    let err = bad("apart.json", &text, 10, "elements[0]");
    assert!(err.contains("contact ratio"), "{err}");
}

#[test]
fn an_unknown_law_names_the_known_ones() {
    let text = SPUR_PAIR.replace(r#""law": "coulomb""#, r#""law": "coulom""#);
    let err = bad("unknown_law.json", &text, 13, "elements[0].friction.law");
    assert!(
        err.contains("unknown variant `coulom`") && err.contains("`din3990`"),
        "{err}"
    );
}

#[test]
fn a_missing_field_is_named() {
    let text = SPUR_PAIR.replace(r#""mass": 0.8, "inertia": 6e-4, "#, r#""mass": 0.8, "#);
    let err = bad("missing.json", &text, 7, "bodies[1]");
    assert!(err.contains("missing field `inertia`"), "{err}");
}

#[test]
fn a_wrong_type_is_named() {
    let text = SPUR_PAIR.replace(r#""teeth": 40"#, r#""teeth": "forty""#);
    let err = bad("type.json", &text, 12, "elements[0].wheel_b.teeth");
    assert!(
        err.contains("invalid type: string \"forty\", expected u32"),
        "{err}"
    );
}

#[test]
fn a_duplicate_name_is_an_error() {
    let text = SPUR_PAIR.replace(r#""name": "load""#, r#""name": "drive""#);
    let err = bad("duplicate.json", &text, 17, "elements[2].name");
    assert!(
        err.contains("duplicate element name `drive` (also elements[1])"),
        "{err}"
    );
    let text = SPUR_PAIR.replace(r#""name": "load""#, r#""name": "wheel""#);
    let err = bad("element_as_body.json", &text, 17, "elements[2].name");
    assert!(err.contains("is a body's name"), "{err}");
}

#[test]
fn misspelt_fields_tags_not_first_and_bad_toml_are_errors() {
    let text = SPUR_PAIR.replace(r#""damping": 0.01"#, r#""dampnig": 0.01"#);
    let err = bad("misspelt.json", &text, 18, "elements[2].dampnig");
    assert!(err.contains("unknown field `dampnig`"), "{err}");
    let text = SPUR_PAIR.replace(
        r#"{"element": "applied_torque", "name": "drive","#,
        r#"{"name": "drive", "element": "applied_torque","#,
    );
    let err = bad("tag.json", &text, 15, "elements[1]");
    assert!(
        err.contains("the first field of an element must be `element`"),
        "{err}"
    );
    let text = SPUR_PAIR_TOML.replace("teeth = 40", "teeth = -40");
    let err = bad("negative.toml", &text, 28, "elements[0].wheel_b.teeth");
    assert!(err.contains("invalid value"), "{err}");
    let text = SPUR_PAIR.replace(r#""output""#, r#""outputs""#);
    let err = bad("top.json", &text, 21, "outputs");
    assert!(err.contains("unknown field `outputs`"), "{err}");
    let dir = temp_dir("format");
    let path = write(&dir, "model.yaml", SPUR_PAIR);
    let o = gearsim(&["run", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("must end in `.json` or `.toml`"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn an_unknown_output_channel_is_named() {
    let text = SPUR_PAIR.replace(r#""mesh.loss_power""#, r#""mesh.loss""#);
    let err = bad("channel.json", &text, 21, "output.channels[3]");
    assert!(err.contains("no channel `mesh.loss`"), "{err}");
}

#[test]
fn a_write_error_on_stdout_is_a_failure() {
    let dir = temp_dir("full");
    let model = write(&dir, "pair.json", SPUR_PAIR);
    let full = || {
        std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap()
    };
    let run = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_gearsim"))
            .args(args)
            .stdout(full())
            .output()
            .unwrap()
    };
    // A listing, and a run whose result is written but whose report is not.
    let out = dir.join("out");
    for args in [
        vec!["laws"],
        vec![
            "run",
            model.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("cannot write to stdout: No space left on device"),
            "{}",
            stderr(&o)
        );
    }
}
