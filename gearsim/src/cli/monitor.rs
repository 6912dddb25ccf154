//! The monitor of `gearsim run`: progress (a bar on a terminal, else a line on stderr every
//! `--progress-interval SECONDS` of wall time, 10 s by default) and the optional wall-clock
//! limit `--wall-limit SECONDS`.

use std::io::IsTerminal;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};
use planar_mech::Control;

/// Resolution of the progress bar: positions per run.
const BAR_STEPS: u64 = 1000;

/// Watches a run: shows how far it has come and stops it at the wall-clock limit.
pub struct RunMonitor {
    name: String,
    end_time: f64,
    limit: Option<f64>,
    started: Instant,
    bar: Option<ProgressBar>,
    last_line: Instant,
    line_interval: Duration,
    reached: f64,
}

impl RunMonitor {
    /// A monitor for the run `name` to `end_time` (s) with an optional wall-clock `limit` (s),
    /// writing a progress line every `line_interval` seconds of wall time where stderr is no
    /// terminal.
    pub fn new(name: &str, end_time: f64, limit: Option<f64>, line_interval: f64) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::new(BAR_STEPS);
            let template = format!(
                "{name}: {{bar:40}} {{percent}} % of {end_time} s simulated, {{elapsed}} \
                 elapsed, ETA {{eta}}"
            );
            if let Ok(style) = ProgressStyle::with_template(&template) {
                bar.set_style(style);
            }
            bar
        });
        let now = Instant::now();
        Self {
            name: name.to_string(),
            end_time,
            limit,
            started: now,
            bar,
            last_line: now,
            line_interval: Duration::from_secs_f64(line_interval),
            reached: 0.0,
        }
    }

    /// Called after every accepted step at simulated time `t`.
    pub fn check(&mut self, t: f64) -> Control {
        let now = Instant::now();
        let wall = (now - self.started).as_secs_f64();
        // The time reached: a step past a located event is followed by one from the event.
        self.reached = self.reached.max(t);
        let t = self.reached;
        if let Some(limit) = self.limit.filter(|&limit| wall > limit) {
            return Control::Stop(format!(
                "the wall-clock limit of {limit} s (--wall-limit) was reached, {:.3} % of the \
                 {} s simulated",
                100.0 * t / self.end_time,
                self.end_time
            ));
        }
        let fraction = (t / self.end_time).clamp(0.0, 1.0);
        match &self.bar {
            Some(bar) => bar.set_position((fraction * BAR_STEPS as f64) as u64),
            None if now - self.last_line >= self.line_interval => {
                self.last_line = now;
                eprintln!(
                    "gearsim: {}: t = {t:.6} s of {} s ({:.1} %), {wall:.3} s wall",
                    self.name,
                    self.end_time,
                    100.0 * fraction
                );
            }
            None => {}
        }
        Control::Continue
    }

    /// Clears the bar.
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

/// Parses `--wall-limit`: a finite number of seconds > 0.
pub fn wall_limit(text: &str) -> Result<f64, String> {
    seconds(text, "wall-clock limit")
}

/// Parses `--progress-interval`: a finite number of seconds > 0 that a `Duration` holds
/// (below 2⁶⁴ s).
pub fn progress_interval(text: &str) -> Result<f64, String> {
    seconds(text, "progress interval").and_then(|s| {
        Duration::try_from_secs_f64(s)
            .map(|_| s)
            .map_err(|_| format!("`{text}` is no progress interval: too long"))
    })
}

/// A finite number of seconds > 0, or an error naming `what`.
fn seconds(text: &str, what: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(s) if s.is_finite() && s > 0.0 => Ok(s),
        _ => Err(format!(
            "`{text}` is no {what}: give a number of seconds > 0"
        )),
    }
}
