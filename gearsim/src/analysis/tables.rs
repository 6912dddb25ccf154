//! The tables of a linear analysis as CSV text (`name [unit]` headers, as result files).

use std::fmt::Write;

use planar_mech::linear::{FrequencyResponse, ModeKind, Modes};

use super::Campbell;

/// How many bodies and elements a mode's row names.
const SHARES_LISTED: usize = 3;

/// One row per mode: kind, frequencies, damping, eigenvalue, and where its kinetic and
/// strain energy live (`name:share` for the largest shares).
pub fn modes_csv(modes: &Modes) -> String {
    let mut text = String::from(
        "mode,kind,natural_frequency [Hz],damped_frequency [Hz],damping_ratio [1],\
         eigenvalue_re [1/s],eigenvalue_im [1/s],kinetic_energy,strain_energy\n",
    );
    for (i, m) in modes.modes.iter().enumerate() {
        let kind = match m.kind {
            ModeKind::Rigid => "rigid",
            ModeKind::Oscillatory => "oscillatory",
            ModeKind::Real => "real",
        };
        let _ = writeln!(
            text,
            "{},{kind},{},{},{},{},{},{},{}",
            i + 1,
            m.natural_frequency,
            m.damped_frequency,
            m.damping_ratio,
            m.eigenvalue[0],
            m.eigenvalue[1],
            shares(&m.kinetic_energy),
            shares(&m.strain_energy)
        );
    }
    text
}

/// The largest shares as `name:0.62 name:0.30`.
fn shares(list: &[(String, f64)]) -> String {
    list.iter()
        .take(SHARES_LISTED)
        .map(|(n, s)| format!("{n}:{s:.3}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// One row per mode and operating point: speed, time, frequency, damping, where it lives.
pub fn campbell_modes_csv(c: &Campbell) -> String {
    let (name, unit) = &c.channel;
    let mut text = format!("{name} [{unit}],time [s],frequency [Hz],damping_ratio [1],lives_in\n");
    for (i, modes) in c.modes.iter().enumerate() {
        for m in modes {
            let _ = writeln!(
                text,
                "{},{},{},{},{}",
                c.speeds[i], c.times[i], m.frequency, m.damping, m.lives_in
            );
        }
    }
    text
}

/// One row per operating point: speed, time and every order's frequency.
pub fn campbell_orders_csv(c: &Campbell) -> String {
    let (name, unit) = &c.channel;
    let mut text = format!("{name} [{unit}],time [s]");
    for (order, _) in &c.orders {
        let _ = write!(text, ",{order} [Hz]");
    }
    text.push('\n');
    for (i, speed) in c.speeds.iter().enumerate() {
        let _ = write!(text, "{speed},{}", c.times[i]);
        for (_, f) in &c.orders {
            let _ = write!(text, ",{}", f[i]);
        }
        text.push('\n');
    }
    text
}

/// One row per crossing of a mode with an order.
pub fn crossings_csv(c: &Campbell) -> String {
    let (name, unit) = &c.channel;
    let mut text =
        format!("mode (lives in),order,{name} [{unit}],frequency [Hz],damping_ratio [1]\n");
    for x in &c.crossings {
        let _ = writeln!(
            text,
            "{},{},{},{},{}",
            x.mode, x.order, x.speed, x.frequency, x.damping
        );
    }
    text
}

/// Frequency, magnitude (linear and dB) and phase.
pub fn bode_csv(r: &FrequencyResponse) -> String {
    let unit = format!("{}/{}", r.output.1, r.input.1);
    let mut text = format!("frequency [Hz],magnitude [{unit}],magnitude [dB],phase [deg]\n");
    for i in 0..r.frequency.len() {
        let _ = writeln!(
            text,
            "{},{},{},{}",
            r.frequency[i],
            r.magnitude[i],
            20.0 * r.magnitude[i].log10(),
            r.phase[i]
        );
    }
    text
}
