//! A model that no example contains, written only as a model file
//! (`examples/models/two_stage_planetary.toml`), run with `gearsim run`: its Willis ratios at
//! the steady state and its power balance over the run.

use std::path::Path;
use std::process::Command;

use gearsim::model::LoadedModel;
use gearsim::result::{read_result, ResultFile};

fn model_path() -> &'static Path {
    Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/models/two_stage_planetary.toml"
    ))
}

fn run() -> ResultFile {
    let out = std::env::temp_dir().join(format!("gearsim-planetary-{}", std::process::id()));
    let status = Command::new(env!("CARGO_BIN_EXE_gearsim"))
        .arg("run")
        .arg(model_path())
        .arg("--out")
        .arg(&out)
        .status()
        .expect("gearsim starts");
    assert!(status.success());
    read_result(&out.join("two_stage_planetary.csv")).unwrap()
}

/// ∫ f dt by the trapezoidal rule on the result's grid.
fn integral(time: &[f64], f: &[f64]) -> f64 {
    time.windows(2)
        .zip(f.windows(2))
        .map(|(t, y)| 0.5 * (t[1] - t[0]) * (y[0] + y[1]))
        .sum()
}

#[test]
fn willis_ratios_and_the_power_balance_hold() {
    let r = run();
    let last = |name: &str| *r.channel(name).unwrap().last().unwrap();
    let product = |a: &str, b: &str| -> Vec<f64> {
        let (a, b) = (r.channel(a).unwrap(), r.channel(b).unwrap());
        a.iter().zip(b).map(|(x, y)| x * y).collect()
    };

    // Willis, ring fixed: ω_c / ω_s = z_s / (z_s + z_r); planet (ω_p − ω_c)/(ω_s − ω_c) = −z_s/z_p.
    let (w_s1, w_c1, w_p1) = (last("input.w"), last("carrier1.w"), last("planet1.w"));
    let (w_s2, w_c2, w_p2) = (last("sun2.w"), last("carrier2.w"), last("planet2.w"));
    assert!(w_s1 > 100.0, "the input runs up: {w_s1} rad/s");
    for (what, got, want) in [
        ("stage 1 carrier / sun", w_c1 / w_s1, 24.0 / 84.0),
        (
            "stage 1 planet",
            (w_p1 - w_c1) / (w_s1 - w_c1),
            -24.0 / 18.0,
        ),
        ("stage 2 sun = stage 1 carrier", w_s2 / w_c1, 1.0),
        ("stage 2 carrier / sun", w_c2 / w_s2, 20.0 / 90.0),
        (
            "stage 2 planet",
            (w_p2 - w_c2) / (w_s2 - w_c2),
            -20.0 / 25.0,
        ),
        ("overall", w_c2 / w_s1, 4.0 / 63.0),
    ] {
        assert!(
            (got / want - 1.0).abs() < 1e-6,
            "{what}: {got} against {want} ({:e})",
            got / want - 1.0
        );
    }

    // Power balance: input work = output work + kinetic energy + dissipated + stored.
    let t = &r.time;
    let input = integral(t, &product("drive.tau", "input.w"));
    let output = integral(t, &product("load.tau", "load.w_rel"));
    let coupling = integral(t, &product("coupling.tau", "coupling.w_rel"));
    let bearing = integral(t, r.channel("input_bearing.loss_power").unwrap());
    let meshes = ["s1_p1", "p1_r1", "s2_p2", "p2_r2"];
    let mut mesh_loss = 0.0;
    let mut mesh_strain = 0.0;
    for m in meshes {
        mesh_loss += integral(t, r.channel(&format!("{m}.loss_power")).unwrap());
        mesh_loss += integral(t, r.channel(&format!("{m}.damping_power")).unwrap());
        // Steady at the end: the force is elastic, the strain energy ½ F δ of the linear law.
        mesh_strain += 0.5 * last(&format!("{m}.force")) * last(&format!("{m}.deformation"));
    }
    let model = LoadedModel::read(model_path()).unwrap().model;
    let kinetic: f64 = model
        .bodies
        .iter()
        .map(|b| {
            let v = |c: &str| {
                r.channel(&format!("{}.{c}", b.name))
                    .map_or(0.0, |c| *c.last().unwrap())
            };
            0.5 * b.mass * (v("vx").powi(2) + v("vy").powi(2)) + 0.5 * b.inertia * v("w").powi(2)
        })
        .sum();
    let losses = bearing + mesh_loss;
    let balance = output + coupling + kinetic + losses + mesh_strain;
    println!(
        "input {input:.6} J = output {output:.6} + coupling {coupling:.6} + kinetic {kinetic:.6} \
         + bearing {bearing:.6} + meshes {mesh_loss:.6} + strain {mesh_strain:.3e}; \
         relative error {:.2e}",
        balance / input - 1.0
    );
    assert!(
        losses > 0.005 * input,
        "the laws dissipate: {losses} J of {input} J"
    );
    assert!(
        (balance / input - 1.0).abs() < 1e-6,
        "power balance off by {:e}",
        balance / input - 1.0
    );
}
