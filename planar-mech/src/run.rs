//! Recorded results of a simulation: named channels, the event log and solver statistics.

use std::io::Write;
use std::path::Path;

/// One located event: an element changed its mode.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Event {
    /// Event time, s.
    pub time: f64,
    /// The element that switched.
    pub element: String,
    /// Its new mode.
    pub mode: &'static str,
}

/// Work done by the integrator.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Statistics {
    /// Accepted internal steps.
    pub steps: usize,
    /// Steps rejected by the local error test.
    pub rejected_steps: usize,
    /// Newton convergence failures.
    pub nonlinear_failures: usize,
    /// Right-hand-side evaluations (including those inside Jacobian-vector products).
    pub rhs_evaluations: usize,
    /// Jacobian-vector products (a dense Jacobian costs one per state).
    pub jacobian_vector_products: usize,
    /// Jacobian / LU factorisations.
    pub jacobian_evaluations: usize,
    /// Located events per element, by element name (only elements with events).
    pub events_per_element: Vec<(String, usize)>,
    /// Time events (signal breakpoints) at which the integrator restarted.
    pub restarts: usize,
}

impl std::fmt::Display for Statistics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "steps {}, rejected {}, Newton failures {}, RHS {}, JVP {}, Jacobians {}, restarts {}",
            self.steps,
            self.rejected_steps,
            self.nonlinear_failures,
            self.rhs_evaluations,
            self.jacobian_vector_products,
            self.jacobian_evaluations,
            self.restarts
        )?;
        for (name, n) in &self.events_per_element {
            write!(f, ", events {name}: {n}")?;
        }
        Ok(())
    }
}

/// Results of a run: the time column and one column per channel, with the event log.
///
/// Rows are the output grid plus two rows (before and after) at every located event.
#[derive(Debug, Clone, Default)]
pub struct Run {
    /// Channel names (`name`) and units, time excluded.
    pub channels: Vec<(String, &'static str)>,
    /// Time of each row, s.
    pub time: Vec<f64>,
    /// `columns[i][row]` is channel i.
    pub columns: Vec<Vec<f64>>,
    /// Located events in time order.
    pub events: Vec<Event>,
    /// Integrator statistics.
    pub statistics: Statistics,
}

impl Run {
    /// The samples of channel `name`, if recorded.
    pub fn channel(&self, name: &str) -> Option<&[f64]> {
        self.channels
            .iter()
            .position(|(n, _)| n == name)
            .map(|i| self.columns[i].as_slice())
    }

    /// Value of channel `name` at the last row.
    pub fn last(&self, name: &str) -> Option<f64> {
        self.channel(name).and_then(|c| c.last().copied())
    }

    /// Appends a row (values in channel order).
    pub(crate) fn push_row(&mut self, t: f64, values: &[f64]) {
        self.time.push(t);
        for (c, v) in self.columns.iter_mut().zip(values) {
            c.push(*v);
        }
    }

    /// Adds a derived channel (same length as `time`).
    pub fn add_channel(&mut self, name: &str, unit: &'static str, values: Vec<f64>) {
        self.channels.push((name.to_string(), unit));
        self.columns.push(values);
    }

    /// Removes the last row.
    pub(crate) fn pop_row(&mut self) {
        self.time.pop();
        for c in &mut self.columns {
            c.pop();
        }
    }

    /// Writes the run as CSV: header `time [s]`, `name [unit]`, …; full precision.
    pub fn write_csv(&self, path: &Path) -> std::io::Result<()> {
        let all: Vec<(&str, &str)> = self
            .channels
            .iter()
            .map(|(n, _)| (n.as_str(), n.as_str()))
            .collect();
        self.write_csv_channels(path, &all)
    }

    /// Writes the given channels only, in the given order, each as `(channel, column name)`
    /// (e.g. to use a reference file's signal names).
    pub fn write_csv_channels(&self, path: &Path, columns: &[(&str, &str)]) -> std::io::Result<()> {
        let mut cols = vec![];
        for (name, header) in columns {
            let i = self
                .channels
                .iter()
                .position(|(n, _)| n == name)
                .ok_or_else(|| {
                    std::io::Error::new(
                        std::io::ErrorKind::NotFound,
                        format!("no channel `{name}`"),
                    )
                })?;
            cols.push((i, *header));
        }
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let mut w = std::io::BufWriter::new(std::fs::File::create(path)?);
        write!(w, "time [s]")?;
        for &(i, header) in &cols {
            write!(w, ",{header} [{}]", self.channels[i].1)?;
        }
        writeln!(w)?;
        for (row, t) in self.time.iter().enumerate() {
            write!(w, "{t}")?;
            for &(i, _) in &cols {
                write!(w, ",{}", self.columns[i][row])?;
            }
            writeln!(w)?;
        }
        w.flush()
    }
}
