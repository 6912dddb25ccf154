//! Driveshafts: torsional spring-dampers between the drive outputs and the wheels.

use gear_core::require_non_negative;
use planar_mech::RotationalSpringDamper;
use serde::{Deserialize, Serialize};

use crate::error::VehicleError;

/// A driveshaft's torsion: τ = c (φ_drive − φ_wheel) + d (ω_drive − ω_wheel) drives the wheel
/// (planar_mech [`RotationalSpringDamper`] from the drive output to the wheel).
///
/// The paper (§5.1–5.2) compares its nominal driveshafts with ten times stiffer and more
/// damped ones but gives no values; ours: nominal c = 1e4 N·m/rad, d = 10 N·m·s/rad (a small
/// car's half shaft, first torsion mode about 50 Hz against the default wheel and drive
/// inertias), stiff c = 1e5 N·m/rad, d = 100 N·m·s/rad.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Driveshaft {
    /// Torsional stiffness c, N·m/rad.
    pub stiffness: f64,
    /// Torsional damping d, N·m·s/rad.
    pub damping: f64,
}

impl Driveshaft {
    /// The nominal driveshaft: 1e4 N·m/rad, 10 N·m·s/rad.
    pub const NOMINAL: Self = Self {
        stiffness: 1e4,
        damping: 10.0,
    };

    /// The paper's §5.2 variant: ten times stiffer and more damped, 1e5 N·m/rad, 100 N·m·s/rad.
    pub const STIFF: Self = Self {
        stiffness: 1e5,
        damping: 100.0,
    };

    /// The coupling element `name` from drive output `drive` to wheel `wheel`.
    pub fn element(&self, name: &str, drive: &str, wheel: &str) -> RotationalSpringDamper {
        RotationalSpringDamper::new(name, wheel, drive, self.stiffness, self.damping)
    }

    /// Checks c, d ≥ 0; fields prefixed with `prefix.`.
    pub fn validate(&self, prefix: &str) -> Result<(), VehicleError> {
        require_non_negative(format_args!("{prefix}.stiffness"), self.stiffness)?;
        require_non_negative(format_args!("{prefix}.damping"), self.damping)?;
        Ok(())
    }
}

impl Default for Driveshaft {
    fn default() -> Self {
        Self::NOMINAL
    }
}
