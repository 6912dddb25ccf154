//! The paper's Fig. 11–16: the right rear wheel torque and the differential motor speed of
//! the full car (vehicle + TVD + driveshafts + motors) for the runs of one scenario each:
//!
//! | figure | scenario ([`SCENARIOS`](super::car_runs::SCENARIOS)) | shows |
//! |---|---|---|
//! | `fig11_wheel_torque` | `nominal_driveshafts` | right wheel torque, Table 1 configurations |
//! | `fig12_diff_motor_speed` | `nominal_driveshafts` | differential motor speed |
//! | `fig13_wheel_torque_stiff` | `stiff_driveshafts` | as Fig. 11, driveshafts ×10 stiffer and damped |
//! | `fig14_diff_motor_speed_stiff` | `stiff_driveshafts` | as Fig. 12 |
//! | `fig15_wheel_torque_eccentricity` | `eccentricity` | 10 µm eccentricity on the first spur stage |
//! | `fig16_diff_motor_speed_eccentricity` | `eccentricity` | as Fig. 15, with a close-up |
//! | `stick_slip_wheel_torque` | `stick_slip_study` | not in the paper: the stick-slip a friction falling with speed gives |
//!
//! The runs of scenario `<scenario>` are the model files `examples/models/figures/<scenario>/*.json`.
//!
//! Each writes `<figure>.csv` (`time [s]`, then one column `<run>.<channel> [unit]` per run,
//! `<run>` the run's label in snake case, on the 1 ms output grid), `.png` and `.svg`, and prints
//! the figure's measures ([`measure_lines`]). `--quick` simulates 0.3 s.

use planar_mech::Run;

use super::car_runs::{scenario_runs, ScenarioRuns, OUTPUT_INTERVAL};
use super::measures::{order_amplitude, Uniform};
use crate::cli::ExampleArgs;
use gearsim::plot::{draw, Axis, Figure, LegendPosition, Panel, Series};

/// What a car figure plots.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// The right rear wheel's driveshaft torque `driveshaft_rr.tau`, N·m (positive driving).
    WheelTorque,
    /// The differential motor's speed `diff_motor.w`, rad/s.
    DiffMotorSpeed,
}

impl Quantity {
    /// The run channel.
    pub fn channel(self) -> &'static str {
        match self {
            Quantity::WheelTorque => "driveshaft_rr.tau",
            Quantity::DiffMotorSpeed => "diff_motor.w",
        }
    }

    /// Its unit, as in the CSV.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::WheelTorque => "N.m",
            Quantity::DiffMotorSpeed => "rad/s",
        }
    }

    fn axis(self) -> Axis {
        match self {
            Quantity::WheelTorque => Axis::new("right wheel torque", "N·m"),
            Quantity::DiffMotorSpeed => Axis::new("differential motor speed", "rad/s"),
        }
    }
}

/// One of the car figures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CarFigure {
    /// The example's name: the stem of its files.
    pub name: &'static str,
    /// The shipped scenario it shows.
    pub scenario: &'static str,
    /// What it plots.
    pub quantity: Quantity,
    /// The title (the paper's caption, shortened).
    pub title: &'static str,
    /// Start of the first panel's time axis, s (after the start-up transient where it would
    /// set the scale).
    pub start: f64,
    /// A second panel zoomed into a time window, if any.
    pub close_up: Option<CloseUp>,
    /// A third panel with the order spectrum of the last 2 s (eccentricity figures).
    pub spectrum: bool,
    /// Where the (first) panel's legend sits: the corner its lines leave clear.
    pub legend: LegendPosition,
}

/// A zoomed panel: a time window, optionally a clipped value range, its title and legend.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CloseUp {
    /// Window start, s; negative: that many seconds before the end.
    pub from: f64,
    /// Window end, s; `None`: the end of the run.
    pub to: Option<f64>,
    /// The value range shown (lines leaving it are clipped), if not the data's.
    pub range: Option<(f64, f64)>,
    /// The panel's title.
    pub title: &'static str,
    /// Where its legend sits.
    pub legend: LegendPosition,
}

