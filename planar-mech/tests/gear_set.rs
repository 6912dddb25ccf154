//! A gear set's meshes stick and slip together: one lock for the set's internal motion, held
//! up to the summed limits of its meshes.

mod common;

use common::*;
use gear_core::{FrictionLaw, GearContact, PairGeometry};
use gear_friction::{Coulomb, LossTable};
use planar_mech::{
    simulate, AppliedTorque, BodySpec, GearMesh, GearSet, Joint, Model, ModelBuilder, ModelError,
    Run, Signal, SimulationOptions, HOUSING,
};

const K: f64 = 1e8;
/// w_small of the planetary set, rad/s: above the teeth's elastic creep while the ramp loads
/// them (≈ 8e-6 rad/s here), so the meshes the lock does not hold slide the set's way.
const SET_SPEED_THRESHOLD: f64 = 1e-4;
const D: f64 = 2e3;

fn contact(pair: PairGeometry, law: Box<dyn FrictionLaw>) -> GearContact {
    lossy_contact(pair, law, K, D)
}

fn run(model: Model, end: f64) -> Run {
    let options = SimulationOptions {
        rtol: 1e-9,
        atol: 1e-12,
        ..SimulationOptions::new(end, 1e-3)
    };
    simulate(model, &options).unwrap()
}

/// Time of the first break-away (a friction mode `forward` or `backward`) of `element`.
fn break_away(run: &Run, element: &str) -> Option<f64> {
    run.events
        .iter()
        .find(|e| e.element == element && matches!(e.mode, "forward" | "backward"))
        .map(|e| e.time)
}

/// A 20/40 pair driven by a slow torque ramp against a load: as a one-mesh set it switches
/// at the same instants between the same modes and ends in the same state as the plain mesh.
#[test]
fn a_one_mesh_set_is_the_mesh() {
    let build = |as_set: bool| {
        let p = pair(20, 40, false);
        let [a, b] = spur_bodies(p.nominal_centre_distance, 1e-3, 4e-3);
        let law = Box::new(Coulomb::new(0.1, 1.2).unwrap());
        let mesh = GearMesh::new("mesh", "a", "b", contact(p, law));
        let mut m = ModelBuilder::new();
        m.body(a).body(b);
        if as_set {
            m.element(GearSet::new("mesh", vec![mesh]));
        } else {
            m.element(mesh);
        }
        m.element(AppliedTorque::new(
            "drive",
            "a",
            Signal::Ramp {
                height: 2.0,
                duration: 0.2,
                offset: 2.0,
                start_time: 0.0,
            },
        ))
        .element(AppliedTorque::new("load", "b", Signal::constant(4.0)));
        run(m.build().unwrap(), 0.3)
    };
    let (plain, set) = (build(false), build(true));
    println!(
        "events: mesh {:?}\n        set {:?}",
        plain.events, set.events
    );
    assert!(plain.events.len() >= 3);
    assert_eq!(plain.events.len(), set.events.len());
    for (p, s) in plain.events.iter().zip(&set.events) {
        assert_eq!((p.element.as_str(), p.mode), (s.element.as_str(), s.mode));
        assert!((p.time - s.time).abs() < 1e-9, "{} vs {}", p.time, s.time);
    }
    let (w_plain, w_set) = (plain.last("a.w").unwrap(), set.last("a.w").unwrap());
    assert!(
        (w_plain - w_set).abs() < 1e-6 * w_plain.abs(),
        "{w_plain} vs {w_set}"
    );
}

/// No-load torque τ₀ of each mesh of the planetary set, N·m.
const TAU0: f64 = 0.2;

