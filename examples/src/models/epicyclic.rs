//! The paper's simple epicyclic set (Fig. 4/5): sun 24 teeth driven at 10 rad/s, internal ring
//! 60 teeth driven at −2 rad/s, one planet of 18 teeth on a bearing on the carrier, module
//! 2 mm, 20°, face width 20 mm, the paper's linear mesh (20e6 N/m, 20e3 N·s/m per mm); sun,
//! carrier and ring on bearings to the housing, a 20 N·m load on the carrier. Solid steel
//! wheels; the carrier arm is 0.5 kg, 5e-4 kg·m².
//!
//! Written channels: `sun.w`, `planet.w`, `carrier.w`, `ring.w` (rad/s); `sun.tau`, `ring.tau`,
//! `carrier.tau` (N·m) — the torque each member receives from the meshes (the carrier's through
//! the planet bearing) — and the planet's bearing force `planet.bearing.fx`, `.fy` (N).

use gear_core::{PairGeometry, WheelParameters};
use planar_mech::{
    simulate, AppliedTorque, BodySpec, GearMesh, Joint, Model, ModelBuilder, Motion, Run, Signal,
    SimulationOptions, HOUSING,
};

use super::{paper_contact, steel_disc};
use crate::cli::ExampleArgs;

/// Sun, planet and ring teeth.
pub const TEETH: (u32, u32, u32) = (24, 18, 60);
/// Prescribed sun and ring speeds, rad/s.
pub const SPEEDS: (f64, f64) = (10.0, -2.0);
/// Load torque on the carrier, N·m (acting against its rotation).
pub const LOAD: f64 = 20.0;
/// The channels written to `epicyclic.csv`.
pub const CHANNELS: [&str; 11] = [
    "sun.w",
    "planet.w",
    "carrier.w",
    "ring.w",
    "sun.tau",
    "ring.tau",
    "carrier.tau",
    "planet.bearing.fx",
    "planet.bearing.fy",
    "sun_planet.force",
    "planet_ring.force",
];

/// Builds the model.
pub fn model() -> Result<Model, Box<dyn std::error::Error>> {
    let (z_s, z_p, z_r) = TEETH;
    let (alpha, m_n, b) = (20f64.to_radians(), 2e-3, 0.02);
    let sun = WheelParameters::external(z_s, m_n, alpha, b).build("sun")?;
    let planet = WheelParameters::external(z_p, m_n, alpha, b).build("planet")?;
    let ring = WheelParameters::internal(z_r, m_n, alpha, b).build("ring")?;
    let sun_planet = PairGeometry::new(sun.clone(), planet.clone())?;
    let planet_ring = PairGeometry::new(planet.clone(), ring.clone())?;
    let arm = sun_planet.nominal_centre_distance;
    let (w_s, w_r) = SPEEDS;
    let ratio = f64::from(z_r) / f64::from(z_s);
    let w_c = (w_s + ratio * w_r) / (1.0 + ratio);
    let w_p_rel = -(f64::from(z_s) / f64::from(z_p)) * (w_s - w_c);
    let (m_s, j_s) = steel_disc(sun.reference_radius, b);
    let (m_p, j_p) = steel_disc(planet.reference_radius, b);
    let mut m = ModelBuilder::new();
    m.body(
        BodySpec::new("sun", m_s, j_s, HOUSING, Joint::revolute(0.0, 0.0)).driven(Motion::Speed {
            signal: Signal::constant(w_s),
        }),
    )
    .body(
        BodySpec::new("ring", 1.0, 4e-3, HOUSING, Joint::revolute(0.0, 0.0)).driven(
            Motion::Speed {
                signal: Signal::constant(w_r),
            },
        ),
    )
    .body(BodySpec::new("carrier", 0.5, 5e-4, HOUSING, Joint::revolute(0.0, 0.0)).moving(&[w_c]))
    .body(
        BodySpec::new("planet", m_p, j_p, "carrier", Joint::revolute(arm, 0.0)).moving(&[w_p_rel]),
    )
    .element(GearMesh::new(
        "sun_planet",
        "sun",
        "planet",
        paper_contact(sun_planet),
    ))
    .element(GearMesh::new(
        "planet_ring",
        "planet",
        "ring",
        paper_contact(planet_ring),
    ))
    .element(AppliedTorque::new(
        "load",
        "carrier",
        Signal::constant(-LOAD),
    ));
    Ok(m.build()?)
}

/// Runs the example and writes `epicyclic.csv`.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let end = if args.quick { 0.05 } else { 0.5 };
    let mut run = simulate(
        model()?,
        &SimulationOptions {
            rtol: 1e-9,
            atol: 1e-12,
            ..SimulationOptions::new(end, end / 1000.0)
        },
    )?;
    let get = |n: &str| {
        run.channel(n)
            .map(|c| c.to_vec())
            .ok_or_else(|| format!("no channel {n}"))
    };
    let (px, py, fx, fy, cx, cy) = (
        get("planet.x")?,
        get("planet.y")?,
        get("planet.bearing.fx")?,
        get("planet.bearing.fy")?,
        get("carrier.x")?,
        get("carrier.y")?,
    );
    // The carrier receives minus the planet's bearing force at the planet centre.
    let carrier_tau = (0..px.len())
        .map(|i| -((px[i] - cx[i]) * fy[i] - (py[i] - cy[i]) * fx[i]))
        .collect();
    let (sun_tau, ring_tau) = (get("sun_planet.tau_a")?, get("planet_ring.tau_b")?);
    run.add_channel("carrier.tau", "N.m", carrier_tau);
    run.add_channel("sun.tau", "N.m", sun_tau);
    run.add_channel("ring.tau", "N.m", ring_tau);
    let columns: Vec<(&str, &str)> = CHANNELS.iter().map(|n| (*n, *n)).collect();
    run.write_csv_channels(&args.out.join("epicyclic.csv"), &columns)?;
    Ok(run)
}