/// The close-up of the differential-motor speed at the T_d reversal at 4 s: the backlash
/// runs' spikes (to −14 rad/s) clipped, so that *Fixed eta*'s response shows.
const T_D_STEP: CloseUp = CloseUp {
    from: 3.99,
    to: Some(4.05),
    range: Some((-1.5, 1.0)),
    title: "close-up at the T_d reversal (4 s), spikes clipped",
    legend: LegendPosition::LowerRight,
};

/// The last 0.25 s (the eccentricity's ripple at speed).
const LAST_QUARTER_SECOND: CloseUp = CloseUp {
    from: -0.25,
    to: None,
    range: None,
    title: "close-up: the last 0.25 s",
    legend: LegendPosition::LowerRight,
};

/// Fig. 11: wheel torque, nominal driveshafts.
pub const FIG11: CarFigure = CarFigure {
    name: "fig11_wheel_torque",
    scenario: "nominal_driveshafts",
    quantity: Quantity::WheelTorque,
    title: "Fig. 11: right wheel torque, nominal driveshafts",
    start: 0.0,
    close_up: None,
    spectrum: false,
    legend: LegendPosition::LowerRight,
};
/// Fig. 12: differential motor speed, nominal driveshafts.
pub const FIG12: CarFigure = CarFigure {
    name: "fig12_diff_motor_speed",
    scenario: "nominal_driveshafts",
    quantity: Quantity::DiffMotorSpeed,
    title: "Fig. 12: differential motor speed, nominal driveshafts",
    start: 0.0,
    close_up: Some(T_D_STEP),
    spectrum: false,
    legend: LegendPosition::LowerRight,
};
/// Fig. 13: wheel torque, stiff driveshafts.
pub const FIG13: CarFigure = CarFigure {
    name: "fig13_wheel_torque_stiff",
    scenario: "stiff_driveshafts",
    quantity: Quantity::WheelTorque,
    title: "Fig. 13: right wheel torque, driveshafts 10x stiffer and damped",
    start: 0.0,
    close_up: None,
    spectrum: false,
    legend: LegendPosition::LowerRight,
};
/// Fig. 14: differential motor speed, stiff driveshafts.
pub const FIG14: CarFigure = CarFigure {
    name: "fig14_diff_motor_speed_stiff",
    scenario: "stiff_driveshafts",
    quantity: Quantity::DiffMotorSpeed,
    title: "Fig. 14: differential motor speed, driveshafts 10x stiffer and damped",
    start: 0.0,
    close_up: Some(T_D_STEP),
    spectrum: false,
    legend: LegendPosition::LowerRight,
};
/// Fig. 15: wheel torque with and without eccentricity.
pub const FIG15: CarFigure = CarFigure {
    name: "fig15_wheel_torque_eccentricity",
    scenario: "eccentricity",
    quantity: Quantity::WheelTorque,
    title: "Fig. 15: right wheel torque, 10 µm eccentricity on the first spur stage",
    start: 1.0,
    close_up: Some(LAST_QUARTER_SECOND),
    spectrum: true,
    legend: LegendPosition::LowerRight,
};
/// Fig. 16: differential motor speed with and without eccentricity.
pub const FIG16: CarFigure = CarFigure {
    name: "fig16_diff_motor_speed_eccentricity",
    scenario: "eccentricity",
    quantity: Quantity::DiffMotorSpeed,
    title: "Fig. 16: differential motor speed, 10 µm eccentricity on the first spur stage",
    start: 1.0,
    close_up: Some(LAST_QUARTER_SECOND),
    spectrum: false,
    legend: LegendPosition::UpperRight,
};

/// Not a paper figure: the right wheel torque with a tooth friction that falls with speed
/// inside the differential's sliding range (the plugin law `stribeck_friction::Stribeck`,
/// μ_S = 0.2 → μ_C = 0.05 at v_S = 0.1 mm/s, state machine), against a Coulomb μ = 0.05, and
/// with stiff driveshafts: what it takes to see the stick-slip the paper shows for *DIN 3990*
/// (docs/decisions.md §17).
pub const STICK_SLIP_STUDY: CarFigure = CarFigure {
    name: "stick_slip_wheel_torque",
    scenario: "stick_slip_study",
    quantity: Quantity::WheelTorque,
    title: "Study: right wheel torque with a Stribeck tooth friction (not a paper figure)",
    start: 0.0,
    close_up: Some(CloseUp {
        from: -1.0,
        to: None,
        range: None,
        title: "close-up: the last second",
        legend: LegendPosition::OutsideRight,
    }),
    spectrum: false,
    legend: LegendPosition::LowerRight,
};

