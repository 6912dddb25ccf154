//! The numbers by which the car figures are judged: signals on a uniform grid, their
//! oscillation about a moving mean, peak rates and order (angle-domain) spectra.

/// A signal sampled on a uniform time grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Uniform {
    /// Time of the first sample, s.
    pub start: f64,
    /// Sample interval, s.
    pub step: f64,
    /// The samples.
    pub values: Vec<f64>,
}

impl Uniform {
    /// `values` (at the increasing `time`, repeated times allowed: event rows) interpolated
    /// linearly onto t = k·step, k = 0 … ⌊end/step⌋ (clamped to the first and last sample).
    pub fn resample(time: &[f64], values: &[f64], step: f64, end: f64) -> Self {
        let n = (end / step + 1e-9).floor() as usize + 1;
        let mut j = 0;
        let values = (0..n)
            .map(|k| {
                let t = k as f64 * step;
                while j + 1 < time.len() && time[j + 1] <= t {
                    j += 1;
                }
                match (time.get(j), time.get(j + 1)) {
                    (Some(&t0), Some(&t1)) if t1 > t0 && t > t0 => {
                        let s = ((t - t0) / (t1 - t0)).min(1.0);
                        values[j] + s * (values[j + 1] - values[j])
                    }
                    _ => values.get(j).copied().unwrap_or(f64::NAN),
                }
            })
            .collect();
        Self {
            start: 0.0,
            step,
            values,
        }
    }

    /// Time of sample k, s.
    pub fn time(&self, k: usize) -> f64 {
        self.start + k as f64 * self.step
    }

    /// (t, value) pairs, for plotting.
    pub fn points(&self) -> Vec<(f64, f64)> {
        (0..self.values.len())
            .map(|k| (self.time(k), self.values[k]))
            .collect()
    }

    /// Index range of the samples with from ≤ t ≤ to.
    fn range(&self, from: f64, to: f64) -> std::ops::Range<usize> {
        let first = ((from - self.start) / self.step - 1e-9).ceil().max(0.0) as usize;
        let last =
            (((to - self.start) / self.step + 1e-9).floor() as usize + 1).min(self.values.len());
        first.min(last)..last
    }

    /// The mean over from ≤ t ≤ to.
    pub fn mean(&self, from: f64, to: f64) -> f64 {
        let r = self.range(from, to);
        let n = r.len() as f64;
        self.values[r].iter().sum::<f64>() / n
    }

