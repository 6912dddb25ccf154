//! Design maps: one filled cell per (x, y) case of a study on categorical axes, coloured by
//! its value (a viridis-like scale with a colour bar) or by its class (a categorical palette
//! with a legend), the value printed in the cell, and optionally a region's boundary drawn as
//! a thick line along the cell edges. Written as PNG and SVG like [`draw`](super::draw).

use std::collections::BTreeSet;
use std::error::Error;
use std::path::Path;

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::PathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::font::{ensure_registered, FAMILY};
use super::render::{
    check_stem, draw_outside_legend, outside_legend_height, outside_legend_width,
    without_trailing_zeros, write_png_and_svg, Picture, Sample, CROSS_COLOUR, LEGEND_BORDER,
    LEGEND_GAP,
};
use super::style::{LineStyle, PALETTE};

/// A design map: one cell per (x, y) case of a study, coloured by a value or by a class.
///
/// Column `i` is centred at x = i and row `j` at y = j; both axes are categorical and
/// labelled with [`x_ticks`](Self::x_ticks) and [`y_ticks`](Self::y_ticks).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct HeatMap {
    /// The title over the map.
    pub title: String,
    /// The horizontal axis' name with its unit, e.g. `driveshaft factor`.
    pub x_label: String,
    /// One label per column, left to right, e.g. `["0.3", "1", "3", "10", "10 / 1"]`.
    pub x_ticks: Vec<String>,
    /// The vertical axis' name with its unit.
    pub y_label: String,
    /// One label per row, bottom to top.
    pub y_ticks: Vec<String>,
    /// What the values are: the colour bar's label, or (with classes) the caption of the
    /// numbers printed in the cells, e.g. `oscillation / Fixed eta`.
    pub value_label: String,
    /// `values[row][column]`, rows bottom to top; `None` is a case without a value (a failed
    /// run), drawn grey with a "×"; so is a non-finite value (a measure that could not be
    /// computed).
    pub values: Vec<Vec<Option<f64>>>,
    /// Logarithmic colour scale (all values > 0) instead of a linear one; ignored with
    /// [`classes`](Self::classes).
    pub log_colour: bool,
    /// `Some`: each cell's class, `classes[row][column]` (`None`: no class, drawn grey). The
    /// cells are coloured by class from a fixed categorical palette (at most
    /// [`MAX_CLASSES`](Self::MAX_CLASSES) classes), the legend lists the classes in order of
    /// first appearance (row 0 left to right, then row 1, …), and each cell shows its value
    /// as text (3 significant digits, "×" without a value) instead of a colour bar.
    pub classes: Option<Vec<Vec<Option<String>>>>,
    /// Classes listed first in the legend, in this order, whether or not a cell has them, so
    /// that maps of one study colour each class alike; other classes follow by first
    /// appearance.
    pub class_order: Vec<String>,
    /// `Some((label, inside))`: a region, `inside[row][column]`, outlined by a thick black line
    /// along the cell edges between cells inside and outside it (not along the map's border),
    /// named `label` in the legend (e.g. `μ_s = 0.15`).
    pub contour: Option<(String, Vec<Vec<bool>>)>,
}

impl HeatMap {
    /// The most classes a map can show (the size of the categorical palette).
    pub const MAX_CLASSES: usize = CLASS_PALETTE.len();
}

/// Draws `map` into `dir/<stem>.png` and `dir/<stem>.svg` (creating `dir`).
///
/// The image is 900 × 600 px, wider or taller when the grid or the legend needs more room.
/// The values are printed in the cells in the largest font (18 px down to 9 px) in which all
/// of them fit, and left out if none does.
/// Errors (returned, never panicking) name what is wrong: an empty map, ragged `values`,
/// `classes` or `contour` of another shape than `values`, tick counts that do not match the
/// grid, a value ≤ 0 on a logarithmic scale, an empty class name, more
/// than [`HeatMap::MAX_CLASSES`] classes, a path-like `stem`, a file that cannot be written.
pub fn draw_heat_map(map: &HeatMap, dir: &Path, stem: &str) -> Result<(), Box<dyn Error>> {
    check_stem(stem)?;
    ensure_registered()?;
    let plan = Plan::new(map).map_err(|e| format!("heat map `{}`: {e}", map.title))?;
    write_png_and_svg(&plan, plan.size, dir, stem)
}

/// The smallest image, px.
const BASE_SIZE: (u32, u32) = (900, 600);
/// Space around the map, px.
const MARGIN: i32 = 14;
/// Height of the x tick-label and axis-name area, px.
const X_LABEL_AREA: u32 = 62;
/// Narrowest y tick-label and axis-name area, px.
const MIN_Y_LABEL_AREA: u32 = 86;
/// Font of the title.
const TITLE_FONT: (&str, u32) = (FAMILY, 30);
/// Font of the tick labels (axes and colour bar).
const TICK_FONT: (&str, u32) = (FAMILY, 17);
/// Font of the axis names and of the colour bar's label.
const DESC_FONT: (&str, u32) = (FAMILY, 20);
/// Largest and smallest font size of the text in the cells, px; text that does not fit in
/// the smallest is left out.
const CELL_FONT_SIZES: (u32, u32) = (18, 9);
/// Width of the white lines between cells, px.
const CELL_GAP: u32 = 2;
/// Fill of a cell without a value (or without a class).
const MISSING: (u8, u8, u8) = (218, 218, 218);
/// Width of the contour line, px.
const CONTOUR_WIDTH: u32 = 4;
/// Width of the colour bar, px.
const BAR_WIDTH: i32 = 24;
/// Length of the colour bar's ticks, px.
const BAR_TICK: i32 = 5;
/// Dark text (on light cells).
const DARK_INK: RGBColor = RGBColor(20, 20, 20);
/// Light text (on dark cells).
const LIGHT_INK: RGBColor = WHITE;

