//! Out-of-tree use: a fresh crate outside the workspace, with path dependencies on our crates,
//! defines its own friction law (typetag-registered under a namespaced name, with a catalogue
//! entry), builds a spur pair with it, simulates and prints the steady pinion speed — proving
//! the public API is enough (nothing needed is `pub(crate)`). A second fresh crate ships its
//! own five-line `gearsim` with its law linked, lists the law with `laws` and runs a model
//! file that uses it.
//!
//! The crate gets a copy of the workspace's Cargo.lock (the same dependency versions) and builds
//! into the workspace's target directory with the workspace's dev profile, so it reuses the
//! compiled dependencies whose features agree with the workspace's (cargo releases its lock on
//! the target directory before it runs the tests). Many do not: a fresh crate's graph is
//! smaller, so some crates lose features the workspace unifies into them (syn's `extra-traits`,
//! matrixmultiply's `cgemm`, …) and are compiled again with everything above them — in fresh
//! CI runs both crates together took 288–402 s of this test. `GEAR_OUT_OF_TREE_TARGET` overrides the
//! target directory.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use gear_core::{PairGeometry, WheelParameters};

const MAIN: &str = r##"//! A user's drive model with its own tooth-friction law.

use gear_core::catalogue::{friction_laws, verify_round_trip, FrictionLawEntry};
use gear_core::{FrictionLaw, GearContact, GearError, MeshState, PairGeometry, WheelParameters};
use gear_elasticity::Linear;
use gear_forcing::NoError;
use planar_mech::{
    simulate, AppliedTorque, BodySpec, GearMesh, Joint, ModelBuilder, Signal, SimulationOptions,
    HOUSING,
};
use serde::{Deserialize, Serialize};

// LAW

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let laws = friction_laws();
    verify_round_trip(&laws)?;
    for law in &laws {
        println!("law {}", law.name);
    }
    // The law as a scenario file would name it.
    let law: Box<dyn FrictionLaw> =
        serde_json::from_str(r#"{"law": "my_drive::SpeedDrag", "coefficient": 1e4}"#)?;

    let alpha = 20f64.to_radians();
    let pinion = WheelParameters::external(20, 2e-3, alpha, 0.02).build("pinion")?;
    let wheel = WheelParameters::external(40, 2e-3, alpha, 0.02).build("wheel")?;
    let pair = PairGeometry::new(pinion, wheel)?;
    let a = pair.nominal_centre_distance;
    let stiffness = Linear::new(1e8 / 0.02, 2e3 / 0.02)?;
    let contact = GearContact::new(pair, law, Box::new(stiffness), Box::new(NoError));

    let mut m = ModelBuilder::new();
    m.body(BodySpec::new("pinion", 0.2, 1e-4, HOUSING, Joint::revolute(0.0, 0.0)))
        .body(BodySpec::new("wheel", 0.8, 4e-4, HOUSING, Joint::revolute(a, 0.0)))
        .element(GearMesh::new("mesh", "pinion", "wheel", contact))
        .element(AppliedTorque::new("drive", "pinion", Signal::constant(1.0)));
    let options = SimulationOptions {
        rtol: 1e-9,
        atol: 1e-12,
        ..SimulationOptions::new(0.05, 1e-3)
    };
    let run = simulate(m.build()?, &options)?;
    let w = run.last("pinion.w").ok_or("no channel pinion.w")?;
    println!("pinion.w {w:.12e}");
    Ok(())
}
"##;

/// The same pair, drive and law in closed form: at steady state the mesh does not deflect
/// (ω_B = −ω_A r_bA / r_bB) and the drive power is the friction loss,
/// τ ω_A = c v_g², v_g = (ω_A − ω_B) ḡ, so ω_A = τ / (c ḡ² (1 + r_bA / r_bB)²).
fn expected_pinion_speed() -> f64 {
    let alpha = 20f64.to_radians();
    let pinion = WheelParameters::external(20, 2e-3, alpha, 0.02)
        .build("pinion")
        .unwrap();
    let wheel = WheelParameters::external(40, 2e-3, alpha, 0.02)
        .build("wheel")
        .unwrap();
    let pair = PairGeometry::new(pinion, wheel).unwrap();
    let lever = pair
        .at_centre_distance(pair.nominal_centre_distance)
        .unwrap()
        .friction_lever;
    let ratio = pair.wheel_a.base_radius / pair.wheel_b.base_radius;
    1.0 / (1e4 * lever * lever * (1.0 + ratio).powi(2))
}

