//! The measures of a study: named numbers computed from a run — oscillation about a moving
//! mean, RMS, extremes, peak rates, final values, order amplitudes, an element's stick phases,
//! stuck fraction and events, wall time and steps.

use planar_mech::Run;
use serde::{Deserialize, Serialize};

use super::signal::{order_amplitude, Uniform};

fn zero() -> f64 {
    0.0
}

fn infinity() -> f64 {
    f64::INFINITY
}

fn one() -> f64 {
    1.0
}

/// What a measure computes. `from` / `to` (s) bound the time window (default: the whole run).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "measure", rename_all = "snake_case", deny_unknown_fields)]
pub enum Measure {
    /// The standard deviation of `channel` about its centred moving mean over `window` s.
    Oscillation {
        /// The channel.
        channel: String,
        /// Moving-mean window, s.
        window: f64,
        /// Window start, s.
        #[serde(default = "zero")]
        from: f64,
        /// Window end, s.
        #[serde(default = "infinity")]
        to: f64,
    },
    /// The root mean square.
    Rms {
        /// The channel.
        channel: String,
        /// Window start, s.
        #[serde(default = "zero")]
        from: f64,
        /// Window end, s.
        #[serde(default = "infinity")]
        to: f64,
    },
    /// The mean of scale · (channel − minus), e.g. a torque split (T_rr − T_rl) / T_d.
    Mean {
        /// The channel.
        channel: String,
        /// A channel subtracted first (default none).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        minus: Option<String>,
        /// A factor applied to the difference (default 1).
        #[serde(default = "one")]
        scale: f64,
        /// Window start, s.
        #[serde(default = "zero")]
        from: f64,
        /// Window end, s.
        #[serde(default = "infinity")]
        to: f64,
    },
    /// The largest value.
    Max {
        /// The channel.
        channel: String,
        /// Window start, s.
        #[serde(default = "zero")]
        from: f64,
        /// Window end, s.
        #[serde(default = "infinity")]
        to: f64,
    },
    /// The smallest value.
    Min {
        /// The channel.
        channel: String,
        /// Window start, s.
        #[serde(default = "zero")]
        from: f64,
        /// Window end, s.
        #[serde(default = "infinity")]
        to: f64,
    },
    /// The largest |d channel / dt| (differences on the output grid).
    PeakRate {
        /// The channel.
        channel: String,
        /// Window start, s.
        #[serde(default = "zero")]
        from: f64,
        /// Window end, s.
        #[serde(default = "infinity")]
        to: f64,
    },
    /// The value at the end of the run.
    Final {
        /// The channel.
        channel: String,
    },
    /// The amplitude of the component of `channel` repeating `order` times per revolution of
    /// the shaft whose angle channel is `angle` (angle-domain Fourier coefficient).
    OrderAmplitude {
        /// The channel.
        channel: String,
        /// The shaft's angle channel, rad.
        angle: String,
        /// The order (per revolution).
        order: f64,
        /// Window start, s.
        #[serde(default = "zero")]
        from: f64,
        /// Window end, s.
        #[serde(default = "infinity")]
        to: f64,
    },
    /// How often a friction mode channel (1 forward, 0 stuck, −1 backward) enters Stuck, per
    /// second of the window if `per_second`.
    StickPhases {
        /// The mode channel, e.g. `tvd.rav.mode`.
        channel: String,
        /// Divide by the window's length.
        #[serde(default)]
        per_second: bool,
        /// Window start, s.
        #[serde(default = "zero")]
        from: f64,
        /// Window end, s.
        #[serde(default = "infinity")]
        to: f64,
    },
    /// The fraction of the window a mode channel spends in Stuck (0).
    StuckFraction {
        /// The mode channel.
        channel: String,
        /// Window start, s.
        #[serde(default = "zero")]
        from: f64,
        /// Window end, s.
        #[serde(default = "infinity")]
        to: f64,
    },
    /// The largest |scale · (channel − minus)|, counted only while the mode channel `sliding`
    /// (if given) is not Stuck — e.g. a sun's speed relative to its carrier during slips,
    /// scaled to a sum velocity.
    MaxAbs {
        /// The channel.
        channel: String,
        /// A channel subtracted first (default none).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        minus: Option<String>,
        /// A factor applied to the difference (default 1).
        #[serde(default = "one")]
        scale: f64,
        /// A mode channel: only samples where it is not 0 count.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        sliding: Option<String>,
        /// Window start, s.
        #[serde(default = "zero")]
        from: f64,
        /// Window end, s.
        #[serde(default = "infinity")]
        to: f64,
    },
    /// Located events, of `element` only if given.
    Events {
        /// The element.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        element: Option<String>,
    },
    /// Wall-clock time of the simulation, s (the one measure that varies between reruns).
    WallTime,
    /// Accepted solver steps.
    Steps,
}

