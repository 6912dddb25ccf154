//! Shared test models.
#![allow(dead_code)]

use gear_core::{GearContact, PairGeometry, WheelParameters};
use gear_elasticity::Linear;
use gear_forcing::NoError;
use gear_friction::NoFriction;
use planar_mech::{
    AppliedTorque, BearingFriction, BodySpec, GearMesh, Joint, Model, ModelBuilder, Signal, HOUSING,
};

pub const MODULE: f64 = 2e-3;
pub const FACE_WIDTH: f64 = 0.02;

pub fn alpha() -> f64 {
    20f64.to_radians()
}

pub fn pair(z_a: u32, z_b: u32, internal: bool) -> PairGeometry {
    let a = WheelParameters::external(z_a, MODULE, alpha(), FACE_WIDTH)
        .build("a")
        .unwrap();
    let b = if internal {
        WheelParameters::internal(z_b, MODULE, alpha(), FACE_WIDTH)
    } else {
        WheelParameters::external(z_b, MODULE, alpha(), FACE_WIDTH)
    }
    .build("b")
    .unwrap();
    PairGeometry::new(a, b).unwrap()
}

/// A lossless contact with linear stiffness k (N/m) and damping d (N·s/m).
pub fn contact(pair: PairGeometry, k: f64, d: f64) -> GearContact<NoFriction, Linear, NoError> {
    let law = Linear::new(k / FACE_WIDTH, d / FACE_WIDTH).unwrap();
    GearContact::new(pair, Box::new(NoFriction), Box::new(law), Box::new(NoError))
}

/// A contact with friction law `law` and linear stiffness k (N/m) and damping d (N·s/m).
pub fn lossy_contact(
    pair: PairGeometry,
    law: Box<dyn gear_core::FrictionLaw>,
    k: f64,
    d: f64,
) -> GearContact {
    let stiffness: Box<dyn gear_core::StiffnessLaw> =
        Box::new(Linear::new(k / FACE_WIDTH, d / FACE_WIDTH).unwrap());
    let forcing: Box<dyn gear_core::ForcingError> = Box::new(NoError);
    GearContact::new(pair, law, stiffness, forcing)
}

/// Wheel A on a bearing at the origin, wheel B on a bearing at (a, 0).
pub fn spur_bodies(a: f64, j_a: f64, j_b: f64) -> [BodySpec; 2] {
    [
        BodySpec::new("a", 0.5, j_a, HOUSING, Joint::revolute(0.0, 0.0)),
        BodySpec::new("b", 1.0, j_b, HOUSING, Joint::revolute(a, 0.0)),
    ]
}

pub fn mesh(c: GearContact<NoFriction, Linear, NoError>) -> GearMesh<NoFriction, Linear, NoError> {
    GearMesh::new("mesh", "a", "b", c)
}

/// The stick-slip flywheel: inertia, kg·m².
pub const FLYWHEEL_J: f64 = 0.01;
/// Its bearing's sliding friction torque, N·m (a one-row table: constant), and the static
/// peak factor.
pub const FLYWHEEL_FRICTION: f64 = 1.0;
pub const FLYWHEEL_PEAK: f64 = 1.5;
/// Its drive: a sine of this amplitude (N·m) at 1 Hz, plus a 0.5 N·m step at this time (s).
pub const FLYWHEEL_AMPLITUDE: f64 = 2.0;
pub const FLYWHEEL_STEP_TIME: f64 = 0.6;

/// A flywheel whose bearing friction sticks and slips (a lock while stuck) under a sine
/// torque with a step (a breakpoint); the torque `drive.tau` is the model's input.
pub fn stick_slip_flywheel() -> Model {
    stick_slip_flywheel_builder().build().unwrap()
}

/// The builder of [`stick_slip_flywheel`], to add elements to.
pub fn stick_slip_flywheel_builder() -> ModelBuilder {
    let drive = Signal::Sum {
        terms: vec![
            Signal::Sine {
                amplitude: FLYWHEEL_AMPLITUDE,
                frequency: 1.0,
                phase: 0.0,
                offset: 0.0,
                start_time: 0.0,
            },
            Signal::Step {
                height: 0.5,
                offset: 0.0,
                start_time: FLYWHEEL_STEP_TIME,
            },
        ],
    };
    let mut m = ModelBuilder::new();
    m.body(BodySpec::new(
        "flywheel",
        1.0,
        FLYWHEEL_J,
        HOUSING,
        Joint::revolute(0.0, 0.0),
    ))
    .element(BearingFriction::new(
        "bearing",
        "flywheel",
        "housing",
        vec![[0.0, FLYWHEEL_FRICTION]],
        FLYWHEEL_PEAK,
    ))
    .element(AppliedTorque::new("drive", "flywheel", drive));
    m
}
