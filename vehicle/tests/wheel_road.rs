//! The wheel–road element on its own: sliding, rolling direction turning with the hub, the
//! spin torque −F_long r, and the normal load as an input.

use approx::assert_relative_eq;
use planar_mech::{
    simulate, BodySpec, Joint, ModelBuilder, Motion, Run, Signal, SimulationOptions, HOUSING,
};
use vehicle::{DryFriction, SlipBased, TyreLaw, WheelRoad};

fn options(end: f64) -> SimulationOptions {
    SimulationOptions {
        rtol: 1e-10,
        atol: 1e-12,
        ..SimulationOptions::new(end, 1e-3)
    }
}

/// A hub pushed along x at a prescribed speed, its wheel spin shaft `spin` (or the housing:
/// a locked wheel).
fn pushed(speed: f64, spin: Option<f64>, law: Box<dyn TyreLaw>, load: Signal, end: f64) -> Run {
    let mut m = ModelBuilder::new();
    m.body(
        BodySpec::new(
            "hub",
            10.0,
            0.0,
            HOUSING,
            Joint::Prismatic {
                offset: [0.0, 0.0],
                axis: [1.0, 0.0],
            },
        )
        .driven(Motion::Speed {
            signal: Signal::constant(speed),
        }),
    );
    let wheel = match spin {
        Some(j) => {
            m.body(BodySpec::shaft("spin", j));
            "spin"
        }
        None => HOUSING,
    };
    m.element(WheelRoad::new("tyre", "hub", wheel, 0.3, law, 0.0).with_load(load));
    simulate(m.build().unwrap(), &options(end)).unwrap()
}

#[test]
fn a_locked_wheel_slides_with_the_sliding_friction() {
    let law = DryFriction::default();
    let run = pushed(5.0, None, Box::new(law), Signal::constant(100.0), 0.1);
    let f = run.last("tyre.f_long").unwrap();
    assert_relative_eq!(f, -0.4 * 100.0 * 5.0 / (5.0 + 1e-4), max_relative = 1e-12);
    assert_eq!(run.last("tyre.v_slip_long").unwrap(), 5.0);
    assert_relative_eq!(
        run.last("tyre.loss_power").unwrap(),
        -f * 5.0,
        max_relative = 1e-12
    );
}

#[test]
fn a_free_wheel_spins_up_to_rolling_by_the_torque_minus_f_long_r() {
    let (j, v, r) = (0.5, 4.0, 0.3);
    let run = pushed(
        v,
        Some(j),
        Box::new(SlipBased::default()),
        Signal::constant(500.0),
        2.0,
    );
    let (w, f) = (
        run.channel("spin.w").unwrap(),
        run.channel("tyre.f_long").unwrap(),
    );
    // J ω̇ = −F_long r: the angular momentum equals the integrated torque (trapezoids).
    let dt = run.time[1] - run.time[0];
    let impulse: f64 = f.windows(2).map(|p| -(p[0] + p[1]) / 2.0 * r * dt).sum();
    println!(
        "ω(2 s) r = {:.6} m/s; J ω = {:.6}, ∫τ dt = {impulse:.6}",
        w[w.len() - 1] * r,
        j * w[w.len() - 1]
    );
    assert_relative_eq!(j * w[w.len() - 1], impulse, max_relative = 1e-4);
    assert_relative_eq!(w[w.len() - 1] * r, v, max_relative = 1e-4);
}

#[test]
fn the_normal_load_is_an_input() {
    let ramp = Signal::Ramp {
        height: 200.0,
        duration: 1.0,
        offset: 0.0,
        start_time: 0.0,
    };
    let run = pushed(5.0, None, Box::new(DryFriction::default()), ramp, 1.0);
    let (n, f) = (
        run.channel("tyre.f_n").unwrap(),
        run.channel("tyre.f_long").unwrap(),
    );
    for i in [250, 500, 1000] {
        assert_relative_eq!(n[i], 200.0 * run.time[i], max_relative = 1e-12);
        assert_relative_eq!(f[i], -0.4 * n[i] * 5.0 / (5.0 + 1e-4), max_relative = 1e-12);
    }
    // A negative load signal means lift-off: no force.
    let run = pushed(
        5.0,
        None,
        Box::new(DryFriction::default()),
        Signal::constant(-50.0),
        0.1,
    );
    assert_eq!(run.last("tyre.f_n").unwrap(), 0.0);
    assert_eq!(run.last("tyre.f_long").unwrap(), 0.0);
}

/// The rolling direction turns with the hub: a hub turned by 90° moving along +y rolls
/// forward; its locked wheel's force brakes it along −y and never pushes sideways.
#[test]
fn the_rolling_direction_turns_with_the_hub() {
    let mut m = ModelBuilder::new();
    m.body(
        BodySpec::new(
            "hub",
            10.0,
            1.0,
            HOUSING,
            Joint::Planar { offset: [0.0, 0.0] },
        )
        .at(&[0.0, 0.0, std::f64::consts::FRAC_PI_2])
        .moving(&[0.0, 3.0, 0.0]),
    )
    .element(WheelRoad::new(
        "tyre",
        "hub",
        HOUSING,
        0.3,
        Box::new(DryFriction::default()),
        100.0,
    ));
    let run = simulate(m.build().unwrap(), &options(0.5)).unwrap();
    let (vx, vy) = (run.last("hub.vx").unwrap(), run.last("hub.vy").unwrap());
    println!("v = ({vx:.3e}, {vy:.6}) m/s");
    assert!(vx.abs() < 1e-12);
    // Sliding at μ_S: dv/dt ≈ −0.4·100/10 = −4 m/s² (the 1e-4 regularisation aside).
    assert_relative_eq!(vy, 3.0 - 4.0 * 0.5, max_relative = 1e-3);
    assert_relative_eq!(run.last("tyre.v_long").unwrap(), vy, max_relative = 1e-12);
}
