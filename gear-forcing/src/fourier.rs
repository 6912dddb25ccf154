//! Fourier series in one wheel's angle, of rotation or mesh order.

use gear_core::catalogue::ForcingErrorEntry;
use gear_core::{
    require_finite, ForcingError, ForcingValue, GearError, InvalidParameter, PairConstants,
    WheelSide,
};
use serde::{Deserialize, Serialize};

/// The fundamental order of a [`Fourier`] series.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Order {
    /// Harmonics of the wheel's rotation: n = 1 (run-out, eccentricity, pitch errors).
    Rotation,
    /// Harmonics of the tooth mesh: n = z_w, the wheel's number of teeth (profile errors).
    #[default]
    Mesh,
}

/// A Fourier series in the chosen wheel's angle φ_w relative to the centre line (rad):
///
/// Δ_AB,0 = Σ_{k=1..N} a_k sin(k n φ_w + p_k),  ∂Δ_AB,0/∂φ_w = Σ_{k=1..N} a_k k n cos(k n φ_w + p_k)
///
/// with n = 1 for [`Order::Rotation`] and n = z_w (teeth of the chosen wheel, from
/// `PairConstants::teeth_a` / `teeth_b`) for [`Order::Mesh`]; amplitudes a_k in m, phases p_k
/// in rad. The derivative with respect to the other wheel is zero.
///
/// Source: the usual harmonic form of a periodic static transmission error, in mesh orders
/// (profile errors) and rotation orders (run-out, eccentricity); the amplitudes are inputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fourier {
    /// The wheel whose angle the series follows.
    pub wheel: WheelSide,
    /// Fundamental order: once per revolution or once per tooth.
    pub order: Order,
    /// Amplitudes a_1 … a_N, m.
    pub amplitudes: Vec<f64>,
    /// Phases p_1 … p_N, rad (as many as amplitudes).
    pub phases: Vec<f64>,
}

impl Fourier {
    /// Validated series; `amplitudes` (m) and `phases` (rad) must have the same length.
    pub fn new(
        wheel: WheelSide,
        order: Order,
        amplitudes: Vec<f64>,
        phases: Vec<f64>,
    ) -> Result<Self, GearError> {
        let law = Self {
            wheel,
            order,
            amplitudes,
            phases,
        };
        law.validate()?;
        Ok(law)
    }

    /// The fundamental multiplier n: 1 or the chosen wheel's teeth.
    fn fundamental(&self, pair: &PairConstants) -> f64 {
        match self.order {
            Order::Rotation => 1.0,
            Order::Mesh => self.wheel.teeth(pair),
        }
    }
}

impl Default for Fourier {
    /// Mesh order of wheel A: 1 µm first and 0.3 µm second harmonic.
    fn default() -> Self {
        Self {
            wheel: WheelSide::A,
            order: Order::Mesh,
            amplitudes: vec![1e-6, 0.3e-6],
            phases: vec![0.0, 0.0],
        }
    }
}

#[typetag::serde(name = "fourier")]
impl ForcingError for Fourier {
    fn evaluate(&self, angle_a: f64, angle_b: f64, pair: &PairConstants) -> ForcingValue {
        let n = self.fundamental(pair);
        let phi = self.wheel.pick(angle_a, angle_b);
        let (mut distance, mut derivative) = (0.0, 0.0);
        for (k, (a, p)) in self.amplitudes.iter().zip(&self.phases).enumerate() {
            let kn = (k + 1) as f64 * n;
            let (sin, cos) = (kn * phi + p).sin_cos();
            distance += a * sin;
            derivative += a * kn * cos;
        }
        ForcingValue::following(self.wheel, distance, derivative)
    }

    fn validate(&self) -> Result<(), GearError> {
        let (na, np) = (self.amplitudes.len(), self.phases.len());
        if na != np {
            return Err(InvalidParameter::new(
                format!("phases.len() [amplitudes.len() = {na}]"),
                np as f64,
                "equal to amplitudes.len()",
            )
            .into());
        }
        for (k, a) in self.amplitudes.iter().enumerate() {
            require_finite(format_args!("amplitudes[{k}]"), *a)?;
        }
        for (k, p) in self.phases.iter().enumerate() {
            require_finite(format_args!("phases[{k}]"), *p)?;
        }
        Ok(())
    }
}

