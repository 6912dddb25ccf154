//! # stribeck-friction
//!
//! A user-style plugin crate: it adds a tooth-friction law the library does not have, from
//! outside the library crates, the way a user's own crate would (docs/extending.md walks
//! through it). [`Stribeck`] is a Stribeck-type coefficient of friction with stiction,
//!
//! μ(v) = μ_C + (μ_S − μ_C) exp(−(v / v_S)²),  v = |v_g| (mean sliding speed, m/s),
//!
//! turned into the mesh friction force exactly like the library's μ-laws (`coulomb`,
//! `din3990`, …): the mesh loses μ H_V of the transmitted power, η = 1 − μ H_V, and
//! [`gear_friction::MeshLosses`] gives the friction force F_t for that efficiency. While the
//! mesh is stuck it holds up to the force of the static peak μ_S.
//!
//! The law is registered under the namespaced typetag name [`NAME`],
//! `"stribeck_friction::Stribeck"` (a namespace keeps it clear of the library's names and of
//! other plugins: typetag does not reject duplicate names at compile time), and in the law
//! catalogue ([`gear_core::catalogue::friction_laws`]).
//!
//! ## The linking requirement
//!
//! typetag and inventory register a law from a static constructor inside this crate. A crate
//! that the final binary (or test, or example) never names is not linked at all — it may sit
//! in `Cargo.toml` and still be missing: scenario files naming `"stribeck_friction::Stribeck"`
//! then fail with `unknown variant`, and the catalogue silently lacks the entry. Name the
//! crate once in the final binary:
//!
//! ```
//! // At the start of the binary's `main` (or `use stribeck_friction as _;` in main.rs):
//! stribeck_friction::link();
//! // ... then read scenario files, list `gear_core::catalogue::friction_laws()`, ...
//! ```
//!
//! We provide [`link`] (a function that does nothing) rather than only documenting the
//! `use … as _;` idiom: a call in `main` reads as what it is, it is not removed by an editor's
//! "remove unused imports", and a typo in it is a compile error. Code that names any item of
//! the crate (for example constructs a [`Stribeck`]) links it as well.
//!
//! ## Example
//!
//! ```
//! use gear_core::FrictionLaw;
//! use stribeck_friction::Stribeck;
//!
//! stribeck_friction::link();
//! let law: Box<dyn FrictionLaw> = serde_json::from_str(
//!     r#"{"law": "stribeck_friction::Stribeck",
//!         "mu_static": 0.1, "mu_coulomb": 0.05, "stribeck_speed": 0.01}"#,
//! )?;
//! law.validate()?;
//! assert!(gear_core::catalogue::friction_laws()
//!     .iter()
//!     .any(|e| e.name == stribeck_friction::NAME));
//!
//! let s = Stribeck::new(0.1, 0.05, 0.01)?;
//! assert_eq!(s.mu(0.0), 0.1); // the static peak
//! assert!((s.mu(0.01) - (0.05 + 0.05 / std::f64::consts::E)).abs() < 1e-15);
//! assert!((s.mu(0.1) - 0.05).abs() < 1e-40); // μ_C far above v_S
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![deny(missing_docs)]

use gear_core::catalogue::FrictionLawEntry;
use gear_core::{
    require, require_non_negative, require_positive, FrictionLaw, GearError, MeshState,
};
use gear_friction::MeshLosses;
use serde::{Deserialize, Serialize};

/// The typetag (scenario-file) name of [`Stribeck`]: `{"law": "stribeck_friction::Stribeck", ...}`.
pub const NAME: &str = "stribeck_friction::Stribeck";

/// Makes sure this crate is linked into the final binary, so that its law is registered with
/// typetag (scenario files) and in the catalogue. It does nothing else; call it once, e.g.
/// at the start of `main` (see the crate documentation for why).
#[inline(never)]
pub fn link() {}

/// Stribeck tooth friction with stiction (dimensionless coefficients, speed in m/s):
///
/// μ(v) = μ_C + (μ_S − μ_C) exp(−(v / v_S)²),  v = |v_g|,
///
/// with the mean sliding speed v_g of the mesh ([`MeshState::sliding_speed`]). The friction
/// force is that of the efficiency η = 1 − μ(v) H_V, the same conversion as the library's
/// `coulomb` law (so `Stribeck` with μ_S = μ_C is `coulomb` with that μ and peak 1). The stuck
/// mesh holds up to the force for the static peak μ_S.
///
/// Source: the Stribeck curve in the exponential form of Armstrong-Hélouvry (1991).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stribeck {
    /// Static (peak) coefficient μ_S ≥ μ_C: at rest and the stiction limit.
    pub mu_static: f64,
    /// Coulomb (sliding) coefficient μ_C ≥ 0, reached for v ≫ v_S.
    pub mu_coulomb: f64,
    /// Stribeck speed v_S > 0, m/s: μ − μ_C falls by 1/e at v = v_S.
    pub stribeck_speed: f64,
}

