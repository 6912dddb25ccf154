//! The planar spring-damper (bushing): an undamped anisotropic one between two free bodies
//! conserves energy, linear and angular momentum; a damped one carries a hanging body's
//! weight at the static deflection m g / c.

use gear_core::InvalidParameter;
use planar_mech::{
    simulate, BodySpec, Joint, ModelBuilder, ModelError, PlanarSpringDamper, Run,
    SimulationOptions, HOUSING,
};

const C: [f64; 3] = [40.0, 15.0, 3.0];

fn options(end: f64) -> SimulationOptions {
    SimulationOptions {
        rtol: 1e-10,
        atol: 1e-12,
        ..SimulationOptions::new(end, 1e-3)
    }
}

fn two_free_bodies() -> Run {
    let mut m = ModelBuilder::new();
    m.body(
        BodySpec::new("a", 2.0, 0.3, HOUSING, Joint::Planar { offset: [0.0, 0.0] })
            .moving(&[0.1, -0.2, 0.5]),
    )
    .body(
        BodySpec::new("b", 1.0, 0.1, HOUSING, Joint::Planar { offset: [0.0, 0.0] })
            .at(&[0.8, 0.3, 0.2])
            .moving(&[-0.3, 0.6, -1.0]),
    )
    .element(
        PlanarSpringDamper::new(
            "bushing",
            ("a", [0.2, 0.1]),
            ("b", [-0.1, 0.0]),
            C,
            [0.0; 3],
        )
        .with_rest([0.4, 0.1, 0.1]),
    );
    simulate(m.build().unwrap(), &options(5.0)).unwrap()
}

#[test]
fn an_undamped_bushing_conserves_energy_and_momentum() {
    let run = two_free_bodies();
    let ch = |n: &str| run.channel(n).unwrap();
    let (mass, inertia) = ([2.0, 1.0], [0.3, 0.1]);
    let n = run.time.len();
    let at = |k: usize| {
        let (mut energy, mut p, mut l) = (0.0, [0.0; 2], 0.0);
        for (i, body) in ["a", "b"].iter().enumerate() {
            let get = |c: &str| ch(&format!("{body}.{c}"))[k];
            let (x, y, vx, vy, w) = (get("x"), get("y"), get("vx"), get("vy"), get("w"));
            energy += 0.5 * mass[i] * (vx * vx + vy * vy) + 0.5 * inertia[i] * w * w;
            p[0] += mass[i] * vx;
            p[1] += mass[i] * vy;
            l += mass[i] * (x * vy - y * vx) + inertia[i] * w;
        }
        let f = ["fx", "fy", "tau"].map(|c| ch(&format!("bushing.{c}"))[k]);
        energy += (0..3).map(|i| 0.5 * f[i] * f[i] / C[i]).sum::<f64>();
        (energy, p, l)
    };
    let (e0, p0, l0) = at(0);
    let (mut worst_e, mut worst_p, mut worst_l) = (0.0f64, 0.0f64, 0.0f64);
    for k in 0..n {
        let (e, p, l) = at(k);
        worst_e = worst_e.max((e - e0).abs());
        worst_p = worst_p.max((p[0] - p0[0]).abs().max((p[1] - p0[1]).abs()));
        worst_l = worst_l.max((l - l0).abs());
    }
    println!("E0 {e0:.4} J: drift {worst_e:.2e} J, momentum {worst_p:.2e}, angular {worst_l:.2e}");
    // The spring is loaded: the bodies exchange energy with it.
    let f_max = ch("bushing.fx").iter().fold(0.0f64, |m, f| m.max(f.abs()));
    assert!(f_max > 1.0, "{f_max} N");
    assert!(worst_e < 1e-6 * e0, "{worst_e} J of {e0} J");
    assert!(worst_p < 1e-9, "{worst_p}");
    assert!(worst_l < 1e-8, "{worst_l}");
}

#[test]
fn a_hanging_body_settles_at_the_static_deflection() {
    let mut m = ModelBuilder::new();
    m.gravity([0.0, -9.81])
        .body(
            BodySpec::new(
                "body",
                0.5,
                0.1,
                HOUSING,
                Joint::Planar { offset: [0.0, 0.0] },
            )
            .at(&[1.0, 1.0, 0.0]),
        )
        .element(PlanarSpringDamper::new(
            "mount",
            (HOUSING, [-1.0, 0.0]),
            ("body", [0.0, 0.0]),
            [5.0, 20.0, 0.0],
            [2.0, 2.0, 0.0],
        ));
    let run = simulate(m.build().unwrap(), &options(40.0)).unwrap();
    let (x, y) = (run.last("body.x").unwrap(), run.last("body.y").unwrap());
    assert!((x + 1.0).abs() < 1e-6, "{x}");
    assert!((y + 0.5 * 9.81 / 20.0).abs() < 1e-6, "{y}");
}

#[test]
fn a_negative_stiffness_is_rejected_by_name() {
    let mut m = ModelBuilder::new();
    m.body(BodySpec::new(
        "body",
        1.0,
        0.1,
        HOUSING,
        Joint::Planar { offset: [0.0, 0.0] },
    ))
    .element(PlanarSpringDamper::new(
        "mount",
        (HOUSING, [0.0, 0.0]),
        ("body", [0.0, 0.0]),
        [5.0, -1.0, 0.0],
        [0.0; 3],
    ));
    let err = m.build().unwrap_err();
    assert!(
        matches!(&err, ModelError::InvalidParameter(InvalidParameter { field, value, .. }) if field == "mount.stiffness_y" && *value == -1.0),
        "{err}"
    );
}
