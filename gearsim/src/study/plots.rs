//! Figures of a study's table: line plots of measures over an axis, and heat maps (design
//! maps) of a measure or the classes over two axes — PNG and SVG, the figures' style.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::{Study, Table};
use crate::error::GearsimError;
use crate::plot::{draw, draw_heat_map, Axis, Figure, HeatMap, Panel, Series};

/// A figure of the table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "plot", rename_all = "snake_case", deny_unknown_fields)]
pub enum PlotSpec {
    /// Columns over one axis; one line per value of `series` (another axis) if given.
    Line {
        /// File stem (`<name>.png`, `.svg`).
        name: String,
        /// Title.
        title: String,
        /// The axis on the horizontal.
        x: String,
        /// The measure columns drawn.
        y: Vec<String>,
        /// An axis whose values get a line each.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        series: Option<String>,
    },
    /// A design map: one cell per case over `x` (one or more axes, zipped as a group, their
    /// values joined as the column label) and `y`, coloured by `value` or by the classes.
    HeatMap {
        /// File stem.
        name: String,
        /// Title.
        title: String,
        /// The axes of the columns.
        x: Vec<String>,
        /// The axis of the rows.
        y: String,
        /// The column shown in the cells.
        value: String,
        /// Colour the cells by class (and print the value) instead of by value.
        #[serde(default)]
        classes: bool,
        /// Logarithmic colour scale.
        #[serde(default)]
        log_colour: bool,
        /// The horizontal axis's label (default: the axis names).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        x_label: Option<String>,
        /// The vertical axis's label (default: the axis name).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        y_label: Option<String>,
        /// A region outlined on the map: the cells whose `column` is within the bounds.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        contour: Option<Contour>,
    },
}

/// A region of a heat map: the cells whose `column` (an axis or a measure) is above `above`
/// and below `below` (each optional), outlined and named `label` in the legend.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Contour {
    /// The column.
    pub column: String,
    /// Lower bound (exclusive).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub above: Option<f64>,
    /// Upper bound (exclusive).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub below: Option<f64>,
    /// Its legend entry.
    pub label: String,
}

fn io(file: &Path) -> impl FnOnce(Box<dyn std::error::Error>) -> GearsimError + '_ {
    move |e| GearsimError::Write {
        file: file.to_path_buf(),
        source: std::io::Error::other(e.to_string()),
    }
}

/// Draws every figure of the study into `out`.
pub fn draw_all(study: &Study, table: &Table, out: &Path) -> Result<(), GearsimError> {
    for plot in &study.file.plots {
        match plot {
            PlotSpec::Line {
                name,
                title,
                x,
                y,
                series,
            } => line(table, title, x, y, series.as_deref())
                .and_then(|f| draw(&f, out, name).map_err(io(&out.join(name))))?,
            PlotSpec::HeatMap { name, .. } => {
                let order: Vec<String> = study
                    .file
                    .classes
                    .iter()
                    .map(|c| c.label.clone())
                    .chain(["failed".to_string()])
                    .collect();
                let map = heat_map(table, plot, order)?;
                draw_heat_map(&map, out, name).map_err(io(&out.join(name)))?
            }
        }
    }
    Ok(())
}

fn column(table: &Table, name: &str) -> Result<usize, GearsimError> {
    table
        .columns
        .iter()
        .position(|c| c == name)
        .ok_or_else(|| GearsimError::Result(format!("a plot names no column `{name}`")))
}

fn line(
    table: &Table,
    title: &str,
    x: &str,
    y: &[String],
    series: Option<&str>,
) -> Result<Figure, GearsimError> {
    let xc = column(table, x)?;
    let sc = series.map(|s| column(table, s)).transpose()?;
    let mut panel = Panel::new(Axis::new(x, ""), Axis::new(&y.join(", "), ""));
    for name in y {
        let yc = column(table, name)?;
        let mut groups: Vec<(String, Vec<(f64, f64)>)> = vec![];
        for r in &table.rows {
            let (Ok(xv), Ok(yv)) = (r[xc].parse::<f64>(), r[yc].parse::<f64>()) else {
                continue;
            };
            let key = sc.map(|c| r[c].clone()).unwrap_or_default();
            match groups.iter_mut().find(|(k, _)| *k == key) {
                Some((_, points)) => points.push((xv, yv)),
                None => groups.push((key, vec![(xv, yv)])),
            }
        }
        for (key, mut points) in groups {
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            let legend = match series {
                Some(s) => format!("{name}, {s} = {key}"),
                None => name.clone(),
            };
            panel = panel.with_series(Series::new(&legend, points));
        }
    }
    Ok(Figure::new(title, panel))
}

fn heat_map(table: &Table, plot: &PlotSpec, order: Vec<String>) -> Result<HeatMap, GearsimError> {
    let PlotSpec::HeatMap {
        title,
        x,
        y,
        value,
        classes,
        log_colour,
        x_label,
        y_label,
        contour,
        ..
    } = plot
    else {
        return Err(GearsimError::Result("not a heat map".to_string()));
    };
    let xcs = x
        .iter()
        .map(|a| column(table, a))
        .collect::<Result<Vec<_>, _>>()?;
    let (yc, vc, cc) = (
        column(table, y)?,
        column(table, value)?,
        column(table, "class")?,
    );
    let region = contour
        .as_ref()
        .map(|c| column(table, &c.column).map(|k| (k, c)))
        .transpose()?;
    let mut x_ticks: Vec<String> = vec![];
    let mut y_ticks: Vec<String> = vec![];
    let key = |r: &Vec<String>| {
        xcs.iter()
            .map(|&c| r[c].clone())
            .collect::<Vec<_>>()
            .join(" / ")
    };
    for r in &table.rows {
        if !x_ticks.contains(&key(r)) {
            x_ticks.push(key(r));
        }
        if !y_ticks.contains(&r[yc]) {
            y_ticks.push(r[yc].clone());
        }
    }
    let (rows, columns) = (y_ticks.len(), x_ticks.len());
    let mut values: Vec<Vec<Option<f64>>> = vec![vec![None; columns]; rows];
    let mut labels: Vec<Vec<Option<String>>> = vec![vec![None; columns]; rows];
    let mut inside = vec![vec![false; columns]; rows];
    for r in &table.rows {
        let (i, j) = (
            y_ticks.iter().position(|t| *t == r[yc]).unwrap_or(0),
            x_ticks.iter().position(|t| *t == key(r)).unwrap_or(0),
        );
        values[i][j] = r[vc].parse::<f64>().ok();
        labels[i][j] = Some(r[cc].clone()).filter(|c| !c.is_empty());
        if let Some((k, c)) = region {
            inside[i][j] = r[k]
                .parse::<f64>()
                .is_ok_and(|v| c.above.is_none_or(|a| v > a) && c.below.is_none_or(|b| v < b));
        }
    }
    Ok(HeatMap {
        title: title.to_string(),
        x_label: x_label.clone().unwrap_or_else(|| x.join(" / ")),
        x_ticks,
        y_label: y_label.clone().unwrap_or_else(|| y.to_string()),
        y_ticks,
        value_label: value.to_string(),
        values,
        log_colour: *log_colour,
        classes: classes.then_some(labels),
        class_order: if *classes { order } else { vec![] },
        contour: region.map(|(_, c)| (c.label.clone(), inside)),
    })
}