/// Viridis (matplotlib's default colour map) at t = 0, 1/8, …, 1; linear in between.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 45, 123),
    (59, 82, 139),
    (44, 114, 142),
    (33, 145, 140),
    (40, 174, 128),
    (94, 201, 98),
    (173, 220, 48),
    (253, 231, 37),
];

/// Class colours: Okabe & Ito without black (the contour's colour), then three of Tol's
/// muted colours; cells use them lightened towards white by [`CLASS_STRENGTH`].
const CLASS_PALETTE: [(u8, u8, u8); 10] = [
    PALETTE[0],
    PALETTE[1],
    PALETTE[2],
    PALETTE[3],
    PALETTE[4],
    PALETTE[5],
    (240, 228, 66),
    (136, 34, 85),
    (153, 153, 51),
    (51, 34, 136),
];

/// Strength of a class colour over white.
const CLASS_STRENGTH: f64 = 0.6;

/// The colour scale's colour at `t` in [0, 1] (clamped).
fn viridis(t: f64) -> (u8, u8, u8) {
    let x = t.clamp(0.0, 1.0) * (VIRIDIS.len() - 1) as f64;
    let k = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - k as f64;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    let mix = |p: u8, q: u8| (f64::from(p) + f * (f64::from(q) - f64::from(p))).round() as u8;
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The `index`-th class colour as drawn in the cells.
fn class_colour(index: usize) -> (u8, u8, u8) {
    let (r, g, b) = CLASS_PALETTE[index];
    let mix = |c: u8| (255.0 - CLASS_STRENGTH * (255.0 - f64::from(c))).round() as u8;
    (mix(r), mix(g), mix(b))
}

/// Text colour readable on `fill`: dark on light fills, light on dark ones (whichever has
/// the higher WCAG contrast).
fn ink((r, g, b): (u8, u8, u8)) -> RGBColor {
    let linear = |c: u8| {
        let c = f64::from(c) / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    let luminance = 0.2126 * linear(r) + 0.7152 * linear(g) + 0.0722 * linear(b);
    // Contrast with black (L + 0.05) / 0.05 exceeds that with white 1.05 / (L + 0.05).
    if luminance > 0.179 {
        DARK_INK
    } else {
        LIGHT_INK
    }
}

/// `value` to 3 significant digits, without trailing zeros after the decimal point;
/// in exponent form outside [0.001, 10 000).
fn significant(value: f64) -> String {
    if value == 0.0 || !value.is_finite() {
        return if value == 0.0 {
            "0".into()
        } else {
            value.to_string()
        };
    }
    let digits = |v: f64| v.abs().log10().floor();
    let scale = 10f64.powf(digits(value) - 2.0);
    let rounded = (value / scale).round() * scale;
    let magnitude = digits(rounded);
    if !(-3.0..4.0).contains(&magnitude) {
        return format!("{rounded:.2e}");
    }
    let decimals = (2.0 - magnitude).max(0.0) as usize;
    without_trailing_zeros(format!("{rounded:.decimals$}"))
}

/// The continuous colour scale of a map coloured by value.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Scale {
    /// The smallest value.
    low: f64,
    /// The largest value.
    high: f64,
    /// Logarithmic (low > 0).
    log: bool,
}

impl Scale {
    /// Where `value` sits on the scale, 0 (low) to 1 (high); 0.5 for a one-value scale.
    fn position(&self, value: f64) -> f64 {
        let f = |v: f64| if self.log { v.ln() } else { v };
        let span = f(self.high) - f(self.low);
        if span > 0.0 {
            ((f(value) - f(self.low)) / span).clamp(0.0, 1.0)
        } else {
            0.5
        }
    }

    /// The labelled values of the colour bar: low, middle (geometric on a log scale), high;
    /// just the one value of a one-value scale.
    fn labels(&self) -> Vec<f64> {
        if self.high > self.low {
            let middle = if self.log {
                (self.low * self.high).sqrt()
            } else {
                0.5 * (self.low + self.high)
            };
            vec![self.low, middle, self.high]
        } else {
            vec![self.low]
        }
    }
}

/// One cell as drawn.
#[derive(Debug, Clone, PartialEq)]
struct Cell {
    /// Fill colour.
    fill: (u8, u8, u8),
    /// The text in the cell (the value, or "×").
    text: String,
    /// The text's colour.
    ink: RGBColor,
}

/// How the cells are keyed: a colour bar or a class legend.
#[derive(Debug, Clone, PartialEq)]
enum Key {
    /// Coloured by value; `None` when no cell has a value.
    Bar(Option<Scale>),
    /// Coloured by class.
    Classes,
}

/// A validated map, ready to draw.
struct Plan<'a> {
    map: &'a HeatMap,
    columns: usize,
    rows: usize,
    /// `cells[row][column]`.
    cells: Vec<Vec<Cell>>,
    key: Key,
    /// Legend entries (classes, missing cells, contour), in order.
    legend: Vec<(String, Sample)>,
    /// The contour's segments, each from one grid vertex to a neighbouring one; vertex
    /// (a, b) is the corner at x = a − ½, y = b − ½.
    contour: Vec<[(usize, usize); 2]>,
    size: (u32, u32),
}

