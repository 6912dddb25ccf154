//! Physical bounds of law and wheel parameters: the ranges outside which a value makes the
//! model meaningless or its run degenerate, each with its unit and reason (docs/decisions.md
//! §23). A law's `validate` checks its fields with [`Bound::check`]; the error names the
//! field, the value and the range with its reason.

use crate::parameter::{require, InvalidParameter};

/// A closed range [`min`, `max`] of a parameter with the requirement in words (unit and
/// reason), as the error gives it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    /// Smallest admissible value.
    pub min: f64,
    /// Largest admissible value.
    pub max: f64,
    /// The range, its unit and why, e.g. "in [1e-9, 1e3] m/s: …".
    pub requirement: &'static str,
}

impl Bound {
    /// `value` if it is finite and inside the range, else an error naming `field`.
    pub fn check(
        &self,
        field: impl std::fmt::Display,
        value: f64,
    ) -> Result<f64, InvalidParameter> {
        let inside = value.is_finite() && value >= self.min && value <= self.max;
        require(field, value, inside, self.requirement)
    }
}

/// The velocity scale of a regularised friction law (`reference_speed` of `regularized` and
/// `smoothed`), m/s.
pub const VELOCITY_SCALE: Bound = Bound {
    min: 1e-9,
    max: 1e3,
    requirement: "in [1e-9, 1e3] m/s: below 1 nm/s the regularisation is a step the solver \
                  cannot resolve (a flank at that speed slides less than its roughness in \
                  minutes); above 1 km/s it is no friction at any gear speed",
};

/// The sum velocity below which an empirical friction formula (DIN 3990, Niemann–Winter) is
/// held (`minimum_sum_velocity`, `static_sum_velocity`), m/s.
pub const HOLD_SUM_VELOCITY: Bound = Bound {
    min: 1e-6,
    max: 1e3,
    requirement: "in [1e-6, 1e3] m/s: the formula's μ grows as v_Σ^-0.2 toward zero speed, \
                  15× its value at 0.7 m/s at 1 µm/s and past any lubricated contact's below",
};

/// Mesh stiffness per face width, N/m².
pub const STIFFNESS_PER_WIDTH: Bound = Bound {
    min: f64::MIN_POSITIVE,
    max: 1e13,
    requirement: "> 0 and at most 1e13 N/m²: a mesh without stiffness does not transmit, and \
                  steel teeth have about 2e10 N/m² (no tooth material is 500× stiffer)",
};

/// Mesh damping per face width, N·s/m².
pub const DAMPING_PER_WIDTH: Bound = Bound {
    min: 0.0,
    max: 1e10,
    requirement: "in [0, 1e10] N·s/m²: 500× the paper's 2e7 N·s/m²; beyond it the damping \
                  force alone locks the mesh on time scales below the solver's resolution",
};

/// The face width of a wheel relative to its module, b / m.
pub const FACE_WIDTH_TO_MODULE: Bound = Bound {
    min: 0.1,
    max: 1e3,
    requirement: "between 0.1 and 1000 modules: spur gears have b/m of 6 to 40; a face of a \
                  tenth of a module is no tooth, one of 1000 modules no wheel",
};

/// The least backlash a mesh resolves, m: a smaller total backlash is treated as none (a
/// backlash-free, bilateral mesh). 1 µm is about the flank roughness (0.5 µm) and below the
/// mesh deflection under load (≈ 2.5 µm at 1 kN for the paper's stiffness over 20 mm), and
/// far below the backlash of real drives (tens of µm, DIN 3967); a smaller clearance is
/// crossed in microseconds, and its flank events cost seconds to minutes of run time (the car:
/// 0.1 µm 9 s, 1 nm 12 s, 5e-324 m 42 s, against 1.7 s at 1 µm and 0.03 s without backlash)
/// without changing the transmitted torques.
pub const BACKLASH_RESOLUTION: f64 = 1e-6;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_name_the_field_and_the_reason() {
        assert_eq!(VELOCITY_SCALE.check("v", 1e-3), Ok(1e-3));
        let e = VELOCITY_SCALE.check("reference_speed", 5e-324).unwrap_err();
        let text = e.to_string();
        assert!(text.contains("`reference_speed` = 5e-324"), "{text}");
        assert!(text.contains("m/s") && text.contains("1 nm/s"), "{text}");
        assert!(STIFFNESS_PER_WIDTH.check("k", 0.0).is_err());
        assert!(DAMPING_PER_WIDTH.check("d", 0.0).is_ok());
        assert!(DAMPING_PER_WIDTH.check("d", f64::NAN).is_err());
        assert!(DAMPING_PER_WIDTH.check("d", 2e19).is_err());
    }
}
