//! The public hybrid layer of `Dynamics` is enough for an external driver: a fixed-step RK4
//! written here, with its own event location by bisection on the guards, runs a flywheel
//! whose bearing friction sticks and slips (a lock while stuck) under a sine torque with a
//! step (a breakpoint), and finds the events `simulate` finds, at the same times.

mod common;

use common::{
    stick_slip_flywheel as model, FLYWHEEL_AMPLITUDE as AMPLITUDE, FLYWHEEL_FRICTION as FRICTION,
    FLYWHEEL_PEAK as PEAK, FLYWHEEL_STEP_TIME as STEP_TIME,
};
use planar_mech::{simulate, Dynamics, Model, SimulationOptions};

const END: f64 = 2.0;

/// One classical Runge–Kutta step of size `h` from (t, x), its stages evaluated no later
/// than `before` (just before the next breakpoint: a step ending there sees the signal's
/// left limit, not the value after the jump).
fn rk4(d: &mut Dynamics, t: f64, x: &[f64], h: f64, before: f64) -> Vec<f64> {
    let n = x.len();
    let mut k = vec![vec![0.0; n]; 4];
    let mut xs = vec![0.0; n];
    d.derivative(t, x, &mut k[0]);
    for (stage, c) in [(1, 0.5), (2, 0.5), (3, 1.0)] {
        for i in 0..n {
            xs[i] = x[i] + c * h * k[stage - 1][i];
        }
        d.derivative((t + c * h).min(before), &xs, &mut k[stage]);
    }
    (0..n)
        .map(|i| x[i] + h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]))
        .collect()
}

fn guards(d: &mut Dynamics, t: f64, x: &[f64]) -> Vec<f64> {
    let mut g = vec![0.0; d.guard_count()];
    d.guards(t, x, &mut g);
    g
}

/// A guard changed sign from `g0` to `g1` (or reached zero).
fn crossed(g0: &[f64], g1: &[f64]) -> bool {
    g0.iter()
        .zip(g1)
        .any(|(&a, &b)| (a > 0.0 && b <= 0.0) || (a < 0.0 && b >= 0.0))
}

/// An event as the driver logs it: (time, element, new mode).
type Logged = (f64, String, &'static str);

/// The external driver: fixed steps `h`, events located by bisection to 1e-12 s, modes
/// updated there, steps cut at every breakpoint. Returns the events, the final state and
/// the largest |ω| seen while the bearing was stuck.
fn drive(model: Model, h: f64) -> (Vec<Logged>, Vec<f64>, f64) {
    let mut d = Dynamics::new(model);
    let names: Vec<String> = d
        .model()
        .elements()
        .iter()
        .map(|e| e.name().to_string())
        .collect();
    let mut events = vec![];
    let mut t = 0.0;
    let mut x = d.initial_state();
    for (i, mode) in d.update_modes(t, &mut x) {
        events.push((t, names[i].clone(), mode));
    }
    let mut stops = d.breakpoints(0.0, END);
    stops.push(END);
    stops.reverse();
    let mut g0 = guards(&mut d, t, &x);
    let mut stuck_speed = 0.0f64;
    let n = d.model().dof_count();
    while t < END {
        let stop = *stops.last().unwrap();
        let step = h.min(stop - t);
        let before = stop - 1e-12;
        let mut x1 = rk4(&mut d, t, &x, step, before);
        let mut g1 = guards(&mut d, t + step, &x1);
        let mut t1 = t + step;
        if crossed(&g0, &g1) {
            let (mut lo, mut hi) = (0.0, step);
            while hi - lo > 1e-12 {
                let mid = 0.5 * (lo + hi);
                let xm = rk4(&mut d, t, &x, mid, before);
                if crossed(&g0, &guards(&mut d, t + mid, &xm)) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            t1 = t + hi;
            x1 = rk4(&mut d, t, &x, hi, before);
            for (i, mode) in d.update_modes(t1, &mut x1) {
                events.push((t1, names[i].clone(), mode));
            }
            g1 = guards(&mut d, t1, &x1);
        } else if t1 >= stop {
            t1 = stop;
            stops.pop();
        }
        if let Some(e) = d.take_failure() {
            panic!("element failure: {e}");
        }
        d.settle_modes(t1, &x1);
        if d.modes() == [("bearing".to_string(), "stuck")] {
            stuck_speed = stuck_speed.max(x1[n].abs());
        }
        (t, x, g0) = (t1, x1, g1);
    }
    (events, x, stuck_speed)
}

#[test]
fn external_rk4_driver_finds_simulates_events() {
    let model = model();
    let d = Dynamics::new(model.clone());
    assert_eq!(d.guard_count(), 2, "the bearing's two stick-slip guards");
    assert_eq!(d.breakpoints(0.0, END), vec![STEP_TIME]);
    let options = SimulationOptions {
        rtol: 1e-10,
        atol: 1e-12,
        ..SimulationOptions::new(END, 1e-3)
    };
    let reference = simulate(model.clone(), &options).unwrap();
    let (events, x, stuck_speed) = drive(model, 1e-4);
    for (ours, theirs) in events.iter().zip(&reference.events) {
        println!(
            "{:>12.9} {:>12.9} {} {} / {}",
            ours.0, theirs.time, ours.1, ours.2, theirs.mode
        );
    }
    assert!(
        reference.events.len() >= 4,
        "the flywheel sticks and slips: {:?}",
        reference.events
    );
    assert_eq!(events.len(), reference.events.len());
    for (ours, theirs) in events.iter().zip(&reference.events) {
        assert_eq!(
            (ours.1.as_str(), ours.2),
            (theirs.element.as_str(), theirs.mode)
        );
        assert!(
            (ours.0 - theirs.time).abs() < 1e-7,
            "{} at {} vs {}",
            ours.2,
            ours.0,
            theirs.time
        );
    }
    // Physics: the bearing starts stuck and breaks away where the drive reaches the static
    // limit 1.5 N·m: 2 sin(2πt) = 1.5, then (with the step) 2 sin(2πt) + 0.5 = 1.5 at 1 + 1/12 s.
    let first = (PEAK * FRICTION / AMPLITUDE).asin() / (2.0 * std::f64::consts::PI);
    for (k, expected) in [(0, first), (2, 1.0 + 1.0 / 12.0)] {
        assert_eq!(events[k].2, "forward");
        assert!((events[k].0 - expected).abs() < 1e-9, "{:?}", events[k]);
    }
    // The lock holds the flywheel still while stuck (pinned at each stick, zero acceleration).
    assert!(stuck_speed < 1e-12, "{stuck_speed}");
    // The same final state.
    for (name, &ours) in ["flywheel.phi", "flywheel.w"].iter().zip(&x) {
        let theirs = reference.last(name).unwrap();
        assert!((ours - theirs).abs() < 1e-6, "{name}: {ours} vs {theirs}");
    }
}
