//! The paper-figure examples: each writes its CSV, PNG and SVG; the numbers behind them.

use examples::cli::ExampleArgs;
use examples::figures::fig05_epicyclic_geometry::{self as fig05, Outlines, Pose, Wheels};
use examples::figures::fig10_motor_torques as fig10;
use std::path::{Path, PathBuf};

fn out_dir(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("gear-figures-{name}-{}", std::process::id()))
}

fn args(name: &str, quick: bool) -> ExampleArgs {
    ExampleArgs {
        out: out_dir(name),
        quick,
    }
}

/// The CSV header of `path`.
fn header(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let first = text.lines().next().unwrap_or_default();
    first.split(',').map(str::to_string).collect()
}

/// PNG (> 10 kB, PNG signature), SVG (an `<svg` element with text) and CSV exist.
fn assert_files(out: &Path, stem: &str) {
    let png = out.join(format!("{stem}.png"));
    let bytes = std::fs::read(&png).unwrap_or_else(|e| panic!("{}: {e}", png.display()));
    assert!(
        bytes.len() > 10_000,
        "{}: {} bytes",
        png.display(),
        bytes.len()
    );
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{}", png.display());
    let svg = out.join(format!("{stem}.svg"));
    let text = std::fs::read_to_string(&svg).unwrap_or_else(|e| panic!("{}: {e}", svg.display()));
    assert!(
        text.contains("<svg") && text.contains("<text"),
        "{}",
        svg.display()
    );
    assert!(out.join(format!("{stem}.csv")).is_file());
}

#[test]
fn fig10_quick_writes_png_svg_and_csv_with_the_motor_torques() {
    let a = args("fig10", true);
    let run = fig10::run(&a).unwrap();
    assert_files(&a.out, fig10::NAME);
    assert_eq!(
        header(&a.out.join("fig10_motor_torques.csv")),
        ["time [s]", "main_motor.tau [N.m]", "diff_motor.tau [N.m]"]
    );
    assert!((run.time.last().unwrap() - 2.0).abs() < 1e-12);
    let svg = std::fs::read_to_string(a.out.join("fig10_motor_torques.svg")).unwrap();
    for text in [
        "main motor",
        "differential motor",
        "time [s]",
        "motor torque [N·m]",
    ] {
        assert!(svg.contains(text), "the SVG lacks `{text}`");
    }
}

/// The motor torques are the references through the 1 ms first-order lag.
#[test]
fn fig10_torques_follow_the_references_through_the_1ms_lag() {
    let a = args("fig10-full", false);
    let run = fig10::run(&a).unwrap();
    let t_lag = 1e-3;
    let at = |name: &str, t: f64| {
        let i = run.time.iter().position(|&s| (s - t).abs() < 1e-9).unwrap();
        run.channel(name).unwrap()[i]
    };
    let e = |x: f64| (-x).exp();
    // Ramp 15 N·m/s: τ = 15 (t − T (1 − e^{−t/T})); after the ramp's end at 1 s the lag
    // closes as 15 − 15 T (e^{−(t−1)/T} − e^{−t/T}).
    let cases = [
        ("main_motor.tau", 0.5, 15.0 * (0.5 - t_lag)),
        (
            "main_motor.tau",
            1.001,
            15.0 - 15.0 * t_lag * (e(1.0) - e(1001.0)),
        ),
        ("main_motor.tau", 10.0, 15.0),
        // Steps: +5 at 2 s, −10 at 4 s, +5 at 6 s.
        ("diff_motor.tau", 1.999, 0.0),
        ("diff_motor.tau", 2.001, 5.0 * (1.0 - e(1.0))),
        ("diff_motor.tau", 2.005, 5.0 * (1.0 - e(5.0))),
        ("diff_motor.tau", 4.001, 5.0 - 10.0 * (1.0 - e(1.0))),
        ("diff_motor.tau", 5.0, -5.0),
    ];
    for (name, t, expected) in cases {
        let got = at(name, t);
        println!("{name} at {t} s: {got:.9} N·m (first-order lag: {expected:.9})");
        assert!(
            (got - expected).abs() < 1e-5,
            "{name} at {t}: {got} vs {expected}"
        );
    }
    // The 0.5 Hz sine after 6 s: amplitude 5/√(1 + (ωT)²), lag ωT rad.
    let w = std::f64::consts::PI;
    for t in [7.5, 8.0, 9.3] {
        let phase = w * (t - 6.0) - (w * t_lag).atan();
        let expected = 5.0 / (1.0 + (w * t_lag).powi(2)).sqrt() * phase.sin();
        let got = at("diff_motor.tau", t);
        assert!(
            (got - expected).abs() < 1e-5,
            "diff at {t}: {got} vs {expected}"
        );
    }
}

#[test]
fn fig05_quick_writes_png_svg_and_csvs() {
    let a = args("fig05", true);
    fig05::run(&a).unwrap();
    assert_files(&a.out, fig05::NAME);
    let mut expected = vec!["time [s]".to_string()];
    let run_columns = header(&a.out.join("fig05_epicyclic_geometry.csv"));
    for c in fig05::CHANNELS {
        let unit = if c.ends_with(".phi") { "rad" } else { "m" };
        expected.push(format!("{c} [{unit}]"));
    }
    assert_eq!(run_columns, expected);
    let outline = a.out.join("fig05_epicyclic_geometry_outline.csv");
    assert_eq!(header(&outline), ["part", "x [m]", "y [m]"]);
    let text = std::fs::read_to_string(&outline).unwrap();
    for part in ["sun", "planet", "ring", "ring_rim", "carrier_arm"] {
        let rows = text
            .lines()
            .filter(|l| l.split(',').next() == Some(part))
            .count();
        assert!(rows >= 2, "{part}: {rows} rows");
    }
}