/// A named measure (a table column).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NamedMeasure {
    /// Column name.
    pub name: String,
    /// What it computes.
    pub value: Measure,
    /// Also give it relative to the study's baseline case (column `<name>_relative`).
    #[serde(default)]
    pub relative: bool,
}

/// The run of one case as the measures see it.
pub struct Observed<'a> {
    /// The run.
    pub run: &'a Run,
    /// The output interval of its grid, s.
    pub step: f64,
    /// Wall time, s.
    pub wall: f64,
}

impl Observed<'_> {
    fn channel(&self, name: &str) -> Result<&[f64], String> {
        self.run
            .channel(name)
            .ok_or_else(|| format!("the run has no channel `{name}`"))
    }

    fn uniform(&self, name: &str) -> Result<Uniform, String> {
        let end = self.run.time.last().copied().unwrap_or(0.0);
        Ok(Uniform::resample(
            &self.run.time,
            self.channel(name)?,
            self.step,
            end,
        ))
    }

    /// (row values, row times) of `name` within [from, to] (event rows included).
    fn rows(&self, name: &str, from: f64, to: f64) -> Result<Vec<(f64, f64)>, String> {
        let values = self.channel(name)?;
        Ok(self
            .run
            .time
            .iter()
            .zip(values)
            .filter(|(t, _)| (from..=to).contains(*t))
            .map(|(&t, &v)| (t, v))
            .collect())
    }

    fn end(&self, to: f64) -> f64 {
        to.min(self.run.time.last().copied().unwrap_or(0.0))
    }
}

impl Measure {
    /// The measure's value for `o`; an error names the missing channel.
    pub fn evaluate(&self, o: &Observed) -> Result<f64, String> {
        Ok(match self {
            Measure::Oscillation {
                channel,
                window: w,
                from,
                to,
            } => o.uniform(channel)?.oscillation(*w, *from, o.end(*to)),
            Measure::Rms { channel, from, to } => {
                let v = window(&o.uniform(channel)?, *from, *to);
                (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
            }
            Measure::Mean {
                channel,
                minus,
                scale,
                from,
                to,
            } => {
                let base = minus
                    .as_deref()
                    .map_or(Ok(0.0), |m| o.uniform(m).map(|u| u.mean(*from, o.end(*to))))?;
                scale * (o.uniform(channel)?.mean(*from, o.end(*to)) - base)
            }
            Measure::Max { channel, from, to } => window(&o.uniform(channel)?, *from, *to)
                .into_iter()
                .fold(f64::NEG_INFINITY, f64::max),
            Measure::Min { channel, from, to } => window(&o.uniform(channel)?, *from, *to)
                .into_iter()
                .fold(f64::INFINITY, f64::min),
            Measure::PeakRate { channel, from, to } => {
                o.uniform(channel)?.peak_rate(*from, o.end(*to))
            }
            Measure::Final { channel } => *o.channel(channel)?.last().ok_or("an empty run")?,
            Measure::OrderAmplitude {
                channel,
                angle,
                order,
                from,
                to,
            } => order_amplitude(
                &o.uniform(channel)?,
                &o.uniform(angle)?,
                *order,
                *from,
                o.end(*to),
            ),
            Measure::StickPhases {
                channel,
                per_second,
                from,
                to,
            } => stick_phases(o, channel, *per_second, *from, *to)?,
            Measure::StuckFraction { channel, from, to } => stuck_fraction(o, channel, *from, *to)?,
            Measure::MaxAbs {
                channel,
                minus,
                scale,
                sliding,
                from,
                to,
            } => max_abs(
                o,
                channel,
                minus.as_deref(),
                *scale,
                sliding.as_deref(),
                *from,
                *to,
            )?,
            Measure::Events { element } => match element {
                None => o.run.events.len() as f64,
                Some(e) => o.run.events.iter().filter(|ev| ev.element == *e).count() as f64,
            },
            Measure::WallTime => o.wall,
            Measure::Steps => o.run.statistics.steps as f64,
        })
    }
}

/// The values of `u` at its grid times within [from, to].
fn window(u: &Uniform, from: f64, to: f64) -> Vec<f64> {
    (0..u.values.len())
        .filter(|&k| (from..=to).contains(&u.time(k)))
        .map(|k| u.values[k])
        .collect()
}

/// How often the mode channel enters stuck (value 0 after non-zero) within [from, to], or
/// that count per second.
fn stick_phases(
    o: &Observed,
    channel: &str,
    per_second: bool,
    from: f64,
    to: f64,
) -> Result<f64, String> {
    let rows = o.rows(channel, from, to)?;
    let entries = rows
        .windows(2)
        .filter(|w| w[1].1 == 0.0 && w[0].1 != 0.0)
        .count() as f64;
    Ok(if per_second {
        entries / (o.end(to) - from).max(f64::MIN_POSITIVE)
    } else {
        entries
    })
}

/// The share of [from, to] the mode channel spends stuck (value 0).
fn stuck_fraction(o: &Observed, channel: &str, from: f64, to: f64) -> Result<f64, String> {
    let rows = o.rows(channel, from, to)?;
    let stuck: f64 = rows
        .windows(2)
        .filter(|w| w[0].1 == 0.0)
        .map(|w| w[1].0 - w[0].0)
        .sum();
    Ok(stuck / (o.end(to) - from).max(f64::MIN_POSITIVE))
}

/// max |scale (x − minus)| over the rows within [from, to], only where the `sliding` mode
/// channel is non-zero if one is given.
fn max_abs(
    o: &Observed,
    channel: &str,
    minus: Option<&str>,
    scale: f64,
    sliding: Option<&str>,
    from: f64,
    to: f64,
) -> Result<f64, String> {
    let x = o.channel(channel)?;
    let m = minus.map(|n| o.channel(n)).transpose()?;
    let s = sliding.map(|n| o.channel(n)).transpose()?;
    Ok((0..x.len())
        .filter(|&k| (from..=to).contains(&o.run.time[k]))
        .filter(|&k| s.is_none_or(|s| s[k] != 0.0))
        .map(|k| (scale * (x[k] - m.map_or(0.0, |m| m[k]))).abs())
        .fold(0.0, f64::max))
}

#[cfg(test)]
mod tests {
    use super::*;
    use planar_mech::Event;

