//! Figures as PNG and SVG files: a small description ([`Figure`] of [`Panel`]s of [`Series`])
//! and [`draw`], which renders it with plotters (pure Rust, no system fonts: the shipped DejaVu
//! Sans is registered once, see [`font`]).
//!
//! ```no_run
//! use gearsim::plot::{draw, Axis, Figure, Panel, Series};
//!
//! let t: Vec<f64> = (0..=100).map(|i| 0.01 * f64::from(i)).collect();
//! let panel = Panel::new(Axis::new("time", "s"), Axis::new("torque", "N·m"))
//!     .with_series(Series::new("ramp", t.iter().map(|&t| (t, 15.0 * t)).collect()))
//!     .with_series(Series::new("constant", t.iter().map(|&t| (t, 5.0)).collect()));
//! draw(&Figure::new("Two torques", panel), "out".as_ref(), "two_torques")?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod clip;
mod figure;
pub mod font;
mod heat_map;
mod render;
mod style;

pub use figure::{Axis, Figure, LegendPosition, Panel, Series};
pub use heat_map::{draw_heat_map, HeatMap};
pub use render::draw;
pub use style::{Dash, LineStyle, PALETTE};
