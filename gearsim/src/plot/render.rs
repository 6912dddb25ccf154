//! Rendering a [`Figure`] with plotters into `stem.png` and `stem.svg`.

use std::error::Error;
use std::path::Path;

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::{DashedPathElement, PathElement};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::clip::{visible_pieces, visible_polygons, Rect};
use super::figure::{Figure, LegendPosition, Panel, Series};
use super::font::{ensure_registered, FAMILY};
use super::style::LineStyle;

/// Space around each panel, px.
const MARGIN: i32 = 14;
/// Height of the x tick-label and axis-name area, px.
const X_LABEL_AREA: u32 = 62;
/// Width of the y tick-label and axis-name area, px.
const Y_LABEL_AREA: u32 = 86;
/// Length of a legend's line sample, px.
const LEGEND_SAMPLE: i32 = 40;
/// Padding inside the legend box, px.
pub(super) const LEGEND_MARGIN: i32 = 12;
/// Gap between the plotting area and an outside legend, px.
pub(super) const LEGEND_GAP: i32 = 16;
/// Font of the legend entries.
pub(super) const LEGEND_FONT: (&str, u32) = (FAMILY, 18);
/// Colour of the legend box's border.
pub(super) const LEGEND_BORDER: RGBColor = RGBColor(120, 120, 120);
/// Colour of the "×" that marks a heat-map cell without a value.
pub(super) const CROSS_COLOUR: RGBColor = RGBColor(90, 90, 90);

/// Writes `figure` as `out_dir/stem.png` and `out_dir/stem.svg` (creating `out_dir`).
///
/// Errors (returned, never panicking): an empty or path-like `stem`, a figure without panels,
/// zero columns or size, a panel without finite points and without fixed ranges, a bad fixed
/// range, a file that cannot be written.
pub fn draw(figure: &Figure, out_dir: &Path, stem: &str) -> Result<(), Box<dyn Error>> {
    validate(figure, stem)?;
    write_png_and_svg(figure, figure.size, out_dir, stem)
}

/// A picture that draws itself the same way onto the bitmap and the SVG backend.
pub(super) trait Picture {
    /// Draws the whole picture onto `root` (and presents it).
    fn paint<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), Box<dyn Error>>
    where
        DB::ErrorType: 'static;
}

impl Picture for Figure {
    fn paint<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), Box<dyn Error>>
    where
        DB::ErrorType: 'static,
    {
        render(root, self)
    }
}

/// Writes `picture` (`size` px) as `out_dir/stem.png` and `out_dir/stem.svg`, creating
/// `out_dir`; errors name the file. `stem` must have passed [`check_stem`].
pub(super) fn write_png_and_svg(
    picture: &impl Picture,
    size: (u32, u32),
    out_dir: &Path,
    stem: &str,
) -> Result<(), Box<dyn Error>> {
    ensure_registered()?;
    std::fs::create_dir_all(out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let png = out_dir.join(format!("{stem}.png"));
    picture
        .paint(&BitMapBackend::new(&png, size).into_drawing_area())
        .map_err(|e| format!("{}: {e}", png.display()))?;
    let svg = out_dir.join(format!("{stem}.svg"));
    picture
        .paint(&SVGBackend::new(&svg, size).into_drawing_area())
        .map_err(|e| format!("{}: {e}", svg.display()))?;
    Ok(())
}

/// Checks that `stem` is a plain file name (not empty, `.`, `..`, nor containing a slash).
pub(super) fn check_stem(stem: &str) -> Result<(), String> {
    if stem.is_empty() || stem == "." || stem == ".." || stem.contains(['/', '\\']) {
        return Err(format!(
            "figure file stem `{stem}` must be a plain file name"
        ));
    }
    Ok(())
}

fn validate(figure: &Figure, stem: &str) -> Result<(), String> {
    check_stem(stem)?;
    let what = |msg: &str| format!("figure `{}`: {msg}", figure.title);
    if figure.panels.is_empty() {
        return Err(what("has no panels"));
    }
    if figure.columns == 0 {
        return Err(what("columns must be at least 1"));
    }
    if figure.size.0 < 200 || figure.size.1 < 150 {
        return Err(what(&format!(
            "size {}×{} px is below 200×150",
            figure.size.0, figure.size.1
        )));
    }
    for (i, panel) in figure.panels.iter().enumerate() {
        for axis in [&panel.x, &panel.y] {
            if let Some((lo, hi)) = axis.range {
                if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                    return Err(what(&format!(
                        "panel {i}: range {lo}..{hi} of `{}` must be finite and increasing",
                        axis.label()
                    )));
                }
            }
        }
    }
    Ok(())
}

