//! Teeth, modules, face widths and inertias of the three units (the parameter file).

use gear_core::{
    require_non_negative, require_positive, InvalidParameter, PairGeometry, WheelParameters,
};
use serde::{Deserialize, Serialize};

use super::error::TvdError;

/// One unit's common gear data.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearData {
    /// Normal module, m.
    pub module: f64,
    /// Pressure angle, rad.
    pub pressure_angle: f64,
    /// Face width of one wheel, m.
    pub face_width: f64,
}

impl GearData {
    /// A validated standard wheel of `teeth` teeth; `width_factor` multiplies the face width
    /// (planets standing for several planet sets).
    pub fn wheel(
        &self,
        field: &str,
        teeth: u32,
        internal: bool,
        width_factor: f64,
    ) -> Result<gear_core::Wheel, TvdError> {
        let p = if internal {
            WheelParameters::internal(
                teeth,
                self.module,
                self.pressure_angle,
                self.face_width * width_factor,
            )
        } else {
            WheelParameters::external(
                teeth,
                self.module,
                self.pressure_angle,
                self.face_width * width_factor,
            )
        };
        p.build(field).map_err(TvdError::gear(field))
    }
}

/// Spur gear train: main-motor pinion z1 → intermediate wheel z2 (stage 1), intermediate
/// pinion z3 → output wheel z4 (stage 2), the output coupled to the Ravigneaux ring.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpurTrainParameters {
    /// Gear data of both stages.
    pub gears: GearData,
    /// Teeth z1, z2, z3, z4.
    pub teeth: [u32; 4],
    /// Main-motor rotor inertia, kg·m² (added to the pinion shaft).
    pub motor_inertia: f64,
}

/// Ravigneaux differential: ring R (input), large sun S_L (left output), small sun S_S (right
/// output), carrier C; long pinion P_L meshes S_L and R, short pinion P_S meshes S_S and P_L.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RavigneauxParameters {
    /// Gear data.
    pub gears: GearData,
    /// Ring teeth z_R.
    pub ring: u32,
    /// Large sun teeth z_SL.
    pub large_sun: u32,
    /// Small sun teeth z_SS.
    pub small_sun: u32,
    /// Long pinion teeth z_PL (must equal (z_R − z_SL)/2).
    pub long_pinion: u32,
    /// Short pinion teeth z_PS.
    pub short_pinion: u32,
    /// Number of planet sets the single modelled set stands for (face width and mass ×).
    pub planet_sets: u32,
    /// Carrier mass, kg, and inertia, kg·m².
    pub carrier: [f64; 2],
}

/// Superimposing gear: two simple planetary sets A and B with the same sun/ring teeth, sharing
/// one ring X; set A: sun = differential motor, carrier → Ravigneaux ring; set B: sun held by
/// the housing, carrier → Ravigneaux carrier.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuperimposingParameters {
    /// Gear data.
    pub gears: GearData,
    /// Sun teeth z_S.
    pub sun: u32,
    /// Ring teeth z_X.
    pub ring: u32,
    /// Planet teeth (must equal (z_X − z_S)/2).
    pub planet: u32,
    /// Number of planet sets per set (face width and mass ×).
    pub planet_sets: u32,
    /// Each carrier's mass, kg, and inertia, kg·m².
    pub carrier: [f64; 2],
    /// Differential-motor rotor inertia, kg·m² (added to sun A).
    pub motor_inertia: f64,
}

/// A rotational coupling between two units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CouplingParameters {
    /// Stiffness, N·m/rad (paper: 1e7).
    pub stiffness: f64,
    /// Damping, N·m·s/rad (paper: 1e5).
    pub damping: f64,
}

/// All parameters of the drive (`vehicle/data/tvd.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TvdParameters {
    /// Spur gear train.
    pub spur_train: SpurTrainParameters,
    /// Ravigneaux differential.
    pub ravigneaux: RavigneauxParameters,
    /// Superimposing gear.
    pub superimposing: SuperimposingParameters,
    /// Couplings between the units.
    pub coupling: CouplingParameters,
    /// Density of the wheels, kg/m³ (steel 7850).
    pub density: f64,
}

impl TvdParameters {
    /// The shipped parameter file `vehicle/data/tvd.json`, validated.
    pub fn shipped() -> Result<Self, TvdError> {
        Self::from_json("vehicle/data/tvd.json", include_str!("../../data/tvd.json"))
    }

    /// Parses and validates parameters; parse errors name the file, line and column.
    pub fn from_json(file: &str, text: &str) -> Result<Self, TvdError> {
        let p: Self = serde_json::from_str(text).map_err(|e| TvdError::Parse {
            file: file.to_string(),
            line: e.line(),
            column: e.column(),
            message: e.to_string(),
        })?;
        p.validate()?;
        Ok(p)
    }

