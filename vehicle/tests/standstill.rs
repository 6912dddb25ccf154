//! Starting from standstill and braking to standstill: finite, smooth results, no blow-up of
//! the slip at zero speed.

mod common;

use common::{channel, drive};
use planar_mech::{Run, Signal};
use vehicle::{Maneuver, VehicleParameters};

const WHEELS: [&str; 4] = ["fl", "fr", "rl", "rr"];

/// Every channel finite; slips bounded; tyre forces within μ F_N; the largest jump of a wheel
/// speed between output rows (a measure of smoothness), rad/s.
fn check_sane(run: &Run, mu: f64) -> f64 {
    for (i, (name, _)) in run.channels.iter().enumerate() {
        assert!(
            run.columns[i].iter().all(|v| v.is_finite()),
            "{name} is not finite"
        );
    }
    for w in WHEELS {
        let slip = channel(run, &format!("vehicle.{w}.slip"));
        assert!(
            slip.iter().all(|s| s.abs() <= 1.0 + 1e-9),
            "{w} slip {slip:?}"
        );
        let (fl, ft, n) = (
            channel(run, &format!("vehicle.{w}.f_long")),
            channel(run, &format!("vehicle.{w}.f_lat")),
            channel(run, &format!("vehicle.{w}.f_n")),
        );
        for i in 0..n.len() {
            assert!(fl[i].hypot(ft[i]) <= mu * n[i] * (1.0 + 1e-9));
        }
    }
    let mut jump = 0.0f64;
    for w in ["wheel_fl.w", "wheel_rl.w"] {
        let c = channel(run, w);
        for i in 1..c.len() {
            jump = jump.max((c[i] - c[i - 1]).abs());
        }
    }
    jump
}

#[test]
fn starting_from_standstill_is_finite_and_smooth() {
    let p = VehicleParameters::default();
    let mu = p.tyre.peak_friction();
    // A hard launch: 600 N·m per rear wheel within 0.1 s (the rear tyres slip up to ~25 %).
    let ramp = Signal::Ramp {
        height: 600.0,
        duration: 0.1,
        offset: 0.0,
        start_time: 0.0,
    };
    let run = drive(p, Maneuver::straight(ramp), 3.0, 0.005);
    let jump = check_sane(&run, mu);
    let v = channel(&run, "vehicle.vx");
    let slip = channel(&run, "vehicle.rl.slip");
    let max_slip = slip.iter().fold(0.0f64, |m, s| m.max(s.abs()));
    println!(
        "v(3 s) {:.3} m/s, max rear slip {max_slip:.3}, largest wheel-speed step {jump:.3} rad/s per 5 ms",
        v[v.len() - 1]
    );
    assert!(
        v.windows(2).all(|w| w[1] >= w[0] - 1e-12),
        "speed not monotone"
    );
    assert!(jump < 1.0);
    assert!(max_slip > 0.05 && max_slip < 0.5);
}

#[test]
fn braking_to_standstill_is_finite_and_smooth() {
    let p = VehicleParameters::default();
    let mu = p.tyre.peak_friction();
    let m = Maneuver {
        brake: Some(Signal::Ramp {
            height: 400.0,
            duration: 0.2,
            offset: 0.0,
            start_time: 0.0,
        }),
        initial_speed: 10.0,
        ..Maneuver::straight(Signal::constant(0.0))
    };
    let run = drive(p, m, 5.0, 0.005);
    let jump = check_sane(&run, mu);
    let v = channel(&run, "vehicle.vx");
    let stop = run.time[v.iter().position(|&v| v < 1e-3).unwrap()];
    let tail = v[v.len() / 2..].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let wheel_tail = channel(&run, "wheel_rl.w")[v.len() / 2..]
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    println!(
        "stopped at {stop:.3} s; after 2.5 s: max |v| {tail:.2e} m/s, max |ω| {wheel_tail:.2e} rad/s; \
         largest wheel-speed step {jump:.3} rad/s per 5 ms"
    );
    assert!(stop > 1.5 && stop < 2.5);
    assert!(tail < 1e-6 && wheel_tail < 1e-5, "creeps or reverses");
    assert!(jump < 1.0);
}