fn render<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: &Figure,
) -> Result<(), Box<dyn Error>>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let body = root.titled(&figure.title, (FAMILY, 30))?;
    let columns = figure.columns;
    let rows = figure.panels.len().div_ceil(columns);
    let areas = body.split_evenly((rows, columns));
    for (i, (panel, area)) in figure.panels.iter().zip(&areas).enumerate() {
        draw_panel(area, panel).map_err(|e| format!("panel {i}: {e}"))?;
    }
    root.present()?;
    Ok(())
}

/// An axis range (low, high).
type AxisRange = (f64, f64);

/// The (x, y) ranges of a panel whose plotting area is `width × height` px.
fn ranges(panel: &Panel, width: u32, height: u32) -> Result<(AxisRange, AxisRange), String> {
    let finite = || {
        panel
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|p| p.0.is_finite() && p.1.is_finite())
    };
    let fit = |coord: fn(&(f64, f64)) -> f64, pad: f64| -> Option<(f64, f64)> {
        let (lo, hi) = finite()
            .map(coord)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        if lo > hi {
            return None;
        }
        let span = hi - lo;
        let pad = if span > 0.0 {
            pad * span
        } else {
            0.5 * lo.abs().max(1.0)
        };
        Some((lo - pad, hi + pad))
    };
    let no_data = |axis: &str| format!("no finite points to fit the {axis} range");
    let mut x = match panel.x.range {
        Some(r) => r,
        None => fit(|p| p.0, 0.0).ok_or_else(|| no_data("x"))?,
    };
    let mut y = match panel.y.range {
        Some(r) => r,
        None => fit(|p| p.1, 0.06).ok_or_else(|| no_data("y"))?,
    };
    if panel.equal_aspect {
        let (w, h) = (f64::from(width.max(1)), f64::from(height.max(1)));
        let per_px = ((x.1 - x.0) / w).max((y.1 - y.0) / h);
        let widen = |r: (f64, f64), px: f64| {
            let (mid, half) = (0.5 * (r.0 + r.1), 0.5 * per_px * px);
            (mid - half, mid + half)
        };
        x = widen(x, w);
        y = widen(y, h);
    }
    Ok((x, y))
}

/// Strength of a filled series' colour over white (opaque, so that overlapping or slit
/// polygon edges leave no seams).
const FILL_STRENGTH: f64 = 0.3;

/// `colour` lightened towards white, as an opaque fill style.
fn fill_style((r, g, b): (u8, u8, u8)) -> ShapeStyle {
    let mix = |c: u8| (255.0 - FILL_STRENGTH * (255.0 - f64::from(c))).round() as u8;
    RGBColor(mix(r), mix(g), mix(b)).filled()
}

/// What a legend entry shows: a line sample, a filled box, or a heat-map cell.
#[derive(Clone, Copy)]
pub(super) enum Sample {
    /// A line sample in the style.
    Line(LineStyle),
    /// A box filled as [`Series::fill`] fills (the colour lightened over white).
    Fill((u8, u8, u8)),
    /// A bordered box of exactly the colour, with a "×" if `cross`.
    Cell {
        /// The box's colour.
        colour: (u8, u8, u8),
        /// Whether a "×" (a cell without a value) is drawn on it.
        cross: bool,
    },
}

impl Sample {
    fn of(series: &Series, index: usize) -> Self {
        match series.fill {
            Some(colour) => Sample::Fill(colour),
            None => Sample::Line(series.style.unwrap_or_else(|| LineStyle::automatic(index))),
        }
    }