gear_core::inventory::submit! {
    ForcingErrorEntry {
        name: "fourier",
        summary: "Fourier series Σ a_k sin(k n φ_w + p_k), rotation (n = 1) or mesh (n = z_w) order",
        default: || Box::new(Fourier::default()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{central_difference, pair};
    use approx::assert_relative_eq;
    use std::f64::consts::{FRAC_PI_2, TAU};

    #[test]
    fn single_harmonic_values() {
        let p = pair();
        let law = Fourier::new(WheelSide::A, Order::Rotation, vec![2e-6], vec![0.5]).unwrap();
        let v = law.evaluate(FRAC_PI_2 - 0.5, 1.0, &p);
        assert_relative_eq!(v.distance, 2e-6, max_relative = 1e-14);
        // Mesh order of wheel B (40 teeth): the maximum repeats every tooth.
        let law = Fourier::new(WheelSide::B, Order::Mesh, vec![2e-6], vec![0.0]).unwrap();
        let tooth = TAU / 40.0;
        for j in [0.0, 1.0, 17.0] {
            let v = law.evaluate(0.3, (0.25 + j) * tooth, &p);
            assert_relative_eq!(v.distance, 2e-6, max_relative = 1e-12);
            assert_eq!(v.d_angle_a, 0.0);
            assert!(v.d_angle_b.abs() < 1e-15);
        }
    }

    #[test]
    fn sum_of_harmonics() {
        let p = pair();
        let law = Fourier::new(
            WheelSide::A,
            Order::Mesh,
            vec![1e-6, -0.5e-6, 0.2e-6],
            vec![0.1, 2.0, -1.0],
        )
        .unwrap();
        let phi: f64 = 0.37;
        let expect = 1e-6 * (20.0 * phi + 0.1).sin() - 0.5e-6 * (40.0 * phi + 2.0).sin()
            + 0.2e-6 * (60.0 * phi - 1.0).sin();
        assert_relative_eq!(
            law.evaluate(phi, 0.0, &p).distance,
            expect,
            max_relative = 1e-13
        );
    }

    #[test]
    fn derivative_matches_finite_difference() {
        for (wheel, order) in [(WheelSide::A, Order::Mesh), (WheelSide::B, Order::Rotation)] {
            let law = Fourier::new(wheel, order, vec![1e-6, 0.4e-6], vec![0.3, -0.8]).unwrap();
            for (a, b) in [(0.0, 0.0), (0.41, -1.7), (-3.0, 5.5)] {
                let v = law.evaluate(a, b, &pair());
                let (da, db) = central_difference(&law, a, b, 1e-7);
                assert_relative_eq!(v.d_angle_a, da, epsilon = 1e-11);
                assert_relative_eq!(v.d_angle_b, db, epsilon = 1e-11);
            }
        }
    }

    #[test]
    fn periodic_in_one_revolution() {
        let p = pair();
        let law = Fourier::default();
        for x in [0.0, 0.9, -4.0] {
            let (v0, v1) = (law.evaluate(x, 0.0, &p), law.evaluate(x + TAU, 0.0, &p));
            assert_relative_eq!(v0.distance, v1.distance, epsilon = 1e-17);
            assert_relative_eq!(v0.d_angle_a, v1.d_angle_a, epsilon = 1e-15);
        }
    }

    #[test]
    fn invalid_values_are_named() {
        let e = Fourier::new(
            WheelSide::A,
            Order::Mesh,
            vec![1e-6, 2e-6, 3e-6],
            vec![0.0, 0.0],
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("phases") && e.contains("amplitudes") && e.contains('3') && e.contains('2'),
            "{e}"
        );
        let e = Fourier::new(
            WheelSide::A,
            Order::Mesh,
            vec![1e-6, f64::NAN],
            vec![0.0, 0.0],
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("amplitudes[1]") && e.contains("NaN"), "{e}");
        let e = Fourier::new(
            WheelSide::A,
            Order::Rotation,
            vec![1e-6],
            vec![f64::INFINITY],
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("phases[0]") && e.contains("inf"), "{e}");
    }

    #[test]
    fn empty_series_is_zero() {
        let law = Fourier::new(WheelSide::A, Order::Mesh, vec![], vec![]).unwrap();
        assert_eq!(law.evaluate(1.0, 2.0, &pair()), ForcingValue::default());
    }
}
