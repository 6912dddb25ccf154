//! The Campbell diagram: the modes at operating points along a run, at the times a chosen
//! channel (a vehicle speed, a rig's input speed) passes given values, with the excitation
//! orders of every mesh overlaid and their crossings with the modes.
//!
//! Modes are not tracked by index (slow vehicle modes appear and vanish along a run): a
//! crossing is where a mode and its continuation at the next point — the mode there of
//! nearest frequency, within [`CONTINUATION`] — lie on opposite sides of an order. Only modes
//! damped less than [`CampbellOptions::max_damping`] count: a more damped mode shows no
//! resonance peak.

use planar_mech::linear::ModalOptions;
use planar_mech::{operating_points, simulate};
use serde::{Deserialize, Serialize};

use crate::error::GearsimError;
use crate::model::LoadedModel;

/// The largest relative frequency change of a mode from one operating point to the next.
pub const CONTINUATION: f64 = 0.1;

/// What a Campbell diagram shows.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellOptions {
    /// The channel whose values set the operating points (e.g. `chassis.vx`).
    pub channel: String,
    /// The channel values, in the order the run reaches them.
    pub speeds: Vec<f64>,
    /// Modes and orders above this frequency (Hz) are left out.
    pub max_frequency: f64,
    /// Modes damped more than this (damping ratio) cross no order (default 0.3).
    pub max_damping: f64,
    /// The modal analysis at each point.
    pub modal: ModalOptions,
}

/// One oscillatory mode at an operating point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampbellMode {
    /// Natural frequency, Hz.
    pub frequency: f64,
    /// Damping ratio.
    pub damping: f64,
    /// The element holding most of its strain energy (else the body with most kinetic
    /// energy).
    pub lives_in: String,
}

/// One crossing of a mode with an excitation order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Crossing {
    /// The element (or body) the mode lives in.
    pub mode: String,
    /// The excitation order (`<mesh>.mesh`, `<wheel>.order1`, …).
    pub order: String,
    /// The channel value at the crossing (linear interpolation between points).
    pub speed: f64,
    /// The frequency there, Hz.
    pub frequency: f64,
    /// The mode's damping ratio there.
    pub damping: f64,
}

/// The modes and orders at each operating point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Campbell {
    /// The channel (name, unit).
    pub channel: (String, String),
    /// The channel values of the points, in time order.
    pub speeds: Vec<f64>,
    /// The times the run reaches them, s.
    pub times: Vec<f64>,
    /// `modes[i]`: the oscillatory modes at point i up to the maximum frequency, lowest
    /// first.
    pub modes: Vec<Vec<CampbellMode>>,
    /// The excitation orders: (name, frequency in Hz at each point).
    pub orders: Vec<(String, Vec<f64>)>,
    /// Every crossing of a mode with an order, by speed.
    pub crossings: Vec<Crossing>,
}

/// The Campbell diagram of `model` along its run (see the [module](self) documentation):
/// one run to find the times the channel reaches the speeds, a second that takes the
/// operating points there.
pub fn campbell(model: &LoadedModel, options: &CampbellOptions) -> Result<Campbell, GearsimError> {
    let run_options = model.model.simulation.resolve();
    let failed = |e: planar_mech::SimulationError| GearsimError::Simulation(e.to_string());
    let run = simulate(model.build()?, &run_options).map_err(failed)?;
    let (unit, values) = run
        .channels
        .iter()
        .position(|(n, _)| *n == options.channel)
        .map(|i| (run.channels[i].1, &run.columns[i]))
        .ok_or_else(|| planar_mech::LinearError::UnknownOutput {
            name: options.channel.clone(),
            known: run.channels.iter().map(|(n, _)| n.clone()).collect(),
        })?;
    let times = options
        .speeds
        .iter()
        .map(|&s| {
            first_time_at(&run.time, values, s).ok_or_else(|| {
                GearsimError::Simulation(format!(
                    "the run never reaches `{}` = {s} {unit} (it spans {:.4} to {:.4} {unit})",
                    options.channel,
                    values.iter().copied().fold(f64::INFINITY, f64::min),
                    values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                ))
            })
        })
        .collect::<Result<Vec<f64>, _>>()?;
    let (_, points) = operating_points(model.build()?, &run_options, &times).map_err(failed)?;
    let mut modes = vec![];
    let mut orders: Vec<(String, Vec<f64>)> = vec![];
    for (i, point) in points.iter().enumerate() {
        let found = point.modes(&options.modal)?;
        modes.push(
            found
                .oscillatory()
                .filter(|m| m.natural_frequency <= options.max_frequency)
                .map(|m| CampbellMode {
                    frequency: m.natural_frequency,
                    damping: m.damping_ratio,
                    lives_in: m
                        .strain_energy
                        .first()
                        .or(m.kinetic_energy.first())
                        .map(|(name, _)| name.clone())
                        .unwrap_or_default(),
                })
                .collect(),
        );
        for (name, f) in point.excitations() {
            match orders.iter_mut().find(|(n, _)| *n == name) {
                Some((_, values)) => values.push(f),
                None if i == 0 => orders.push((name, vec![f])),
                None => {}
            }
        }
    }
    orders
        .retain(|(_, f)| f.len() == points.len() && f.iter().any(|&v| v <= options.max_frequency));
    // Points sorted by time: the speeds in that order.
    let mut order: Vec<usize> = (0..times.len()).collect();
    order.sort_by(|&a, &b| times[a].total_cmp(&times[b]));
    let speeds: Vec<f64> = order.iter().map(|&i| options.speeds[i]).collect();
    let crossings = crossings(&speeds, &modes, &orders, options.max_damping);
    Ok(Campbell {
        channel: (options.channel.clone(), unit.to_string()),
        times: order.iter().map(|&i| times[i]).collect(),
        speeds,
        modes,
        orders,
        crossings,
    })
}