/// Checks that `grid` (named `name`) has `rows` rows of `columns` entries.
fn check_shape<T>(name: &str, grid: &[Vec<T>], rows: usize, columns: usize) -> Result<(), String> {
    if grid.len() != rows {
        return Err(format!("{name} has {} rows, values has {rows}", grid.len()));
    }
    for (j, row) in grid.iter().enumerate() {
        if row.len() != columns {
            return Err(format!(
                "{name} row {j} has {} columns, values has {columns}",
                row.len()
            ));
        }
    }
    Ok(())
}

/// The grid's (rows, columns), checking that the map is not empty, that `values` is not
/// ragged and that the tick counts match.
fn grid_shape(map: &HeatMap) -> Result<(usize, usize), String> {
    let rows = map.values.len();
    let Some(first) = map.values.first() else {
        return Err("the map is empty (values has no rows)".into());
    };
    let columns = first.len();
    if columns == 0 {
        return Err("the map is empty (values row 0 has no columns)".into());
    }
    for (j, row) in map.values.iter().enumerate() {
        if row.len() != columns {
            return Err(format!(
                "values is ragged: row {j} has {} columns, row 0 has {columns}",
                row.len()
            ));
        }
    }
    if map.x_ticks.len() != columns {
        return Err(format!(
            "x_ticks has {} labels for {columns} columns",
            map.x_ticks.len()
        ));
    }
    if map.y_ticks.len() != rows {
        return Err(format!(
            "y_ticks has {} labels for {rows} rows",
            map.y_ticks.len()
        ));
    }
    Ok((rows, columns))
}

/// The edges between cells inside and outside the region, as pairs of grid vertices.
fn contour_segments(inside: &[Vec<bool>]) -> Vec<[(usize, usize); 2]> {
    let mut segments = vec![];
    for (j, row) in inside.iter().enumerate() {
        for (i, &here) in row.iter().enumerate() {
            if row.get(i + 1).is_some_and(|&right| right != here) {
                segments.push([(i + 1, j), (i + 1, j + 1)]);
            }
            if inside
                .get(j + 1)
                .and_then(|above| above.get(i))
                .is_some_and(|&above| above != here)
            {
                segments.push([(i, j + 1), (i + 1, j + 1)]);
            }
        }
    }
    segments
}

impl<'a> Plan<'a> {
    fn new(map: &'a HeatMap) -> Result<Self, String> {
        let (rows, columns) = grid_shape(map)?;
        let (values, missing_value) = finite_values(map)?;
        let mut legend = vec![];
        let (cells, key) = match &map.classes {
            None => {
                let scale = colour_scale(&values, map.log_colour);
                let cells = value_cells(&values, scale, missing_value, &mut legend);
                (cells, Key::Bar(scale))
            }
            Some(classes) => {
                check_shape("classes", classes, rows, columns)?;
                let cells = class_cells(map, classes, &values, missing_value, &mut legend)?;
                (cells, Key::Classes)
            }
        };
        let contour = match &map.contour {
            None => vec![],
            Some((label, inside)) => {
                check_shape("contour", inside, rows, columns)?;
                legend.push((
                    label.clone(),
                    Sample::Line(LineStyle::solid((0, 0, 0), CONTOUR_WIDTH)),
                ));
                contour_segments(inside)
            }
        };
        let size = image_size(map, rows, columns, legend.len())?;
        Ok(Self {
            map,
            columns,
            rows,
            cells,
            key,
            legend,
            contour,
            size,
        })
    }

    /// The legend entries as drawn.
    fn legend_entries(&self) -> Vec<(&str, Sample)> {
        self.legend.iter().map(|(t, s)| (t.as_str(), *s)).collect()
    }
}

/// Values by row (bottom to top), then column.
type Grid<T> = Vec<Vec<T>>;

/// The map's values with every non-finite value (a measure that could not be computed) as no
/// value, and whether any cell has no value; a value ≤ 0 on a logarithmic colour scale is an
/// error.
fn finite_values(map: &HeatMap) -> Result<(Grid<Option<f64>>, bool), String> {
    let values: Grid<Option<f64>> = map
        .values
        .iter()
        .map(|row| row.iter().map(|v| v.filter(|v| v.is_finite())).collect())
        .collect();
    let mut missing_value = false;
    for (j, row) in values.iter().enumerate() {
        for (i, value) in row.iter().enumerate() {
            match *value {
                None => missing_value = true,
                Some(v) if map.log_colour && map.classes.is_none() && v <= 0.0 => {
                    return Err(format!(
                        "values[{j}][{i}] = {v} is not > 0, as the logarithmic colour \
                         scale (log_colour) needs"
                    ))
                }
                Some(_) => {}
            }
        }
    }
    Ok((values, missing_value))
}

/// The colour scale over the values (`None` without any value).
fn colour_scale(values: &[Vec<Option<f64>>], log: bool) -> Option<Scale> {
    let finite = values.iter().flatten().flatten().copied();
    let (low, high) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
        (l.min(v), h.max(v))
    });
    (low <= high).then_some(Scale { low, high, log })
}