/// All six, in the paper's order.
pub const CAR_FIGURES: [CarFigure; 6] = [FIG11, FIG12, FIG13, FIG14, FIG15, FIG16];

/// A run label as a column prefix: lower case, runs of other characters as one `_`.
pub fn slug(label: &str) -> String {
    let mut s = String::new();
    for c in label.chars() {
        if c.is_ascii_alphanumeric() {
            s.push(c.to_ascii_lowercase());
        } else if !s.ends_with('_') {
            s.push('_');
        }
    }
    s.trim_matches('_').to_string()
}

/// The column of run `label` in the figure's CSV (without the unit).
pub fn column(label: &str, quantity: Quantity) -> String {
    format!("{}.{}", slug(label), quantity.channel())
}

/// A channel of a run on the uniform output grid.
pub fn uniform(run: &Run, channel: &str, end: f64) -> Result<Uniform, Box<dyn std::error::Error>> {
    let values = run
        .channel(channel)
        .ok_or_else(|| format!("no channel `{channel}`"))?;
    Ok(Uniform::resample(&run.time, values, OUTPUT_INTERVAL, end))
}

impl CarFigure {
    /// Simulates (or reuses) the scenario, writes the CSV, PNG and SVG, prints the measures
    /// and returns the figure's table (time and one column per run) with the runs' summed
    /// statistics.
    pub fn run(&self, args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
        let runs = scenario_runs(self.scenario, args.quick)?;
        let end = runs.end_time;
        let mut table = Run::default();
        let start = if end > self.start { self.start } else { 0.0 };
        let mut panel = Panel::new(
            Axis::new("time", "s").with_range(start, end),
            self.quantity.axis(),
        )
        .with_legend(self.legend);
        // A close-up outside a shortened (`--quick`) run is left out.
        let window = self
            .close_up
            .map(|c| {
                let from = if c.from < 0.0 { end + c.from } else { c.from };
                (from.clamp(0.0, end), c.to.unwrap_or(end).min(end))
            })
            .filter(|(from, to)| from < to);
        let mut close_up = self.close_up.zip(window).map(|(c, (from, to))| {
            let values = match c.range {
                Some((low, high)) => self.quantity.axis().with_range(low, high),
                None => self.quantity.axis(),
            };
            Panel::new(Axis::new("time", "s").with_range(from, to), values)
                .with_title(c.title)
                .with_legend(c.legend)
        });
        let mut spectrum = self.spectrum.then(|| {
            let unit = self.quantity.unit().replace('.', "·");
            let amplitude = Axis::new("order amplitude", &unit);
            Panel::new(Axis::new("order of the main motor shaft", "1"), amplitude)
                .with_title("order spectrum, last 2 s")
                .with_legend(LegendPosition::UpperRight)
        });
        for r in &runs.runs {
            let u = uniform(&r.run, self.quantity.channel(), end)?;
            if table.time.is_empty() {
                table.time = (0..u.values.len()).map(|k| u.time(k)).collect();
            }
            let points = u.points();
            let after: Vec<_> = points
                .iter()
                .copied()
                .filter(|(t, _)| *t >= start)
                .collect();
            panel = panel.with_series(Series::new(&r.label, after));
            if let (Some(p), Some((from, to))) = (close_up.take(), window) {
                let near: Vec<_> = points
                    .iter()
                    .copied()
                    .filter(|(t, _)| (from..=to).contains(t))
                    .collect();
                close_up = Some(p.with_series(Series::new(&r.label, near)));
            }
            if let Some(p) = spectrum.take() {
                let angle = uniform(&r.run, "main_motor.w", end)?.integral();
                let orders: Vec<(f64, f64)> = (1..=120)
                    .map(|k| {
                        let n = 0.025 * f64::from(k);
                        (n, order_amplitude(&u, &angle, n, end - 2.0, end))
                    })
                    .collect();
                spectrum = Some(p.with_series(Series::new(&r.label, orders)));
            }
            table.add_channel(
                &column(&r.label, self.quantity),
                self.quantity.unit(),
                u.values,
            );
        }
        table.statistics = runs.statistics();
        let columns: Vec<(&str, &str)> = table
            .channels
            .iter()
            .map(|(n, _)| (n.as_str(), n.as_str()))
            .collect();
        table.write_csv_channels(&args.out.join(format!("{}.csv", self.name)), &columns)?;
        let mut figure = Figure::new(self.title, panel);
        let panels = usize::from(close_up.is_some()) + usize::from(spectrum.is_some());
        for p in close_up.into_iter().chain(spectrum) {
            figure = figure.with_panel(p);
        }
        if panels > 0 {
            figure = figure.with_size(1200, 600 + 400 * panels as u32);
        }
        draw(&figure, &args.out, self.name)?;
        for line in measure_lines(self, &runs)? {
            println!("  {line}");
        }
        Ok(table)
    }
}

