//! Generated models whose size grows with a number of meshes, for the scaling bench
//! (`cargo bench -p geardyn-examples --bench scaling`): a chain of N spur meshes and a chain of
//! epicyclic stages of six meshes each. Module 2 mm, 20°, face width 20 mm, the paper's linear
//! mesh (20e6 N/m and 20e3 N·s/m per mm: 4e8 N/m, 4e5 N·s/m), the paper's fixed efficiency
//! (97 %) under the Forward / Stuck / Backward machine, solid steel wheels.

use gear_core::{GearContact, GearError, PairGeometry, WheelParameters};
use gear_elasticity::Linear;
use gear_forcing::NoError;
use gear_friction::FixedEfficiency;
use planar_mech::{
    AppliedTorque, BodySpec, GearMesh, Joint, Model, ModelBuilder, Motion, RotationalSpringDamper,
    Signal,
};

use super::steel_disc;

/// Module, m.
const MODULE: f64 = 2e-3;
/// Face width, m.
const FACE_WIDTH: f64 = 0.02;
/// Speed of the driven first wheel (chain) or sun (stages), rad/s.
const DRIVE_SPEED: f64 = 10.0;
/// Load torque on the last wheel or output, N·m (against its rotation).
const LOAD: f64 = 20.0;

fn wheel(teeth: u32) -> WheelParameters {
    WheelParameters::external(teeth, MODULE, 20f64.to_radians(), FACE_WIDTH)
}

/// A mesh `name` between bodies `a` and `b` with the paper's laws and `backlash` (m, 0 for
/// none).
fn mesh(
    name: &str,
    (a, wa): (&str, WheelParameters),
    (b, wb): (&str, WheelParameters),
    backlash: f64,
) -> Result<GearMesh, GearError> {
    let pair = PairGeometry::new(wa.build(a)?, wb.build(b)?)?;
    let contact = GearContact::new(
        pair,
        Box::new(FixedEfficiency::default()) as Box<dyn gear_core::FrictionLaw>,
        Box::new(Linear::default()) as Box<dyn gear_core::StiffnessLaw>,
        Box::new(NoError) as Box<dyn gear_core::ForcingError>,
    );
    let contact = if backlash > 0.0 {
        contact.with_backlash(backlash)?
    } else {
        contact
    };
    Ok(GearMesh::new(name, a, b, contact))
}

/// A chain of `meshes` spur meshes: `meshes + 1` wheels of alternately 24 and 36 teeth on
/// bearings along a line, the first driven at 10 rad/s, a viscous load of 20 N·m at the
/// start speed on the last (a constant torque would stop the last wheel of a long chain
/// before the drive's torque arrives, and it would stick), every wheel starting at its
/// kinematic speed; `backlash` (m) on every mesh (0 for none).
pub fn chain(meshes: usize, backlash: f64) -> Result<Model, Box<dyn std::error::Error>> {
    let teeth = |i: usize| if i.is_multiple_of(2) { 24 } else { 36 };
    let mut b = ModelBuilder::new();
    let (mut x, mut speed) = (0.0, DRIVE_SPEED);
    for i in 0..=meshes {
        let w = wheel(teeth(i)).build("w")?;
        let (m, j) = steel_disc(w.reference_radius, FACE_WIDTH);
        if i > 0 {
            let pair = PairGeometry::new(wheel(teeth(i - 1)).build("a")?, w)?;
            x += pair.nominal_centre_distance;
            speed *= -f64::from(teeth(i - 1)) / f64::from(teeth(i));
        }
        let body = BodySpec::new(&format!("w{i}"), m, j, "housing", Joint::revolute(x, 0.0));
        b.body(if i == 0 {
            body.driven(Motion::Speed {
                signal: Signal::constant(speed),
            })
        } else {
            body.moving(&[speed])
        });
    }
    for i in 0..meshes {
        let (a, c) = (format!("w{i}"), format!("w{}", i + 1));
        let m = mesh(
            &format!("m{i}"),
            (&a, wheel(teeth(i))),
            (&c, wheel(teeth(i + 1))),
            backlash,
        )?;
        b.element(m);
    }
    b.element(RotationalSpringDamper::new(
        "load",
        "housing",
        &format!("w{meshes}"),
        0.0,
        LOAD / speed.abs(),
    ));
    Ok(b.build()?)
}

/// Sun, planet and ring teeth of a stage.
const STAGE_TEETH: (u32, u32, u32) = (24, 18, 60);