/// A TOML basic string holding `path` (forward slashes, quotes escaped).
fn toml_path(path: &Path) -> String {
    format!(
        "\"{}\"",
        path.display()
            .to_string()
            .replace('\\', "/")
            .replace('"', "\\\"")
    )
}

/// The user's friction law, viscous F_t = c |v_g|, registered as `name` with its catalogue
/// entry (`summary`): the code that [`MAIN`] and [`LAWS`] hold at their `// LAW` line.
fn law(name: &str, summary: &str) -> String {
    LAW.replace("{NAME}", name).replace("{SUMMARY}", summary)
}

const LAW: &str = r##"/// Viscous tooth friction F_t = c |v_g| (N), c in N·s/m: the user's own law.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedDrag {
    coefficient: f64,
}

#[typetag::serde(name = "{NAME}")]
impl FrictionLaw for SpeedDrag {
    fn sliding_force(&self, mesh: &MeshState) -> f64 {
        self.coefficient * mesh.sliding_speed.abs()
    }

    fn validate(&self) -> Result<(), GearError> {
        gear_core::require_non_negative("coefficient", self.coefficient)?;
        Ok(())
    }
}

gear_core::inventory::submit! {
    FrictionLawEntry {
        name: "{NAME}",
        summary: "viscous tooth friction F_t = c |v_g| ({SUMMARY})",
        default: || Box::new(SpeedDrag { coefficient: 1e4 }),
    }
}

"##;

/// The published package of a workspace directory (the import name stays the directory's,
/// `gear-core` → `gear_core`, as docs/extending.md's dependency lines write it).
fn package(dir: &str) -> &str {
    match dir {
        "gear-core" => "geardyn-core",
        "gear-elasticity" => "geardyn-elasticity",
        "gear-forcing" => "geardyn-forcing",
        "planar-mech" => "geardyn-planar",
        other => other,
    }
}

fn manifest(workspace: &Path, name: &str, crates: &[&str]) -> String {
    let dep = |name: &str| {
        format!(
            "{name} = {{ package = \"{}\", path = {} }}\n",
            package(name),
            toml_path(&workspace.join(name))
        )
    };
    let s = String::from(
        "[package]\n\
         name = \"{name}\"\n\
         version = \"0.1.0\"\n\
         edition = \"2021\"\n\
         publish = false\n\n\
         # Its own workspace root, wherever the temp dir is.\n\
         [workspace]\n\n\
         [dependencies]\n",
    );
    let mut s = s.replace("{name}", name);
    for name in crates {
        s.push_str(&dep(name));
    }
    s.push_str(
        "serde = { version = \"1\", features = [\"derive\"] }\n\
         serde_json = \"1\"\n\
         typetag = \"0.2\"\n\n\
         # The workspace's dev profile, so the compiled dependencies are shared.\n",
    );
    s.push_str(&dev_profile(workspace));
    s
}

/// The workspace manifest's `[profile.dev]` section, verbatim: the fresh crate must build the
/// dependencies (ours among them) with the same settings to share them (with other settings
/// cargo builds them all again).
fn dev_profile(workspace: &Path) -> String {
    let text = std::fs::read_to_string(workspace.join("Cargo.toml")).expect("workspace manifest");
    let mut out = String::new();
    let mut copy = false;
    for line in text.lines() {
        if line.starts_with('[') {
            copy = line == "[profile.dev]";
        }
        if copy && !line.starts_with('#') {
            out.push_str(line);
            out.push('\n');
        }
    }
    assert!(
        out.contains("[profile.dev]"),
        "no [profile.dev] in the workspace manifest"
    );
    out
}

