//! Geometry of one involute spur wheel (transverse section).

use serde::{Deserialize, Serialize};

use crate::error::GearError;
use crate::parameter::{
    require_finite, require_non_negative, require_positive, Dotted, InvalidParameter,
};

/// Whether the teeth point outwards (external wheel) or inwards (ring gear).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Toothing {
    /// Teeth on the outside of the blank (pinion, sun, planet, spur wheel).
    External,
    /// Teeth on the inside of a ring (annulus of an epicyclic set).
    Internal,
}

/// Design parameters of an involute spur wheel, in SI units.
///
/// Profile shift `x` follows ISO 21771: for an internal wheel a positive shift moves the
/// tip circle inwards, `r_a = r − m (h_a* + x)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WheelParameters {
    /// Number of teeth z (≥ 1 for external, ≥ 2 more than any meshing pinion for internal).
    pub teeth: u32,
    /// Normal module m, m.
    pub module: f64,
    /// Normal pressure angle α, rad (20° = 0.349 rad is standard).
    pub pressure_angle: f64,
    /// Face width b, m.
    pub face_width: f64,
    /// Profile shift coefficient x (dimensionless).
    #[serde(default)]
    pub profile_shift: f64,
    /// Addendum coefficient h_a* (dimensionless, standard 1.0).
    #[serde(default = "default_addendum")]
    pub addendum: f64,
    /// Dedendum coefficient h_f* (dimensionless, standard 1.25).
    #[serde(default = "default_dedendum")]
    pub dedendum: f64,
    /// External wheel or internal ring.
    pub toothing: Toothing,
}

fn default_addendum() -> f64 {
    1.0
}

fn default_dedendum() -> f64 {
    1.25
}

impl WheelParameters {
    /// A standard external wheel (x = 0, h_a* = 1, h_f* = 1.25).
    pub fn external(teeth: u32, module: f64, pressure_angle: f64, face_width: f64) -> Self {
        Self {
            teeth,
            module,
            pressure_angle,
            face_width,
            profile_shift: 0.0,
            addendum: default_addendum(),
            dedendum: default_dedendum(),
            toothing: Toothing::External,
        }
    }

    /// A standard internal ring gear (x = 0, h_a* = 1, h_f* = 1.25).
    pub fn internal(teeth: u32, module: f64, pressure_angle: f64, face_width: f64) -> Self {
        Self {
            toothing: Toothing::Internal,
            ..Self::external(teeth, module, pressure_angle, face_width)
        }
    }

    /// Validates the parameters and derives the radii. `name` prefixes field names in errors.
    pub fn build(&self, name: &str) -> Result<Wheel, GearError> {
        let field = |f: &str| format!("{name}.{f}");
        if self.teeth == 0 {
            return Err(InvalidParameter::new(field("teeth"), 0.0, "at least 1").into());
        }
        let module = require_positive(Dotted(name, "module"), self.module)?;
        let alpha = require_positive(Dotted(name, "pressure_angle"), self.pressure_angle)?;
        if alpha >= std::f64::consts::FRAC_PI_2 {
            return Err(
                InvalidParameter::new(field("pressure_angle"), alpha, "below π/2 rad").into(),
            );
        }
        let width = crate::bounds::FACE_WIDTH_TO_MODULE;
        if width.check("", self.face_width / module).is_err() {
            return Err(InvalidParameter::new(
                field("face_width"),
                self.face_width,
                width.requirement,
            )
            .into());
        }
        let x = require_finite(Dotted(name, "profile_shift"), self.profile_shift)?;
        let ha = require_non_negative(Dotted(name, "addendum"), self.addendum)?;
        let hf = require_non_negative(Dotted(name, "dedendum"), self.dedendum)?;
        let z = f64::from(self.teeth);
        let reference_radius = 0.5 * module * z;
        let base_radius = reference_radius * alpha.cos();
        let (tip_radius, root_radius) = match self.toothing {
            Toothing::External => (
                reference_radius + module * (ha + x),
                reference_radius - module * (hf - x),
            ),
            Toothing::Internal => (
                reference_radius - module * (ha + x),
                reference_radius + module * (hf - x),
            ),
        };
        if root_radius.is_nan() || root_radius <= 0.0 {
            return Err(InvalidParameter::new(
                field("teeth"),
                z,
                "large enough for a positive root radius",
            )
            .into());
        }
        if self.toothing == Toothing::Internal && tip_radius <= base_radius {
            return Err(InvalidParameter::new(
                field("addendum"),
                ha,
                "small enough that the ring's tip circle lies outside its base circle",
            )
            .into());
        }
        Ok(Wheel {
            parameters: self.clone(),
            reference_radius,
            base_radius,
            tip_radius,
            root_radius,
            base_pitch: std::f64::consts::PI * module * alpha.cos(),
        })
    }
}

