//! Published reference trajectories (read in place, never copied) and the MSL-style tube
//! comparison used to accept our examples against them.

use std::path::{Path, PathBuf};

use planar_mech::SimulationOptions;

/// The options of our PlanarMechanics examples: rtol 1e-8, atol 1e-10, `end` seconds, output
/// on the reference's grid (its stop time / 5000, as the reference files were written).
pub fn planar_mechanics_options(end: f64, reference_stop_time: f64) -> SimulationOptions {
    SimulationOptions {
        rtol: 1e-8,
        atol: 1e-10,
        ..SimulationOptions::new(end, reference_stop_time / 5000.0)
    }
}

/// The reference folder: `$GEAR_REFERENCE_DIR`, else `../shared/reference` beside the workspace.
pub fn reference_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("GEAR_REFERENCE_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/reference"));
    dir.is_dir().then_some(dir)
}

/// Why a reference test is ignored (the folder was not found when the tests were built).
pub const NO_REFERENCE: &str =
    "reference folder not found: set GEAR_REFERENCE_DIR or place the published references at ../shared/reference";

/// Compares every signal of `signals` in our CSV `out/file` with the reference file
/// `reference` (a path in the reference folder) by the 2e-3 tube, and panics listing every
/// signal outside it — or when the reference folder is missing (the tests that call this are
/// ignored then, unless `GEAR_REQUIRE_REFERENCE=1` makes a missing folder a failure).
pub fn assert_in_tube(out: &Path, file: &str, reference: &str, signals: &[&str]) {
    let dir = reference_dir().unwrap_or_else(|| panic!("{NO_REFERENCE}"));
    let reference = Trajectories::read(&dir.join(reference)).unwrap();
    let ours = Trajectories::read(&out.join(file)).unwrap();
    let mut failed = vec![];
    for signal in signals {
        let r = tube_compare(&reference, &ours, signal, signal, 2e-3).unwrap();
        println!("{r:?}");
        if r.outside > 0 {
            failed.push(r);
        }
    }
    assert!(failed.is_empty(), "outside the tube: {failed:?}");
}

/// A CSV of signals: the first column is time; names have any ` [unit]` suffix removed.
#[derive(Debug, Clone)]
pub struct Trajectories {
    /// Signal names, time first.
    pub names: Vec<String>,
    /// `columns[i]` holds signal i.
    pub columns: Vec<Vec<f64>>,
}

impl Trajectories {
    /// Reads a CSV file written by Dymola or by our examples.
    pub fn read(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut lines = text.lines();
        let header = lines
            .next()
            .ok_or_else(|| format!("{}: empty", path.display()))?;
        let names: Vec<String> = header
            .split(',')
            .map(|h| {
                let h = h.trim().trim_matches('"');
                h.split(" [").next().unwrap_or(h).to_string()
            })
            .collect();
        let mut columns = vec![vec![]; names.len()];
        for (n, line) in lines.enumerate() {
            if line.trim().is_empty() {
                continue;
            }
            for (c, v) in columns.iter_mut().zip(line.split(',')) {
                c.push(
                    v.trim()
                        .parse::<f64>()
                        .map_err(|e| format!("{}:{}: {e}", path.display(), n + 2))?,
                );
            }
        }
        Ok(Self { names, columns })
    }

    /// The samples of signal `name`.
    pub fn signal(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }

    /// The time column.
    pub fn time(&self) -> &[f64] {
        &self.columns[0]
    }
}

/// Result of the tube test of one signal.
#[derive(Debug, Clone, PartialEq)]
pub struct TubeResult {
    /// Signal name.
    pub signal: String,
    /// Reference samples outside the tube.
    pub outside: usize,
    /// Number of reference samples.
    pub samples: usize,
    /// Worst excess beyond the tube, as a fraction of the signal's range.
    pub worst: f64,
}

fn range_on(t: &[f64], y: &[f64], a: f64, b: f64) -> (f64, f64) {
    let at = |x: f64| {
        let i = t.partition_point(|&s| s < x);
        if i == 0 {
            y[0]
        } else if i >= t.len() {
            y[y.len() - 1]
        } else {
            let w = if t[i] == t[i - 1] {
                0.0
            } else {
                (x - t[i - 1]) / (t[i] - t[i - 1])
            };
            y[i - 1] + w * (y[i] - y[i - 1])
        }
    };
    let (mut lo, mut hi) = (at(a).min(at(b)), at(a).max(at(b)));
    let (i0, i1) = (
        t.partition_point(|&s| s < a),
        t.partition_point(|&s| s <= b),
    );
    for &v in &y[i0..i1] {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    (lo, hi)
}

/// MSL CSV-compare style tube: every reference sample (t, y) must be reached by our signal
/// within ±tol·(t_end − t_0) in time and ±tol·range(y) in value (as MSL's csv-compare).
pub fn tube_compare(
    reference: &Trajectories,
    ours: &Trajectories,
    signal: &str,
    ours_name: &str,
    tol: f64,
) -> Result<TubeResult, String> {
    let y = reference
        .signal(signal)
        .ok_or_else(|| format!("reference has no `{signal}`"))?;
    let o = ours
        .signal(ours_name)
        .ok_or_else(|| format!("result has no `{ours_name}`"))?;
    let (tr, to) = (reference.time(), ours.time());
    let dt = tol * (tr[tr.len() - 1] - tr[0]);
    let range = y.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
        - y.iter().cloned().fold(f64::INFINITY, f64::min);
    let dy = tol * range.max(1e-12);
    let (mut outside, mut worst) = (0, 0.0f64);
    for (&t, &v) in tr.iter().zip(y) {
        let (lo, hi) = range_on(to, o, t - dt, t + dt);
        let excess = (lo - dy - v).max(v - (hi + dy)).max(0.0);
        if excess > 0.0 {
            outside += 1;
            worst = worst.max(excess / range.max(1e-12));
        }
    }
    Ok(TubeResult {
        signal: signal.to_string(),
        outside,
        samples: y.len(),
        worst,
    })
}
