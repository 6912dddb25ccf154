//! The paper's simple epicyclic set (Fig. 4/5): sun 24 teeth driven at 10 rad/s, internal ring
//! 60 teeth driven at −2 rad/s, one planet of 18 teeth on a bearing on the carrier, module
//! 2 mm, 20°, face width 20 mm, the paper's linear mesh (20e6 N/m, 20e3 N·s/m per mm); sun,
//! carrier and ring on bearings to the housing, a 20 N·m load on the carrier. Solid steel
//! wheels; the carrier arm is 0.5 kg, 5e-4 kg·m². The model is `examples/models/epicyclic.json`
//! (the constants below describe it).
//!
//! Written channels: `sun.w`, `planet.w`, `carrier.w`, `ring.w` (rad/s); `sun.tau`, `ring.tau`,
//! `carrier.tau` (N·m) — the torque each member receives from the meshes (the carrier's through
//! the planet bearing) — and the planet's bearing force `planet.bearing.fx`, `.fy` (N).

use planar_mech::{Model, Run};

use crate::cli::ExampleArgs;
use crate::model_files;

/// The model file in `examples/models`.
pub const MODEL_FILE: &str = "epicyclic.json";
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

/// Builds the model from its file.
pub fn model() -> Result<Model, Box<dyn std::error::Error>> {
    Ok(model_files::model(MODEL_FILE)?)
}

/// Runs the model file (0.5 s; `--quick` 0.05 s), derives the members' torques and writes
/// `epicyclic.csv`.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let mut run = model_files::simulate(MODEL_FILE, args.quick.then_some(0.05))?;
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

#[cfg(test)]
mod tests {
    use gear_core::PairGeometry;
    use gearsim::model::ElementSpec;
    use planar_mech::{Motion, Signal};

    use super::*;
    use crate::models::steel_disc;

    /// The file's numbers are those the constants and the geometry give: the teeth, the
    /// prescribed speeds, the load, the steel discs, the carrier arm and the kinematic start
    /// speeds of carrier and planet.
    #[test]
    fn the_model_file_agrees_with_the_constants_and_the_geometry() {
        let file = model_files::load(MODEL_FILE).unwrap().model;
        let body = |n: &str| file.bodies.iter().find(|b| b.name == n).unwrap();
        let element = |n: &str| file.elements.iter().find(|e| e.name() == n).unwrap();
        let mesh = |n: &str| match element(n) {
            ElementSpec::GearMesh(m) => m,
            _ => panic!("{n} is not a gear mesh"),
        };
        let (sp, pr) = (mesh("sun_planet"), mesh("planet_ring"));
        let (z_s, z_p, z_r) = TEETH;
        assert_eq!((sp.wheel_a.teeth, sp.wheel_b.teeth), (z_s, z_p));
        assert_eq!((pr.wheel_a.teeth, pr.wheel_b.teeth), (z_p, z_r));
        assert_eq!(sp.wheel_b, pr.wheel_a);
        for w in [&sp.wheel_a, &sp.wheel_b, &pr.wheel_b] {
            let geometry = (w.module, w.pressure_angle, w.face_width);
            assert_eq!(geometry, (2e-3, 20f64.to_radians(), 0.02), "{}", w.body);
        }
        let sun = sp.wheel_a.parameters().build("sun").unwrap();
        let planet = sp.wheel_b.parameters().build("planet").unwrap();
        let b = sun.face_width();
        for (name, wheel) in [("sun", &sun), ("planet", &planet)] {
            let (m, j) = steel_disc(wheel.reference_radius, b);
            assert_eq!((body(name).mass, body(name).inertia), (m, j), "{name}");
        }
        let arm = PairGeometry::new(sun, planet)
            .unwrap()
            .nominal_centre_distance;
        assert_eq!(body("planet").joint.offset().x, arm);
        let speed = |n: &str| match &body(n).motion[..] {
            [Motion::Speed {
                signal: Signal::Constant { value },
            }] => *value,
            other => panic!("{n}: {other:?}"),
        };
        let (w_s, w_r) = SPEEDS;
        assert_eq!((speed("sun"), speed("ring")), (w_s, w_r));
        let ratio = f64::from(z_r) / f64::from(z_s);
        let w_c = (w_s + ratio * w_r) / (1.0 + ratio);
        let w_p_rel = -(f64::from(z_s) / f64::from(z_p)) * (w_s - w_c);
        assert_eq!(body("carrier").initial_speed, [w_c]);
        assert_eq!(body("planet").initial_speed, [w_p_rel]);
        match element("load") {
            ElementSpec::AppliedTorque(t) => assert_eq!(t.torque, Signal::constant(-LOAD)),
            _ => panic!("load is not an applied torque"),
        }
    }
}