    /// A run of `channels` on t = 0, 1e-3, …, 2 s.
    fn run(channels: &[(&str, &dyn Fn(f64) -> f64)]) -> Run {
        run_on(1e-3, channels)
    }

    /// A run of `channels` on t = 0, step, …, 2 s.
    fn run_on(step: f64, channels: &[(&str, &dyn Fn(f64) -> f64)]) -> Run {
        let n = (2.0 / step).round() as usize;
        let time: Vec<f64> = (0..=n).map(|k| k as f64 * step).collect();
        let mut r = Run {
            time: time.clone(),
            ..Run::default()
        };
        for (name, f) in channels {
            r.add_channel(name, "1", time.iter().map(|&t| f(t)).collect());
        }
        r
    }

    fn value(m: Measure, r: &Run) -> f64 {
        m.evaluate(&Observed {
            run: r,
            step: r.time[1],
            wall: 0.5,
        })
        .unwrap()
    }

    const TAU: f64 = std::f64::consts::TAU;

    #[test]
    fn signal_measures_have_their_known_answers() {
        let sine = |t: f64| 3.0 * (TAU * 10.0 * t).sin();
        let r = run(&[("x", &sine), ("ramp", &|t| 5.0 * t)]);
        let all = |channel: &str| (channel.to_string(), 0.0, f64::INFINITY);
        let (c, from, to) = all("x");
        // RMS of a sine over whole periods: A/√2; mean 0; extremes ±A; peak rate 2π f A.
        let rms = value(
            Measure::Rms {
                channel: c.clone(),
                from,
                to,
            },
            &r,
        );
        assert!((rms - 3.0 / 2f64.sqrt()).abs() < 1e-3, "{rms}");
        let mean = |minus: Option<&str>, scale| Measure::Mean {
            channel: c.clone(),
            minus: minus.map(String::from),
            scale,
            from,
            to,
        };
        assert!(value(mean(None, 1.0), &r).abs() < 1e-6);
        // (x − ramp) / 2 averages −5 t / 2 over 0 … 2 s: −2.5.
        assert!((value(mean(Some("ramp"), 0.5), &r) + 2.5).abs() < 1e-6);
        let max = value(
            Measure::Max {
                channel: c.clone(),
                from,
                to,
            },
            &r,
        );
        assert!((max - 3.0).abs() < 1e-9, "{max}");
        let min = value(
            Measure::Min {
                channel: c.clone(),
                from,
                to,
            },
            &r,
        );
        assert!((min + 3.0).abs() < 1e-9, "{min}");
        let rate = value(
            Measure::PeakRate {
                channel: c.clone(),
                from,
                to,
            },
            &r,
        );
        assert!((rate / (TAU * 30.0) - 1.0).abs() < 2e-3, "{rate}");
        let fin = value(
            Measure::Final {
                channel: "ramp".into(),
            },
            &r,
        );
        assert_eq!(fin, 10.0);
        // A 10 Hz sine about a moving mean of 0.5 s (0.501 s of samples: the mean keeps 0.2 %
        // of the sine): its standard deviation A/√2.
        let osc = Measure::Oscillation {
            channel: c,
            window: 0.5,
            from: 0.5,
            to: 1.5,
        };
        assert!((value(osc, &r) / (3.0 / 2f64.sqrt()) - 1.0).abs() < 3e-3);
        assert_eq!(value(Measure::WallTime, &r), 0.5);
        let mut stepped = r.clone();
        stepped.statistics.steps = 1234;
        assert_eq!(value(Measure::Steps, &stepped), 1234.0);
    }