/// A validated wheel with its derived radii (m).
#[derive(Debug, Clone, PartialEq)]
pub struct Wheel {
    /// The design parameters it was built from.
    pub parameters: WheelParameters,
    /// Reference (pitch) radius r = m z / 2, m.
    pub reference_radius: f64,
    /// Base radius r_b = r cos α, m.
    pub base_radius: f64,
    /// Tip radius r_a, m (for a ring: the inner tip circle).
    pub tip_radius: f64,
    /// Root radius r_f, m.
    pub root_radius: f64,
    /// Transverse base pitch p_b = π m cos α = 2π r_b / z, m.
    pub base_pitch: f64,
}

impl Wheel {
    /// Number of teeth as a float.
    pub fn teeth(&self) -> f64 {
        f64::from(self.parameters.teeth)
    }

    /// External or internal toothing.
    pub fn toothing(&self) -> Toothing {
        self.parameters.toothing
    }

    /// Face width b, m.
    pub fn face_width(&self) -> f64 {
        self.parameters.face_width
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn standard_wheel_radii() {
        let w = WheelParameters::external(20, 2e-3, 20f64.to_radians(), 0.02)
            .build("w")
            .unwrap();
        assert_relative_eq!(w.reference_radius, 0.020, epsilon = 1e-15);
        assert_relative_eq!(
            w.base_radius,
            0.020 * 20f64.to_radians().cos(),
            epsilon = 1e-15
        );
        assert_relative_eq!(w.tip_radius, 0.022, epsilon = 1e-15);
        assert_relative_eq!(w.root_radius, 0.0175, epsilon = 1e-15);
        assert_relative_eq!(
            w.base_pitch,
            2.0 * std::f64::consts::PI * w.base_radius / 20.0,
            epsilon = 1e-15
        );
    }

    #[test]
    fn ring_tip_is_inside() {
        let w = WheelParameters::internal(60, 2e-3, 20f64.to_radians(), 0.02)
            .build("ring")
            .unwrap();
        assert_relative_eq!(w.tip_radius, 0.058, epsilon = 1e-15);
        assert_relative_eq!(w.root_radius, 0.0625, epsilon = 1e-15);
    }

    #[test]
    fn bad_inputs_name_field_and_value() {
        let good = WheelParameters::external(20, 2e-3, 0.35, 0.02);
        let e = WheelParameters {
            teeth: 0,
            ..good.clone()
        }
        .build("sun")
        .unwrap_err();
        assert!(e.to_string().contains("sun.teeth"), "{e}");
        let e = WheelParameters {
            module: -1.0,
            ..good.clone()
        }
        .build("sun")
        .unwrap_err();
        assert!(
            e.to_string().contains("sun.module") && e.to_string().contains("-1"),
            "{e}"
        );
        let e = WheelParameters {
            module: 0.0,
            ..good.clone()
        }
        .build("sun")
        .unwrap_err();
        assert!(e.to_string().contains("sun.module"), "{e}");
        let e = WheelParameters {
            face_width: 0.0,
            ..good.clone()
        }
        .build("sun")
        .unwrap_err();
        assert!(e.to_string().contains("sun.face_width"), "{e}");
        let e = WheelParameters {
            pressure_angle: f64::NAN,
            ..good.clone()
        }
        .build("sun")
        .unwrap_err();
        assert!(
            e.to_string().contains("sun.pressure_angle") && e.to_string().contains("NaN"),
            "{e}"
        );
        let e = WheelParameters {
            profile_shift: f64::NAN,
            ..good
        }
        .build("sun")
        .unwrap_err();
        assert!(e.to_string().contains("sun.profile_shift"), "{e}");
    }
}