    /// The sample's element with its left end at `(x, y)` (backend pixels).
    fn element<DB: DrawingBackend>(
        self,
        (x, y): (i32, i32),
    ) -> DynElement<'static, DB, (i32, i32)> {
        match self {
            Sample::Line(style) => {
                let (r, g, b) = style.colour;
                let stroke = RGBColor(r, g, b).stroke_width(style.width.max(2));
                let ends = vec![(x, y), (x + LEGEND_SAMPLE, y)];
                match style.dash.pattern() {
                    None => PathElement::new(ends, stroke).into_dyn(),
                    Some((d, g)) => DashedPathElement::new(ends, d, g, stroke).into_dyn(),
                }
            }
            Sample::Fill(colour) => {
                Rectangle::new([(x, y - 7), (x + LEGEND_SAMPLE, y + 7)], fill_style(colour))
                    .into_dyn()
            }
            Sample::Cell {
                colour: (r, g, b), ..
            } => Rectangle::new(
                CELL_SAMPLE.map(|(dx, dy)| (x + dx, y + dy)),
                RGBColor(r, g, b).filled(),
            )
            .into_dyn(),
        }
    }
}

/// The corners of a [`Sample::Cell`] relative to its left end, px.
const CELL_SAMPLE: [(i32, i32); 2] = [(0, -9), (LEGEND_SAMPLE, 9)];

impl Sample {
    /// Draws the sample with its left end at `(x, y)` (pixels of `area`): its
    /// [`element`](Self::element), and a cell's border and cross.
    fn draw_at<DB: DrawingBackend>(
        self,
        area: &DrawingArea<DB, Shift>,
        (x, y): (i32, i32),
    ) -> Result<(), Box<dyn Error>>
    where
        DB::ErrorType: 'static,
    {
        area.draw(&self.element::<DB>((x, y)))?;
        if let Sample::Cell { cross, .. } = self {
            let corners = CELL_SAMPLE.map(|(dx, dy)| (x + dx, y + dy));
            area.draw(&Rectangle::new(corners, LEGEND_BORDER))?;
            if cross {
                let font = TextStyle::from((FAMILY, 18).into_font())
                    .color(&CROSS_COLOUR)
                    .pos(Pos::new(HPos::Center, VPos::Center));
                area.draw(&Text::new("×", (x + LEGEND_SAMPLE / 2, y), font))?;
            }
        }
        Ok(())
    }
}

/// The legend entries of a panel: (text, sample), in series order.
fn legend_entries(panel: &Panel) -> Vec<(&str, Sample)> {
    panel
        .series
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.legend.is_empty())
        .map(|(i, s)| (s.legend.as_str(), Sample::of(s, i)))
        .collect()
}

/// Width (px) to reserve right of the plotting area for an outside legend (0 without entries).
pub(super) fn outside_legend_width<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(&str, Sample)],
) -> Result<u32, Box<dyn Error>>
where
    DB::ErrorType: 'static,
{
    if entries.is_empty() {
        return Ok(0);
    }
    let font = LEGEND_FONT.into_text_style(area);
    let mut text = 0;
    for (legend, _) in entries {
        text = text.max(area.estimate_text_size(legend, &font)?.0);
    }
    Ok(text + (LEGEND_SAMPLE + 10 + 2 * LEGEND_MARGIN + 2 * LEGEND_GAP) as u32)
}

/// Height of one legend entry, px.
const LEGEND_LINE: i32 = (LEGEND_FONT.1 as i32 * 3) / 2;

/// Height (px) of an outside legend box with `entries` entries.
pub(super) fn outside_legend_height(entries: usize) -> i32 {
    2 * LEGEND_MARGIN + LEGEND_LINE * entries as i32
}

/// Draws a legend box at the top left of `strip` (a panel's right-hand strip).
pub(super) fn draw_outside_legend<DB: DrawingBackend>(
    strip: &DrawingArea<DB, Shift>,
    entries: &[(&str, Sample)],
) -> Result<(), Box<dyn Error>>
where
    DB::ErrorType: 'static,
{
    let font = LEGEND_FONT
        .into_text_style(strip)
        .pos(Pos::new(HPos::Left, VPos::Center));
    let line = LEGEND_LINE;
    let (w, _) = strip.dim_in_pixel();
    let (x0, y0) = (LEGEND_GAP, 0);
    let (x1, y1) = (w as i32 - LEGEND_GAP, outside_legend_height(entries.len()));
    strip.draw(&Rectangle::new([(x0, y0), (x1, y1)], WHITE.filled()))?;
    strip.draw(&Rectangle::new([(x0, y0), (x1, y1)], LEGEND_BORDER))?;
    for (k, (text, sample)) in entries.iter().enumerate() {
        let y = y0 + LEGEND_MARGIN + line * k as i32 + line / 2;
        let x = x0 + LEGEND_MARGIN;
        sample.draw_at(strip, (x, y))?;
        strip.draw(&Text::new(*text, (x + LEGEND_SAMPLE + 10, y), font.clone()))?;
    }
    Ok(())
}

