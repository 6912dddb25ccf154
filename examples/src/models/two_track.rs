//! PlanarMechanics `VehicleComponents.Examples.TwoTrackWithDifferentialGear` built from our
//! parts.
//!
//! A four-wheel planar car without gravity, heading along +y: chassis `body1` (m = 300 kg,
//! I = 0.1 kg·m²) at the rear-axle centre; rear wheels at x = ∓0.75 m (left `wheelJoint2`, right
//! `wheelJoint3`); front axle 2 m ahead with two steering revolutes at x = ∓0.75 m, each
//! carrying a wheel carrier (`body`, `body2`: m = 100 kg, I = 1 kg·m²) 0.05 m behind the pin
//! (caster trail). All four wheels: dry friction, radius 0.25 m, μ_A = 1 at 0.1 m/s, μ_S = 0.7
//! at 0.3 m/s, N = 1500 N rear and 1000 N front, spin inertias J = 1 kg·m² (`inertia1`,
//! `inertia2` rear, `inertia`, `inertia3` front), rolling along the carrier's y axis. A
//! constant 25 N·m drives the rear wheels through the differential; the front wheels start
//! steered 25° to the left, and a pulse torque (−2 N·m for 30 % of every 2 s from 1 s)
//! acts on the coupled steering axes.
//!
//! Our departures (documented in docs/vehicle.md): the ideal differential (IdealPlanetary of
//! ratio −2, ring = input, massless) is a stiff elastic coupling of a ring shaft of inertia
//! 1e-3 kg·m² to the mean of the wheel angles ([`vehicle::Differential`], c = 1e5 N·m/rad,
//! d = 20 N·m·s/rad); the two steering revolutes' rigidly connected flanges are a stiff
//! rotational spring-damper between the carriers' knuckles (c = 1e6 N·m/rad, d = 1e3 N·m·s/rad),
//! so the joint tree needs no closed loop; the pulse is a sum of steps.
//! Reference signals: see [`SIGNALS`]; `revolute2.phi` is the chassis angle minus the left
//! knuckle's (the reference's revolute turns from the carrier to the chassis). The model is
//! `examples/models/two_track.json`.

use planar_mech::{Model, Run, Signal};

use crate::cli::ExampleArgs;
use crate::model_files;

/// The model file in `examples/models`.
pub const MODEL_FILE: &str = "two_track.json";
/// The reference file in the reference folder.
pub const REFERENCE: &str = "planarmechanics-2.0.0-alpha/PlanarMechanics.VehicleComponents.Examples.TwoTrackWithDifferentialGear.csv";

/// The reference signals, all written by [`run`].
pub const SIGNALS: [&str; 16] = [
    "body1.phi",
    "body1.r[1]",
    "body1.r[2]",
    "body1.v[2]",
    "body1.w",
    "body2.v[1]",
    "inertia.phi",
    "inertia.w",
    "inertia1.phi",
    "inertia1.w",
    "inertia2.phi",
    "inertia2.w",
    "inertia3.phi",
    "inertia3.w",
    "revolute2.phi",
    "revolute2.w",
];

/// Initial steering angle of the reference, rad (revolute2.phi = −25°): the knuckles' initial
/// position in the model file.
pub const INITIAL_STEER: f64 = 0.43633231299858;

/// The steering pulse of the reference (Modelica `Pulse`: amplitude −2 N·m, width 30 % of a
/// 2 s period, from 1 s) scaled by `gain`, as a sum of steps up to `end` s: the model file's
/// `torqueLeft`, `torqueRight` (gain −½) and `torqueChassis` (gain 1) to 10 s.
pub fn pulse(gain: f64, end: f64) -> Signal {
    let mut terms = vec![];
    let mut start = 1.0;
    while start < end {
        terms.push(Signal::Step {
            height: -2.0 * gain,
            offset: 0.0,
            start_time: start,
        });
        terms.push(Signal::Step {
            height: 2.0 * gain,
            offset: 0.0,
            start_time: start + 0.6,
        });
        start += 2.0;
    }
    Signal::Sum { terms }
}

/// Builds the model from its file (the steering pulse to 10 s).
pub fn model() -> Result<Model, Box<dyn std::error::Error>> {
    Ok(model_files::model(MODEL_FILE)?)
}

/// Runs the model file (10 s; `--quick` 2 s) and writes `two_track.csv` with the reference's
/// column names.
pub fn run(args: &ExampleArgs) -> Result<Run, Box<dyn std::error::Error>> {
    let mut run = model_files::simulate(MODEL_FILE, args.quick.then_some(2.0))?;
    let column = |name: &str| {
        run.channel(name)
            .map(<[f64]>::to_vec)
            .ok_or(format!("no {name}"))
    };
    let (chassis, knuckle) = (column("body1.phi")?, column("knuckle_left.phi")?);
    let (w_chassis, w_knuckle) = (column("body1.w")?, column("knuckle_left.w")?);
    let relative = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(a, b)| a - b).collect();
    run.add_channel("revolute2.phi", "rad", relative(&chassis, &knuckle));
    run.add_channel("revolute2.w", "rad/s", relative(&w_chassis, &w_knuckle));
    let ours = |s: &'static str| match s {
        "body1.r[1]" => "body1.x",
        "body1.r[2]" => "body1.y",
        "body1.v[2]" => "body1.vy",
        "body2.v[1]" => "body2.vx",
        other => other,
    };
    let pairs = SIGNALS.map(|s| (ours(s), s));
    run.write_csv_channels(&args.out.join("two_track.csv"), &pairs)?;
    Ok(run)
}

#[cfg(test)]
mod tests {
    use gearsim::model::ElementSpec;

    use super::*;

    /// The file's steering torques are [`pulse`] to its end time and its knuckles start at
    /// [`INITIAL_STEER`].
    #[test]
    fn the_model_file_holds_the_pulse_and_the_initial_steer() {
        let file = model_files::load(MODEL_FILE).unwrap().model;
        let end = file.simulation.end_time;
        for (name, gain) in [
            ("torqueLeft", -0.5),
            ("torqueRight", -0.5),
            ("torqueChassis", 1.0),
        ] {
            match file.elements.iter().find(|e| e.name() == name) {
                Some(ElementSpec::AppliedTorque(t)) => assert_eq!(t.torque, pulse(gain, end)),
                other => panic!("{name}: {other:?}"),
            }
        }
        for knuckle in ["knuckle_left", "knuckle_right"] {
            let body = file.bodies.iter().find(|b| b.name == knuckle).unwrap();
            assert_eq!(body.initial_position, [INITIAL_STEER], "{knuckle}");
        }
    }
}
