//! The figure font: DejaVu Sans, shipped in `gearsim/assets/` (Bitstream Vera licence, see
//! `gearsim/assets/DejaVuSans-LICENSE.txt`) and registered with plotters once per process.

use std::sync::OnceLock;

/// The font family name the figures use (plotters' `sans-serif`).
pub const FAMILY: &str = "sans-serif";

/// DejaVu Sans, embedded in the binary.
static DEJAVU_SANS: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// Registers DejaVu Sans as plotters' `sans-serif` (normal style) on the first call; later
/// calls return the first call's outcome.
pub fn ensure_registered() -> Result<(), String> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            plotters::style::register_font(FAMILY, plotters::style::FontStyle::Normal, DEJAVU_SANS)
                .map_err(|_| "the embedded DejaVu Sans font could not be parsed".to_string())
        })
        .clone()
}