/// Window of the torque split (T_rr − T_rl) / T_d: T_d constant (its first step) from here…
pub const SPLIT_FROM: f64 = 2.5;
/// … to here, s.
pub const SPLIT_TO: f64 = 4.0;

/// Window of the oscillation measures: from 2 s (the differential motor starts) to the end.
pub const MEASURE_FROM: f64 = 2.0;
/// Moving-mean window of the oscillation measure, s.
pub const MOVING_MEAN: f64 = 0.2;

/// The figure's measures, one line per run: wall time, real-time factor and solver work, then
/// - wheel torque: the oscillation (standard deviation about the 0.2 s moving mean, 2 s to the
///   end) and the torque split T_rr − T_rl per differential-motor torque (2.5–4 s, T_d from the
///   run's model file; the ideal drive gives k_TV = 2.85);
/// - differential motor speed: the peak acceleration (2 s to the end);
/// - eccentricity runs: the wheel-torque order amplitudes of the first stage's pinion (order 1
///   of the main motor shaft) and wheel (order z1/z2 of the model's first stage) over the last
///   2 s.
///
/// Runs shorter than 3 s (`--quick`) report the work only.
pub fn measure_lines(
    figure: &CarFigure,
    runs: &ScenarioRuns,
) -> Result<Vec<String>, Box<dyn std::error::Error>> {
    let end = runs.end_time;
    let mut lines = vec![];
    for r in &runs.runs {
        let s = &r.run.statistics;
        let mut line = format!(
            "{:<46} wall {:>7.2} s, RTF {:>7.3}, steps {}, Newton failures {}, events {}",
            r.label,
            r.wall,
            r.wall / end,
            s.steps,
            s.nonlinear_failures,
            r.run.events.len()
        );
        if end >= 3.0 {
            let q = uniform(&r.run, figure.quantity.channel(), end)?;
            match figure.quantity {
                Quantity::WheelTorque => {
                    let left = uniform(&r.run, "driveshaft_rl.tau", end)?;
                    let t_d = r.diff_motor.value(0.5 * (SPLIT_FROM + SPLIT_TO));
                    let split =
                        (q.mean(SPLIT_FROM, SPLIT_TO) - left.mean(SPLIT_FROM, SPLIT_TO)) / t_d;
                    line += &format!(
                        "; oscillation {:.3} N·m, split/T_d {split:.3}",
                        q.oscillation(MOVING_MEAN, MEASURE_FROM, end)
                    );
                }
                Quantity::DiffMotorSpeed => {
                    line += &format!(
                        "; peak acceleration {:.3} rad/s²",
                        q.peak_rate(MEASURE_FROM, end)
                    );
                }
            }
            if figure.scenario == "eccentricity" {
                let torque = uniform(&r.run, Quantity::WheelTorque.channel(), end)?;
                let angle = uniform(&r.run, "main_motor.w", end)?.integral();
                let (z1, z2) = r.first_stage;
                let (from, to) = (end - 2.0, end);
                line += &format!(
                    "; order 1: {:.4} N·m, order 1/3: {:.4} N·m, high-speed oscillation {:.3} N·m",
                    order_amplitude(&torque, &angle, 1.0, from, to),
                    order_amplitude(&torque, &angle, f64::from(z1) / f64::from(z2), from, to),
                    torque.oscillation(MOVING_MEAN, from, to)
                );
            }
        }
        lines.push(line);
    }
    Ok(lines)
}