/// Cells coloured by value on the colour scale, a grey "×" without a value (then a legend
/// entry for it).
fn value_cells(
    values: &[Vec<Option<f64>>],
    scale: Option<Scale>,
    missing_value: bool,
    legend: &mut Vec<(String, Sample)>,
) -> Vec<Vec<Cell>> {
    let cells = values
        .iter()
        .map(|row| {
            row.iter()
                .map(|&value| match (value, scale) {
                    (Some(v), Some(scale)) => {
                        let fill = viridis(scale.position(v));
                        Cell {
                            fill,
                            text: significant(v),
                            ink: ink(fill),
                        }
                    }
                    _ => Cell {
                        fill: MISSING,
                        text: "×".into(),
                        ink: CROSS_COLOUR,
                    },
                })
                .collect()
        })
        .collect();
    if missing_value {
        legend.push((
            "no value".to_string(),
            Sample::Cell {
                colour: MISSING,
                cross: true,
            },
        ));
    }
    cells
}

/// The class names in legend order: `class_order` first, then by first appearance; whether a
/// cell has no class. An empty name or more classes than the palette has is an error.
fn class_names<'m>(
    map: &'m HeatMap,
    classes: &'m [Vec<Option<String>>],
) -> Result<(Vec<&'m str>, bool), String> {
    let mut names: Vec<&str> = map.class_order.iter().map(String::as_str).collect();
    let mut unclassified = false;
    for (j, row) in classes.iter().enumerate() {
        for (i, class) in row.iter().enumerate() {
            match class.as_deref() {
                None => unclassified = true,
                Some("") => {
                    return Err(format!(
                        "classes[{j}][{i}] is an empty name: use None for no class"
                    ))
                }
                Some(name) if !names.contains(&name) => names.push(name),
                Some(_) => {}
            }
        }
    }
    if names.len() > HeatMap::MAX_CLASSES {
        return Err(format!(
            "{} classes, more than the {} the palette can tell apart",
            names.len(),
            HeatMap::MAX_CLASSES
        ));
    }
    Ok((names, unclassified))
}

/// Cells coloured by class with their value as text, and the legend of the classes (and of
/// no class, no value).
fn class_cells(
    map: &HeatMap,
    classes: &[Vec<Option<String>>],
    values: &[Vec<Option<f64>>],
    missing_value: bool,
    legend: &mut Vec<(String, Sample)>,
) -> Result<Vec<Vec<Cell>>, String> {
    let (names, unclassified) = class_names(map, classes)?;
    let text_of = |v: Option<f64>| v.map_or_else(|| "×".to_string(), significant);
    let cells = classes
        .iter()
        .zip(values)
        .map(|(class_row, value_row)| {
            class_row
                .iter()
                .zip(value_row)
                .map(|(class, &value)| {
                    let fill = class
                        .as_deref()
                        .and_then(|c| names.iter().position(|&n| n == c))
                        .map_or(MISSING, class_colour);
                    Cell {
                        fill,
                        text: text_of(value),
                        ink: if value.is_some() {
                            ink(fill)
                        } else {
                            CROSS_COLOUR
                        },
                    }
                })
                .collect()
        })
        .collect();
    for (k, name) in names.iter().enumerate() {
        legend.push((
            name.to_string(),
            Sample::Cell {
                colour: class_colour(k),
                cross: false,
            },
        ));
    }
    if unclassified {
        legend.push((
            "no class".into(),
            Sample::Cell {
                colour: MISSING,
                cross: false,
            },
        ));
    }
    if missing_value {
        legend.push((
            "no value".into(),
            Sample::Cell {
                colour: (255, 255, 255),
                cross: true,
            },
        ));
    }
    Ok(cells)
}

/// Width and height (px) of `text` in `font`.
fn text_size(text: &str, (family, size): (&str, u32)) -> Result<(u32, u32), String> {
    (family, size)
        .into_font()
        .box_size(text)
        .map_err(|e| format!("cannot measure text `{text}`: {e:?}"))
}

/// The widest of `texts` in `font`, px.
fn widest<'t>(
    texts: impl IntoIterator<Item = &'t String>,
    font: (&str, u32),
) -> Result<u32, String> {
    let mut w = 0;
    for text in texts {
        w = w.max(text_size(text, font)?.0);
    }
    Ok(w)
}

/// The width of the y tick-label and axis-name area, px.
fn y_label_area(map: &HeatMap) -> Result<u32, String> {
    Ok(MIN_Y_LABEL_AREA.max(widest(&map.y_ticks, TICK_FONT)? + 52))
}

/// The image size: [`BASE_SIZE`], grown so that every column is wider than its tick label,
/// every row at least 30 px high, and the legend (`entries` entries and a caption) beside
/// the grid.
fn image_size(
    map: &HeatMap,
    rows: usize,
    columns: usize,
    entries: usize,
) -> Result<(u32, u32), String> {
    let column = (widest(&map.x_ticks, TICK_FONT)? + 16).max(48);
    // Room beside the grid at the base size: margins, y labels, the key strip (≈ 250 px).
    let beside = 2 * MARGIN as u32 + 10 + y_label_area(map)? + 250;
    let above = 2 * MARGIN as u32 + 50 + X_LABEL_AREA;
    let width = BASE_SIZE.0.max(beside + column * columns as u32);
    let legend = outside_legend_height(entries) as u32 + 60;
    let height = BASE_SIZE.1.max(above + (30 * rows as u32).max(legend));
    Ok((width, height))
}