/// The target directory this test was built in, so the fresh crate reuses its dependencies:
/// `GEAR_OUT_OF_TREE_TARGET`, else `CARGO_TARGET_DIR`, else the one holding this test binary
/// (`<target>/<profile>/deps/out_of_tree-…`, recognised by cargo's `CACHEDIR.TAG`), else
/// `<workspace>/target`.
fn target_dir(workspace: &Path) -> PathBuf {
    let from_env = ["GEAR_OUT_OF_TREE_TARGET", "CARGO_TARGET_DIR"]
        .iter()
        .find_map(std::env::var_os)
        .map(PathBuf::from);
    let from_exe = || {
        let exe = std::env::current_exe().ok()?;
        let target = exe.parent()?.parent()?.parent()?;
        target
            .join("CACHEDIR.TAG")
            .is_file()
            .then(|| target.to_path_buf())
    };
    from_env
        .or_else(from_exe)
        .unwrap_or_else(|| workspace.join("target"))
}

fn cargo_run(dir: &Path, target: &Path, offline: bool, args: &[&str]) -> Output {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.arg("run").arg("--quiet");
    if offline {
        cmd.arg("--offline");
    }
    cmd.args(args)
        .current_dir(dir)
        .env("CARGO_TARGET_DIR", target)
        .output()
        .expect("could not start cargo")
}

/// `cargo run` in `dir` (offline first, online if a dependency is not cached); panics with
/// cargo's output unless it succeeds; returns stdout.
fn cargo_run_ok(dir: &Path, target: &Path, args: &[&str]) -> String {
    let started = std::time::Instant::now();
    let mut out = cargo_run(dir, target, true, args);
    if !out.status.success() && String::from_utf8_lossy(&out.stderr).contains("offline") {
        out = cargo_run(dir, target, false, args);
    }
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    println!(
        "cargo run {args:?} in {} ({:.1} s, target {}):\n{stdout}{stderr}",
        dir.display(),
        started.elapsed().as_secs_f64(),
        target.display()
    );
    assert!(out.status.success(), "the fresh crate failed: {stderr}");
    stdout
}

/// A fresh crate at `dir` with `files` (path, text), the given dependencies and the workspace's
/// Cargo.lock.
fn fresh_crate(workspace: &Path, dir: &Path, name: &str, crates: &[&str], files: &[(&str, &str)]) {
    let _ = std::fs::remove_dir_all(dir);
    for (path, text) in files {
        let path = dir.join(path);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, text).unwrap();
    }
    std::fs::write(dir.join("Cargo.toml"), manifest(workspace, name, crates)).unwrap();
    std::fs::copy(workspace.join("Cargo.lock"), dir.join("Cargo.lock")).unwrap();
}

