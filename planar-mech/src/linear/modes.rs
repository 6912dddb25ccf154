//! Modes of a linearised model: eigenvalues of A (natural frequency, damping ratio), mode
//! shapes by coordinate, and the share of kinetic energy per body and of strain energy per
//! element — which mesh, shaft or coupling a mode lives in.
//!
//! An eigenvalue λ = −ζω_n ± jω_n√(1 − ζ²) of A gives the natural frequency ω_n = |λ| and
//! the damping ratio ζ = −Re λ / |λ|. Complex pairs are oscillatory modes (listed once, by
//! the eigenvalue with Im λ > 0); real eigenvalues are over-damped or first-order modes (a
//! motor lag: λ = −1/T); eigenvalues with ω_n below [`ModalOptions::rigid_below`] are the
//! rigid-body and constraint modes (a free rotation of the whole train, a locked relative
//! rotation) and are separated. Mode shapes come from inverse iteration on (A − λI), since
//! nalgebra has no eigenvectors of non-symmetric matrices; for a mode shape v = (v_q, v_u, …)
//! body b's kinetic energy is ½ (m |J_xy v_u|² + I |J_φ v_u|²) and element e's strain energy
//! ½ Re(v_qᴴ K_e v_q) with K_e = −∂Q_e/∂q, its tangent stiffness.

use nalgebra::{Complex, DMatrix, DVector, Schur};
use serde::{Deserialize, Serialize};

use super::{OperatingPoint, STATE_STEP};
use crate::error::LinearError;
use crate::system::Dynamics;

/// Options of a modal analysis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModalOptions {
    /// Natural frequency (Hz) below which a mode counts as a rigid-body or constraint mode
    /// (default 1e-3 Hz: no driveline or vehicle mode is slower; the zero eigenvalues of a
    /// free train come out of the finite-difference A at ~1e-6 Hz).
    pub rigid_below: f64,
}

impl Default for ModalOptions {
    fn default() -> Self {
        Self { rigid_below: 1e-3 }
    }
}

/// What kind of mode an eigenvalue is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeKind {
    /// A zero eigenvalue: rigid-body motion or a locked (constrained) relative motion.
    Rigid,
    /// A complex pair: a vibration mode.
    Oscillatory,
    /// A real eigenvalue: an over-damped or first-order mode (a motor lag, a tyre's slip).
    Real,
}

/// One coordinate's part in a mode shape.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeShapeEntry {
    /// The coordinate (`<body>.angle`, …) or element state (`<element>.state0`).
    pub coordinate: String,
    /// Amplitude relative to the largest coordinate amplitude of the mode (0–1).
    pub magnitude: f64,
    /// Phase relative to the largest coordinate, rad.
    pub phase: f64,
}

/// One mode of the linearised model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mode {
    /// Rigid, oscillatory or real.
    pub kind: ModeKind,
    /// The eigenvalue λ (real, imaginary part), 1/s.
    pub eigenvalue: [f64; 2],
    /// Natural frequency |λ| / 2π, Hz.
    pub natural_frequency: f64,
    /// Damped frequency Im λ / 2π, Hz (zero for real modes).
    pub damped_frequency: f64,
    /// Damping ratio ζ = −Re λ / |λ| (1 for a decaying real mode).
    pub damping_ratio: f64,
    /// The mode shape over the joint coordinates and element states.
    pub shape: Vec<ModeShapeEntry>,
    /// Share of the mode's kinetic energy per body (name, 0–1), largest first.
    pub kinetic_energy: Vec<(String, f64)>,
    /// Share of the mode's strain energy per element (name, 0–1), largest first; empty for a
    /// mode without strain.
    pub strain_energy: Vec<(String, f64)>,
}

/// The modes at an operating point: rigid ones first, then by natural frequency.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Modes {
    /// Time of the operating point, s.
    pub time: f64,
    /// The modes.
    pub modes: Vec<Mode>,
}

impl Modes {
    /// The oscillatory modes, by natural frequency.
    pub fn oscillatory(&self) -> impl Iterator<Item = &Mode> {
        self.modes
            .iter()
            .filter(|m| m.kind == ModeKind::Oscillatory)
    }
}