/// The largest cell font size (px) in which every text fits a `width × height` px cell, if
/// any does.
fn cell_font_size<'t>(
    texts: impl Iterator<Item = &'t str> + Clone,
    width: i32,
    height: i32,
) -> Result<Option<u32>, String> {
    let (largest, smallest) = CELL_FONT_SIZES;
    for size in (smallest..=largest).rev() {
        let mut fits = true;
        for text in texts.clone() {
            let (w, h) = text_size(text, (FAMILY, size))?;
            if w as i32 > width - 16 || h as i32 > height - 6 {
                fits = false;
                break;
            }
        }
        if fits {
            return Ok(Some(size));
        }
    }
    Ok(None)
}

/// A categorical axis of `n` categories: category `k` is centred at `k` (the axis runs from
/// −½ to n − ½) and each has a tick.
struct Categories(usize);

impl Categories {
    fn linear(&self) -> RangedCoordf64 {
        (-0.5..self.0 as f64 - 0.5).into()
    }
}

impl Ranged for Categories {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.linear().map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            vec![]
        } else {
            (0..self.0).map(|k| k as f64).collect()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.linear().range()
    }
}

/// The label of the categorical tick at `value` (an integer).
fn tick_label(ticks: &[String], value: f64) -> String {
    let i = value.round();
    if i >= 0.0 && (i as usize) < ticks.len() {
        ticks[i as usize].clone()
    } else {
        String::new()
    }
}

impl Picture for Plan<'_> {
    fn paint<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), Box<dyn Error>>
    where
        DB::ErrorType: 'static,
    {
        let map = self.map;
        root.fill(&WHITE)?;
        let body = root
            .titled(&map.title, TITLE_FONT)?
            .margin(MARGIN, MARGIN, MARGIN, MARGIN + 10);
        let (w, _) = body.dim_in_pixel();
        let strip_width = self.strip_width(&body)?.min(w / 2);
        let (left, strip) = body.split_horizontally(w - strip_width);
        let mut chart = ChartBuilder::on(&left)
            .x_label_area_size(X_LABEL_AREA)
            .y_label_area_size(y_label_area(map)?)
            .build_cartesian_2d(Categories(self.columns), Categories(self.rows))?;
        let x_tick = |v: &f64| tick_label(&map.x_ticks, *v);
        let y_tick = |v: &f64| tick_label(&map.y_ticks, *v);
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(map.x_label.as_str())
            .y_desc(map.y_label.as_str())
            .label_style(TICK_FONT)
            .axis_desc_style(DESC_FONT)
            .x_label_formatter(&x_tick)
            .y_label_formatter(&y_tick)
            .draw()?;

        let cells = || {
            self.cells.iter().enumerate().flat_map(|(j, row)| {
                row.iter()
                    .enumerate()
                    .map(move |(i, cell)| (i as f64, j as f64, cell))
            })
        };
        let corners = |x: f64, y: f64| [(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)];
        chart.draw_series(cells().map(|(x, y, cell)| {
            Rectangle::new(
                corners(x, y),
                RGBColor(cell.fill.0, cell.fill.1, cell.fill.2).filled(),
            )
        }))?;
        // White gaps between the cells, and a frame around them.
        let (x1, y1) = (self.columns as f64 - 0.5, self.rows as f64 - 0.5);
        let gap = WHITE.stroke_width(CELL_GAP);
        chart.draw_series((1..self.columns).map(|i| {
            let x = i as f64 - 0.5;
            PathElement::new(vec![(x, -0.5), (x, y1)], gap)
        }))?;
        chart.draw_series((1..self.rows).map(|j| {
            let y = j as f64 - 0.5;
            PathElement::new(vec![(-0.5, y), (x1, y)], gap)
        }))?;
        chart.draw_series([Rectangle::new([(-0.5, -0.5), (x1, y1)], BLACK)])?;

        let (px, py) = chart.plotting_area().get_pixel_range();
        let cell_w = (px.end - px.start) / self.columns as i32;
        let cell_h = (py.end - py.start) / self.rows as i32;
        let texts = cells().map(|(_, _, cell)| cell.text.as_str());
        if let Some(size) = cell_font_size(texts, cell_w, cell_h)? {
            let centred = Pos::new(HPos::Center, VPos::Center);
            chart.draw_series(cells().map(|(x, y, cell)| {
                // A "×" alone is a small glyph: larger, so that it reads as a mark.
                let size = if cell.text == "×" {
                    size * 3 / 2
                } else {
                    size
                };
                let font = TextStyle::from((FAMILY, size).into_font())
                    .color(&cell.ink)
                    .pos(centred);
                Text::new(cell.text.clone(), (x, y), font)
            }))?;
        }

        self.draw_contour(&mut chart)?;
        self.draw_key(&strip, py)?;
        root.present()?;
        Ok(())
    }
}

