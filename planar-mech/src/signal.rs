//! Time signals that drive sources and prescribed motions (MSL Blocks.Sources semantics).

use gear_core::{require, require_positive, Bound, Dotted};
use serde::{Deserialize, Serialize};

use crate::error::ModelError;

/// The largest magnitude of a signal's value, in its unit.
pub const SIGNAL_MAGNITUDE: Bound = Bound {
    min: -1e9,
    max: 1e9,
    requirement: "finite and within ±1e9 in the signal's unit (N·m, N, rad/s, rad, m): no \
                  drive's torque, force, speed or travel comes near it, and beyond it the \
                  integrator's steps shrink to nothing",
};

/// The largest frequency of a sine signal, Hz.
pub const SIGNAL_FREQUENCY: Bound = Bound {
    min: -1e5,
    max: 1e5,
    requirement: "within ±1e5 Hz: above every excitation of a gear drive (mesh frequencies \
                  z·n stay below 20 kHz), and the integrator would resolve each period",
};

/// Any finite number (times, phases).
const FINITE: Bound = Bound {
    min: f64::MIN,
    max: f64::MAX,
    requirement: "finite",
};

/// A scalar function of time, with its first and second derivatives.
///
/// Discontinuities (steps, ramp corners, table points) are reported by
/// [`Signal::breakpoints`], so the integrator restarts there instead of stepping across.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "signal", rename_all = "snake_case", deny_unknown_fields)]
pub enum Signal {
    /// y = value.
    Constant {
        /// The constant value.
        value: f64,
    },
    /// y = offset for t < start_time, offset + height afterwards.
    Step {
        /// Height of the step.
        height: f64,
        /// Value before the step.
        #[serde(default)]
        offset: f64,
        /// Time of the step, s.
        #[serde(default)]
        start_time: f64,
    },
    /// y = offset, rising linearly by `height` over `duration` from `start_time`, then held.
    Ramp {
        /// Total rise.
        height: f64,
        /// Duration of the rise, s (> 0).
        duration: f64,
        /// Value before the ramp.
        #[serde(default)]
        offset: f64,
        /// Start of the ramp, s.
        #[serde(default)]
        start_time: f64,
    },
    /// y = offset + amplitude sin(2π f (t − start_time) + phase) for t ≥ start_time, else offset.
    Sine {
        /// Amplitude.
        amplitude: f64,
        /// Frequency f, Hz.
        frequency: f64,
        /// Phase, rad.
        #[serde(default)]
        phase: f64,
        /// Offset.
        #[serde(default)]
        offset: f64,
        /// Start time, s.
        #[serde(default)]
        start_time: f64,
    },
    /// Piecewise-linear interpolation of (t, y) points with strictly increasing t; held
    /// constant before the first and after the last point.
    Table {
        /// The (time s, value) points.
        points: Vec<[f64; 2]>,
    },
    /// y = Σ terms(t): the superposition of signals (a pulse train as a sum of steps, a ramp
    /// plus a sine, …); derivatives and breakpoints are those of the terms, summed and merged.
    Sum {
        /// The signals added (at least one).
        terms: Vec<Signal>,
    },
}

impl Signal {
    /// A constant signal.
    pub fn constant(value: f64) -> Self {
        Signal::Constant { value }
    }

    /// The signal multiplied by `gain`: y(t) → gain·y(t), with the same breakpoints.
    pub fn scaled(&self, gain: f64) -> Signal {
        match self {
            Signal::Constant { value } => Signal::Constant {
                value: gain * value,
            },
            Signal::Step {
                height,
                offset,
                start_time,
            } => Signal::Step {
                height: gain * height,
                offset: gain * offset,
                start_time: *start_time,
            },
            Signal::Ramp {
                height,
                duration,
                offset,
                start_time,
            } => Signal::Ramp {
                height: gain * height,
                duration: *duration,
                offset: gain * offset,
                start_time: *start_time,
            },
            Signal::Sine {
                amplitude,
                frequency,
                phase,
                offset,
                start_time,
            } => Signal::Sine {
                amplitude: gain * amplitude,
                frequency: *frequency,
                phase: *phase,
                offset: gain * offset,
                start_time: *start_time,
            },
            Signal::Table { points } => Signal::Table {
                points: points.iter().map(|p| [p[0], gain * p[1]]).collect(),
            },
            Signal::Sum { terms } => Signal::Sum {
                terms: terms.iter().map(|t| t.scaled(gain)).collect(),
            },
        }
    }

