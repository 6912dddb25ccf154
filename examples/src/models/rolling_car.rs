//! The paper's full car with the Table 1 *DIN 3990 with backlash* laws under the
//! Forward / Stuck / Backward machine, rolling at 5 m/s into the paper's maneuver: the full
//! model of the RHS bench and of the Jacobian tests.

use planar_mech::Model;
use vehicle::tvd::{table1, TvdCarRun, TvdParameters};

/// Initial speed of the car, m/s.
pub const INITIAL_SPEED: f64 = 5.0;

/// The car with the shipped TVD parameters.
pub fn din3990_state_machine_car() -> Result<Model, Box<dyn std::error::Error>> {
    let (_, din) = table1()?
        .into_iter()
        .find(|(stem, _)| *stem == "din3990_backlash")
        .ok_or("Table 1 has no din3990_backlash configuration")?;
    let run = TvdCarRun {
        initial_speed: INITIAL_SPEED,
        ..TvdCarRun::paper_maneuver(din)
    };
    Ok(run.model(&TvdParameters::shipped()?)?.0)
}