    #[test]
    fn the_order_amplitude_of_a_pure_sinusoid_is_its_amplitude() {
        // φ = 2π · 5 t (5 rev/s), x = 0.7 cos(3 φ) sampled every 10 µs: order 3 has amplitude
        // 0.7 (the midpoint rule's error is (3 Δφ)²/24 ≈ 4e-8 of it).
        let r = run_on(
            1e-5,
            &[
                ("phi", &|t| TAU * 5.0 * t),
                ("x", &|t| 0.7 * (3.0 * TAU * 5.0 * t).cos()),
            ],
        );
        let m = |order| Measure::OrderAmplitude {
            channel: "x".into(),
            angle: "phi".into(),
            order,
            from: 0.0,
            to: 2.0,
        };
        let a3 = value(m(3.0), &r);
        assert!((a3 / 0.7 - 1.0).abs() < 1e-6, "{a3}");
        assert!(value(m(2.0), &r) < 1e-6);
    }

    #[test]
    fn mode_measures_count_stick_phases_and_time() {
        // Stuck on [0.5, 1) and [1.5, 2]: two entries, 1 s of 2 stuck.
        let mode = |t: f64| {
            if (0.5..1.0).contains(&t) || t >= 1.5 {
                0.0
            } else {
                1.0
            }
        };
        let mut r = run(&[("m", &mode), ("w", &|t| t), ("c", &|_| 0.25)]);
        r.events = vec![
            Event {
                time: 0.5,
                element: "set".into(),
                mode: "stuck",
            },
            Event {
                time: 1.0,
                element: "set".into(),
                mode: "forward",
            },
            Event {
                time: 1.0,
                element: "other".into(),
                mode: "forward",
            },
        ];
        let phases = |per_second| Measure::StickPhases {
            channel: "m".into(),
            per_second,
            from: 0.0,
            to: f64::INFINITY,
        };
        assert_eq!(value(phases(false), &r), 2.0);
        assert_eq!(value(phases(true), &r), 1.0);
        let f = value(
            Measure::StuckFraction {
                channel: "m".into(),
                from: 0.0,
                to: f64::INFINITY,
            },
            &r,
        );
        assert!((f - 0.5).abs() < 2e-3, "{f}");
        let slipping = Measure::MaxAbs {
            channel: "w".into(),
            minus: Some("c".into()),
            scale: 2.0,
            sliding: Some("m".into()),
            from: 0.0,
            to: f64::INFINITY,
        };
        // While sliding (t < 0.5 or 1 ≤ t < 1.5) the largest 2 |t − 0.25| is at t → 1.5.
        assert!((value(slipping, &r) - 2.0 * (1.499 - 0.25)).abs() < 1e-9);
        assert_eq!(value(Measure::Events { element: None }, &r), 3.0);
        assert_eq!(
            value(
                Measure::Events {
                    element: Some("set".into())
                },
                &r
            ),
            2.0
        );
    }
}
