//! The paper's Fig. 5 as a 2-D drawing: the epicyclic set of [`crate::models::epicyclic`]
//! (sun 24, planet 18 on the carrier, ring 60 internal; module 2 mm, 20°) with involute tooth
//! outlines at the wheels' positions and angles at the end of its simulation (0.5 s,
//! `--quick`: 0.05 s), with the carrier arm, the wheel centres, the reference circles and the
//! line of centres. Four panels: the whole set, the planet between sun and ring, and the
//! sun–planet and planet–ring meshes around their pitch points.
//!
//! The tooth phases follow [`super::mesh_phase`]: the sun's tooth 0 on its +x axis, the
//! planet turned by half a pitch (10°), a ring tooth on the +x axis — the meshes' assembled
//! (ξ = 0) reference configuration, so the teeth mesh whenever the simulated deformation is
//! small.
//!
//! Writes `fig05_epicyclic_geometry.csv` (the run: `time [s]` and [`CHANNELS`]),
//! `fig05_epicyclic_geometry_outline.csv` (`part,x [m],y [m]`: the drawn outlines at the
//! drawn time, parts `sun`, `planet`, `ring`, `ring_rim`, `carrier_arm`), `.png` and `.svg`.

use std::f64::consts::PI;

use gear_core::{PairGeometry, Wheel, WheelParameters};
use planar_mech::{simulate, Run, SimulationOptions};

use gear_core::outline::tooth_outline;

use super::drawing::{circle, place};
use super::mesh_phase::meshing_phase;
use crate::cli::ExampleArgs;
use crate::models::epicyclic;
use gearsim::plot::{draw, Axis, Dash, Figure, LegendPosition, LineStyle, Panel, Series, PALETTE};

/// The example's name: the stem of its files.
pub const NAME: &str = "fig05_epicyclic_geometry";
/// Module, m (as in `examples::models::epicyclic`).
pub const MODULE: f64 = 2e-3;
/// Pressure angle, degrees.
pub const PRESSURE_ANGLE_DEG: f64 = 20.0;
/// Face width, m.
pub const FACE_WIDTH: f64 = 0.02;
/// Involute points per flank in the drawing.
pub const POINTS_PER_FLANK: usize = 16;
/// The channels written to the CSV, after `time`.
pub const CHANNELS: [&str; 8] = [
    "sun.phi",
    "planet.phi",
    "planet.x",
    "planet.y",
    "ring.phi",
    "carrier.phi",
    "sun_planet.deformation",
    "planet_ring.deformation",
];
/// Half-width of the mesh close-ups, m.
const CLOSE_UP: f64 = 6.5e-3;

/// The three wheels of the set.
#[derive(Debug, Clone)]
pub struct Wheels {
    /// Sun, 24 teeth.
    pub sun: Wheel,
    /// Planet, 18 teeth.
    pub planet: Wheel,
    /// Ring, 60 teeth, internal.
    pub ring: Wheel,
}

impl Wheels {
    /// The wheels of `examples::models::epicyclic`.
    pub fn epicyclic() -> Result<Self, Box<dyn std::error::Error>> {
        let (z_s, z_p, z_r) = epicyclic::TEETH;
        let alpha = PRESSURE_ANGLE_DEG.to_radians();
        Ok(Self {
            sun: WheelParameters::external(z_s, MODULE, alpha, FACE_WIDTH).build("sun")?,
            planet: WheelParameters::external(z_p, MODULE, alpha, FACE_WIDTH).build("planet")?,
            ring: WheelParameters::internal(z_r, MODULE, alpha, FACE_WIDTH).build("ring")?,
        })
    }

    /// The carrier arm: the sun–planet nominal centre distance, m.
    pub fn arm(&self) -> Result<f64, Box<dyn std::error::Error>> {
        Ok(PairGeometry::new(self.sun.clone(), self.planet.clone())?.nominal_centre_distance)
    }

    /// Tooth phases (sun, planet, ring), rad: the sun's tooth 0 on its +x axis, the others
    /// meshing in the reference configuration (planet at (arm, 0), all angles zero).
    pub fn phases(&self) -> Result<(f64, f64, f64), String> {
        let psi_s = 0.0;
        let psi_p = meshing_phase(&self.sun, psi_s, &self.planet, 0.0)?;
        let psi_r = meshing_phase(&self.planet, psi_p, &self.ring, PI)?;
        Ok((psi_s, psi_p, psi_r))
    }
}

