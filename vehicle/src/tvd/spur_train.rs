//! The two-stage spur gear train from the main motor to the differential input.

use super::assembly::Assembly;
use super::error::TvdError;
use super::parameters::SpurTrainParameters;

/// Bodies of the spur train: the motor pinion shaft, the intermediate shaft and the output.
pub(crate) struct SpurTrain {
    pub motor_shaft: String,
    pub output: String,
}

/// Adds the spur train with its output wheel's bearing at `at`; stages `spur1` (z1 → z2) and
/// `spur2` (z3 → z4), the shafts in a line to the left of the output.
pub(crate) fn add(
    asm: &mut Assembly,
    p: &SpurTrainParameters,
    at: [f64; 2],
) -> Result<SpurTrain, TvdError> {
    let g = &p.gears;
    let [z1, z2, z3, z4] = p.teeth;
    let w1 = g.wheel("spur_train.teeth[0]", z1, false, 1.0)?;
    let w2 = g.wheel("spur_train.teeth[1]", z2, false, 1.0)?;
    let w3 = g.wheel("spur_train.teeth[2]", z3, false, 1.0)?;
    let w4 = g.wheel("spur_train.teeth[3]", z4, false, 1.0)?;
    let distance = |a: &gear_core::Wheel, b: &gear_core::Wheel| {
        0.5 * g.module * f64::from(a.parameters.teeth + b.parameters.teeth)
    };
    let (a1, a2) = (distance(&w1, &w2), distance(&w3, &w4));
    let b = g.face_width;
    let (m1, j1) = asm.disc(&w1, b);
    let motor_shaft = asm.body(
        "main_pinion",
        (m1, j1 + p.motor_inertia),
        planar_mech::HOUSING,
        [at[0] - a2 - a1, at[1]],
    );
    let ((m2, j2), (m3, j3)) = (asm.disc(&w2, b), asm.disc(&w3, b));
    let intermediate = asm.body(
        "intermediate",
        (m2 + m3, j2 + j3),
        planar_mech::HOUSING,
        [at[0] - a2, at[1]],
    );
    let output = asm.body("spur_output", asm.disc(&w4, b), planar_mech::HOUSING, at);
    asm.mesh("spur1", (&motor_shaft, w1), (&intermediate, w2))?;
    asm.mesh("spur2", (&intermediate, w3), (&output, w4))?;
    Ok(SpurTrain {
        motor_shaft,
        output,
    })
}