impl Stribeck {
    /// Validated law from μ_S, μ_C and v_S (m/s).
    pub fn new(mu_static: f64, mu_coulomb: f64, stribeck_speed: f64) -> Result<Self, GearError> {
        let law = Self {
            mu_static,
            mu_coulomb,
            stribeck_speed,
        };
        law.validate()?;
        Ok(law)
    }

    /// The coefficient of friction μ(v) at sliding speed `speed` (m/s, either sign).
    pub fn mu(&self, speed: f64) -> f64 {
        let x = speed / self.stribeck_speed;
        self.mu_coulomb + (self.mu_static - self.mu_coulomb) * (-x * x).exp()
    }

    /// The friction force (N) of coefficient `mu` for motion in `direction`: η = 1 − μ H_V
    /// through [`MeshLosses::of_coefficient`], as the library's μ-laws do.
    fn force(mu: f64, mesh: &MeshState, direction: f64) -> f64 {
        MeshLosses::of_coefficient(mu, mesh).friction_force(mesh, direction)
    }
}

impl Default for Stribeck {
    /// μ_S = 0.1, μ_C = 0.05, v_S = 0.01 m/s.
    fn default() -> Self {
        Self {
            mu_static: 0.1,
            mu_coulomb: 0.05,
            stribeck_speed: 0.01,
        }
    }
}

#[typetag::serde(name = "stribeck_friction::Stribeck")]
impl FrictionLaw for Stribeck {
    fn sliding_force(&self, mesh: &MeshState) -> f64 {
        Self::force(self.mu(mesh.sliding_speed.abs()), mesh, mesh.direction)
    }

    fn static_force(&self, mesh: &MeshState, direction: f64) -> Option<f64> {
        Some(Self::force(self.mu_static, mesh, direction))
    }

    fn validate(&self) -> Result<(), GearError> {
        require_non_negative("mu_coulomb", self.mu_coulomb)?;
        let ok = self.mu_static.is_finite() && self.mu_static >= self.mu_coulomb;
        require("mu_static", self.mu_static, ok, "finite and >= mu_coulomb")?;
        require_positive("stribeck_speed", self.stribeck_speed)?;
        Ok(())
    }
}

inventory::submit! {
    FrictionLawEntry {
        name: NAME,
        summary: "Stribeck friction μ_C + (μ_S − μ_C) exp(−(v/v_S)²) (η = 1 − μ H_V), with stiction at μ_S (plugin)",
        default: || Box::new(Stribeck::default()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use gear_core::InvalidParameter;

    fn invalid(law: Stribeck) -> (String, f64) {
        match law.validate() {
            Err(GearError::InvalidParameter(InvalidParameter { field, value, .. })) => {
                (field, value)
            }
            other => panic!("expected an invalid parameter, got {other:?}"),
        }
    }

    #[test]
    fn validation_names_field_and_value() {
        assert!(Stribeck::default().validate().is_ok());
        assert!(Stribeck::new(0.05, 0.05, 1e-3).is_ok());
        let (f, v) = invalid(Stribeck {
            mu_static: 0.04,
            mu_coulomb: 0.05,
            stribeck_speed: 0.01,
        });
        assert_eq!((f.as_str(), v), ("mu_static", 0.04));
        let (f, v) = invalid(Stribeck {
            mu_coulomb: -0.01,
            ..Stribeck::default()
        });
        assert_eq!((f.as_str(), v), ("mu_coulomb", -0.01));
        let (f, v) = invalid(Stribeck {
            stribeck_speed: 0.0,
            ..Stribeck::default()
        });
        assert_eq!((f.as_str(), v), ("stribeck_speed", 0.0));
        for law in [
            Stribeck {
                mu_static: f64::NAN,
                ..Stribeck::default()
            },
            Stribeck {
                mu_coulomb: f64::NAN,
                ..Stribeck::default()
            },
            Stribeck {
                stribeck_speed: f64::NAN,
                ..Stribeck::default()
            },
        ] {
            let (field, value) = invalid(law);
            assert!(value.is_nan(), "{field}");
        }
        let err = Stribeck::new(0.1, 0.05, -1.0).unwrap_err().to_string();
        assert!(
            err.contains("stribeck_speed") && err.contains("-1"),
            "{err}"
        );
    }

    #[test]
    fn coefficient_follows_the_stribeck_curve() {
        let s = Stribeck::new(0.12, 0.04, 0.02).unwrap();
        assert_eq!(s.mu(0.0), 0.12);
        assert_eq!(s.mu(0.013), s.mu(-0.013));
        let expected = 0.04 + 0.08 * (-1.0f64).exp();
        assert!((s.mu(0.02) - expected).abs() < 1e-16);
        assert!((s.mu(0.2) - 0.04).abs() < 1e-40);
        // Monotonic decrease from the peak.
        let samples: Vec<f64> = (0..100).map(|i| s.mu(f64::from(i) * 1e-3)).collect();
        assert!(samples.windows(2).all(|w| w[1] <= w[0]));
    }
}