/// Sun 20, planet 20, fixed ring 60, free carrier; each mesh holds a no-load torque τ₀
/// (LossyGear table, η = 1); a torque ramp of 1 N·m/s on the sun. The set's lock between the
/// wheels `lock_between` (default: the first mesh's).
fn planetary(lock_between: Option<[&str; 2]>) -> ModelBuilder {
    let tau0 = TAU0;
    let law = || {
        Box::new(LossTable::new(vec![[0.0, 1.0, 1.0, tau0, tau0]]).unwrap()) as Box<dyn FrictionLaw>
    };
    let sun_planet = pair(20, 20, false);
    let planet_ring = pair(20, 60, true);
    let arm = sun_planet.nominal_centre_distance;
    let mut m = ModelBuilder::new();
    m.body(BodySpec::new(
        "sun",
        0.3,
        1e-4,
        HOUSING,
        Joint::revolute(0.0, 0.0),
    ))
    .body(BodySpec::new(
        "carrier",
        0.5,
        1e-3,
        HOUSING,
        Joint::revolute(0.0, 0.0),
    ))
    .body(BodySpec::new(
        "planet",
        0.3,
        1e-4,
        "carrier",
        Joint::revolute(arm, 0.0),
    ))
    .body(BodySpec::new(
        "ring",
        1.0,
        1e-2,
        HOUSING,
        Joint::Rigid {
            offset: [0.0, 0.0],
            angle: 0.0,
        },
    ))
    .element({
        let set = GearSet::new(
            "set",
            vec![
                GearMesh::new("sp", "sun", "planet", contact(sun_planet, law())),
                GearMesh::new("pr", "planet", "ring", contact(planet_ring, law())),
            ],
        )
        .with_speed_threshold(SET_SPEED_THRESHOLD);
        match lock_between {
            Some([p, q]) => set.with_lock_between(p, q),
            None => set,
        }
    })
    .element(AppliedTorque::new(
        "drive",
        "sun",
        Signal::Ramp {
            height: 1.0,
            duration: 1.0,
            offset: 0.0,
            start_time: 0.0,
        },
    ));
    m
}

/// The planetary set under its ramp: while stuck no mesh slides (the wheels move only by the
/// teeth's elastic deflection); the set breaks away when the sun torque's virtual power on
/// the set's motion reaches the summed limits, τ_s ∂ω_s/∂w = Σ |r_i| L_i. With
/// L_i = τ₀ /(1 + k/i) this is τ_s = τ₀ (1 + z_s/z_p)/(1 + z_s/z_r) = 1.5 τ₀ — twice what the
/// sun–planet mesh alone would hold (0.75 τ₀). After the first tooth vibrations the set
/// slides steadily, every mesh the set's way.
fn holds_up_to_the_summed_limits(lock_between: Option<[&str; 2]>) -> Run {
    let tau0 = TAU0;
    let end: f64 = std::env::var("END")
        .map(|v| v.parse().unwrap())
        .unwrap_or(0.5);
    let run = run(planetary(lock_between).build().unwrap(), end);
    let t = break_away(&run, "set").unwrap();
    println!(
        "break-away at {t} s: {} events, the last at {:?}",
        run.events.len(),
        run.events.last().map(|e| e.time)
    );
    assert!((t - 1.5 * tau0).abs() < 1e-3 * tau0, "{t}");
    // Held before: no mesh slid.
    for channel in ["sun.w", "planet.w", "carrier.w"] {
        let held = run
            .time
            .iter()
            .zip(run.channel(channel).unwrap())
            .filter(|(time, _)| **time < 0.99 * t)
            .fold(0.0f64, |m, (_, w)| m.max(w.abs()));
        assert!(held < 5e-5, "{channel}: {held}");
    }
    // After the first tooth vibrations the set slides steadily, every mesh the set's way
    // (the sun–planet mesh forwards, the planet–ring mesh backwards: r = −1/3).
    assert!(
        run.events.iter().all(|e| e.time < t + 1e-3),
        "events after {}: {:?}",
        t + 1e-3,
        run.events.last()
    );
    let slide = |a: &str, b: &str| {
        run.last(&format!("{a}.w")).unwrap() - run.last(&format!("{b}.w")).unwrap()
    };
    let (w_sp, w_pr) = (slide("sun", "planet"), slide("planet", "ring"));
    println!("sliding: sun–planet {w_sp} rad/s, planet–ring {w_pr} rad/s");
    assert!(w_sp > 0.0 && w_pr < 0.0);
    assert!((w_pr / w_sp + 1.0 / 3.0).abs() < 1e-3, "{}", w_pr / w_sp);
    assert!(run.last("set.mode").unwrap() == 1.0);
    run
}

#[test]
fn the_set_holds_up_to_the_summed_limits_of_its_meshes() {
    holds_up_to_the_summed_limits(None);
}

/// Held between the sun and the ring instead of across the sun–planet mesh, the set has the
/// same limit (the lock moment is referred to the first mesh by rigid rolling) and holds
/// and slides the same way. The planet's tooth vibration after the break-away is in neither
/// its speed nor its lock: it sticks and slips three times in all (held across the sun–planet
/// mesh, ≈ 700 times in the 0.1 ms after the break-away).
#[test]
fn held_between_sun_and_ring_the_set_has_the_same_limit() {
    let run = holds_up_to_the_summed_limits(Some(["sun", "ring"]));
    let switches = run
        .events
        .iter()
        .filter(|e| e.element == "set" && matches!(e.mode, "forward" | "stuck" | "backward"))
        .count();
    assert!(switches <= 3, "{switches} switches: {:?}", run.events);
}

