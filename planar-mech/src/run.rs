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

    /// Adds a derived channel (same length as `time`).
    pub fn add_channel(&mut self, name: &str, unit: &'static str, values: Vec<f64>) {
        self.channels.push((name.to_string(), unit));
        self.columns.push(values);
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

/// Rows on their way into a [`Run`], kept side by side (row-major) and moved into the run's
/// columns [`RowBlock::ROWS`] rows at a time.
///
/// A row appended straight to a run writes one value into each of its columns, every one in
/// a cache line and a page of its own: with a thousand channels each of those stores misses
/// (the 100-mesh chain's samples spent a quarter of its run there). Here a sample is one
/// contiguous copy, and a column takes its rows as one contiguous copy too.
#[derive(Debug, Clone, Default)]
pub(crate) struct RowBlock {
    time: Vec<f64>,
    /// `values[k * width + c]`: channel c of row k.
    values: Vec<f64>,
}

impl RowBlock {
    /// Rows gathered before they join the columns.
    const ROWS: usize = 32;

    /// Appends a row (`values` in channel order) for `run`, moving the block into it when
    /// full.
    pub(crate) fn push(&mut self, run: &mut Run, t: f64, values: &[f64]) {
        self.time.push(t);
        self.values.extend_from_slice(values);
        if self.time.len() == Self::ROWS {
            self.flush(run);
        }
    }

    /// Removes the last row appended, from the block or else from `run`.
    pub(crate) fn pop(&mut self, run: &mut Run) {
        if self.time.pop().is_some() {
            self.values.truncate(self.time.len() * run.columns.len());
        } else {
            run.time.pop();
            for c in &mut run.columns {
                c.pop();
            }
        }
    }

    /// Moves the rows gathered into `run`'s columns.
    pub(crate) fn flush(&mut self, run: &mut Run) {
        let (rows, width) = (self.time.len(), run.columns.len());
        run.time.extend_from_slice(&self.time);
        let mut column_rows = [0.0; Self::ROWS];
        for (c, column) in run.columns.iter_mut().enumerate() {
            for (k, v) in column_rows[..rows].iter_mut().enumerate() {
                *v = self.values[k * width + c];
            }
            column.extend_from_slice(&column_rows[..rows]);
        }
        self.clear();
    }

    /// Drops the rows gathered.
    pub(crate) fn clear(&mut self) {
        self.time.clear();
        self.values.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rows through the block land in the columns in order, across flushes, and a pop takes
    /// the last row whether it is still in the block or already in the run.
    #[test]
    fn rows_through_the_block_are_the_rows_pushed() {
        let mut run = Run {
            columns: vec![vec![]; 3],
            ..Run::default()
        };
        let mut block = RowBlock::default();
        let row = |k: usize| [k as f64, -(k as f64), 0.5 * k as f64];
        let rows = 2 * RowBlock::ROWS + 5;
        for k in 0..rows {
            block.push(&mut run, k as f64, &row(k));
        }
        block.pop(&mut run); // from the block
        block.flush(&mut run);
        block.pop(&mut run); // from the run
        let kept = rows - 2;
        assert_eq!(run.time, (0..kept).map(|k| k as f64).collect::<Vec<_>>());
        for (c, column) in run.columns.iter().enumerate() {
            let expected: Vec<f64> = (0..kept).map(|k| row(k)[c]).collect();
            assert_eq!(column, &expected, "column {c}");
        }
    }
}
