//! Tabulated forcing error over one revolution of a wheel, periodic.

use std::f64::consts::TAU;

use gear_core::catalogue::ForcingErrorEntry;
use gear_core::{
    require, require_finite, ForcingError, ForcingValue, GearError, InvalidParameter,
    PairConstants, WheelSide,
};
use serde::{Deserialize, Serialize};

/// How a [`Table`] interpolates between its points.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Interpolation {
    /// Straight lines between the points (continuous, kinks at the points).
    Linear,
    /// Periodic cubic Hermite with Catmull-Rom tangents (continuous first derivative).
    #[default]
    Cubic,
}

/// A forcing error tabulated over one revolution of the chosen wheel, repeated periodically:
///
/// Δ_AB,0 = f(φ_w mod 2π),  ∂Δ_AB,0/∂φ_w = f′(φ_w mod 2π)
///
/// with φ_w the wheel's angle relative to the centre line (rad) and f the interpolant of the
/// points (φ_i rad, Δ_i m), φ_i strictly increasing in [0, 2π); the last segment joins the
/// last point to the first one at φ_0 + 2π. On the segment [φ_i, φ_i+1] of length h, with
/// t = (φ_w − φ_i)/h:
///
/// - linear: f = Δ_i + t (Δ_i+1 − Δ_i);
/// - cubic (Hermite, Catmull-Rom tangents m_i = (Δ_i+1 − Δ_i−1)/(φ_i+1 − φ_i−1), indices
///   wrapping around the revolution): f = h₀₀(t) Δ_i + h₁₀(t) h m_i + h₀₁(t) Δ_i+1 +
///   h₁₁(t) h m_i+1, with h₀₀ = 2t³ − 3t² + 1, h₁₀ = t³ − 2t² + t, h₀₁ = −2t³ + 3t²,
///   h₁₁ = t³ − t².
///
/// The derivative is that of the interpolant (exact); with respect to the other wheel it is
/// zero. Source: a measured or computed single-flank transmission error; interpolation after
/// Catmull & Rom (1974).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table {
    /// The wheel whose angle the table follows.
    pub wheel: WheelSide,
    /// Points (φ_i rad, Δ_i m) over one revolution, angles strictly increasing in [0, 2π).
    pub points: Vec<[f64; 2]>,
    /// Interpolation between the points.
    pub interpolation: Interpolation,
}

impl Table {
    /// Validated table of (angle rad, Δ₀ m) points over one revolution of `wheel`.
    pub fn new(
        wheel: WheelSide,
        points: Vec<[f64; 2]>,
        interpolation: Interpolation,
    ) -> Result<Self, GearError> {
        let law = Self {
            wheel,
            points,
            interpolation,
        };
        law.validate()?;
        Ok(law)
    }

    /// Point `j` of the periodic continuation: (φ_(j mod n) + 2π ⌊j/n⌋, Δ_(j mod n)).
    /// Requires at least one point.
    fn node(&self, j: isize) -> (f64, f64) {
        let n = self.points.len() as isize;
        let p = self.points[j.rem_euclid(n) as usize];
        (p[0] + TAU * j.div_euclid(n) as f64, p[1])
    }

    /// Catmull-Rom tangent at point `j`.
    fn tangent(&self, j: isize) -> f64 {
        let (x0, y0) = self.node(j - 1);
        let (x1, y1) = self.node(j + 1);
        (y1 - y0) / (x1 - x0)
    }

    /// Interpolated value and derivative at wheel angle `phi` (rad, any value).
    fn interpolate(&self, phi: f64) -> (f64, f64) {
        if self.points.is_empty() {
            return (0.0, 0.0);
        }
        let mut phi = phi.rem_euclid(TAU);
        if phi >= TAU {
            phi = 0.0; // rem_euclid rounds tiny negative angles up to 2π
        }
        // The segment starts at the last point not after phi, or wraps from the last point.
        let count = self.points.partition_point(|p| p[0] <= phi);
        let i = if count == 0 {
            phi += TAU;
            self.points.len() as isize - 1
        } else {
            count as isize - 1
        };
        let (x0, y0) = self.node(i);
        let (x1, y1) = self.node(i + 1);
        let h = x1 - x0;
        let t = (phi - x0) / h;
        match self.interpolation {
            Interpolation::Linear => (y0 + t * (y1 - y0), (y1 - y0) / h),
            Interpolation::Cubic => {
                let (m0, m1) = (self.tangent(i), self.tangent(i + 1));
                let (t2, t3) = (t * t, t * t * t);
                let value = (2.0 * t3 - 3.0 * t2 + 1.0) * y0
                    + (t3 - 2.0 * t2 + t) * h * m0
                    + (-2.0 * t3 + 3.0 * t2) * y1
                    + (t3 - t2) * h * m1;
                let slope = (6.0 * t2 - 6.0 * t) * (y0 - y1) / h
                    + (3.0 * t2 - 4.0 * t + 1.0) * m0
                    + (3.0 * t2 - 2.0 * t) * m1;
                (value, slope)
            }
        }
    }
}