/// A chain of `stages` epicyclic stages (sun, three planets on a carrier, a fixed ring: six
/// meshes each). Even stages reduce (sun in, carrier out), odd ones step up again (carrier
/// in, sun out), so speeds and torques stay alike along the chain; each output drives the
/// next input through a shaft (1e7 N·m/rad, 1e5 N·m·s/rad). The first input is driven at
/// 10 rad/s, the last output carries 20 N·m.
pub fn epicyclic_stages(stages: usize) -> Result<Model, Box<dyn std::error::Error>> {
    let (z_s, z_p, z_r) = STAGE_TEETH;
    let ring = WheelParameters::internal(z_r, MODULE, 20f64.to_radians(), FACE_WIDTH);
    let arm =
        PairGeometry::new(wheel(z_s).build("s")?, wheel(z_p).build("p")?)?.nominal_centre_distance;
    let (m_s, j_s) = steel_disc(wheel(z_s).build("s")?.reference_radius, FACE_WIDTH);
    let (m_p, j_p) = steel_disc(wheel(z_p).build("p")?.reference_radius, FACE_WIDTH);
    let carrier_ratio = f64::from(z_s) / f64::from(z_s + z_r);
    let mut b = ModelBuilder::new();
    let mut output = String::new();
    let mut input_speed = DRIVE_SPEED;
    for k in 0..stages {
        let (sun, carrier, ring_name) = (
            format!("s{k}.sun"),
            format!("s{k}.carrier"),
            format!("s{k}.ring"),
        );
        let (w_s, w_c) = if k % 2 == 0 {
            (input_speed, input_speed * carrier_ratio)
        } else {
            (input_speed / carrier_ratio, input_speed)
        };
        let sun_body = BodySpec::new(&sun, m_s, j_s, "housing", Joint::revolute(0.0, 0.0));
        b.body(if k == 0 {
            sun_body.driven(Motion::Speed {
                signal: Signal::constant(w_s),
            })
        } else {
            sun_body.moving(&[w_s])
        });
        b.body(
            BodySpec::new(&carrier, 0.5, 5e-4, "housing", Joint::revolute(0.0, 0.0)).moving(&[w_c]),
        );
        b.body(
            BodySpec::new(&ring_name, 1.0, 4e-3, "housing", Joint::revolute(0.0, 0.0)).driven(
                Motion::Speed {
                    signal: Signal::constant(0.0),
                },
            ),
        );
        // Planet speed relative to the carrier: −z_s/z_p (ω_s − ω_c).
        let w_p = -(f64::from(z_s) / f64::from(z_p)) * (w_s - w_c);
        for p in 0..3 {
            let planet = format!("s{k}.planet{p}");
            let angle = f64::from(p) * 2.0 * std::f64::consts::PI / 3.0;
            let joint = Joint::revolute(arm * angle.cos(), arm * angle.sin());
            b.body(BodySpec::new(&planet, m_p, j_p, &carrier, joint).moving(&[w_p]));
            b.element(mesh(
                &format!("s{k}.sun_planet{p}"),
                (&sun, wheel(z_s)),
                (&planet, wheel(z_p)),
                0.0,
            )?);
            b.element(mesh(
                &format!("s{k}.planet{p}_ring"),
                (&planet, wheel(z_p)),
                (&ring_name, ring.clone()),
                0.0,
            )?);
        }
        let input = if k % 2 == 0 { &sun } else { &carrier };
        if k > 0 {
            b.element(RotationalSpringDamper::new(
                &format!("shaft{k}"),
                &output,
                input,
                1e7,
                1e5,
            ));
        }
        output = if k % 2 == 0 { carrier } else { sun };
        input_speed = if k % 2 == 0 { w_c } else { w_s };
    }
    b.element(AppliedTorque::new(
        "load",
        &output,
        Signal::constant(-LOAD * input_speed.signum()),
    ));
    Ok(b.build()?)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The generated models have the sizes they promise: N meshes and N + 1 wheels for the
    /// chain, six meshes, five wheels and a carrier per stage.
    #[test]
    fn generated_models_have_their_sizes() {
        let c = chain(10, 0.0).unwrap();
        assert_eq!(c.dof_count(), 11);
        assert_eq!(c.elements().len(), 11);
        let s = epicyclic_stages(3).unwrap();
        assert_eq!(s.dof_count(), 3 * 6);
        assert_eq!(s.elements().len(), 3 * 6 + 2 + 1);
    }
}