/// The first time at which `values` (sampled at `time`) reaches `target`, interpolated.
fn first_time_at(time: &[f64], values: &[f64], target: f64) -> Option<f64> {
    if values.first() == Some(&target) {
        return time.first().copied();
    }
    (1..values.len()).find_map(|i| {
        let (a, b) = (values[i - 1] - target, values[i] - target);
        (a * b <= 0.0 && a != b).then(|| time[i - 1] + (time[i] - time[i - 1]) * a / (a - b))
    })
}

/// Where a mode (damped less than `max_damping`) and its continuation at the next point lie
/// on opposite sides of an order.
fn crossings(
    speeds: &[f64],
    modes: &[Vec<CampbellMode>],
    orders: &[(String, Vec<f64>)],
    max_damping: f64,
) -> Vec<Crossing> {
    let mut found = vec![];
    for i in 1..speeds.len() {
        for m in modes[i - 1].iter().filter(|m| m.damping <= max_damping) {
            let Some(next) = modes[i].iter().min_by(|a, b| {
                (a.frequency - m.frequency)
                    .abs()
                    .total_cmp(&(b.frequency - m.frequency).abs())
            }) else {
                continue;
            };
            if (next.frequency - m.frequency).abs() > CONTINUATION * m.frequency {
                continue;
            }
            for (name, order) in orders {
                let (a, b) = (m.frequency - order[i - 1], next.frequency - order[i]);
                if a * b <= 0.0 && a != b && a != 0.0 {
                    let s = a / (a - b);
                    found.push(Crossing {
                        mode: m.lives_in.clone(),
                        order: name.clone(),
                        speed: speeds[i - 1] + s * (speeds[i] - speeds[i - 1]),
                        frequency: m.frequency + s * (next.frequency - m.frequency),
                        damping: m.damping + s * (next.damping - m.damping),
                    });
                }
            }
        }
    }
    found.sort_by(|a, b| a.speed.total_cmp(&b.speed));
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mode(frequency: f64, damping: f64) -> CampbellMode {
        CampbellMode {
            frequency,
            damping,
            lives_in: "shaft".into(),
        }
    }

    #[test]
    fn a_rising_order_crosses_a_lightly_damped_mode_where_they_are_equal() {
        // Mode at 10 Hz (plus a slow mode that appears at one point only), order
        // f = 2·speed: one crossing at speed 5; a heavily damped mode at 12 Hz crosses none.
        let speeds = [0.0, 4.0, 8.0];
        let modes = vec![
            vec![mode(10.0, 0.1), mode(12.0, 0.6)],
            vec![mode(0.2, 0.1), mode(10.0, 0.1), mode(12.0, 0.6)],
            vec![mode(10.0, 0.1), mode(12.0, 0.6)],
        ];
        let orders = vec![("pinion.order1".to_string(), vec![0.0, 8.0, 16.0])];
        let c = crossings(&speeds, &modes, &orders, 0.3);
        assert_eq!(c.len(), 1, "{c:?}");
        assert!((c[0].speed - 5.0).abs() < 1e-12 && (c[0].frequency - 10.0).abs() < 1e-12);
        assert_eq!(
            (c[0].mode.as_str(), c[0].order.as_str()),
            ("shaft", "pinion.order1")
        );
    }

    #[test]
    fn the_first_passage_of_a_channel_is_interpolated() {
        let time = [0.0, 1.0, 2.0, 3.0];
        let values = [0.0, 2.0, 4.0, 2.0];
        assert_eq!(first_time_at(&time, &values, 3.0), Some(1.5));
        assert_eq!(first_time_at(&time, &values, 0.0), Some(0.0));
        assert_eq!(first_time_at(&time, &values, 5.0), None);
    }
}
