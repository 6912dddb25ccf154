//! Measured or computed force–deformation curve, interpolated linearly.

use gear_core::catalogue::StiffnessLawEntry;
use gear_core::{require, require_finite, Compression, GearError, StiffnessLaw, StiffnessParts};
use serde::{Deserialize, Serialize};

/// Elastic force from a table of deformation δ (m) against force per metre of face width
/// w (N/m), interpolated linearly and extrapolated beyond the last point with the slope of
/// the last segment:
///
/// ```text
/// F_elastic = b w(δ),   w(δ) = w_i + (w_{i+1} − w_i)(δ − δ_i)/(δ_{i+1} − δ_i)
/// F_damping = d b dδ/dt
/// ```
///
/// `points` are `[δ, w]` pairs: at least two, starting at `[0, 0]`, δ strictly increasing and
/// w non-decreasing (so the force is continuous, zero at contact and monotone). The line
/// load per face width keeps a table valid for any face width b, like the other laws.
///
/// Source: any force–deflection curve of a tooth pair, e.g. from the potential-energy method
/// (Ma et al. 2014, with the fillet-foundation stiffness of Sainsot, Velex & Duverger 2004)
/// or FE. Default: a stiffening curve through 5 µm at 5e4 N/m and 10 µm at 1.5e5 N/m (slopes
/// 1e10 and 2e10 N/m², then 2e10 N/m² onwards), d = 2e7 N·s/m².
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table {
    /// `[deformation δ (m), force per face width w (N/m)]`, from `[0, 0]`, δ increasing.
    pub points: Vec<[f64; 2]>,
    /// Mesh damping per face width d, N·s/m².
    pub damping_per_width: f64,
}

impl Table {
    /// Validated table of `[δ (m), w (N/m)]` points and damping per face width (N·s/m²).
    pub fn new(points: Vec<[f64; 2]>, damping_per_width: f64) -> Result<Self, GearError> {
        let law = Self {
            points,
            damping_per_width,
        };
        law.validate()?;
        Ok(law)
    }

    /// Force per metre of face width w(δ) (N/m) at deformation δ (m); 0 for an invalid table
    /// with fewer than two points.
    pub fn force_per_width(&self, deformation: f64) -> f64 {
        let p = &self.points;
        if p.len() < 2 {
            return 0.0;
        }
        let i = p
            .partition_point(|q| q[0] <= deformation)
            .clamp(1, p.len() - 1);
        let ([d0, w0], [d1, w1]) = (p[i - 1], p[i]);
        w0 + (w1 - w0) * (deformation - d0) / (d1 - d0)
    }
}

impl Default for Table {
    /// A stiffening curve [0, 0], [5 µm, 5e4 N/m], [10 µm, 1.5e5 N/m]; d = 2e7 N·s/m².
    fn default() -> Self {
        Self {
            points: vec![[0.0, 0.0], [5e-6, 5e4], [10e-6, 1.5e5]],
            damping_per_width: 2e7,
        }
    }
}

#[typetag::serde(name = "table")]
impl StiffnessLaw for Table {
    fn force(&self, c: &Compression) -> StiffnessParts {
        let b = c.pair.face_width;
        StiffnessParts {
            elastic: b * self.force_per_width(c.deformation),
            damping: b * self.damping_per_width * c.rate,
        }
    }

    fn validate(&self) -> Result<(), GearError> {
        gear_core::bounds::DAMPING_PER_WIDTH.check("damping_per_width", self.damping_per_width)?;
        let count = self.points.len() as f64;
        require(
            "points",
            count,
            count >= 2.0,
            "a list of at least two [deformation, force] points",
        )?;
        let mut previous: Option<[f64; 2]> = None;
        for (i, &[d, w]) in self.points.iter().enumerate() {
            let deformation = format_args!("points[{i}].deformation");
            let force = format_args!("points[{i}].force");
            require_finite(deformation, d)?;
            require_finite(force, w)?;
            match previous {
                None => {
                    let start = "0 (the table starts at [0, 0])";
                    require(deformation, d, d == 0.0, start)?;
                    require(force, w, w == 0.0, start)?;
                }
                Some([d_prev, w_prev]) => {
                    require(
                        deformation,
                        d,
                        d > d_prev,
                        "greater than the previous point's (strictly increasing)",
                    )?;
                    require(
                        force,
                        w,
                        w >= w_prev,
                        "not less than the previous point's (monotone)",
                    )?;
                }
            }
            previous = Some([d, w]);
        }
        Ok(())
    }
}