impl OperatingPoint {
    /// The modes of the model at this point (see the [module](self) documentation).
    pub fn modes(&self, options: &ModalOptions) -> Result<Modes, LinearError> {
        if !(options.rigid_below.is_finite() && options.rigid_below >= 0.0) {
            return Err(LinearError::InvalidOption {
                field: "rigid_below",
                value: options.rigid_below,
                requirement: "finite and >= 0 (Hz)",
            });
        }
        let a = self.linearise(&[], &[])?.a;
        let n = a.nrows();
        let eigenvalues = Schur::try_new(a.clone(), 1e-14, 100 * n.max(10))
            .ok_or(LinearError::Eigen { time: self.time })?
            .complex_eigenvalues();
        let a = a.map(|v| Complex::new(v, 0.0));
        let mut analysis = ModeAnalysis::new(self);
        let mut modes = vec![];
        for &lambda in eigenvalues.iter() {
            let size = lambda.norm();
            let imaginary_tolerance = 1e-9 * size.max(1.0);
            if lambda.im < -imaginary_tolerance {
                continue; // the conjugate of a listed pair
            }
            let natural_frequency = size / std::f64::consts::TAU;
            let kind = if natural_frequency < options.rigid_below {
                ModeKind::Rigid
            } else if lambda.im > imaginary_tolerance {
                ModeKind::Oscillatory
            } else {
                ModeKind::Real
            };
            let vector = eigenvector(&a, lambda).ok_or(LinearError::Eigen { time: self.time })?;
            let mut mode = analysis.describe(&vector, lambda, kind);
            mode.natural_frequency = natural_frequency;
            modes.push(mode);
        }
        modes.sort_by(|a, b| {
            (a.kind != ModeKind::Rigid)
                .cmp(&(b.kind != ModeKind::Rigid))
                .then(a.natural_frequency.total_cmp(&b.natural_frequency))
        });
        Ok(Modes {
            time: self.time,
            modes,
        })
    }
}

/// The eigenvector of `a` for the eigenvalue `lambda` by inverse iteration with a slightly
/// shifted λ (so that A − λI is invertible), normalised to a largest entry of 1.
fn eigenvector(a: &DMatrix<Complex<f64>>, lambda: Complex<f64>) -> Option<DVector<Complex<f64>>> {
    let n = a.nrows();
    let shift = lambda * (1.0 + 1e-10) + Complex::new(1e-10, 1e-10);
    let lu = (a - DMatrix::identity(n, n) * shift).lu();
    let mut v = DVector::from_fn(n, |i, _| Complex::new(1.0 + 0.01 * i as f64, 0.0));
    for _ in 0..4 {
        v = lu.solve(&v)?;
        let largest = v.iter().map(|c| c.norm()).fold(0.0, f64::max);
        if !(largest.is_finite() && largest > 0.0) {
            return None;
        }
        v /= Complex::new(largest, 0.0);
    }
    Some(v)
}

/// The system at the operating point, ready to describe modes by body and element.
struct ModeAnalysis {
    system: Dynamics,
    time: f64,
    state: Vec<f64>,
    names: Vec<String>,
    dof_count: usize,
}

impl ModeAnalysis {
    fn new(point: &OperatingPoint) -> Self {
        let mut system = point.dynamics.clone();
        system.update_kinematics(point.time, &point.state);
        Self {
            names: system.state_names(),
            dof_count: system.model.tree.dof_count,
            system,
            time: point.time,
            state: point.state.clone(),
        }
    }

    /// The mode of eigenvector `v` (eigenvalue `lambda`): shape and energy shares.
    fn describe(
        &mut self,
        v: &DVector<Complex<f64>>,
        lambda: Complex<f64>,
        kind: ModeKind,
    ) -> Mode {
        let n = self.dof_count;
        let size = lambda.norm();
        let (damped_frequency, damping_ratio) = match kind {
            ModeKind::Oscillatory => (lambda.im / std::f64::consts::TAU, -lambda.re / size),
            _ => (0.0, if size > 0.0 { -lambda.re / size } else { 0.0 }),
        };
        Mode {
            kind,
            eigenvalue: [lambda.re, lambda.im],
            natural_frequency: size / std::f64::consts::TAU,
            damped_frequency,
            damping_ratio,
            shape: self.shape(v),
            kinetic_energy: self.kinetic_energy(&v.rows(n, n).into_owned()),
            strain_energy: self.strain_energy(&v.rows(0, n).into_owned()),
        }
    }