/// `s` (a formatted number) without trailing decimal zeros and without a negative zero.
pub(super) fn without_trailing_zeros(s: String) -> String {
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// A tick label with as few decimals as the axis span needs (no trailing zeros).
fn tick(value: f64, span: f64) -> String {
    if span > 0.0 && !(1e-3..1e7).contains(&span) {
        return format!("{value:.2e}");
    }
    let decimals = (2.0 - (span / 10.0).log10().floor()).clamp(0.0, 9.0) as usize;
    without_trailing_zeros(format!("{value:.decimals$}"))
}

/// Draws the panel's series clipped to `rect`, each labelled for the chart's own legend when
/// `labelled` (the legend is drawn inside the plot).
fn draw_series<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    panel: &Panel,
    rect: &Rect,
    labelled: bool,
) -> Result<(), Box<dyn Error>>
where
    DB::ErrorType: 'static,
{
    for (i, series) in panel.series.iter().enumerate() {
        let sample = Sample::of(series, i);
        let annotation = match sample {
            Sample::Fill(colour) | Sample::Cell { colour, .. } => {
                let style = fill_style(colour);
                let polygons = visible_polygons(&series.points, rect);
                chart.draw_series(polygons.into_iter().map(|p| Polygon::new(p, style)))?
            }
            Sample::Line(style) => {
                let (r, g, b) = style.colour;
                let stroke = RGBColor(r, g, b).stroke_width(style.width);
                let pieces = visible_pieces(&series.points, rect);
                match style.dash.pattern() {
                    None => chart
                        .draw_series(pieces.into_iter().map(|p| PathElement::new(p, stroke)))?,
                    Some((dash, gap)) => {
                        let scale = style.width.max(1);
                        let (dash, gap) = ((dash * scale / 2).max(1), (gap * scale / 2).max(1));
                        chart.draw_series(
                            pieces
                                .into_iter()
                                .map(|p| DashedPathElement::new(p, dash, gap, stroke)),
                        )?
                    }
                }
            }
        };
        if !series.legend.is_empty() && labelled {
            annotation
                .label(series.legend.as_str())
                .legend(move |p| sample.element::<DB>(p));
        }
    }
    Ok(())
}