// --- fig05: do the drawn teeth mesh? --------------------------------------------------------

/// Even-odd point-in-polygon test (closed polygon).
fn inside(p: (f64, f64), polygon: &[(f64, f64)]) -> bool {
    let mut c = false;
    for w in polygon.windows(2) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        if (y0 > p.1) != (y1 > p.1) && p.0 < x0 + (p.1 - y0) / (y1 - y0) * (x1 - x0) {
            c = !c;
        }
    }
    c
}

/// Distance from `p` to the polyline.
fn distance(p: (f64, f64), line: &[(f64, f64)]) -> f64 {
    line.windows(2)
        .map(|w| {
            let ((x0, y0), (x1, y1)) = (w[0], w[1]);
            let (dx, dy) = (x1 - x0, y1 - y0);
            let l2 = dx * dx + dy * dy;
            let t = if l2 > 0.0 {
                (((p.0 - x0) * dx + (p.1 - y0) * dy) / l2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (p.0 - x0 - t * dx).hypot(p.1 - y0 - t * dy)
        })
        .fold(f64::INFINITY, f64::min)
}

/// How far the planet's outline reaches into the sun's teeth and into the ring's teeth (m),
/// and the smallest gap (m) between the planet and each.
struct MeshCheck {
    into_sun: f64,
    into_ring: f64,
    gap_sun: f64,
    gap_ring: f64,
}

fn check(o: &Outlines) -> MeshCheck {
    let mut m = MeshCheck {
        into_sun: 0.0,
        into_ring: 0.0,
        gap_sun: f64::INFINITY,
        gap_ring: f64::INFINITY,
    };
    for &p in &o.planet {
        let (ds, dr) = (distance(p, &o.sun), distance(p, &o.ring));
        if inside(p, &o.sun) {
            m.into_sun = m.into_sun.max(ds);
        } else {
            m.gap_sun = m.gap_sun.min(ds);
        }
        // The ring outline bounds the free space inside the ring.
        if inside(p, &o.ring) {
            m.gap_ring = m.gap_ring.min(dr);
        } else {
            m.into_ring = m.into_ring.max(dr);
        }
    }
    m
}

#[test]
fn fig05_teeth_mesh_in_the_reference_and_the_simulated_configuration() {
    let wheels = Wheels::epicyclic().unwrap();
    let arm = wheels.arm().unwrap();
    assert!((arm - 0.042).abs() < 1e-12);
    let n = 60;
    let reference = check(&Outlines::new(&wheels, &Pose::reference(arm), n).unwrap());
    // The simulated pose (full run: 0.5 s, the sun turned by 5 rad).
    let a = args("fig05-full", false);
    let run = fig05::run(&a).unwrap();
    let last = run.time.len() - 1;
    let pose = Pose::from_run(&run, last).unwrap();
    assert!((pose.planet_centre.0.hypot(pose.planet_centre.1) - arm).abs() < 1e-9);
    let (s, c) = pose.carrier_phi.sin_cos();
    assert!((pose.planet_centre.0 - arm * c).hypot(pose.planet_centre.1 - arm * s) < 1e-9);
    let simulated = check(&Outlines::new(&wheels, &pose, n).unwrap());
    let deformation = |name: &str| run.last(name).unwrap();
    println!(
        "t = {:.3} s: sun {:.4} rad, planet {:.4} rad, carrier {:.4} rad, ring {:.4} rad; \
         deformation sun–planet {:.3e} m, planet–ring {:.3e} m",
        pose.time,
        pose.sun_phi,
        pose.planet_phi,
        pose.carrier_phi,
        pose.ring_phi,
        deformation("sun_planet.deformation"),
        deformation("planet_ring.deformation")
    );
    for (what, m) in [("reference", &reference), ("simulated", &simulated)] {
        println!(
            "{what}: planet into sun {:.2e} m, into ring {:.2e} m; smallest gap to sun {:.2e} m, \
             to ring {:.2e} m",
            m.into_sun, m.into_ring, m.gap_sun, m.gap_ring
        );
        // No visible interference (a pixel of the close-ups is ~20 µm) ...
        assert!(m.into_sun < 5e-6 && m.into_ring < 5e-6, "{what}");
        // ... and the flanks touch: no backlash in the drawing either.
        assert!(m.gap_sun < 5e-6 && m.gap_ring < 5e-6, "{what}");
    }
    // The check bites: turn the planet by half a pitch and the teeth collide by millimetres.
    let mut wrong = Pose::reference(arm);
    wrong.planet_phi = std::f64::consts::PI / 18.0;
    let m = check(&Outlines::new(&wheels, &wrong, n).unwrap());
    println!(
        "planet off by half a pitch: into sun {:.2e} m, into ring {:.2e} m",
        m.into_sun, m.into_ring
    );
    assert!(m.into_sun > 5e-4 && m.into_ring > 5e-4);
}
