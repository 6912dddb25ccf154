//! The `gearsim` command, run as the built binary: `laws` lists every catalogue (the plugin
//! law included), `template` prints defaults that parse back, `run` works on every shipped
//! scenario in both formats, bad scenarios give exit code 2 with file, line and field, model
//! errors exit code 1 — and the plugin's Stribeck law runs from a scenario file and differs
//! from plain Coulomb as its μ(v) predicts (issue 8, acceptance 1).

#[path = "../../planar-mech/tests/support/mat_reader.rs"]
mod mat_reader;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use examples::reference::Trajectories;
use gear_core::{FrictionLaw, PairGeometry, WheelParameters};

fn gearsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gearsim"))
        .args(args)
        .output()
        .expect("cannot start gearsim")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn scenarios_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios")
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("gearsim-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn shipped_scenarios() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(scenarios_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    files
}

/// Runs `scenario` into `out` and returns the result file's path.
fn run_ok(scenario: &Path, out: &Path, format: &str) -> PathBuf {
    let o = gearsim(&[
        "run",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--format",
        format,
    ]);
    assert!(
        o.status.success(),
        "{}: {:?}\n{}",
        scenario.display(),
        o.status,
        stderr(&o)
    );
    let text = stdout(&o);
    println!("{text}");
    assert!(text.contains("solver statistics: steps"), "{text}");
    let stem = scenario.file_stem().unwrap().to_str().unwrap();
    let path = out.join(format!("{stem}.{format}"));
    assert!(text.contains(&path.display().to_string()), "{text}");
    assert!(path.exists(), "{} not written", path.display());
    path
}

#[test]
fn laws_lists_every_catalogue_and_the_plugin() {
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
        "stribeck_friction::Stribeck",
        "din3990",
        "coulomb",
        "mesh_cycle",
        "linear",
        "eccentricity",
        "slip_based",
        "magic_formula",
    ] {
        let line = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("{name} not listed:\n{text}"));
        assert!(
            line.trim().len() > name.len() + 10,
            "{name} without a summary: {line}"
        );
    }
    // Sorted by name within each kind.
    let friction: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("friction laws"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert!(friction.len() >= 9, "{friction:?}");
    assert!(friction.windows(2).all(|w| w[0] < w[1]), "{friction:?}");
}