/// Draws one panel: title, axes with their ticks, series, legend.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
) -> Result<(), Box<dyn Error>>
where
    DB::ErrorType: 'static,
{
    let area = area.margin(MARGIN, MARGIN, MARGIN, MARGIN + 10);
    let area = match &panel.title {
        Some(title) => area.titled(title, (FAMILY, 22))?,
        None => area,
    };
    let entries = legend_entries(panel);
    let (w, h) = area.dim_in_pixel();
    let outside = if panel.legend == LegendPosition::OutsideRight {
        outside_legend_width(&area, &entries)?.min(w / 2)
    } else {
        0
    };
    let (area, strip) = area.split_horizontally(w - outside);
    let plot_width = (w - outside).saturating_sub(Y_LABEL_AREA);
    let (x, y) = ranges(panel, plot_width, h.saturating_sub(X_LABEL_AREA))?;
    let mut chart = ChartBuilder::on(&area)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(Y_LABEL_AREA)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)?;
    let (x_span, y_span) = (x.1 - x.0, y.1 - y.0);
    let x_tick = move |v: &f64| tick(*v, x_span);
    let y_tick = move |v: &f64| tick(*v, y_span);
    chart
        .configure_mesh()
        .x_desc(panel.x.label())
        .y_desc(panel.y.label())
        .label_style((FAMILY, 17))
        .axis_desc_style((FAMILY, 20))
        .bold_line_style(RGBColor(210, 210, 210))
        .light_line_style(RGBColor(242, 242, 242))
        .x_labels(10)
        .y_labels(8)
        .x_label_formatter(&x_tick)
        .y_label_formatter(&y_tick)
        .draw()?;
    let rect = Rect {
        x0: x.0,
        x1: x.1,
        y0: y.0,
        y1: y.1,
    };
    draw_series(&mut chart, panel, &rect, outside == 0)?;
    if entries.is_empty() {
        return Ok(());
    }
    if outside > 0 {
        return draw_outside_legend(&strip, &entries);
    }
    chart
        .configure_series_labels()
        .position(match panel.legend {
            LegendPosition::UpperLeft => SeriesLabelPosition::UpperLeft,
            LegendPosition::LowerRight => SeriesLabelPosition::LowerRight,
            LegendPosition::LowerLeft => SeriesLabelPosition::LowerLeft,
            LegendPosition::UpperRight | LegendPosition::OutsideRight => {
                SeriesLabelPosition::UpperRight
            }
        })
        .legend_area_size(LEGEND_SAMPLE + 10)
        .margin(LEGEND_MARGIN)
        .label_font(LEGEND_FONT)
        .background_style(WHITE.mix(0.9))
        .border_style(LEGEND_BORDER)
        .draw()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::{Axis, Series};

    #[test]
    fn equal_aspect_widens_the_short_range() {
        let panel = Panel::new(
            Axis::new("x", "mm").with_range(-1.0, 1.0),
            Axis::new("y", "mm").with_range(-1.0, 1.0),
        )
        .with_equal_aspect();
        let (x, y) = ranges(&panel, 400, 200).unwrap();
        assert_eq!(y, (-1.0, 1.0));
        assert!((x.1 - x.0 - 4.0).abs() < 1e-12, "{x:?}");
    }

    #[test]
    fn draws_png_and_svg_and_returns_io_errors() {
        let dir = std::env::temp_dir().join(format!("gear-plot-{}", std::process::id()));
        let panel = Panel::new(Axis::new("t", "s"), Axis::new("y", "m"))
            .with_series(Series::new("a", vec![(0.0, 0.0), (1.0, 1.0)]))
            .with_series(Series::filled(
                "b",
                vec![(0.2, 0.0), (0.8, 0.0), (0.5, 0.5)],
                (0, 0, 0),
            ));
        let fig = Figure::new("f", panel.clone().with_legend(LegendPosition::OutsideRight))
            .with_panel(panel);
        draw(&fig, &dir, "two").unwrap();
        for ext in ["png", "svg"] {
            assert!(dir.join(format!("two.{ext}")).metadata().unwrap().len() > 1000);
        }
        // A regular file where the folder should be: an error, no panic.
        let e = draw(&fig, &dir.join("two.png"), "x").unwrap_err();
        assert!(e.to_string().contains("two.png"), "{e}");
    }

    #[test]
    fn ticks_carry_only_the_decimals_the_span_needs() {
        assert_eq!(tick(20.0, 27.5), "20");
        assert_eq!(tick(2.5, 27.5), "2.5");
        assert_eq!(tick(-0.0, 10.0), "0");
        assert_eq!(tick(0.30000000000000004, 1.0), "0.3");
        assert_eq!(tick(1.5e-7, 1e-6), "1.50e-7");
    }

    #[test]
    fn a_panel_without_points_is_an_error_not_a_panic() {
        let panel = Panel::new(Axis::new("t", "s"), Axis::new("y", "1"))
            .with_series(Series::new("nan", vec![(f64::NAN, 1.0)]));
        assert!(ranges(&panel, 100, 100).is_err());
    }

    #[test]
    fn bad_stems_and_ranges_are_rejected() {
        let panel = Panel::new(Axis::new("t", "s"), Axis::new("y", "1"))
            .with_series(Series::new("a", vec![(0.0, 0.0), (1.0, 1.0)]));
        let fig = Figure::new("f", panel.clone());
        assert!(validate(&fig, "../x").is_err());
        assert!(validate(&fig, "").is_err());
        assert!(validate(&fig, "ok").is_ok());
        let mut bad = fig.clone();
        bad.panels[0].x = Axis::new("t", "s").with_range(1.0, 0.0);
        assert!(validate(&bad, "ok").is_err());
        assert!(validate(&fig.clone().with_columns(0), "ok").is_err());
    }
}