impl Plan<'_> {
    /// The width of the strip right of the map, px: the colour bar with its labels, or the
    /// legend with its caption.
    fn strip_width<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<u32, Box<dyn Error>>
    where
        DB::ErrorType: 'static,
    {
        let legend = outside_legend_width(area, &self.legend_entries())?;
        let key = match &self.key {
            Key::Bar(None) => 0,
            Key::Bar(Some(scale)) => {
                let labels: Vec<String> = scale.labels().into_iter().map(significant).collect();
                let (_, desc_h) = text_size("Mg", DESC_FONT)?;
                (2 * LEGEND_GAP + BAR_WIDTH + BAR_TICK + 6 + 16) as u32
                    + widest(&labels, TICK_FONT)?
                    + desc_h
            }
            Key::Classes => widest(self.caption().iter(), TICK_FONT)? + 2 * LEGEND_GAP as u32,
        };
        Ok(legend.max(key))
    }

    /// The lines under a class legend that say what the numbers in the cells are.
    fn caption(&self) -> Vec<String> {
        match (&self.key, self.map.value_label.is_empty()) {
            (Key::Classes, false) => vec!["numbers in cells:".into(), self.map.value_label.clone()],
            _ => vec![],
        }
    }

    /// Draws the contour as thick black segments, with square caps where segments meet inside
    /// the map (so that corners are closed).
    fn draw_contour<DB: DrawingBackend, X, Y>(
        &self,
        chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    ) -> Result<(), Box<dyn Error>>
    where
        DB::ErrorType: 'static,
        X: Ranged<ValueType = f64>,
        Y: Ranged<ValueType = f64>,
    {
        if self.contour.is_empty() {
            return Ok(());
        }
        let point = |(a, b): (usize, usize)| (a as f64 - 0.5, b as f64 - 0.5);
        let stroke = BLACK.stroke_width(CONTOUR_WIDTH);
        chart.draw_series(
            self.contour
                .iter()
                .map(|&[p, q]| PathElement::new(vec![point(p), point(q)], stroke)),
        )?;
        let inner: BTreeSet<(usize, usize)> = self
            .contour
            .iter()
            .flatten()
            .copied()
            .filter(|&(a, b)| a > 0 && b > 0 && a < self.columns && b < self.rows)
            .collect();
        let half = CONTOUR_WIDTH as i32 / 2;
        chart.draw_series(inner.into_iter().map(|v| {
            EmptyElement::at(point(v))
                + Rectangle::new([(-half, -half), (half, half)], BLACK.filled())
        }))?;
        Ok(())
    }

    /// Draws the colour bar or the class legend (and the legend of missing cells and of the
    /// contour) into `strip`, their tops level with the plotting area's (`plot_y`: its
    /// vertical pixel range).
    fn draw_key<DB: DrawingBackend>(
        &self,
        strip: &DrawingArea<DB, Shift>,
        plot_y: std::ops::Range<i32>,
    ) -> Result<(), Box<dyn Error>>
    where
        DB::ErrorType: 'static,
    {
        let (w, _) = strip.dim_in_pixel();
        let base = strip.get_base_pixel().1;
        let (top, bottom) = (plot_y.start - base, plot_y.end - base);
        let entries = self.legend_entries();
        let legend_h = if entries.is_empty() {
            0
        } else {
            outside_legend_height(entries.len())
        };
        let legend_at = |y: i32| -> Result<(), Box<dyn Error>> {
            if !entries.is_empty() {
                let area = strip.clone().shrink((0, y), (w, legend_h as u32 + 1));
                draw_outside_legend(&area, &entries)?;
            }
            Ok(())
        };
        match &self.key {
            Key::Bar(None) => legend_at(top),
            Key::Bar(Some(scale)) => {
                let bar_bottom = if entries.is_empty() {
                    bottom
                } else {
                    bottom - legend_h - 30
                };
                self.draw_bar(strip, scale, top, bar_bottom)?;
                legend_at(bottom - legend_h)
            }
            Key::Classes => {
                legend_at(top)?;
                let font =
                    TextStyle::from(TICK_FONT.into_font()).pos(Pos::new(HPos::Left, VPos::Top));
                let line = TICK_FONT.1 as i32 * 3 / 2;
                let y0 = top + legend_h + 14;
                for (k, text) in self.caption().iter().enumerate() {
                    strip.draw(&Text::new(
                        text.as_str(),
                        (LEGEND_GAP, y0 + line * k as i32),
                        font.clone(),
                    ))?;
                }
                Ok(())
            }
        }
    }

    /// Draws the colour bar from `top` to `bottom` (strip pixels) with its value labels and,
    /// beside them, the value label.
    fn draw_bar<DB: DrawingBackend>(
        &self,
        strip: &DrawingArea<DB, Shift>,
        scale: &Scale,
        top: i32,
        bottom: i32,
    ) -> Result<(), Box<dyn Error>>
    where
        DB::ErrorType: 'static,
    {
        let (x0, x1) = (LEGEND_GAP, LEGEND_GAP + BAR_WIDTH);
        let height = (bottom - top).max(1);
        let band = 2;
        let mut y = top;
        while y < bottom {
            // A one-value scale is one colour, the one its cells have.
            let t = if scale.high > scale.low {
                1.0 - f64::from(y - top + band / 2) / f64::from(height)
            } else {
                scale.position(scale.low)
            };
            let (r, g, b) = viridis(t);
            strip.draw(&Rectangle::new(
                [(x0, y), (x1, (y + band).min(bottom))],
                RGBColor(r, g, b).filled(),
            ))?;
            y += band;
        }
        strip.draw(&Rectangle::new([(x0, top), (x1, bottom)], LEGEND_BORDER))?;
        let font = TextStyle::from(TICK_FONT.into_font()).pos(Pos::new(HPos::Left, VPos::Center));
        let mut labels_right = x1;
        for value in scale.labels() {
            let y = bottom - (scale.position(value) * f64::from(bottom - top)).round() as i32;
            strip.draw(&PathElement::new(vec![(x1, y), (x1 + BAR_TICK, y)], BLACK))?;
            let text = significant(value);
            strip.draw(&Text::new(
                text.as_str(),
                (x1 + BAR_TICK + 4, y),
                font.clone(),
            ))?;
            labels_right =
                labels_right.max(x1 + BAR_TICK + 4 + text_size(&text, TICK_FONT)?.0 as i32);
        }
        if !self.map.value_label.is_empty() {
            // The label along the bar, reading upwards, shrunk to the bar's length if need be.
            let mut size = DESC_FONT.1;
            while size > 11 && text_size(&self.map.value_label, (FAMILY, size))?.0 as i32 > height {
                size -= 1;
            }
            let font = TextStyle::from((FAMILY, size).into_font())
                .transform(FontTransform::Rotate270)
                .pos(Pos::new(HPos::Center, VPos::Top));
            strip.draw(&Text::new(
                self.map.value_label.as_str(),
                (labels_right + 12, (top + bottom) / 2),
                font,
            ))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strings(labels: &[&str]) -> Vec<String> {
        labels.iter().map(|s| s.to_string()).collect()
    }

    fn out_dir(name: &str) -> std::path::PathBuf {
        std::env::temp_dir().join(format!("gear-heat-map-{}-{name}", std::process::id()))
    }

    /// 3 columns × 2 rows, one cell without a value.
    fn small_map() -> HeatMap {
        HeatMap {
            title: "Oscillation over the driveshaft factor".into(),
            x_label: "driveshaft factor".into(),
            x_ticks: strings(&["0.3", "1", "10 / 1"]),
            y_label: "friction law".into(),
            y_ticks: strings(&["Fixed eta", "DIN 3990"]),
            value_label: "oscillation / Fixed eta".into(),
            values: vec![
                vec![Some(1.0), Some(0.42), Some(3.7)],
                vec![Some(12.5), None, Some(0.05)],
            ],
            ..HeatMap::default()
        }
    }

    /// Whether the SVG shows `text` (plotters writes each text on a line of its own).
    fn shows(svg: &str, text: &str) -> bool {
        svg.lines().any(|line| line == text)
    }

    fn assert_written(dir: &Path, stem: &str) -> String {
        for ext in ["png", "svg"] {
            let len = dir.join(format!("{stem}.{ext}")).metadata().unwrap().len();
            assert!(len > 5000, "{stem}.{ext} has only {len} bytes");
        }
        std::fs::read_to_string(dir.join(format!("{stem}.svg"))).unwrap()
    }

    #[test]
    fn a_value_map_with_a_missing_cell_is_written_as_png_and_svg() {
        let dir = out_dir("values");
        let map = small_map();
        draw_heat_map(&map, &dir, "values").unwrap();
        let svg = assert_written(&dir, "values");
        for text in map.x_ticks.iter().chain(&map.y_ticks) {
            assert!(shows(&svg, text), "tick `{text}` not in the SVG");
        }
        for text in [&map.title, &map.x_label, &map.y_label, &map.value_label] {
            assert!(shows(&svg, text), "`{text}` not in the SVG");
        }
        // Cell values, the colour bar's ends, the missing cell and its legend entry.
        for text in ["0.42", "12.5", "0.05", "×", "no value"] {
            assert!(shows(&svg, text), "{text} not in the SVG");
        }
        // A NaN is drawn as a cell without a value, not refused.
        let mut nan = map.clone();
        nan.values[0][1] = Some(f64::NAN);
        draw_heat_map(&nan, &dir, "nan").unwrap();
        let svg = assert_written(&dir, "nan");
        // Two cells and the legend sample.
        assert_eq!(svg.lines().filter(|l| *l == "×").count(), 3);
        // The same map on a log scale.
        let log = HeatMap {
            log_colour: true,
            ..map
        };
        draw_heat_map(&log, &dir, "log").unwrap();
        assert!(
            shows(&assert_written(&dir, "log"), "0.791"),
            "geometric middle"
        );
    }

    #[test]
    fn a_classified_map_with_a_contour_is_written() {
        let dir = out_dir("classes");
        let class = |c: &str| Some(c.to_string());
        let map = HeatMap {
            title: "Regimes".into(),
            classes: Some(vec![
                vec![class("smooth"), class("smooth"), None],
                vec![class("stick-slip"), class("smooth"), class("stick-slip")],
            ]),
            contour: Some((
                "μ_s = 0.15".into(),
                vec![vec![false, false, true], vec![true, false, true]],
            )),
            ..small_map()
        };
        draw_heat_map(&map, &dir, "classes").unwrap();
        let svg = assert_written(&dir, "classes");
        for text in [
            "smooth",
            "stick-slip",
            "no class",
            "no value",
            "μ_s = 0.15",
            "oscillation / Fixed eta",
            "12.5",
            "×",
        ] {
            assert!(shows(&svg, text), "{text} not in the SVG");
        }
    }

    #[test]
    fn a_study_sized_map_with_a_contour_on_a_log_scale_is_written() {
        let dir = out_dir("study");
        let x_ticks = strings(&["0.3", "1", "3", "10", "10 / 1", "1 / 10"]);
        let y_ticks = strings(&["0.05", "0.1", "0.15", "0.2", "0.3"]);
        let values = (0..5)
            .map(|j| {
                (0..6)
                    .map(|i| {
                        let v = 0.02 * 3f64.powi(i - 1) * (1.0 + j as f64).powi(2);
                        (!(i == 4 && j == 2)).then_some(v)
                    })
                    .collect()
            })
            .collect();
        let inside = (0..5)
            .map(|j| (0..6).map(|i| i + 2 * j >= 6).collect())
            .collect();
        let map = HeatMap {
            title: "Stick-slip oscillation of the test rig".into(),
            x_label: "driveshaft stiffness factor".into(),
            x_ticks,
            y_label: "static friction μ_s".into(),
            y_ticks,
            value_label: "oscillation amplitude / Fixed eta".into(),
            values,
            log_colour: true,
            classes: None,
            class_order: vec![],
            contour: Some(("μ_s = 0.15 boundary".into(), inside)),
        };
        draw_heat_map(&map, &dir, "study").unwrap();
        let svg = assert_written(&dir, "study");
        for text in [
            "10 / 1",
            "1 / 10",
            "μ_s = 0.15 boundary",
            "no value",
            "0.00667",
        ] {
            assert!(shows(&svg, text), "{text} not in the SVG");
        }
    }

    #[test]
    fn invalid_maps_are_errors_naming_the_problem() {
        let dir = out_dir("invalid");
        let error = |map: &HeatMap| draw_heat_map(map, &dir, "bad").unwrap_err().to_string();

        let mut ragged = small_map();
        ragged.values[1].pop();
        let e = error(&ragged);
        assert!(e.contains("ragged") && e.contains("row 1"), "{e}");

        let mut ticks = small_map();
        ticks.x_ticks.pop();
        assert!(error(&ticks).contains("x_ticks has 2 labels for 3 columns"));
        let mut ticks = small_map();
        ticks.y_ticks.push("extra".into());
        assert!(error(&ticks).contains("y_ticks has 3 labels for 2 rows"));

        assert!(error(&HeatMap::default()).contains("empty"));
        let no_columns = HeatMap {
            values: vec![vec![]],
            ..HeatMap::default()
        };
        assert!(error(&no_columns).contains("empty"));

        let mut log = small_map();
        log.log_colour = true;
        log.values[1][2] = Some(0.0);
        assert!(error(&log).contains("values[1][2] = 0"));

        let mut classes = small_map();
        classes.classes = Some(vec![vec![None; 3]]);
        assert!(error(&classes).contains("classes has 1 rows"));
        classes.classes = Some(vec![vec![None; 3], vec![Some(String::new()); 3]]);
        assert!(error(&classes).contains("classes[1][0] is an empty name"));
        let many = (0..11).map(|k| Some(format!("c{k}"))).collect::<Vec<_>>();
        let mut wide = small_map();
        wide.values = vec![vec![Some(1.0); 11]];
        wide.x_ticks = (0..11).map(|k| k.to_string()).collect();
        wide.y_ticks = strings(&["a"]);
        wide.classes = Some(vec![many]);
        assert!(error(&wide).contains("11 classes"));

        let mut contour = small_map();
        contour.contour = Some(("c".into(), vec![vec![true; 2]; 2]));
        assert!(error(&contour).contains("contour row 0 has 2 columns"));

        assert!(draw_heat_map(&small_map(), &dir, "a/b").is_err());
        assert!(!dir.exists(), "nothing written for invalid input");
    }

    #[test]
    fn values_are_printed_to_three_significant_digits() {
        assert_eq!(significant(0.0), "0");
        assert_eq!(significant(1.0), "1");
        assert_eq!(significant(0.42), "0.42");
        assert_eq!(significant(4.56789), "4.57");
        assert_eq!(significant(-12.345), "-12.3");
        assert_eq!(significant(999.7), "1000");
        assert_eq!(significant(0.0012345), "0.00123");
        assert_eq!(significant(12345.0), "1.23e4");
        assert_eq!(significant(9999.7), "1.00e4");
        assert_eq!(significant(0.000_123_4), "1.23e-4");
    }

    #[test]
    fn the_colour_scale_runs_from_dark_purple_to_yellow_with_readable_text() {
        assert_eq!(viridis(0.0), VIRIDIS[0]);
        assert_eq!(viridis(1.0), VIRIDIS[8]);
        assert_eq!(viridis(2.0), VIRIDIS[8]);
        assert_eq!(viridis(0.0625), (70, 23, 104));
        assert_eq!(ink(viridis(0.0)), LIGHT_INK);
        assert_eq!(ink(viridis(1.0)), DARK_INK);
        assert_eq!(ink(MISSING), DARK_INK);
        let scale = Scale {
            low: 0.1,
            high: 10.0,
            log: true,
        };
        assert!((scale.position(1.0) - 0.5).abs() < 1e-12);
        let flat = Scale {
            low: 2.0,
            high: 2.0,
            log: false,
        };
        assert_eq!((flat.position(2.0), flat.labels()), (0.5, vec![2.0]));
    }

    #[test]
    fn the_contour_follows_the_edges_between_inside_and_outside() {
        // Region: the top-right 2 × 1 block of a 3 × 2 grid.
        let inside = vec![vec![false, false, false], vec![false, true, true]];
        let mut segments = contour_segments(&inside);
        segments.sort();
        assert_eq!(
            segments,
            vec![[(1, 1), (1, 2)], [(1, 1), (2, 1)], [(2, 1), (3, 1)]]
        );
        assert!(contour_segments(&[vec![true, true]]).is_empty());
    }
}