impl Default for Table {
    /// A cubic once-per-revolution wave of 5 µm on wheel A, from four points.
    fn default() -> Self {
        Self {
            wheel: WheelSide::A,
            points: vec![
                [0.0, 0.0],
                [0.25 * TAU, 5e-6],
                [0.5 * TAU, 0.0],
                [0.75 * TAU, -5e-6],
            ],
            interpolation: Interpolation::Cubic,
        }
    }
}

#[typetag::serde(name = "table")]
impl ForcingError for Table {
    fn evaluate(&self, angle_a: f64, angle_b: f64, _pair: &PairConstants) -> ForcingValue {
        let (distance, derivative) = self.interpolate(self.wheel.pick(angle_a, angle_b));
        ForcingValue::following(self.wheel, distance, derivative)
    }

    fn validate(&self) -> Result<(), GearError> {
        if self.points.len() < 2 {
            return Err(
                InvalidParameter::new("points.len()", self.points.len() as f64, ">= 2").into(),
            );
        }
        for (i, [angle, distance]) in self.points.iter().enumerate() {
            let field = format_args!("points[{i}][0]");
            let in_turn = (0.0..TAU).contains(angle);
            require(field, *angle, in_turn, "an angle in [0, 2π) rad")?;
            require(
                field,
                *angle,
                i == 0 || *angle > self.points[i - 1][0],
                "greater than the previous angle (strictly increasing)",
            )?;
            require_finite(format_args!("points[{i}][1]"), *distance)?;
        }
        Ok(())
    }
}