/// Where the set's members are: the sun, carrier and ring turn about the origin (their
/// bearings), the planet's centre moves with the carrier. Angles are world angles, rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Time, s.
    pub time: f64,
    /// Sun angle.
    pub sun_phi: f64,
    /// Planet world angle (carrier angle + joint angle).
    pub planet_phi: f64,
    /// Planet centre, m.
    pub planet_centre: (f64, f64),
    /// Ring angle.
    pub ring_phi: f64,
    /// Carrier angle.
    pub carrier_phi: f64,
}

impl Pose {
    /// The reference configuration: every joint coordinate zero, the planet at (arm, 0).
    pub fn reference(arm: f64) -> Self {
        Self {
            time: 0.0,
            sun_phi: 0.0,
            planet_phi: 0.0,
            planet_centre: (arm, 0.0),
            ring_phi: 0.0,
            carrier_phi: 0.0,
        }
    }

    /// The pose at row `row` of an epicyclic run (channels `sun.phi`, `planet.phi`,
    /// `planet.x`, `planet.y`, `ring.phi`, `carrier.phi`).
    pub fn from_run(run: &Run, row: usize) -> Result<Self, String> {
        let at = |name: &str| {
            run.channel(name)
                .ok_or_else(|| format!("the run has no channel `{name}`"))?
                .get(row)
                .copied()
                .ok_or_else(|| format!("the run has no row {row}"))
        };
        Ok(Self {
            time: *run
                .time
                .get(row)
                .ok_or_else(|| format!("the run has no row {row}"))?,
            sun_phi: at("sun.phi")?,
            planet_phi: at("planet.phi")?,
            planet_centre: (at("planet.x")?, at("planet.y")?),
            ring_phi: at("ring.phi")?,
            carrier_phi: at("carrier.phi")?,
        })
    }
}

/// The drawn outlines in world coordinates, m.
#[derive(Debug, Clone, PartialEq)]
pub struct Outlines {
    /// Sun tooth outline (closed).
    pub sun: Vec<(f64, f64)>,
    /// Planet tooth outline (closed).
    pub planet: Vec<(f64, f64)>,
    /// Ring tooth outline (closed, teeth inwards).
    pub ring: Vec<(f64, f64)>,
    /// Ring rim, r + 4 m (closed).
    pub ring_rim: Vec<(f64, f64)>,
    /// Carrier arm from the set's axis along the carrier angle, as long as the planet's
    /// distance from the axis (so it ends at the planet centre when the pose is consistent).
    pub carrier_arm: Vec<(f64, f64)>,
}

impl Outlines {
    /// The outlines of `wheels` in `pose`, `points_per_flank` involute points per flank.
    pub fn new(wheels: &Wheels, pose: &Pose, points_per_flank: usize) -> Result<Self, String> {
        let (psi_s, psi_p, psi_r) = wheels.phases()?;
        let arm = pose.planet_centre.0.hypot(pose.planet_centre.1);
        let (s, c) = pose.carrier_phi.sin_cos();
        let origin = (0.0, 0.0);
        Ok(Self {
            sun: place(
                &tooth_outline(&wheels.sun, psi_s, points_per_flank).map_err(|e| e.to_string())?,
                origin,
                pose.sun_phi,
            ),
            planet: place(
                &tooth_outline(&wheels.planet, psi_p, points_per_flank)
                    .map_err(|e| e.to_string())?,
                pose.planet_centre,
                pose.planet_phi,
            ),
            ring: place(
                &tooth_outline(&wheels.ring, psi_r, points_per_flank).map_err(|e| e.to_string())?,
                origin,
                pose.ring_phi,
            ),
            ring_rim: circle(
                origin,
                wheels.ring.reference_radius + 4.0 * wheels.ring.parameters.module,
            ),
            carrier_arm: vec![origin, (arm * c, arm * s)],
        })
    }

