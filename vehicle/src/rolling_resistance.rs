//! Rolling resistance of the tyres.

use gear_core::{require_non_negative, require_positive};
use serde::{Deserialize, Serialize};

use crate::error::VehicleError;

/// Rolling resistance F_rr = −c_rr F_N v_long / √(v_long² + v₀²) (N) at each hub, along the
/// rolling direction: c_rr F_N opposing the motion, smoothed below v₀ (m/s) so that it vanishes
/// at standstill instead of switching sign. Defaults c_rr = 0.010, v₀ = 0.1 m/s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RollingResistance {
    /// Rolling-resistance coefficient c_rr.
    pub coefficient: f64,
    /// Smoothing speed v₀, m/s (> 0).
    pub smoothing_speed: f64,
}

impl Default for RollingResistance {
    fn default() -> Self {
        Self {
            coefficient: 0.010,
            smoothing_speed: 0.1,
        }
    }
}

impl RollingResistance {
    /// The longitudinal force (N) at normal load `normal_load` (N) and speed `speed_long` (m/s).
    pub fn force(&self, normal_load: f64, speed_long: f64) -> f64 {
        -self.coefficient * normal_load * speed_long / speed_long.hypot(self.smoothing_speed)
    }

    /// Checks c_rr ≥ 0 and v₀ > 0; fields prefixed with `prefix.`.
    pub fn validate(&self, prefix: &str) -> Result<(), VehicleError> {
        require_non_negative(format_args!("{prefix}.coefficient"), self.coefficient)?;
        require_positive(
            format_args!("{prefix}.smoothing_speed"),
            self.smoothing_speed,
        )?;
        Ok(())
    }
}