    /// Coordinates and element states, relative to the largest of them.
    fn shape(&self, v: &DVector<Complex<f64>>) -> Vec<ModeShapeEntry> {
        let n = self.dof_count;
        let entries: Vec<usize> = (0..n).chain(2 * n..v.len()).collect();
        let Some(&top) = entries
            .iter()
            .max_by(|&&i, &&j| v[i].norm().total_cmp(&v[j].norm()))
        else {
            return vec![];
        };
        let reference = v[top];
        if reference.norm() == 0.0 {
            return vec![];
        }
        entries
            .iter()
            .map(|&i| {
                let c = v[i] / reference;
                ModeShapeEntry {
                    coordinate: self.names[i].trim_start_matches("q:").to_string(),
                    magnitude: c.norm(),
                    phase: c.arg(),
                }
            })
            .collect()
    }

    /// Each body's share of ½ (m |v_xy|² + I |ω|²) for the rates `u`.
    fn kinetic_energy(&self, u: &DVector<Complex<f64>>) -> Vec<(String, f64)> {
        let j = &self.system.kin.jacobian;
        let energies = self
            .system
            .model
            .tree
            .bodies
            .iter()
            .enumerate()
            .map(|(i, b)| {
                let twist = |row: usize| {
                    b.dofs
                        .iter()
                        .map(|&k| u[k] * j[(3 * i + row, k)])
                        .sum::<Complex<f64>>()
                };
                let energy = 0.5
                    * (b.mass * (twist(0).norm_sqr() + twist(1).norm_sqr())
                        + b.inertia * twist(2).norm_sqr());
                (b.name.clone(), energy)
            });
        shares(energies.collect())
    }

    /// Each element's share of |½ Re(v_qᴴ K_e v_q)|, K_e v by central differences of the
    /// element's generalised force along Re v_q and Im v_q.
    fn strain_energy(&mut self, q: &DVector<Complex<f64>>) -> Vec<(String, f64)> {
        let n = self.dof_count;
        let parts = [q.map(|c| c.re), q.map(|c| c.im)];
        let (mut plus, mut minus) = (vec![0.0; n], vec![0.0; n]);
        let mut shifted = self.state.clone();
        let mut energies = vec![];
        for i in 0..self.system.model.elements.len() {
            let mut energy = 0.0;
            for part in &parts {
                let scale = part.amax();
                if scale == 0.0 {
                    continue;
                }
                let h = STATE_STEP / scale;
                for (sign, out) in [(1.0, &mut plus), (-1.0, &mut minus)] {
                    for k in 0..n {
                        shifted[k] = self.state[k] + sign * h * part[k];
                    }
                    self.system
                        .element_generalized_force(i, self.time, &shifted, out);
                }
                // ½ vᵀ K v with K v = −(Q(x + hv) − Q(x − hv)) / 2h.
                energy -= 0.5
                    * (0..n)
                        .map(|k| part[k] * (plus[k] - minus[k]) / (2.0 * h))
                        .sum::<f64>();
            }
            energies.push((
                self.system.model.elements[i].name().to_string(),
                energy.abs(),
            ));
        }
        self.system.update_kinematics(self.time, &self.state);
        shares(energies)
    }
}

/// Normalises energies to shares of their sum, largest first; empty when the sum is zero.
fn shares(mut energies: Vec<(String, f64)>) -> Vec<(String, f64)> {
    let total: f64 = energies.iter().map(|(_, e)| e).sum();
    if !(total.is_finite() && total > 0.0) {
        return vec![];
    }
    for (_, e) in &mut energies {
        *e /= total;
    }
    energies.sort_by(|a, b| b.1.total_cmp(&a.1));
    energies
}
