//! The torque vectoring drive of van der Linden & Tobolář (2015, §3): a two-stage spur gear
//! train, a Ravigneaux differential and a superimposing gear — ten gear contacts — joined by
//! rotational couplings, built from planar-mech bodies, bearings and gear meshes (never from
//! ideal ratios). docs/tvd.md derives the kinematics and torques; the parameters are in
//! `vehicle/data/tvd.json`, the paper's Table 1 configurations in `vehicle/data/*.json`.
//!
//! Ideal relations (lossless, rigid; [`ideal`]), with a = z_R/z_SL and k = z_X/z_S of the
//! superimposing sets: the differential ring turns at the mean wheel speed, the differential
//! motor stands still when the wheels turn equally, and ΔT = T_left − T_right = −k_TV T_motor
//! with k_TV = (1 + k)/(1 + a) (2.85 with the shipped parameters).

mod assembly;
mod car;
mod configuration;
mod error;
pub mod ideal;
pub mod paper_maneuver;
mod parameters;
mod ravigneaux;
mod spur_train;
mod superimposing;

pub use car::{TvdCarRun, DIFF_MOTOR, MAIN_MOTOR};
pub use configuration::{table1, MeshConfiguration, MeshLaws, TvdUnit};
pub use error::TvdError;
pub use parameters::{
    CouplingParameters, GearData, RavigneauxParameters, SpurTrainParameters,
    SuperimposingParameters, TvdParameters,
};

use gear_core::InvalidParameter;
use planar_mech::ModelBuilder;

// The shipped data files name friction and stiffness laws: keep their crates linked wherever
// the drive is used (an unreferenced crate's registrations are dropped by the linker).
use gear_elasticity as _;
use gear_friction as _;

use assembly::Assembly;

/// Where the drive connects to the rest of the model (full body names) and its meshes.
#[derive(Debug, Clone, PartialEq)]
pub struct TvdPorts {
    /// The main motor's rotor shaft (the spur-train pinion).
    pub main_motor_shaft: String,
    /// The differential motor's rotor shaft (sun of superimposing set A).
    pub diff_motor_shaft: String,
    /// Left output: the large sun.
    pub left_output: String,
    /// Right output: the small sun.
    pub right_output: String,
    /// The ten gear meshes.
    pub meshes: Vec<String>,
}

/// Adds the drive to `builder` under the name prefix `prefix` (e.g. `tvd`): the spur train at
/// x = −0.3 m, the differential at the origin and the superimposing gear at x = +0.3 m (the
/// units are coupled rotationally only, so their places in the plane do not matter).
pub fn add_tvd(
    builder: &mut ModelBuilder,
    parameters: &TvdParameters,
    config: &MeshConfiguration,
    prefix: &str,
) -> Result<TvdPorts, TvdError> {
    parameters.validate()?;
    if !(config.backlash.is_finite() && config.backlash >= 0.0) {
        return Err(InvalidParameter::new("backlash", config.backlash, "finite and >= 0").into());
    }
    let mut asm = Assembly {
        builder,
        config,
        density: parameters.density,
        prefix,
        meshes: vec![],
        unit: TvdUnit::SpurTrain,
    };
    let spur = spur_train::add(&mut asm, &parameters.spur_train, [-0.3, 0.0])?;
    asm.unit = TvdUnit::Ravigneaux;
    let diff = ravigneaux::add(&mut asm, parameters, [0.0, 0.0])?;
    asm.unit = TvdUnit::Superimposing;
    let sup = superimposing::add(&mut asm, &parameters.superimposing, [0.3, 0.0])?;
    for (field, name) in config
        .forcing
        .keys()
        .map(|k| ("forcing", k))
        .chain(config.meshes.keys().map(|k| ("meshes", k)))
    {
        if !asm.meshes.contains(name) {
            return Err(TvdError::UnknownMesh {
                field: format!("{field}.{name}"),
                name: name.clone(),
                known: asm.meshes.clone(),
            });
        }
    }
    let c = parameters.coupling;
    asm.coupling(
        "coupling_input",
        &spur.output,
        &diff.ring,
        c.stiffness,
        c.damping,
    );
    asm.coupling(
        "coupling_ring",
        &sup.carrier_a,
        &diff.ring,
        c.stiffness,
        c.damping,
    );
    asm.coupling(
        "coupling_carrier",
        &sup.carrier_b,
        &diff.carrier,
        c.stiffness,
        c.damping,
    );
    Ok(TvdPorts {
        main_motor_shaft: spur.motor_shaft,
        diff_motor_shaft: sup.motor_shaft,
        left_output: diff.large_sun,
        right_output: diff.small_sun,
        meshes: asm.meshes,
    })
}
