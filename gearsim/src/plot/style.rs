//! Line styles: a colour-blind-safe palette (Okabe & Ito) and dash patterns, so that series
//! stay distinguishable in colour and in grey.

/// Line colours (sRGB) in the order automatic styles use them: blue, vermillion, bluish green,
/// reddish purple, orange, sky blue, black (Okabe & Ito 2008).
pub const PALETTE: [(u8, u8, u8); 7] = [
    (0, 114, 178),
    (213, 94, 0),
    (0, 158, 115),
    (204, 121, 167),
    (230, 159, 0),
    (86, 180, 233),
    (0, 0, 0),
];

/// The dash pattern of a line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    /// A continuous line.
    Solid,
    /// Dashes of 12 px with gaps of 6 px.
    Dashed,
    /// Short dashes of 3 px with gaps of 4 px.
    Dotted,
    /// Long dashes of 24 px with gaps of 6 px.
    LongDash,
}

impl Dash {
    /// The patterns in the order automatic styles use them.
    pub const CYCLE: [Dash; 4] = [Dash::Solid, Dash::Dashed, Dash::Dotted, Dash::LongDash];

    /// Dash and gap lengths in pixels, `None` for a solid line.
    pub fn pattern(self) -> Option<(u32, u32)> {
        match self {
            Dash::Solid => None,
            Dash::Dashed => Some((12, 6)),
            Dash::Dotted => Some((3, 4)),
            Dash::LongDash => Some((24, 6)),
        }
    }
}

/// Colour, dash pattern and width of one series' line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LineStyle {
    /// sRGB colour.
    pub colour: (u8, u8, u8),
    /// Dash pattern.
    pub dash: Dash,
    /// Stroke width, px.
    pub width: u32,
}

impl LineStyle {
    /// The automatic style of the `index`-th series of a panel: colour and dash both change
    /// with the index (2 px wide).
    pub fn automatic(index: usize) -> Self {
        Self {
            colour: PALETTE[index % PALETTE.len()],
            dash: Dash::CYCLE[index % Dash::CYCLE.len()],
            width: 2,
        }
    }

    /// A solid line of the given colour and width.
    pub fn solid(colour: (u8, u8, u8), width: u32) -> Self {
        Self {
            colour,
            dash: Dash::Solid,
            width,
        }
    }

    /// The same style with dash pattern `dash`.
    pub fn with_dash(self, dash: Dash) -> Self {
        Self { dash, ..self }
    }
}