/// The lock's wheels must be wheels of the set that turn at different rates in rigid
/// rolling: the error names the set, the field and the wheels.
#[test]
fn a_lock_between_wheels_that_cannot_hold_the_set_is_an_error() {
    for (wheels, expected) in [
        (["sun", "carrier"], "`carrier` is not a wheel"),
        (["planet", "planet"], "turn together"),
    ] {
        let err = planetary(Some(wheels)).build().unwrap_err();
        println!("{err}");
        assert!(
            matches!(&err, ModelError::InvalidElement { element, reason }
            if element == "set" && reason.contains("lock_between") && reason.contains(expected)),
            "{err}"
        );
    }
}

/// Meshes that share no wheel are no set: the error names the set and the mesh.
#[test]
fn unconnected_meshes_are_an_error() {
    let p = pair(20, 40, false);
    let a = p.nominal_centre_distance;
    let law = || Box::new(Coulomb::new(0.1, 1.0).unwrap()) as Box<dyn FrictionLaw>;
    let [body_a, body_b] = spur_bodies(a, 1e-3, 4e-3);
    let mut m = ModelBuilder::new();
    m.body(body_a)
        .body(body_b)
        .body(BodySpec::new(
            "c",
            0.5,
            1e-3,
            HOUSING,
            Joint::revolute(0.0, 1.0),
        ))
        .body(BodySpec::new(
            "d",
            1.0,
            4e-3,
            HOUSING,
            Joint::revolute(a, 1.0),
        ))
        .element(GearSet::new(
            "set",
            vec![
                GearMesh::new("ab", "a", "b", contact(p.clone(), law())),
                GearMesh::new("cd", "c", "d", contact(p, law())),
            ],
        ));
    let err = m.build().unwrap_err();
    println!("{err}");
    assert!(
        matches!(&err, ModelError::InvalidElement { element, reason }
        if element == "set" && reason.contains("`cd`"))
    );
}

/// The planetary set driven past its break-away and let go (the sun torque rises at 1 N·m/s
/// to 0.35 N·m, then falls at 1 N·m/s): it slides, slows down and sticks again. Across that
/// stick the planet–ring mesh, held by the sun–planet mesh's lock, keeps the friction moment
/// it slid with (docs/decisions.md §36): the same in the rows just before and after the
/// event, not zero; the set's friction moment referred to the first mesh then lies within
/// its limits, and the set holds.
#[test]
fn a_held_mesh_keeps_its_friction_moment_across_the_stick() {
    let mut model = planetary(None);
    model.element(AppliedTorque::new(
        "let_go",
        "sun",
        Signal::Ramp {
            height: -2.0,
            duration: 1.0,
            offset: 0.0,
            start_time: 0.35,
        },
    ));
    let run = run(model.build().unwrap(), 0.8);
    let t_slide = break_away(&run, "set").unwrap();
    let stick = run
        .events
        .iter()
        .find(|e| e.element == "set" && e.mode == "stuck" && e.time > t_slide + 0.05)
        .unwrap_or_else(|| panic!("the set does not stick again: {:?}", run.events));
    let rows: Vec<usize> = (0..run.time.len())
        .filter(|&i| run.time[i] == stick.time)
        .collect();
    assert!(
        rows.len() >= 2,
        "rows at the stick {}: {rows:?}",
        stick.time
    );
    let (before, after) = (rows[0], rows[rows.len() - 1]);
    let friction = run.channel("pr.friction").unwrap();
    let force = run.channel("pr.force").unwrap();
    println!(
        "stick at {} s: pr friction {} N before, {} N after (normal force {} N)",
        stick.time, friction[before], friction[after], force[before]
    );
    assert!(friction[before].abs() > 1.0, "{}", friction[before]);
    assert!(
        (friction[after] - friction[before]).abs() <= 1e-9 * friction[before].abs(),
        "{} N before, {} N after",
        friction[before],
        friction[after]
    );
    // It holds: the sun torque (≤ 0.23 N·m from here) stays below the break-away 1.5 τ₀.
    let later: Vec<_> = run
        .events
        .iter()
        .filter(|e| e.element == "set" && e.time > stick.time)
        .collect();
    assert!(later.is_empty(), "switches after the stick: {later:?}");
    assert_eq!(run.last("set.mode").unwrap(), 0.0);
}