    /// Checks every number — values within [`SIGNAL_MAGNITUDE`], frequencies within
    /// [`SIGNAL_FREQUENCY`], times finite; `field` prefixes the names in errors.
    pub fn validate(&self, field: &str) -> Result<(), ModelError> {
        let check = |bound: Bound, name: &str, v: f64| -> Result<(), ModelError> {
            bound.check(Dotted(field, name), v)?;
            Ok(())
        };
        let magnitude = |name: &str, v: f64| check(SIGNAL_MAGNITUDE, name, v);
        let finite = |name: &str, v: f64| check(FINITE, name, v);
        match self {
            Signal::Constant { value } => magnitude("value", *value),
            Signal::Step {
                height,
                offset,
                start_time,
            } => {
                magnitude("height", *height)?;
                magnitude("offset", *offset)?;
                finite("start_time", *start_time)
            }
            Signal::Ramp {
                height,
                duration,
                offset,
                start_time,
            } => {
                magnitude("height", *height)?;
                magnitude("offset", *offset)?;
                finite("start_time", *start_time)?;
                require_positive(Dotted(field, "duration"), *duration)?;
                Ok(())
            }
            Signal::Sine {
                amplitude,
                frequency,
                phase,
                offset,
                start_time,
            } => {
                magnitude("amplitude", *amplitude)?;
                check(SIGNAL_FREQUENCY, "frequency", *frequency)?;
                finite("phase", *phase)?;
                magnitude("offset", *offset)?;
                finite("start_time", *start_time)
            }
            Signal::Table { points } => {
                let count = points.len() as f64;
                let enough = count >= 2.0;
                require(
                    Dotted(field, "points"),
                    count,
                    enough,
                    "at least two points",
                )?;
                for (i, p) in points.iter().enumerate() {
                    finite(&format!("points[{i}].t"), p[0])?;
                    magnitude(&format!("points[{i}].y"), p[1])?;
                    let increasing = i == 0 || p[0] > points[i - 1][0];
                    let time = format_args!("{field}.points[{i}].t");
                    require(time, p[0], increasing, "strictly increasing")?;
                }
                Ok(())
            }
            Signal::Sum { terms } => {
                let some = !terms.is_empty();
                require(Dotted(field, "terms"), 0.0, some, "at least one term")?;
                for (i, term) in terms.iter().enumerate() {
                    term.validate(&format!("{field}.terms[{i}]"))?;
                }
                Ok(())
            }
        }
    }

    /// Value y(t).
    pub fn value(&self, t: f64) -> f64 {
        match self {
            Signal::Constant { value } => *value,
            Signal::Step {
                height,
                offset,
                start_time,
            } => offset + if t < *start_time { 0.0 } else { *height },
            Signal::Ramp {
                height,
                duration,
                offset,
                start_time,
            } => offset + height * ((t - start_time) / duration).clamp(0.0, 1.0),
            Signal::Sine {
                amplitude,
                frequency,
                phase,
                offset,
                start_time,
            } => {
                if t < *start_time {
                    *offset
                } else {
                    offset
                        + amplitude
                            * (2.0 * std::f64::consts::PI * frequency * (t - start_time) + phase)
                                .sin()
                }
            }
            Signal::Table { points } => {
                let (first, last) = (points[0], points[points.len() - 1]);
                if t <= first[0] {
                    return first[1];
                }
                if t >= last[0] {
                    return last[1];
                }
                let i = points.partition_point(|p| p[0] <= t);
                let (p0, p1) = (points[i - 1], points[i]);
                p0[1] + (p1[1] - p0[1]) * (t - p0[0]) / (p1[0] - p0[0])
            }
            Signal::Sum { terms } => terms.iter().map(|s| s.value(t)).sum(),
        }
    }

    /// First derivative dy/dt (right-sided at breakpoints).
    pub fn derivative(&self, t: f64) -> f64 {
        match self {
            Signal::Constant { .. } | Signal::Step { .. } => 0.0,
            Signal::Ramp {
                height,
                duration,
                start_time,
                ..
            } => {
                if t >= *start_time && t < start_time + duration {
                    height / duration
                } else {
                    0.0
                }
            }
            Signal::Sine {
                amplitude,
                frequency,
                phase,
                start_time,
                ..
            } => {
                if t < *start_time {
                    0.0
                } else {
                    let w = 2.0 * std::f64::consts::PI * frequency;
                    amplitude * w * (w * (t - start_time) + phase).cos()
                }
            }
            Signal::Table { points } => {
                let (first, last) = (points[0], points[points.len() - 1]);
                if t < first[0] || t >= last[0] {
                    return 0.0;
                }
                let i = points.partition_point(|p| p[0] <= t);
                let (p0, p1) = (points[i - 1], points[i]);
                (p1[1] - p0[1]) / (p1[0] - p0[0])
            }
            Signal::Sum { terms } => terms.iter().map(|s| s.derivative(t)).sum(),
        }
    }