gear_core::inventory::submit! {
    StiffnessLawEntry {
        name: "table",
        summary: "force per face width from a [δ, w] table, linear interpolation and extrapolation (stiffening 3-point curve, 2e7 N·s/m²)",
        default: || Box::new(Table::default()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::compression;
    use approx::assert_relative_eq;

    #[test]
    fn interpolates_and_extrapolates_linearly() {
        let law = Table::default();
        for (d, w) in [
            (0.0, 0.0),
            (2.5e-6, 2.5e4),
            (5e-6, 5e4),
            (7.5e-6, 1e5),
            (10e-6, 1.5e5),
            (20e-6, 3.5e5),
        ] {
            assert_relative_eq!(law.force_per_width(d), w, max_relative = 1e-12);
        }
        let f = law.force(&compression(7.5e-6, -1e-3, 0.0, 0.0));
        assert_relative_eq!(f.elastic, 0.02 * 1e5, max_relative = 1e-12);
        assert_relative_eq!(f.damping, -0.02 * 2e7 * 1e-3, max_relative = 1e-12);
        // Continuous at the breakpoints.
        for d in [5e-6, 10e-6] {
            let jump = law.force_per_width(d + 1e-15) - law.force_per_width(d - 1e-15);
            assert!(jump.abs() < 1e-3, "{jump}");
        }
        // A flat last segment extrapolates flat.
        let flat = Table::new(vec![[0.0, 0.0], [1e-6, 1e4], [2e-6, 1e4]], 0.0).unwrap();
        assert_eq!(flat.force_per_width(1e-3), 1e4);
    }

    #[test]
    fn invalid_tables_are_rejected_by_name() {
        let cases = [
            (Table::new(vec![[0.0, 0.0]], 0.0), "points", "1"),
            (Table::new(vec![], 0.0), "points", "0"),
            (
                Table::new(vec![[1e-6, 0.0], [2e-6, 1.0]], 0.0),
                "points[0].deformation",
                "1e-6",
            ),
            (
                Table::new(vec![[0.0, 5.0], [2e-6, 10.0]], 0.0),
                "points[0].force",
                "5",
            ),
            (
                Table::new(vec![[0.0, 0.0], [2e-6, 10.0], [2e-6, 20.0]], 0.0),
                "points[2].deformation",
                "2e-6",
            ),
            (
                Table::new(vec![[0.0, 0.0], [2e-6, 10.0], [3e-6, 9.0]], 0.0),
                "points[2].force",
                "9",
            ),
            (
                Table::new(vec![[0.0, 0.0], [f64::NAN, 10.0]], 0.0),
                "points[1].deformation",
                "NaN",
            ),
            (
                Table::new(vec![[0.0, 0.0], [1e-6, f64::INFINITY]], 0.0),
                "points[1].force",
                "inf",
            ),
            (
                Table::new(vec![[0.0, 0.0], [1e-6, 1.0]], -1.0),
                "damping_per_width",
                "-1",
            ),
        ];
        for (result, field, value) in cases {
            let e = result.unwrap_err().to_string();
            assert!(e.contains(field) && e.contains(value), "{e}");
        }
    }

    #[test]
    fn too_short_table_gives_no_force_instead_of_panicking() {
        let law = Table {
            points: vec![],
            damping_per_width: 0.0,
        };
        assert_eq!(law.force_per_width(1e-6), 0.0);
    }
}