    /// The oscillation about a moving mean: the standard deviation over from ≤ t ≤ to of
    /// x(t) − x̄(t), x̄ the centred moving mean over `window` seconds (truncated at the ends
    /// of the record).
    pub fn oscillation(&self, window: f64, from: f64, to: f64) -> f64 {
        let half = (0.5 * window / self.step).round() as usize;
        let mut prefix = Vec::with_capacity(self.values.len() + 1);
        prefix.push(0.0);
        for v in &self.values {
            prefix.push(prefix.last().copied().unwrap_or(0.0) + v);
        }
        let r = self.range(from, to);
        let n = r.len() as f64;
        let residual: Vec<f64> = r
            .map(|k| {
                let (lo, hi) = (
                    k.saturating_sub(half),
                    (k + half + 1).min(self.values.len()),
                );
                self.values[k] - (prefix[hi] - prefix[lo]) / (hi - lo) as f64
            })
            .collect();
        let mean = residual.iter().sum::<f64>() / n;
        (residual.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt()
    }

    /// The largest |dx/dt| over from ≤ t ≤ to (differences of neighbouring samples).
    pub fn peak_rate(&self, from: f64, to: f64) -> f64 {
        let r = self.range(from, to);
        self.values[r]
            .windows(2)
            .map(|w| ((w[1] - w[0]) / self.step).abs())
            .fold(0.0, f64::max)
    }

    /// The running integral ∫x dt from the first sample (trapezoidal), e.g. an angle from a
    /// speed.
    pub fn integral(&self) -> Self {
        let mut total = 0.0;
        let mut values = Vec::with_capacity(self.values.len());
        for (k, v) in self.values.iter().enumerate() {
            if k > 0 {
                total += 0.5 * (v + self.values[k - 1]) * self.step;
            }
            values.push(total);
        }
        Self { values, ..*self }
    }
}

/// Order analysis: the amplitude of the component of `signal` (minus its mean) that repeats
/// `order` times per revolution of the shaft whose angle is `angle` (rad), over from ≤ t ≤ to:
///
/// ```text
/// A_n = |2/Φ · Σ_k (x_k − x̄) e^{−i n φ_k} Δφ_k|,   Φ = Σ_k Δφ_k
/// ```
///
/// — the Fourier coefficient in the angle domain, so a frequency that follows the shaft speed
/// (an eccentricity while the car accelerates) stays in one bin. For x = A cos(nφ) over whole
/// revolutions it returns A.
pub fn order_amplitude(signal: &Uniform, angle: &Uniform, order: f64, from: f64, to: f64) -> f64 {
    let r = signal.range(from, to);
    let mean = signal.mean(from, to);
    let (mut re, mut im, mut total) = (0.0, 0.0, 0.0);
    for k in r.start + 1..r.end {
        let dphi = angle.values[k] - angle.values[k - 1];
        let phi = 0.5 * (angle.values[k] + angle.values[k - 1]);
        let x = 0.5 * (signal.values[k] + signal.values[k - 1]) - mean;
        re += x * (order * phi).cos() * dphi;
        im -= x * (order * phi).sin() * dphi;
        total += dphi;
    }
    2.0 * re.hypot(im) / total.abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn uniform(step: f64, end: f64, f: impl Fn(f64) -> f64) -> Uniform {
        let n = (end / step).round() as usize + 1;
        Uniform {
            start: 0.0,
            step,
            values: (0..n).map(|k| f(k as f64 * step)).collect(),
        }
    }

    #[test]
    fn resampling_interpolates_and_keeps_the_grid() {
        let u = Uniform::resample(&[0.0, 1.0, 1.0, 2.0], &[0.0, 1.0, 3.0, 5.0], 0.5, 2.0);
        assert_eq!(u.values, vec![0.0, 0.5, 3.0, 4.0, 5.0]);
    }

    #[test]
    fn oscillation_removes_the_trend_and_measures_the_vibration() {
        // A ramp plus a 50 Hz sine of amplitude 2: the moving mean over 0.2 s (10 periods)
        // removes the ramp, the rest has the sine's standard deviation 2/√2.
        let u = uniform(1e-3, 3.0, |t| {
            10.0 * t + 2.0 * (2.0 * std::f64::consts::PI * 50.0 * t).sin()
        });
        let s = u.oscillation(0.2, 1.0, 2.0);
        assert!((s - 2f64.sqrt()).abs() < 1e-2, "{s}");
        // Peak slope 10 + 2·2π·50; differences of 20 samples per period see it 1.6 % lower.
        let peak = 10.0 + 200.0 * std::f64::consts::PI;
        let got = u.peak_rate(1.0, 2.0);
        assert!((got / peak - 1.0).abs() < 2e-2, "{got} vs {peak}");
    }

    #[test]
    fn order_amplitude_follows_an_accelerating_shaft() {
        // Shaft angle φ = 20 t² (accelerating), signal 3 cos(φ) + 1: order 1 has amplitude 3,
        // order 1.5 nearly nothing.
        let angle = uniform(1e-4, 4.0, |t| 20.0 * t * t);
        let signal = uniform(1e-4, 4.0, |t| 3.0 * (20.0 * t * t).cos() + 1.0);
        let a1 = order_amplitude(&signal, &angle, 1.0, 1.0, 4.0);
        let a15 = order_amplitude(&signal, &angle, 1.5, 1.0, 4.0);
        assert!((a1 - 3.0).abs() < 0.05 && a15 < 0.1, "{a1} {a15}");
        assert!(
            (angle.values[20000]
                - Uniform {
                    values: uniform(1e-4, 4.0, |t| 40.0 * t).values,
                    ..angle.clone()
                }
                .integral()
                .values[20000])
                .abs()
                < 1e-6
        );
    }
}
