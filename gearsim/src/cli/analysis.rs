//! `gearsim modes`, `gearsim campbell` and `gearsim bode`: tables (CSV, and the modes as
//! JSON) and figures (PNG + SVG) of [`crate::analysis`].

use std::path::{Path, PathBuf};

use planar_mech::linear::ModalOptions;

use crate::analysis::{self, figures, tables, CampbellOptions};
use crate::error::GearsimError;
use crate::model::LoadedModel;

/// Modes damped more than this cross no order in `gearsim campbell` (a resonance peak of
/// ζ = 0.3 amplifies 1.7×; more damped modes show none worth naming).
const MAX_DAMPING: f64 = 0.3;

/// A range `A:B:N` of N values from A to B (N ≥ 2), or one value `A`.
pub fn parse_range(text: &str) -> Result<(f64, f64, usize), String> {
    let parts: Vec<&str> = text.split(':').collect();
    let number = |s: &str| {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("`{s}` is not a finite number"))
    };
    match parts.as_slice() {
        [a] => Ok((number(a)?, number(a)?, 1)),
        [a, b, n] => {
            let n: usize = n
                .trim()
                .parse()
                .ok()
                .filter(|&n| (2..=100_000).contains(&n))
                .ok_or_else(|| format!("`{n}` is not a count of 2 to 100000 points"))?;
            Ok((number(a)?, number(b)?, n))
        }
        _ => Err(format!("`{text}` is not `A:B:N` (from A to B in N points)")),
    }
}

/// The N values of a range, evenly spaced.
fn linear_points((a, b, n): (f64, f64, usize)) -> Vec<f64> {
    if n == 1 {
        return vec![a];
    }
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect()
}

/// The N values of a range, logarithmically spaced (A, B > 0).
fn log_points((a, b, n): (f64, f64, usize)) -> Result<Vec<f64>, GearsimError> {
    if !(a > 0.0 && b > 0.0) {
        return Err(GearsimError::Simulation(format!(
            "frequencies {a}:{b} must be > 0 Hz (they are spaced logarithmically)"
        )));
    }
    Ok(linear_points((a.ln(), b.ln(), n))
        .into_iter()
        .map(f64::exp)
        .collect())
}

/// Writes `text` to `dir/name` atomically.
fn write_table(dir: &Path, name: &str, text: &str) -> Result<PathBuf, GearsimError> {
    let path = dir.join(name);
    let failed = |source| GearsimError::Write {
        file: path.clone(),
        source,
    };
    std::fs::create_dir_all(dir).map_err(failed)?;
    crate::result::atomic(&path, |tmp| std::fs::write(tmp, text)).map_err(failed)?;
    Ok(path)
}

/// Draws a figure as `dir/stem.png` and `.svg`.
fn write_figure(dir: &Path, stem: &str, figure: &crate::plot::Figure) -> Result<(), GearsimError> {
    crate::plot::draw(figure, dir, stem).map_err(|e| GearsimError::Write {
        file: dir.join(format!("{stem}.png")),
        source: std::io::Error::other(e.to_string()),
    })
}

/// The model file's stem (the prefix of every file written).
fn file_stem(model: &Path) -> String {
    model
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "model".into())
}

/// `gearsim modes MODEL --at T --out DIR`.
pub fn modes(model: &Path, at: f64, out: &Path) -> Result<String, GearsimError> {
    let loaded = LoadedModel::read(model)?;
    let modes = analysis::modes(&loaded, at, &ModalOptions::default())?;
    let stem = format!("{}_modes", file_stem(model));
    let csv = write_table(out, &format!("{stem}.csv"), &tables::modes_csv(&modes))?;
    let json = serde_json::to_string_pretty(&modes).map_err(|e| GearsimError::Write {
        file: out.join(format!("{stem}.json")),
        source: std::io::Error::other(e),
    })?;
    write_table(out, &format!("{stem}.json"), &json)?;
    let title = format!("{}: modes at t = {at} s", file_stem(model));
    if let Some(figure) = figures::modes_figure(&modes, &title) {
        write_figure(out, &stem, &figure)?;
    }
    let mut report = format!(
        "{} modes at t = {at} s ({} oscillatory) -> {}\n",
        modes.modes.len(),
        modes.oscillatory().count(),
        csv.display()
    );
    for (i, m) in modes.oscillatory().take(8).enumerate() {
        let lives = m
            .strain_energy
            .first()
            .map(|(e, s)| format!(", strain {:.0} % in {e}", 100.0 * s))
            .unwrap_or_default();
        report.push_str(&format!(
            "  mode {}: {:.4} Hz, ζ = {:.4}{lives}\n",
            i + 1,
            m.natural_frequency,
            m.damping_ratio
        ));
    }
    Ok(report)
}

/// `gearsim campbell MODEL --channel C --speeds A:B:N --out DIR`.
pub fn campbell(
    model: &Path,
    channel: &str,
    speeds: (f64, f64, usize),
    max_frequency: f64,
    out: &Path,
) -> Result<String, GearsimError> {
    let loaded = LoadedModel::read(model)?;
    let options = CampbellOptions {
        channel: channel.into(),
        speeds: linear_points(speeds),
        max_frequency,
        max_damping: MAX_DAMPING,
        modal: ModalOptions::default(),
    };
    let c = analysis::campbell(&loaded, &options)?;
    let stem = format!("{}_campbell", file_stem(model));
    let table = write_table(
        out,
        &format!("{stem}_crossings.csv"),
        &tables::crossings_csv(&c),
    )?;
    write_table(
        out,
        &format!("{stem}_modes.csv"),
        &tables::campbell_modes_csv(&c),
    )?;
    write_table(
        out,
        &format!("{stem}_orders.csv"),
        &tables::campbell_orders_csv(&c),
    )?;
    let title = format!("{}: Campbell diagram", file_stem(model));
    let figure = figures::campbell_figure(&c, &title, max_frequency, MAX_DAMPING);
    write_figure(out, &stem, &figure)?;
    let mut report = format!(
        "{} operating points, {} crossings -> {}\n",
        c.speeds.len(),
        c.crossings.len(),
        table.display()
    );
    for x in c.crossings.iter().take(20) {
        report.push_str(&format!(
            "  mode in {} ({:.3} Hz, ζ = {:.3}) × {} at {channel} = {:.4} {}\n",
            x.mode, x.frequency, x.damping, x.order, x.speed, c.channel.1
        ));
    }
    Ok(report)
}

/// `gearsim bode MODEL --input I --output O --at T --frequencies A:B:N --out DIR`.
pub fn bode(
    model: &Path,
    input: &str,
    output: &str,
    at: f64,
    frequencies: (f64, f64, usize),
    out: &Path,
) -> Result<String, GearsimError> {
    let loaded = LoadedModel::read(model)?;
    let response = analysis::bode(&loaded, at, input, output, &log_points(frequencies)?)?;
    let stem = format!("{}_bode", file_stem(model));
    let table = write_table(out, &format!("{stem}.csv"), &tables::bode_csv(&response))?;
    let title = format!("{}: {input} → {output} at t = {at} s", file_stem(model));
    write_figure(out, &stem, &figures::bode_figure(&response, &title))?;
    let (k, peak) = response
        .magnitude
        .iter()
        .enumerate()
        .fold(
            (0, 0.0),
            |best, (k, &m)| if m > best.1 { (k, m) } else { best },
        );
    Ok(format!(
        "{} frequencies -> {}; largest magnitude {peak:.4e} {}/{} at {:.4} Hz\n",
        response.frequency.len(),
        table.display(),
        response.output.1,
        response.input.1,
        response.frequency[k]
    ))
}