    /// The parts by name, in the order of the outline CSV.
    pub fn parts(&self) -> [(&'static str, &[(f64, f64)]); 5] {
        [
            ("sun", &self.sun),
            ("planet", &self.planet),
            ("ring", &self.ring),
            ("ring_rim", &self.ring_rim),
            ("carrier_arm", &self.carrier_arm),
        ]
    }

    /// Writes `part,x [m],y [m]` rows.
    pub fn write_csv(&self, path: &std::path::Path) -> std::io::Result<()> {
        use std::io::Write;
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let mut w = std::io::BufWriter::new(std::fs::File::create(path)?);
        writeln!(w, "part,x [m],y [m]")?;
        for (name, points) in self.parts() {
            for (x, y) in points {
                writeln!(w, "{name},{x},{y}")?;
            }
        }
        w.flush()
    }
}

/// Points in mm with a break (NaN) between polylines.
fn mm(polylines: &[&[(f64, f64)]]) -> Vec<(f64, f64)> {
    let mut out = vec![];
    for (i, line) in polylines.iter().enumerate() {
        if i > 0 {
            out.push((f64::NAN, f64::NAN));
        }
        out.extend(line.iter().map(|(x, y)| (1e3 * x, 1e3 * y)));
    }
    out
}

/// A cross of half-size `h` (m) at `p`.
fn cross(p: (f64, f64), h: f64) -> Vec<(f64, f64)> {
    vec![
        (p.0 - h, p.1),
        (p.0 + h, p.1),
        (f64::NAN, f64::NAN),
        (p.0, p.1 - h),
        (p.0, p.1 + h),
    ]
}

/// What a panel of the drawing shows.
#[derive(Clone, Copy, PartialEq)]
enum View {
    /// The whole set, with the legend.
    Whole,
    /// The planet with its neighbourhood.
    Planet,
    /// A mesh close-up: no carrier arm (it would hide the pitch point).
    CloseUp,
}

/// The series of the drawing (in mm) for `view`.
fn drawing_series(wheels: &Wheels, pose: &Pose, o: &Outlines, view: View) -> Vec<Series> {
    let legends = view == View::Whole;
    let name = |s: &str| {
        if legends {
            s.to_string()
        } else {
            String::new()
        }
    };
    let p = pose.planet_centre;
    let (z_s, z_p, z_r) = epicyclic::TEETH;
    let grey = (150, 150, 150);
    let reference = [
        circle((0.0, 0.0), wheels.sun.reference_radius),
        circle(p, wheels.planet.reference_radius),
        circle((0.0, 0.0), wheels.ring.reference_radius),
    ];
    let rim = wheels.ring.reference_radius + 4.0 * wheels.ring.parameters.module;
    let d = p.0.hypot(p.1).max(f64::MIN_POSITIVE);
    let centre_line = [
        (-rim * p.0 / d, -rim * p.1 / d),
        (rim * p.0 / d, rim * p.1 / d),
    ];
    let mut centres = cross((0.0, 0.0), 2.5e-3);
    centres.push((f64::NAN, f64::NAN));
    centres.extend(cross(p, 2.5e-3));
    let ring_area: Vec<(f64, f64)> = o
        .ring
        .iter()
        .chain(o.ring_rim.iter().rev())
        .copied()
        .collect();
    let (sun_c, planet_c, ring_c, black) = (PALETTE[0], PALETTE[1], PALETTE[2], PALETTE[6]);
    let mut series = vec![
        Series::filled("", mm(&[&ring_area]), ring_c),
        Series::filled("", mm(&[&o.sun]), sun_c),
        Series::filled("", mm(&[&o.planet]), planet_c),
        Series::new(&name("line of centres"), mm(&[&centre_line]))
            .with_style(LineStyle::solid(grey, 1).with_dash(Dash::Dashed)),
        Series::new(
            &name("reference circles"),
            mm(&[&reference[0], &reference[1], &reference[2]]),
        )
        .with_style(LineStyle::solid(grey, 1).with_dash(Dash::Dotted)),
        Series::new(
            &name(&format!("ring ({z_r} teeth, internal)")),
            mm(&[&o.ring, &o.ring_rim]),
        )
        .with_style(LineStyle::solid(ring_c, 2)),
        Series::new(&name(&format!("sun ({z_s} teeth)")), mm(&[&o.sun]))
            .with_style(LineStyle::solid(sun_c, 2)),
        Series::new(&name(&format!("planet ({z_p} teeth)")), mm(&[&o.planet]))
            .with_style(LineStyle::solid(planet_c, 2)),
    ];
    if view != View::CloseUp {
        series.push(
            Series::new(&name("carrier arm"), mm(&[&o.carrier_arm]))
                .with_style(LineStyle::solid(black, 5)),
        );
    }
    series.push(
        Series::new(&name("wheel centres"), mm(&[&centres]))
            .with_style(LineStyle::solid(PALETTE[3], 2)),
    );
    series
}

/// The four-panel figure of the set in `pose`.
pub fn figure(wheels: &Wheels, pose: &Pose, outlines: &Outlines) -> Figure {
    let p = pose.planet_centre;
    let d = p.0.hypot(p.1).max(f64::MIN_POSITIVE);
    let e = (p.0 / d, p.1 / d);
    let (r_s, r_p) = (wheels.sun.reference_radius, wheels.planet.reference_radius);
    let pitch_sun = (r_s * e.0, r_s * e.1);
    let pitch_ring = (p.0 + r_p * e.0, p.1 + r_p * e.1);
    let axes = |centre: (f64, f64), half: f64| {
        (
            Axis::new("x", "mm").with_range(1e3 * (centre.0 - half), 1e3 * (centre.0 + half)),
            Axis::new("y", "mm").with_range(1e3 * (centre.1 - half), 1e3 * (centre.1 + half)),
        )
    };
    let panel = |title: String, (x, y): (Axis, Axis), view: View| {
        let mut panel = Panel::new(x, y)
            .with_title(&title)
            .with_equal_aspect()
            .with_legend(LegendPosition::OutsideRight);
        panel.series = drawing_series(wheels, pose, outlines, view);
        panel
    };
    let rim = wheels.ring.reference_radius + 4.0 * wheels.ring.parameters.module;
    let whole = panel(
        "the set (sun, carrier and ring about the origin)".into(),
        axes((0.0, 0.0), 1.05 * rim),
        View::Whole,
    );
    let planet = panel(
        "the planet between sun and ring".into(),
        axes(p, wheels.planet.tip_radius + 3.0 * MODULE),
        View::Planet,
    );
    let sun_mesh = panel(
        "sun–planet mesh at the pitch point".into(),
        axes(pitch_sun, CLOSE_UP),
        View::CloseUp,
    );
    let ring_mesh = panel(
        "planet–ring mesh at the pitch point".into(),
        axes(pitch_ring, CLOSE_UP),
        View::CloseUp,
    );
    Figure::new(
        &format!(
            "Fig. 5: epicyclic set (m = {} mm, {}°) at t = {:.3} s",
            1e3 * MODULE,
            PRESSURE_ANGLE_DEG,
            pose.time
        ),
        whole,
    )
    .with_panel(planet)
    .with_panel(sun_mesh)
    .with_panel(ring_mesh)
    .with_columns(2)
    .with_size(1600, 1400)
}

/// Simulates the epicyclic set, draws it at the last row and writes the files.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let end = if args.quick { 0.05 } else { 0.5 };
    let run = simulate(
        epicyclic::model()?,
        &SimulationOptions {
            rtol: 1e-9,
            atol: 1e-12,
            ..SimulationOptions::new(end, end / 1000.0)
        },
    )?;
    let columns: Vec<(&str, &str)> = CHANNELS.iter().map(|n| (*n, *n)).collect();
    run.write_csv_channels(&args.out.join(format!("{NAME}.csv")), &columns)?;
    let last = run
        .time
        .len()
        .checked_sub(1)
        .ok_or("the epicyclic run has no rows")?;
    let wheels = Wheels::epicyclic()?;
    let pose = Pose::from_run(&run, last)?;
    let outlines = Outlines::new(&wheels, &pose, POINTS_PER_FLANK)?;
    outlines.write_csv(&args.out.join(format!("{NAME}_outline.csv")))?;
    draw(&figure(&wheels, &pose, &outlines), &args.out, NAME)?;
    Ok(run)
}