#[test]
fn a_fresh_crate_builds_and_simulates_a_spur_pair_with_its_own_law() {
    let manifest_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let workspace = manifest_dir.parent().expect("examples/ has a parent");
    let dir = std::env::temp_dir().join(format!("gear-out-of-tree-{}", std::process::id()));
    let crates = [
        "gear-core",
        "gear-elasticity",
        "gear-forcing",
        "planar-mech",
    ];
    let main = MAIN.replace("// LAW\n", &law("my_drive::SpeedDrag", "out-of-tree test"));
    fresh_crate(
        workspace,
        &dir,
        "my-drive",
        &crates,
        &[("src/main.rs", &main)],
    );
    let stdout = cargo_run_ok(&dir, &target_dir(workspace), &[]);

    // Its law is linked and listed (and only its own: it names no law crate of ours).
    let laws: Vec<&str> = stdout
        .lines()
        .filter_map(|l| l.strip_prefix("law "))
        .collect();
    assert_eq!(laws, ["my_drive::SpeedDrag"]);
    let w: f64 = stdout
        .lines()
        .find_map(|l| l.strip_prefix("pinion.w "))
        .expect("no pinion.w line")
        .trim()
        .parse()
        .unwrap();
    let expected = expected_pinion_speed();
    println!(
        "steady pinion speed {w:.9} rad/s, closed form {expected:.9} rad/s, relative error {:.1e}",
        (w - expected) / expected
    );
    assert!((w - expected).abs() < 1e-8 * expected, "{w} vs {expected}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The user's law crate: the friction law of [`law`] and `link()` for binaries.
const LAWS: &str = r##"//! A user's tooth-friction law.

use gear_core::catalogue::FrictionLawEntry;
use gear_core::{FrictionLaw, GearError, MeshState};
use serde::{Deserialize, Serialize};

// LAW

/// Names this crate so that a binary links its registrations.
#[inline(never)]
pub fn link() {}
"##;

/// The user's own `gearsim`: five lines.
const USER_GEARSIM: &str = "use std::process::ExitCode;

fn main() -> ExitCode {
    my_laws::link();
    gearsim::cli::main()
}
";

/// A spur pair whose mesh uses the user's law (the pair and drive of [`MAIN`]).
const USER_MODEL: &str = r#"{
  "bodies": [
    {"name": "pinion", "mass": 0.2, "inertia": 1e-4, "parent": "housing",
     "joint": {"joint": "revolute", "offset": [0.0, 0.0]}},
    {"name": "wheel", "mass": 0.8, "inertia": 4e-4, "parent": "housing",
     "joint": {"joint": "revolute", "offset": [0.06, 0.0]}}
  ],
  "elements": [
    {"element": "gear_mesh", "name": "mesh",
     "wheel_a": {"body": "pinion", "teeth": 20, "module": 0.002, "pressure_angle": 0.3490658503988659, "face_width": 0.02},
     "wheel_b": {"body": "wheel", "teeth": 40, "module": 0.002, "pressure_angle": 0.3490658503988659, "face_width": 0.02},
     "friction": {"law": "my_laws::SpeedDrag", "coefficient": 1e4},
     "stiffness": {"law": "linear", "stiffness_per_width": 5e9, "damping_per_width": 1e5}},
    {"element": "applied_torque", "name": "drive", "body": "pinion",
     "torque": {"signal": "constant", "value": 1.0}}
  ],
  "simulation": {"end_time": 0.05, "rtol": 1e-9, "atol": 1e-12},
  "output": {"channels": ["pinion.w"]}
}
"#;

#[test]
fn a_user_crate_ships_its_own_gearsim_with_its_law() {
    let manifest_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let workspace = manifest_dir.parent().expect("examples/ has a parent");
    let dir = std::env::temp_dir().join(format!("gear-out-of-tree-cli-{}", std::process::id()));
    fresh_crate(
        workspace,
        &dir,
        "my-laws",
        &["gear-core", "gearsim"],
        &[
            (
                "src/lib.rs",
                &LAWS.replace(
                    "// LAW\n",
                    &law("my_laws::SpeedDrag", "out-of-tree gearsim test"),
                ),
            ),
            ("src/bin/gearsim.rs", USER_GEARSIM),
            ("model.json", USER_MODEL),
        ],
    );
    let target = target_dir(workspace);
    let laws = cargo_run_ok(&dir, &target, &["--bin", "gearsim", "--", "laws"]);
    let line = laws
        .lines()
        .find(|l| l.split_whitespace().next() == Some("my_laws::SpeedDrag"))
        .unwrap_or_else(|| panic!("the user's law is not listed:\n{laws}"));
    assert!(line.contains("out-of-tree gearsim test"), "{line}");
    assert!(
        laws.contains("din3990"),
        "the library's laws are listed too"
    );

    let out = dir.join("out");
    let report = cargo_run_ok(
        &dir,
        &target,
        &[
            "--bin",
            "gearsim",
            "--",
            "run",
            "model.json",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert!(report.contains("solver statistics"), "{report}");
    let csv = std::fs::read_to_string(out.join("model.csv")).unwrap();
    let w: f64 = csv
        .lines()
        .last()
        .and_then(|l| l.split(',').nth(1))
        .and_then(|v| v.parse().ok())
        .expect("a pinion.w column");
    // The same steady state as the Rust model of the first test (the drive power is the
    // friction loss), reached through the model file.
    let expected = expected_pinion_speed();
    println!("steady pinion speed from the model file {w:.9} rad/s, closed form {expected:.9}");
    assert!((w - expected).abs() < 1e-6 * expected, "{w} vs {expected}");
    let _ = std::fs::remove_dir_all(&dir);
}
