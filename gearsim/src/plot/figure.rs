//! The description of a figure: a title and one or more panels, each with two labelled axes
//! and named series of (x, y) points.

use super::style::LineStyle;

/// One axis: a quantity's name and unit (labelled `name [unit]`), and an optional fixed range.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The quantity, e.g. `time`.
    pub name: String,
    /// Its unit, e.g. `s`.
    pub unit: String,
    /// Fixed (low, high) range; `None` fits the data.
    pub range: Option<(f64, f64)>,
}

impl Axis {
    /// An axis for quantity `name` in `unit`, ranged to fit the data.
    pub fn new(name: &str, unit: &str) -> Self {
        Self {
            name: name.into(),
            unit: unit.into(),
            range: None,
        }
    }

    /// The same axis with the fixed range `low..high`.
    pub fn with_range(self, low: f64, high: f64) -> Self {
        Self {
            range: Some((low, high)),
            ..self
        }
    }

    /// The axis label, `name [unit]`.
    pub fn label(&self) -> String {
        format!("{} [{}]", self.name, self.unit)
    }
}

/// One named line, or a filled area. A point with a non-finite coordinate (e.g.
/// `(f64::NAN, f64::NAN)`) breaks the line, so one series can hold several polylines (or
/// polygons).
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend entry; an empty string leaves the series out of the legend.
    pub legend: String,
    /// The (x, y) points in drawing order.
    pub points: Vec<(f64, f64)>,
    /// The line style; `None` takes [`LineStyle::automatic`] of the series' index in its panel.
    pub style: Option<LineStyle>,
    /// `Some(colour)`: the points are closed polygons, filled (opaque) with the sRGB colour
    /// lightened to 30 % over white, and not stroked (a slit polygon — outer boundary, a bridge, the inner boundary
    /// the other way round — fills an annulus).
    pub fill: Option<(u8, u8, u8)>,
}

impl Series {
    /// A series named `legend` with the automatic style.
    pub fn new(legend: &str, points: Vec<(f64, f64)>) -> Self {
        Self {
            legend: legend.into(),
            points,
            style: None,
            fill: None,
        }
    }

    /// Filled polygons named `legend` (see [`Series::fill`]).
    pub fn filled(legend: &str, polygons: Vec<(f64, f64)>, colour: (u8, u8, u8)) -> Self {
        Self {
            legend: legend.into(),
            points: polygons,
            style: None,
            fill: Some(colour),
        }
    }

    /// The same series with style `style`.
    pub fn with_style(self, style: LineStyle) -> Self {
        Self {
            style: Some(style),
            ..self
        }
    }
}

/// Where a panel's legend box sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LegendPosition {
    /// Top right corner (the default).
    #[default]
    UpperRight,
    /// Top left corner.
    UpperLeft,
    /// Bottom right corner.
    LowerRight,
    /// Bottom left corner.
    LowerLeft,
    /// Right of the plotting area, at its top (the area narrows to make room): for drawings
    /// that fill their axes.
    OutsideRight,
}

/// One set of axes with its series.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Optional panel caption (above the axes).
    pub title: Option<String>,
    /// The horizontal axis.
    pub x: Axis,
    /// The vertical axis.
    pub y: Axis,
    /// The lines, drawn in order (later ones on top).
    pub series: Vec<Series>,
    /// Equal scaling of x and y (one unit is as long on both axes): the ranges are widened
    /// to the plotting area's aspect ratio. For drawings of geometry.
    pub equal_aspect: bool,
    /// Where the legend goes.
    pub legend: LegendPosition,
}

impl Panel {
    /// A panel with axes `x` and `y` and no series yet.
    pub fn new(x: Axis, y: Axis) -> Self {
        Self {
            title: None,
            x,
            y,
            series: vec![],
            equal_aspect: false,
            legend: LegendPosition::default(),
        }
    }

    /// Adds a series.
    pub fn with_series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// Sets the caption.
    pub fn with_title(self, title: &str) -> Self {
        Self {
            title: Some(title.into()),
            ..self
        }
    }

    /// Turns on equal axis scaling.
    pub fn with_equal_aspect(self) -> Self {
        Self {
            equal_aspect: true,
            ..self
        }
    }

    /// Sets the legend position.
    pub fn with_legend(self, legend: LegendPosition) -> Self {
        Self { legend, ..self }
    }
}

/// A figure: a title over panels laid out in a grid, row by row.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The title over all panels.
    pub title: String,
    /// The panels (at least one).
    pub panels: Vec<Panel>,
    /// Panels per row (≥ 1); 1 stacks them vertically.
    pub columns: usize,
    /// Image size (width, height) in pixels, the same for PNG and SVG.
    pub size: (u32, u32),
}

impl Figure {
    /// Default image size, px.
    pub const DEFAULT_SIZE: (u32, u32) = (1200, 700);

    /// A one-panel figure of the default size.
    pub fn new(title: &str, panel: Panel) -> Self {
        Self {
            title: title.into(),
            panels: vec![panel],
            columns: 1,
            size: Self::DEFAULT_SIZE,
        }
    }

    /// Adds a panel.
    pub fn with_panel(mut self, panel: Panel) -> Self {
        self.panels.push(panel);
        self
    }

    /// Sets the number of panels per row.
    pub fn with_columns(self, columns: usize) -> Self {
        Self { columns, ..self }
    }

    /// Sets the image size, px.
    pub fn with_size(self, width: u32, height: u32) -> Self {
        Self {
            size: (width, height),
            ..self
        }
    }
}
