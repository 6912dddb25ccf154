//! The monitor of `gearsim run`: progress (a bar on a terminal, else a line on stderr every
//! 10 s of wall time) and the optional wall-clock limit `--wall-limit SECONDS`.

use std::io::IsTerminal;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};
use planar_mech::Control;

/// Wall time between two progress lines when stderr is not a terminal.
const LINE_INTERVAL: Duration = Duration::from_secs(10);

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
}

impl RunMonitor {
    /// A monitor for the run `name` to `end_time` (s) with an optional wall-clock `limit` (s).
    pub fn new(name: &str, end_time: f64, limit: Option<f64>) -> Self {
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
        }
    }

    /// Called after every accepted step at simulated time `t`.
    pub fn check(&mut self, t: f64) -> Control {
        let wall = self.started.elapsed().as_secs_f64();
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
            None if self.last_line.elapsed() >= LINE_INTERVAL => {
                self.last_line = Instant::now();
                eprintln!(
                    "gearsim: {}: t = {t:.6} s of {} s ({:.1} %), {wall:.0} s wall",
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
    match text.parse::<f64>() {
        Ok(s) if s.is_finite() && s > 0.0 => Ok(s),
        _ => Err(format!(
            "`{text}` is no wall-clock limit: give a number of seconds > 0"
        )),
    }
}
