//! Wheel loads from the suspension: the static split, the longitudinal transfer under a steady
//! acceleration and the lateral transfer in steady cornering.

mod common;

use common::{at, drive};
use planar_mech::Signal;
use vehicle::{Maneuver, SteeringInput, VehicleParameters};

const WHEELS: [&str; 4] = ["fl", "fr", "rl", "rr"];

fn loads(run: &planar_mech::Run, t: f64) -> [f64; 4] {
    WHEELS.map(|w| at(run, &format!("vehicle.{w}.f_n"), t))
}

/// Started out of equilibrium (heave, roll and pitch), the body settles and the wheel loads sum
/// to m·g and split by the CoG position: front axle m g b/l, rear m g a/l.
#[test]
fn standing_still_loads_sum_to_the_weight_and_split_by_the_cog() {
    let p = VehicleParameters::default();
    let m = Maneuver {
        initial_heave: 0.02,
        initial_roll: 0.01,
        initial_pitch: -0.01,
        ..Maneuver::default()
    };
    let run = drive(p.clone(), m, 20.0, 0.05);
    let (start, end) = (loads(&run, 0.0), loads(&run, 20.0));
    let weight = p.mass * p.gravity;
    let (a, b, l) = (p.cog_to_front_axle, p.cog_to_rear_axle(), p.wheelbase);
    let (front, rear) = (end[0] + end[1], end[2] + end[3]);
    let rel = |x: f64, y: f64| (x - y).abs() / y;
    println!(
        "start {start:?}\nend {end:?}\nsum error {:.2e}, front {:.2e}, rear {:.2e}, left-right {:.2e}",
        rel(front + rear, weight),
        rel(front, weight * b / l),
        rel(rear, weight * a / l),
        rel(end[0], end[1])
    );
    assert!(rel(start[0], end[0]) > 0.05, "the start was not disturbed");
    assert!(rel(front + rear, weight) < 1e-9);
    assert!(rel(front, weight * b / l) < 1e-9);
    assert!(rel(rear, weight * a / l) < 1e-9);
    assert!(rel(end[0], end[1]) < 1e-9 && rel(end[2], end[3]) < 1e-9);
}

/// Under a steady acceleration a the rear axle gains, and the front loses, m a h / l.
#[test]
fn longitudinal_transfer_is_m_a_h_over_l() {
    let p = VehicleParameters::default();
    let ramp = Signal::Ramp {
        height: 150.0,
        duration: 0.5,
        offset: 0.0,
        start_time: 0.0,
    };
    let run = drive(p.clone(), Maneuver::straight(ramp), 3.0, 0.01);
    let (f0, r0) = p.static_wheel_loads();
    for t in [2.0, 3.0] {
        let f = loads(&run, t);
        let (a, drag) = (at(&run, "vehicle.ax", t), -at(&run, "vehicle.drag", t));
        let expected = p.mass * a * p.cog_height / p.wheelbase;
        let (rear_gain, front_loss) = (f[2] + f[3] - 2.0 * r0, 2.0 * f0 - f[0] - f[1]);
        // The drag at the CoG height adds its own small moment: (m a + D) h / l.
        let with_drag = (p.mass * a + drag) * p.cog_height / p.wheelbase;
        println!(
            "t {t}: a {a:.4} m/s², drag {drag:.3} N: rear +{rear_gain:.3} N, front −{front_loss:.3} N, \
             m a h/l {expected:.3} N (error {:.2e}), with drag {with_drag:.3} N (error {:.2e})",
            rear_gain / expected - 1.0,
            rear_gain / with_drag - 1.0
        );
        assert!((rear_gain / expected - 1.0).abs() < 0.01);
        assert!((front_loss / expected - 1.0).abs() < 0.01);
        assert!((rear_gain / with_drag - 1.0).abs() < 1e-3);
    }
}

/// In steady cornering (prescribed steering angle, speed held by the rear motors) the lateral
/// transfer is m a_y h / track, shared by the axles as their roll stiffness k_f : k_r.
#[test]
fn lateral_transfer_is_m_ay_h_over_track_per_axle() {
    let p = VehicleParameters::default();
    let m = Maneuver {
        steering: SteeringInput::Angle {
            signal: Signal::Ramp {
                height: 0.03,
                duration: 1.0,
                offset: 0.0,
                start_time: 0.0,
            },
        },
        initial_speed: 15.0,
        ..Maneuver::straight(Signal::constant(40.0))
    };
    let run = drive(p.clone(), m, 8.0, 0.01);
    let k = &p.suspension;
    let shares = [
        k.front_rate / (k.front_rate + k.rear_rate),
        k.rear_rate / (k.front_rate + k.rear_rate),
    ];
    for t in [4.0, 8.0] {
        let f = loads(&run, t);
        let ay = at(&run, "vehicle.ay", t);
        let total = p.mass * ay * p.cog_height / p.track;
        // Outer (right) wheels gain, inner lose: the transfer of an axle is half the difference.
        let transfer = [(f[1] - f[0]) / 2.0, (f[3] - f[2]) / 2.0];
        println!(
            "t {t}: a_y {ay:.4} m/s²: front {:.3} N, rear {:.3} N; expected {:.3}, {:.3} N",
            transfer[0],
            transfer[1],
            shares[0] * total,
            shares[1] * total
        );
        assert!(ay > 2.0, "not cornering: a_y = {ay}");
        for (tr, share) in transfer.iter().zip(shares) {
            assert!(
                (tr / (share * total) - 1.0).abs() < 0.01,
                "{tr} vs {}",
                share * total
            );
        }
        assert!(((transfer[0] + transfer[1]) / total - 1.0).abs() < 0.01);
    }
}
