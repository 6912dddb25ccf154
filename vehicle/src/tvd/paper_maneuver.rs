//! The motor torques of the paper's maneuver (our reading of its Fig. 10).

use planar_mech::Signal;

/// Main-motor reference: a ramp from 0 to 15 N·m over the first second, then constant.
pub fn main_motor_torque() -> Signal {
    Signal::Ramp {
        height: 15.0,
        duration: 1.0,
        offset: 0.0,
        start_time: 0.0,
    }
}

/// Differential-motor reference: 0 for t < 2 s, +5 N·m for 2–4 s, −5 N·m for 4–6 s, then a
/// 0.5 Hz sine of 5 N·m amplitude.
pub fn diff_motor_torque() -> Signal {
    let step = |height: f64, start_time: f64| Signal::Step {
        height,
        offset: 0.0,
        start_time,
    };
    Signal::Sum {
        terms: vec![
            step(5.0, 2.0),
            step(-10.0, 4.0),
            step(5.0, 6.0),
            Signal::Sine {
                amplitude: 5.0,
                frequency: 0.5,
                phase: 0.0,
                offset: 0.0,
                start_time: 6.0,
            },
        ],
    }
}