gear_core::inventory::submit! {
    ForcingErrorEntry {
        name: "table",
        summary: "periodic table Δ_AB,0(φ_w) over one revolution, linear or cubic (C¹) interpolation",
        default: || Box::new(Table::default()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{central_difference, pair};
    use approx::assert_relative_eq;

    /// Irregular spacing, a wrap segment from 5.5 rad to 0.3 + 2π rad.
    fn points() -> Vec<[f64; 2]> {
        vec![
            [0.3, 1e-6],
            [1.0, 4e-6],
            [2.5, -2e-6],
            [4.0, 0.5e-6],
            [5.5, -1e-6],
        ]
    }

    fn table(wheel: WheelSide, interpolation: Interpolation) -> Table {
        Table::new(wheel, points(), interpolation).unwrap()
    }

    #[test]
    fn passes_through_the_points() {
        for interpolation in [Interpolation::Linear, Interpolation::Cubic] {
            let law = table(WheelSide::A, interpolation);
            for [x, y] in points() {
                let v = law.evaluate(x, 0.0, &pair()).distance;
                assert_relative_eq!(v, y, epsilon = 1e-20);
            }
        }
    }

    #[test]
    fn linear_values_and_slopes() {
        let law = table(WheelSide::B, Interpolation::Linear);
        let v = law.evaluate(9.0, 1.75, &pair());
        assert_relative_eq!(v.distance, 1e-6, epsilon = 1e-20);
        assert_relative_eq!(v.d_angle_b, -6e-6 / 1.5, max_relative = 1e-12);
        assert_eq!(v.d_angle_a, 0.0);
        // Wrap segment from (5.5, −1e-6) to (0.3 + 2π, 1e-6).
        let h = 0.3 + TAU - 5.5;
        for phi in [5.9, 0.1, 0.1 - TAU, 5.9 + 3.0 * TAU] {
            let r = phi.rem_euclid(TAU);
            let x = if r < 0.3 { r + TAU } else { r };
            let expect = -1e-6 + 2e-6 * (x - 5.5) / h;
            let v = law.evaluate(0.0, phi, &pair());
            assert_relative_eq!(v.distance, expect, epsilon = 1e-18);
            assert_relative_eq!(v.d_angle_b, 2e-6 / h, max_relative = 1e-12);
        }
    }

    #[test]
    fn derivative_matches_finite_difference() {
        for interpolation in [Interpolation::Linear, Interpolation::Cubic] {
            for wheel in [WheelSide::A, WheelSide::B] {
                let law = table(wheel, interpolation);
                // Away from the points (the linear table has kinks there).
                for x in [0.1, 0.6, 2.0, 3.3, 5.0, 6.0, -1.0, 13.0] {
                    let v = law.evaluate(x, x, &pair());
                    let (da, db) = central_difference(&law, x, x, 1e-6);
                    assert_relative_eq!(v.d_angle_a, da, epsilon = 1e-14);
                    assert_relative_eq!(v.d_angle_b, db, epsilon = 1e-14);
                }
            }
        }
    }

    #[test]
    fn cubic_slope_is_continuous_at_the_points() {
        let law = table(WheelSide::A, Interpolation::Cubic);
        for (j, [x, _]) in points().into_iter().enumerate() {
            let left = law.evaluate(x - 1e-10, 0.0, &pair());
            let right = law.evaluate(x + 1e-10, 0.0, &pair());
            assert_relative_eq!(left.distance, right.distance, epsilon = 1e-15);
            assert_relative_eq!(left.d_angle_a, right.d_angle_a, epsilon = 1e-14);
            // At the points the slope is the Catmull-Rom tangent.
            let slope = law.evaluate(x, 0.0, &pair()).d_angle_a;
            assert_relative_eq!(slope, law.tangent(j as isize), epsilon = 1e-18);
            let (da, _) = central_difference(&law, x, 0.0, 1e-8);
            assert_relative_eq!(slope, da, epsilon = 1e-12);
        }
        let expect = (-2e-6 - 1e-6) / (2.5 - 0.3);
        assert_relative_eq!(law.tangent(1), expect, max_relative = 1e-14);
        let expect = (1e-6 - 0.5e-6) / (0.3 + TAU - 4.0);
        assert_relative_eq!(law.tangent(4), expect, max_relative = 1e-14);
    }

    #[test]
    fn periodic_in_one_revolution() {
        for interpolation in [Interpolation::Linear, Interpolation::Cubic] {
            let law = table(WheelSide::A, interpolation);
            for x in [0.0, 0.2, 1.7, 6.2] {
                let v0 = law.evaluate(x, 0.0, &pair());
                for turns in [-2.0, 1.0, 5.0] {
                    let v = law.evaluate(x + turns * TAU, 0.0, &pair());
                    assert_relative_eq!(v.distance, v0.distance, epsilon = 1e-17);
                    assert_relative_eq!(v.d_angle_a, v0.d_angle_a, epsilon = 1e-15);
                }
            }
            // Tiny negative angles wrap to the end of the revolution, not past it.
            let v = law.evaluate(-1e-18, 0.0, &pair()).distance;
            assert_relative_eq!(v, law.evaluate(0.0, 0.0, &pair()).distance, epsilon = 1e-20);
        }
    }

    #[test]
    fn two_points_and_the_default_table() {
        let law = Table::new(
            WheelSide::A,
            vec![[0.0, 1e-6], [3.0, -1e-6]],
            Interpolation::Cubic,
        )
        .unwrap();
        // Both tangents are zero: a smooth step between the two values.
        assert_relative_eq!(
            law.evaluate(1.5, 0.0, &pair()).distance,
            0.0,
            epsilon = 1e-20
        );
        assert_eq!(law.evaluate(0.0, 0.0, &pair()).d_angle_a, 0.0);
        let d = Table::default();
        d.validate().unwrap();
        assert_relative_eq!(
            d.evaluate(0.5 * TAU + 0.25 * TAU, 0.0, &pair()).distance,
            -5e-6
        );
    }

    #[test]
    fn invalid_tables_are_named() {
        let new = |points: Vec<[f64; 2]>| {
            Table::new(WheelSide::A, points, Interpolation::Linear)
                .unwrap_err()
                .to_string()
        };
        let e = new(vec![[0.0, 1e-6]]);
        assert!(e.contains("points.len()") && e.contains("= 1"), "{e}");
        let e = new(vec![[0.0, 0.0], [2.0, 0.0], [1.5, 0.0]]);
        assert!(e.contains("points[2][0]") && e.contains("1.5"), "{e}");
        let e = new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 0.0]]);
        assert!(
            e.contains("points[2][0]") && e.contains("increasing"),
            "{e}"
        );
        let e = new(vec![[-0.5, 0.0], [2.0, 0.0]]);
        assert!(e.contains("points[0][0]") && e.contains("-0.5"), "{e}");
        let e = new(vec![[0.0, 0.0], [TAU, 0.0]]);
        assert!(e.contains("points[1][0]") && e.contains("6.28"), "{e}");
        let e = new(vec![[0.0, 0.0], [f64::NAN, 0.0]]);
        assert!(e.contains("points[1][0]") && e.contains("NaN"), "{e}");
        let e = new(vec![[0.0, 0.0], [1.0, f64::NAN]]);
        assert!(e.contains("points[1][1]") && e.contains("NaN"), "{e}");
    }

    #[test]
    fn unvalidated_empty_table_does_not_panic() {
        let law = Table {
            wheel: WheelSide::A,
            points: vec![],
            interpolation: Interpolation::Cubic,
        };
        assert_eq!(law.evaluate(1.0, 1.0, &pair()), ForcingValue::default());
        assert!(law.validate().is_err());
    }
}
