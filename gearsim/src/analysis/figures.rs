//! The figures of a linear analysis: where the lowest modes live, the Campbell diagram and the
//! Bode plot.

use planar_mech::linear::{FrequencyResponse, Modes};

use super::Campbell;
use crate::plot::{Axis, Dash, Figure, LegendPosition, LineStyle, Panel, Series, PALETTE};

/// How many oscillatory modes the modes figure shows, and bodies / elements per mode.
const MODES_SHOWN: usize = 6;
const SHARES_SHOWN: usize = 5;

/// One panel per lowest oscillatory mode: its kinetic energy per body (bars left of the
/// middle) and strain energy per element (bars right of it), the largest shares named.
pub fn modes_figure(modes: &Modes, title: &str) -> Option<Figure> {
    let panels: Vec<Panel> = modes
        .oscillatory()
        .take(MODES_SHOWN)
        .enumerate()
        .map(|(i, m)| {
            let caption = format!(
                "mode {}: {:.4} Hz, ζ = {:.4}",
                i + 1,
                m.natural_frequency,
                m.damping_ratio
            );
            let mut panel = Panel::new(
                Axis::new("kinetic (bodies) | strain (elements)", "-").with_range(0.0, 12.0),
                Axis::new("energy share", "1").with_range(0.0, 1.05),
            )
            .with_title(&caption)
            .with_legend(LegendPosition::OutsideRight);
            let kinetic = m.kinetic_energy.iter().take(SHARES_SHOWN);
            let strain = m.strain_energy.iter().take(SHARES_SHOWN);
            let bars = kinetic
                .enumerate()
                .map(|(k, s)| (k as f64 + 0.5, s))
                .chain(strain.enumerate().map(|(k, s)| (k as f64 + 6.5, s)));
            for (n, (x, (name, share))) in bars.enumerate() {
                let bar = vec![(x, 0.0), (x + 0.8, 0.0), (x + 0.8, *share), (x, *share)];
                panel = panel.with_series(Series::filled(name, bar, PALETTE[n % PALETTE.len()]));
            }
            panel
        })
        .collect();
    let mut panels = panels.into_iter();
    let first = panels.next()?;
    let figure = panels.fold(Figure::new(title, first), Figure::with_panel);
    Some(figure.with_columns(2).with_size(1500, 1100))
}

/// The modes (squares, the lightly damped ones dark) and excitation orders (dashed; in
/// colour those that cross a mode) over the channel, the crossings marked by diamonds.
pub fn campbell_figure(c: &Campbell, title: &str, max_frequency: f64, max_damping: f64) -> Figure {
    let (name, unit) = &c.channel;
    let mut panel = Panel::new(
        Axis::new(name, unit),
        Axis::new("frequency", "Hz").with_range(0.0, max_frequency),
    )
    .with_legend(LegendPosition::OutsideRight);
    for (i, (order, f)) in c.orders.iter().enumerate() {
        let crosses = c.crossings.iter().any(|x| x.order == *order);
        let points = c.speeds.iter().copied().zip(f.iter().copied()).collect();
        let colour = if crosses {
            PALETTE[1 + i % (PALETTE.len() - 2)]
        } else {
            (190, 190, 190)
        };
        panel = panel.with_series(
            Series::new(if crosses { order } else { "" }, points)
                .with_style(LineStyle::solid(colour, 1).with_dash(Dash::Dashed)),
        );
    }
    let span = c.speeds.last().unwrap_or(&1.0) - c.speeds.first().unwrap_or(&0.0);
    let (dx, dy) = (span.abs().max(1e-9) / 200.0, max_frequency / 120.0);
    let marker = |x: f64, y: f64, diamond: bool| {
        let corners = if diamond {
            vec![(x - dx, y), (x, y - dy), (x + dx, y), (x, y + dy)]
        } else {
            vec![
                (x - dx, y - dy),
                (x + dx, y - dy),
                (x + dx, y + dy),
                (x - dx, y + dy),
            ]
        };
        corners.into_iter().chain([(f64::NAN, f64::NAN)])
    };
    for (light, legend, colour) in [
        (true, format!("modes, ζ ≤ {max_damping}"), PALETTE[0]),
        (false, format!("modes, ζ > {max_damping}"), PALETTE[5]),
    ] {
        let points: Vec<(f64, f64)> = c
            .speeds
            .iter()
            .zip(&c.modes)
            .flat_map(|(&s, modes)| {
                modes
                    .iter()
                    .filter(move |m| (m.damping <= max_damping) == light)
                    .flat_map(move |m| marker(s, m.frequency, false))
            })
            .collect();
        if !points.is_empty() {
            panel = panel.with_series(Series::filled(&legend, points, colour));
        }
    }
    let crossings: Vec<(f64, f64)> = c
        .crossings
        .iter()
        .flat_map(|x| marker(x.speed, x.frequency, true))
        .collect();
    if !crossings.is_empty() {
        panel = panel.with_series(Series::filled("crossings", crossings, PALETTE[6]));
    }
    Figure::new(title, panel)
}

/// Magnitude (dB) and phase (degrees) over frequency.
pub fn bode_figure(r: &FrequencyResponse, title: &str) -> Figure {
    let points = |values: Vec<f64>| r.frequency.iter().copied().zip(values).collect();
    let db: Vec<f64> = r.magnitude.iter().map(|m| 20.0 * m.log10()).collect();
    let legend = format!("{} → {}", r.input.0, r.output.0);
    let magnitude = Panel::new(
        Axis::new("frequency", "Hz"),
        Axis::new(
            "magnitude",
            &format!("dB re 1 {}/{}", r.output.1, r.input.1),
        ),
    )
    .with_series(Series::new(&legend, points(db)));
    let phase = Panel::new(Axis::new("frequency", "Hz"), Axis::new("phase", "deg"))
        .with_series(Series::new(&legend, points(r.phase.clone())));
    Figure::new(title, magnitude)
        .with_panel(phase)
        .with_size(1200, 900)
}