    /// Checks numbers, planet fit, neighbouring planets and the assembly condition.
    pub fn validate(&self) -> Result<(), TvdError> {
        for (unit, g) in [
            ("spur_train", &self.spur_train.gears),
            ("ravigneaux", &self.ravigneaux.gears),
            ("superimposing", &self.superimposing.gears),
        ] {
            require_positive(format_args!("{unit}.gears.module"), g.module)?;
            require_positive(
                format_args!("{unit}.gears.pressure_angle"),
                g.pressure_angle,
            )?;
            require_positive(format_args!("{unit}.gears.face_width"), g.face_width)?;
        }
        require_positive("spur_train.motor_inertia", self.spur_train.motor_inertia)?;
        require_positive(
            "superimposing.motor_inertia",
            self.superimposing.motor_inertia,
        )?;
        require_positive("density", self.density)?;
        for (field, [m, j]) in [
            ("ravigneaux.carrier", self.ravigneaux.carrier),
            ("superimposing.carrier", self.superimposing.carrier),
        ] {
            require_positive(format_args!("{field}[0]"), m)?;
            require_positive(format_args!("{field}[1]"), j)?;
        }
        for (field, v) in [
            ("coupling.stiffness", self.coupling.stiffness),
            ("coupling.damping", self.coupling.damping),
        ] {
            require_non_negative(field, v)?;
        }
        let r = &self.ravigneaux;
        fits(
            "ravigneaux",
            "long_pinion",
            r.large_sun,
            r.long_pinion,
            r.ring,
        )?;
        assembles("ravigneaux", r.planet_sets, r.ring + r.large_sun)?;
        assembles("ravigneaux", r.planet_sets, r.ring + r.small_sun)?;
        let s = &self.superimposing;
        fits("superimposing", "planet", s.sun, s.planet, s.ring)?;
        assembles("superimposing", s.planet_sets, s.ring + s.sun)?;
        // The short pinion must reach both the small sun and the long pinion.
        let (d_sun, d_long, arm) = self.short_pinion_triangle()?;
        if d_sun + d_long <= arm || (d_sun - d_long).abs() >= arm {
            return Err(TvdError::PlanetDoesNotFit {
                unit: "ravigneaux",
                field: "short_pinion",
                detail: format!("centre distances {d_sun:.4} m (small sun) and {d_long:.4} m (long pinion) cannot meet a long pinion at {arm:.4} m"),
            });
        }
        for (unit, field, arm, tip, n) in [
            (
                "ravigneaux",
                "long_pinion",
                0.5 * r.gears.module * f64::from(r.ring - r.long_pinion),
                0.5 * r.gears.module * f64::from(r.long_pinion + 2),
                r.planet_sets,
            ),
            (
                "superimposing",
                "planet",
                0.5 * s.gears.module * f64::from(s.ring - s.planet),
                0.5 * s.gears.module * f64::from(s.planet + 2),
                s.planet_sets,
            ),
        ] {
            let spacing = 2.0 * arm * (std::f64::consts::PI / f64::from(n)).sin();
            if n > 1 && spacing <= 2.0 * tip {
                return Err(TvdError::PlanetDoesNotFit {
                    unit,
                    field,
                    detail: format!("{n} planets at {arm:.4} m are {spacing:.4} m apart, less than the tip diameter {:.4} m", 2.0 * tip),
                });
            }
        }
        Ok(())
    }

    /// Centre distances of the short pinion to the small sun and to the long pinion, and the
    /// long pinion's arm (m).
    pub fn short_pinion_triangle(&self) -> Result<(f64, f64, f64), TvdError> {
        let r = &self.ravigneaux;
        let g = &r.gears;
        let pair = |a: u32, b: u32, field: &str| -> Result<f64, TvdError> {
            Ok(PairGeometry::new(
                g.wheel(field, a, false, 1.0)?,
                g.wheel(field, b, false, 1.0)?,
            )
            .map_err(TvdError::gear(field))?
            .nominal_centre_distance)
        };
        Ok((
            pair(r.small_sun, r.short_pinion, "ravigneaux.short_pinion")?,
            pair(r.short_pinion, r.long_pinion, "ravigneaux.short_pinion")?,
            pair(r.large_sun, r.long_pinion, "ravigneaux.long_pinion")?,
        ))
    }
}

/// A simple set's planet fits when z_P = (z_R − z_S)/2.
fn fits(
    unit: &'static str,
    field: &'static str,
    sun: u32,
    planet: u32,
    ring: u32,
) -> Result<(), TvdError> {
    if ring > sun && 2 * planet + sun == ring {
        Ok(())
    } else {
        Err(TvdError::PlanetDoesNotFit {
            unit,
            field,
            detail: format!(
                "sun {sun} + 2 × planet {planet} = {} teeth, ring has {ring}",
                sun + 2 * planet
            ),
        })
    }
}

/// Equally spaced planets assemble when (z_R + z_S)/n is an integer.
fn assembles(unit: &'static str, planets: u32, teeth_sum: u32) -> Result<(), TvdError> {
    if planets == 0 {
        return Err(InvalidParameter::new(format!("{unit}.planet_sets"), 0.0, "at least 1").into());
    }
    if teeth_sum % planets == 0 {
        Ok(())
    } else {
        Err(TvdError::CannotAssemble {
            unit,
            planets,
            detail: format!("z_ring + z_sun = {teeth_sum} is not divisible by {planets}"),
        })
    }
}