    /// Second derivative d²y/dt² (zero on piecewise-linear segments).
    pub fn second_derivative(&self, t: f64) -> f64 {
        match self {
            Signal::Sine {
                amplitude,
                frequency,
                phase,
                start_time,
                ..
            } if t >= *start_time => {
                let w = 2.0 * std::f64::consts::PI * frequency;
                -amplitude * w * w * (w * (t - start_time) + phase).sin()
            }
            Signal::Sum { terms } => terms.iter().map(|s| s.second_derivative(t)).sum(),
            _ => 0.0,
        }
    }

    /// Times at which the signal or its derivative jumps.
    pub fn breakpoints(&self) -> Vec<f64> {
        match self {
            Signal::Constant { .. } => vec![],
            Signal::Step { start_time, .. } | Signal::Sine { start_time, .. } => vec![*start_time],
            Signal::Ramp {
                duration,
                start_time,
                ..
            } => vec![*start_time, start_time + duration],
            Signal::Table { points } => points.iter().map(|p| p[0]).collect(),
            Signal::Sum { terms } => {
                let mut b: Vec<f64> = terms.iter().flat_map(Signal::breakpoints).collect();
                b.sort_by(f64::total_cmp);
                b.dedup();
                b
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn ramp_and_step_values() {
        let r = Signal::Ramp {
            height: 15.0,
            duration: 1.0,
            offset: 0.0,
            start_time: 0.0,
        };
        assert_eq!(r.value(0.5), 7.5);
        assert_eq!(r.value(3.0), 15.0);
        assert_eq!(r.derivative(0.5), 15.0);
        assert_eq!(r.derivative(1.5), 0.0);
        let s = Signal::Step {
            height: 1.0,
            offset: 0.0,
            start_time: 0.5,
        };
        assert_eq!((s.value(0.49), s.value(0.5)), (0.0, 1.0));
        assert_eq!(s.breakpoints(), vec![0.5]);
    }

    #[test]
    fn sine_derivatives_are_consistent() {
        let s = Signal::Sine {
            amplitude: 2.0,
            frequency: 0.5,
            phase: 0.3,
            offset: 1.0,
            start_time: 0.0,
        };
        assert_derivatives_match_differences(&s, 0.7, (1e-7, 1e-6));
    }

    /// The signal's first and second derivatives at `t` equal central differences (step
    /// 1e-6 s) of its value and first derivative, to `epsilon` (first, second).
    fn assert_derivatives_match_differences(s: &Signal, t: f64, epsilon: (f64, f64)) {
        let h = 1e-6;
        assert_relative_eq!(
            s.derivative(t),
            (s.value(t + h) - s.value(t - h)) / (2.0 * h),
            epsilon = epsilon.0
        );
        assert_relative_eq!(
            s.second_derivative(t),
            (s.derivative(t + h) - s.derivative(t - h)) / (2.0 * h),
            epsilon = epsilon.1
        );
    }

    #[test]
    fn table_interpolates_and_validates() {
        let t = Signal::Table {
            points: vec![[0.0, 0.0], [1.0, 2.0], [2.0, 2.0]],
        };
        t.validate("load").unwrap();
        assert_eq!(t.value(0.25), 0.5);
        assert_eq!(t.value(5.0), 2.0);
        assert_eq!(t.derivative(0.5), 2.0);
        let bad = Signal::Table {
            points: vec![[0.0, 0.0], [0.0, 1.0]],
        };
        let e = bad.validate("load").unwrap_err().to_string();
        assert!(e.contains("load.points[1].t"), "{e}");
        let e = Signal::constant(f64::NAN)
            .validate("drive")
            .unwrap_err()
            .to_string();
        assert!(e.contains("drive.value") && e.contains("NaN"), "{e}");
    }

    #[test]
    fn sum_adds_values_derivatives_and_breakpoints() {
        // A pulse of −2 from 1 s to 1.6 s plus a ramp and a sine.
        let ramp = Signal::Ramp {
            height: 3.0,
            duration: 2.0,
            offset: 1.0,
            start_time: 0.5,
        };
        let sine = Signal::Sine {
            amplitude: 0.5,
            frequency: 2.0,
            phase: 0.1,
            offset: 0.0,
            start_time: 0.0,
        };
        let pulse = [(1.0, -2.0), (1.6, 2.0)].map(|(start_time, height)| Signal::Step {
            height,
            offset: 0.0,
            start_time,
        });
        let mut terms = vec![ramp.clone(), sine.clone()];
        terms.extend(pulse.iter().cloned());
        let sum = Signal::Sum { terms };
        sum.validate("steer").unwrap();
        for t in [0.0, 0.7, 1.0, 1.3, 1.6, 2.2, 3.0] {
            let parts = [&ramp, &sine, &pulse[0], &pulse[1]];
            let v: f64 = parts.iter().map(|s| s.value(t)).sum();
            let d: f64 = parts.iter().map(|s| s.derivative(t)).sum();
            let dd: f64 = parts.iter().map(|s| s.second_derivative(t)).sum();
            assert_eq!(sum.value(t), v);
            assert_eq!(sum.derivative(t), d);
            assert_eq!(sum.second_derivative(t), dd);
        }
        // Derivatives are consistent with the value away from the breakpoints.
        assert_derivatives_match_differences(&sum, 1.9, (1e-6, 1e-5));
        // Breakpoints merged, sorted and distinct (0 from the sine, 0.5 and 2.5 from the ramp).
        assert_eq!(sum.breakpoints(), vec![0.0, 0.5, 1.0, 1.6, 2.5]);
        // Round trip by kind, nested.
        let json = serde_json::to_string(&sum).unwrap();
        let back: Signal = serde_json::from_str(&json).unwrap();
        assert_eq!(back, sum);
    }

    #[test]
    fn scaled_signals_scale_values_and_derivatives() {
        let signals = [
            Signal::constant(2.0),
            Signal::Step {
                height: 1.0,
                offset: 0.5,
                start_time: 0.3,
            },
            Signal::Ramp {
                height: 2.0,
                duration: 1.0,
                offset: -1.0,
                start_time: 0.2,
            },
            Signal::Sine {
                amplitude: 1.5,
                frequency: 1.0,
                phase: 0.2,
                offset: 0.1,
                start_time: 0.0,
            },
            Signal::Table {
                points: vec![[0.0, 1.0], [1.0, 3.0]],
            },
        ];
        let sum = Signal::Sum {
            terms: signals.to_vec(),
        };
        for s in signals.iter().chain([&sum]) {
            let k = s.scaled(-2.5);
            assert_eq!(k.breakpoints(), s.breakpoints());
            for t in [0.0, 0.25, 0.5, 0.9, 1.5] {
                assert_relative_eq!(k.value(t), -2.5 * s.value(t), epsilon = 1e-12);
                assert_relative_eq!(k.derivative(t), -2.5 * s.derivative(t), epsilon = 1e-12);
                assert_relative_eq!(
                    k.second_derivative(t),
                    -2.5 * s.second_derivative(t),
                    epsilon = 1e-10
                );
            }
        }
    }

    #[test]
    fn sum_validates_terms_by_index() {
        let e = Signal::Sum { terms: vec![] }
            .validate("drive")
            .unwrap_err()
            .to_string();
        assert!(e.contains("drive.terms"), "{e}");
        let bad = Signal::Sum {
            terms: vec![Signal::constant(1.0), Signal::constant(f64::NAN)],
        };
        let e = bad.validate("drive").unwrap_err().to_string();
        assert!(
            e.contains("drive.terms[1].value") && e.contains("NaN"),
            "{e}"
        );
        let s: Signal = serde_json::from_str(
            r#"{"signal":"sum","terms":[{"signal":"constant","value":1},{"signal":"step","height":2,"start_time":1}]}"#,
        )
        .unwrap();
        assert_eq!((s.value(0.5), s.value(1.5)), (1.0, 3.0));
    }

    #[test]
    fn serde_by_kind() {
        let s: Signal =
            serde_json::from_str(r#"{"signal":"ramp","height":15,"duration":1}"#).unwrap();
        assert_eq!(s.value(1.0), 15.0);
    }
}