#[test]
fn templates_parse_back_into_laws() {
    stribeck_friction::link();
    for name in ["din3990", "stribeck_friction::Stribeck", "coulomb"] {
        let o = gearsim(&["template", name]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let text = stdout(&o);
        assert!(text.trim_start().starts_with("{\n  \"law\""), "{text}");
        let law: Box<dyn FrictionLaw> =
            serde_json::from_str(&text).unwrap_or_else(|e| panic!("{name}: {e}\n{text}"));
        law.validate().unwrap();
        let back = serde_json::to_value(&law).unwrap();
        assert_eq!(back["law"], name);
    }
    // Other kinds, and a name two kinds use, with --kind.
    let o = gearsim(&["template", "mesh_cycle"]);
    let law: Box<dyn gear_core::StiffnessLaw> = serde_json::from_str(&stdout(&o)).unwrap();
    law.validate().unwrap();
    let o = gearsim(&["template", "slip_based"]);
    let law: Box<dyn vehicle::TyreLaw> = serde_json::from_str(&stdout(&o)).unwrap();
    law.validate().unwrap();
    let o = gearsim(&["template", "none", "--kind", "forcing"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let law: Box<dyn gear_core::ForcingError> = serde_json::from_str(&stdout(&o)).unwrap();
    law.validate().unwrap();
}

#[test]
fn template_of_an_unknown_or_ambiguous_name_is_an_input_error() {
    let o = gearsim(&["template", "din3991"]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(err.contains("unknown law `din3991`"), "{err}");
    for known in [
        "din3990",
        "stribeck_friction::Stribeck",
        "mesh_cycle",
        "slip_based",
    ] {
        assert!(
            err.contains(known),
            "{known} not among the known names: {err}"
        );
    }
    assert!(stdout(&o).is_empty());

    let o = gearsim(&["template", "none"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--kind"), "{}", stderr(&o));
}

#[test]
fn every_shipped_scenario_runs() {
    let files = shipped_scenarios();
    let stems: Vec<String> = files
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    for expected in [
        "tvd_rig_fixed_eta",
        "tvd_rig_fixed_eta_backlash",
        "tvd_rig_din3990_backlash",
        "spur_pair_coulomb",
        "spur_pair_stribeck",
        "tvd_car_fixed_eta",
    ] {
        assert!(
            stems.iter().any(|s| s == expected),
            "{expected} not shipped"
        );
    }
    let out = temp_dir("shipped");
    for file in &files {
        let csv = run_ok(file, &out, "csv");
        let text = std::fs::read_to_string(&csv).unwrap();
        assert!(
            text.starts_with("time [s],"),
            "{}: {}",
            csv.display(),
            &text[..text.len().min(80)]
        );
        let t = Trajectories::read(&csv).unwrap();
        assert!(t.time().len() > 10, "{}: too few rows", csv.display());
        let stem = file.file_stem().unwrap().to_string_lossy();
        let channels: &[&str] = if stem.starts_with("tvd_rig") {
            &[
                "main_motor.w",
                "diff_motor.w",
                "wheel_left.w",
                "wheel_right.tau",
                "tvd.rav.sl_pl.mode",
            ]
        } else if stem.starts_with("tvd_car") {
            &[
                "driveshaft_rr.tau",
                "diff_motor.w",
                "chassis.vx",
                "tvd.rav.sl_pl.mode",
            ]
        } else {
            &["a.w", "b.w", "mesh.force", "mesh.friction", "mesh.mode"]
        };
        for c in channels {
            assert!(t.signal(c).is_some(), "{stem}: no {c}");
        }
    }
}

#[test]
fn mat_format_writes_the_trajectory_layout() {
    let out = temp_dir("mat");
    let mat = run_ok(&scenarios_dir().join("spur_pair_coulomb.json"), &out, "mat");
    let bytes = std::fs::read(&mat).unwrap();
    let int = |i: usize| i32::from_le_bytes(bytes[4 * i..4 * i + 4].try_into().unwrap());
    // The first matrix: Aclass, text (MOPT 51), 4 × 11, real, name length 7 (with the NUL).
    assert_eq!([int(0), int(1), int(2), int(3), int(4)], [51, 4, 11, 0, 7]);
    assert_eq!(&bytes[20..27], b"Aclass\0");
    // Its first column: the first letters of `Atrajectory`, `1.1`, ``, `binTrans`.
    assert_eq!(&bytes[27..31], b"A1 b");
    // The next matrix is `name`.
    let second = 27 + 44;
    assert_eq!(&bytes[second + 20..second + 25], b"name\0");
    // The whole file reads back as the CSV of the same scenario: names, units, values.
    let vars = mat_reader::read_trajectory(&bytes);
    let csv = run_ok(&scenarios_dir().join("spur_pair_coulomb.json"), &out, "csv");
    let table = examples::reference::Trajectories::read(&csv).unwrap();
    let header = std::fs::read_to_string(&csv).unwrap();
    let units: Vec<&str> = header
        .lines()
        .next()
        .unwrap()
        .split(',')
        .map(|h| h.split(" [").nth(1).unwrap_or("").trim_end_matches(']'))
        .collect();
    assert_eq!(vars.len(), table.names.len());
    for (i, var) in vars.iter().enumerate() {
        assert_eq!(var.name, table.names[i]);
        assert_eq!(var.unit, units[i], "{}", var.name);
        let column = &table.columns[i];
        assert_eq!(var.values.len(), column.len(), "{}", var.name);
        for (a, b) in var.values.iter().zip(column) {
            assert!(
                (a - b).abs() <= 1e-12 * b.abs().max(1.0),
                "{}: {a} vs {b}",
                var.name
            );
        }
    }
}

/// Writes `text` as `dir/name.json`, runs it and checks exit code 2 and that stderr names the
/// file, the line (`file:line:`) and each of `mentions` (the field, …).
fn bad_scenario(dir: &Path, name: &str, text: &str, line: usize, mentions: &[&str]) {
    let file = dir.join(format!("{name}.json"));
    std::fs::write(&file, text).unwrap();
    let o = gearsim(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        dir.join("out").to_str().unwrap(),
    ]);
    let err = stderr(&o);
    println!("{name}: {err}");
    assert_eq!(o.status.code(), Some(2), "{name}: {err}");
    let at = format!("{}:{line}:", file.display());
    assert!(err.contains(&at), "{name}: expected `{at}` in: {err}");
    for m in mentions {
        assert!(err.contains(m), "{name}: expected `{m}` in: {err}");
    }
    assert!(!dir.join("out").join(format!("{name}.csv")).exists());
}

const SPUR: &str = r#"{
  "model": "spur_pair",
  "friction": { "law": "coulomb", "mu": 0.05, "peak": 1.0 },
  "stiffness": { "law": "linear", "stiffness_per_width": 2e10, "damping_per_width": 2e7 },
  "inertia_a": 1e-4,
  "inertia_b": 4e-4,
  "drive": { "signal": "ramp", "offset": 5.0, "height": 0.5, "duration": 0.5 },
  "load": { "signal": "constant", "value": 10.0 },
  "end_time": 0.02,
  "options": { "output_interval": 1e-3 }
}
"#;

const RIG: &str = r#"{
  "model": "tvd_rig",
  "configuration": {
    "name": "test",
    "friction": { "law": "din3990", "viscosity": 0.01, "roughness": 0.5e-6, "lubricant": "mineral", "load_factor": 1.0, "minimum_sum_velocity": 0.684 },
    "stiffness": { "law": "linear", "stiffness_per_width": 2e10, "damping_per_width": 2e7 },
    "backlash": 0.0
  },
  "end_time": 0.01
}
"#;

/// `base` with `from` replaced by `to` (which must occur).
fn edit(base: &str, from: &str, to: &str) -> String {
    assert!(base.contains(from), "{from}");
    base.replacen(from, to, 1)
}

#[test]
fn bad_scenarios_name_file_line_and_field() {
    let dir = temp_dir("bad");
    // The bases are good.
    for (name, text) in [("good_spur", SPUR), ("good_rig", RIG)] {
        let file = dir.join(format!("{name}.json"));
        std::fs::write(&file, text).unwrap();
        run_ok(&file, &dir.join("out"), "csv");
    }
    // Unknown law names (library and namespaced).
    bad_scenario(
        &dir,
        "unknown_law",
        &edit(RIG, r#""law": "din3990""#, r#""law": "din3991""#),
        5,
        &[
            "`configuration.friction.law`",
            "unknown variant `din3991`",
            "din3990",
        ],
    );
    bad_scenario(
        &dir,
        "unknown_plugin_law",
        &edit(SPUR, r#""law": "coulomb""#, r#""law": "my_laws::Missing""#),
        3,
        &[
            "`friction.law`",
            "my_laws::Missing",
            "stribeck_friction::Stribeck",
        ],
    );
    // Missing fields: in a law, at the top level.
    bad_scenario(
        &dir,
        "missing_law_field",
        &edit(RIG, r#""viscosity": 0.01, "#, ""),
        5,
        &["`configuration.friction`", "missing field `viscosity`"],
    );
    bad_scenario(
        &dir,
        "missing_top_field",
        &edit(SPUR, "  \"inertia_b\": 4e-4,\n", ""),
        10,
        &["missing field `inertia_b`"],
    );
    // Wrong types: a number given as a string, a signal's value, a law given as a number.
    bad_scenario(
        &dir,
        "wrong_type",
        &edit(SPUR, r#""inertia_a": 1e-4"#, r#""inertia_a": "heavy""#),
        5,
        &[
            "`inertia_a`",
            "invalid type: string \"heavy\", expected f64",
        ],
    );
    bad_scenario(
        &dir,
        "wrong_type_signal",
        &edit(SPUR, r#""value": 10.0"#, r#""value": "ten""#),
        8,
        &["`load.value`", "invalid type: string \"ten\", expected f64"],
    );
    bad_scenario(
        &dir,
        "wrong_type_backlash",
        &edit(RIG, r#""backlash": 0.0"#, r#""backlash": [0.0]"#),
        7,
        &["`configuration.backlash`", "invalid type"],
    );
    // Unknown model, unknown element (a mesh the drive does not have), unknown fields.
    bad_scenario(
        &dir,
        "unknown_model",
        &edit(RIG, r#""tvd_rig""#, r#""tvd_rug""#),
        2,
        &[
            "`model`",
            "unknown variant `tvd_rug`",
            "tvd_rig",
            "spur_pair",
        ],
    );
    let car = std::fs::read_to_string(scenarios_dir().join("tvd_car_fixed_eta.json")).unwrap();
    bad_scenario(
        &dir,
        "unknown_car_field",
        &edit(&car, r#""label": "Fixed eta""#, r#""lable": "Fixed eta""#),
        4,
        &["`run.lable`", "unknown field `lable`", "label"],
    );
    bad_scenario(
        &dir,
        "unknown_mesh",
        &edit(
            RIG,
            "\"backlash\": 0.0\n",
            "\"backlash\": 0.0,\n    \"forcing\": {\n      \"tvd.spur1\": { \"law\": \"none\" },\n      \"tvd.spur9\": { \"law\": \"none\" }\n    }\n",
        ),
        10,
        &[
            "`configuration.forcing.tvd.spur9`",
            "unknown mesh `tvd.spur9`",
            "tvd.spur1",
        ],
    );
    bad_scenario(
        &dir,
        "unknown_field",
        &edit(SPUR, r#""inertia_b""#, r#""inertia_c""#),
        6,
        &["`inertia_c`", "unknown field `inertia_c`", "inertia_b"],
    );
    bad_scenario(
        &dir,
        "unknown_law_field",
        &edit(SPUR, r#""mu": 0.05"#, r#""mu": 0.05, "mew": 0.1"#),
        3,
        &["`friction.mew`", "unknown field `mew`"],
    );
    bad_scenario(
        &dir,
        "unknown_option",
        &edit(
            SPUR,
            r#""output_interval""#,
            r#""rtoll": 1e-6, "output_interval""#,
        ),
        10,
        &["`options.rtoll`", "unknown field `rtoll`"],
    );
    bad_scenario(
        &dir,
        "model_not_first",
        &edit(SPUR, "  \"model\": \"spur_pair\",\n", "").replacen(
            "  \"end_time\"",
            "  \"model\": \"spur_pair\",\n  \"end_time\"",
            1,
        ),
        2,
        &["must be `model`", "found `friction`"],
    );
    // Not JSON at all: the line of the syntax error.
    bad_scenario(
        &dir,
        "syntax",
        &edit(SPUR, r#""inertia_b": 4e-4,"#, r#""inertia_b": 4e-4,,"#),
        6,
        &["key must be a string"],
    );
    // A file that does not exist is wrong input too.
    let o = gearsim(&["run", dir.join("nowhere.json").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("nowhere.json"), "{}", stderr(&o));
}

#[test]
fn model_and_simulation_errors_exit_with_1() {
    let dir = temp_dir("model-errors");
    for (name, text, mention) in [
        (
            "negative_inertia",
            edit(SPUR, r#""inertia_a": 1e-4"#, r#""inertia_a": -1e-4"#),
            "inertia_a",
        ),
        (
            "invalid_law_value",
            edit(SPUR, r#""mu": 0.05"#, r#""mu": -0.05"#),
            "mu",
        ),
        (
            "negative_end_time",
            edit(SPUR, r#""end_time": 0.02"#, r#""end_time": -1.0"#),
            "end_time",
        ),
    ] {
        let file = dir.join(format!("{name}.json"));
        std::fs::write(&file, text).unwrap();
        let o = gearsim(&[
            "run",
            file.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ]);
        let err = stderr(&o);
        println!("{name}: {err}");
        assert_eq!(o.status.code(), Some(1), "{name}: {err}");
        assert!(err.contains(mention), "{name}: {err}");
    }
}

/// Time of the last switch of `mesh.mode` from stuck (0) to forward (1).
fn breakaway(t: &Trajectories) -> (f64, usize) {
    let mode = t.signal("mesh.mode").unwrap();
    let row = (1..mode.len())
        .rev()
        .find(|&i| mode[i - 1] == 0.0 && mode[i] == 1.0)
        .expect("the mesh never broke away");
    (t.time()[row], row)
}

/// The breakaway instant of the shipped spur-pair scenarios for coefficient μ: the drive
/// τ_A = τ₀ + c t (τ₀ = L r_a / r_b, c = 1 N·m/s) reaches τ* = L (r_a + q) / (r_b − q) with the
/// moment factor q(μ) = (1 − η) r_a r_b / (η r_b + r_a), η = 1 − μ H_V (see the plugin's
/// tests/breakaway.rs for the derivation).
fn predicted_breakaway(mu: f64) -> f64 {
    let (alpha, module, width, load, rate) = (20f64.to_radians(), 2e-3, 0.02, 10.0, 1.0);
    let a = WheelParameters::external(20, module, alpha, width)
        .build("a")
        .unwrap();
    let b = WheelParameters::external(40, module, alpha, width)
        .build("b")
        .unwrap();
    let pair = PairGeometry::new(a, b).unwrap();
    let h_v = pair
        .at_centre_distance(pair.nominal_centre_distance)
        .unwrap()
        .loss_factor;
    let (r_a, r_b) = (pair.wheel_a.base_radius, pair.wheel_b.base_radius);
    let eta = 1.0 - mu * h_v;
    let q = (1.0 - eta) * r_a * r_b / (eta * r_b + r_a);
    (load * (r_a + q) / (r_b - q) - load * r_a / r_b) / rate
}

/// Issue 8, acceptance 1: the plugin law runs from a scenario file through `gearsim run` and
/// differs from plain Coulomb (μ = μ_C) as μ(v) predicts: breakaway at the static peak μ_S,
/// sliding at μ_C far above v_S.
#[test]
fn stribeck_scenario_runs_and_differs_from_coulomb_as_mu_v_predicts() {
    let out = temp_dir("stribeck");
    let stribeck = Trajectories::read(&run_ok(
        &scenarios_dir().join("spur_pair_stribeck.json"),
        &out,
        "csv",
    ))
    .unwrap();
    let coulomb = Trajectories::read(&run_ok(
        &scenarios_dir().join("spur_pair_coulomb.json"),
        &out,
        "csv",
    ))
    .unwrap();
    let (mu_s, mu_c) = (0.1, 0.05);
    let (t_s, row_s) = breakaway(&stribeck);
    let (t_c, row_c) = breakaway(&coulomb);
    let (p_s, p_c) = (predicted_breakaway(mu_s), predicted_breakaway(mu_c));
    println!(
        "breakaway: Stribeck {t_s:.9} s (predicted {p_s:.9} s), Coulomb {t_c:.9} s (predicted {p_c:.9} s)"
    );
    // Event rows carry the located instant (the output grid is 1 ms); the start-up transient
    // of the undeformed mesh has died out long before.
    assert!((t_s - p_s).abs() < 1e-6 * p_s, "Stribeck {t_s} vs {p_s}");
    assert!((t_c - p_c).abs() < 1e-6 * p_c, "Coulomb {t_c} vs {p_c}");
    assert!(t_c < 0.6 * t_s);
    // At breakaway the Stribeck mesh holds the μ_S friction, about twice Coulomb's μ_C.
    let friction_at = |t: &Trajectories, row: usize| t.signal("mesh.friction").unwrap()[row];
    let ratio = friction_at(&stribeck, row_s) / friction_at(&coulomb, row_c);
    assert!(
        ratio > 1.8 && ratio < 2.2,
        "friction ratio at breakaway {ratio}"
    );
    // Far above v_S both slide with the μ_C force.
    let last = |t: &Trajectories, name: &str| *t.signal(name).unwrap().last().unwrap();
    let (f_s, f_c) = (
        last(&stribeck, "mesh.friction"),
        last(&coulomb, "mesh.friction"),
    );
    assert!(last(&stribeck, "a.w") > 100.0);
    assert!((f_s - f_c).abs() < 1e-6 * f_c, "{f_s} vs {f_c}");
}
