//! The sprung mass: heave, roll and pitch on four suspension spring-dampers, driven by the
//! chassis accelerations; its spring forces are the dynamic wheel loads.

use crate::suspension::Suspension;

/// Corner order of the four wheels: front left, front right, rear left, rear right.
pub const CORNERS: [&str; 4] = ["fl", "fr", "rl", "rr"];

/// One suspension corner in the chassis frame (x forward from the centre of gravity, y left).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corner {
    /// Longitudinal position of the wheel, m.
    pub x: f64,
    /// Lateral position of the wheel, m.
    pub y: f64,
    /// Wheel rate k, N/m.
    pub rate: f64,
    /// Damping d, N·s/m.
    pub damping: f64,
    /// Static load F₀ (the spring preload at the design position), N.
    pub static_load: f64,
}

/// Heave z (up), roll θ (about x, left side up) and pitch φ (about y, nose down) of the
/// vehicle body above its design position, linearised (small angles, moment arms in the
/// design position, no centre-of-gravity shift), with the whole mass m sprung at height h.
///
/// Corner i at (x_i, y_i) rises by w_i = z + y_i θ − x_i φ; its wheel load is
/// F_i = max(0, F_i0 − k_i w_i − d_i ẇ_i), with static loads F_f0 = m g b/(2l) front and
/// F_r0 = m g a/(2l) rear (a, b: CoG to front / rear axle, l = a + b). With ΔF_i = F_i − F_i0,
/// and a_x, a_y the chassis acceleration in the chassis frame (moments about the ground point
/// below the CoG, where the tyre forces act):
///
/// m z̈ = Σ ΔF_i,
/// I_x θ̈ = Σ y_i ΔF_i + m h a_y + M_x,
/// I_y φ̈ = −Σ x_i ΔF_i − m h a_x + M_y,
///
/// M_x, M_y: further moments (aerodynamic drag at its centre-of-pressure height). In a steady
/// state the axle load transfer is m a_x h / l and the lateral transfer m a_y h / track, split
/// between the axles by their roll stiffness k_f : k_r (roll axis at the ground).
/// States: (z, θ, φ, ż, θ̇, φ̇) in m, rad, m/s, rad/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SprungMass {
    /// Sprung mass m, kg.
    pub mass: f64,
    /// Roll inertia I_x, kg·m².
    pub roll_inertia: f64,
    /// Pitch inertia I_y, kg·m².
    pub pitch_inertia: f64,
    /// Centre-of-gravity height h, m.
    pub cog_height: f64,
    /// The corners in [`CORNERS`] order.
    pub corners: [Corner; 4],
}

impl SprungMass {
    /// Number of states.
    pub const STATES: usize = 6;

    /// The sprung mass of a vehicle: mass `mass` (kg), inertias (kg·m²), CoG height (m), CoG
    /// `cog_to_front_axle` a (m) behind the front axle of wheelbase l (m), track (m),
    /// suspension rates and gravity g (m/s²).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        mass: f64,
        roll_inertia: f64,
        pitch_inertia: f64,
        cog_height: f64,
        wheelbase: f64,
        cog_to_front_axle: f64,
        track: f64,
        suspension: &Suspension,
        gravity: f64,
    ) -> Self {
        let (a, b) = (cog_to_front_axle, wheelbase - cog_to_front_axle);
        let (front, rear) = (
            0.5 * mass * gravity * b / wheelbase,
            0.5 * mass * gravity * a / wheelbase,
        );
        let corner = |x: f64, y: f64, rate: f64, damping: f64, static_load: f64| Corner {
            x,
            y,
            rate,
            damping,
            static_load,
        };
        let (kf, kr, df, dr) = (
            suspension.front_rate,
            suspension.rear_rate,
            suspension.front_damping,
            suspension.rear_damping,
        );
        let half = 0.5 * track;
        Self {
            mass,
            roll_inertia,
            pitch_inertia,
            cog_height,
            corners: [
                corner(a, half, kf, df, front),
                corner(a, -half, kf, df, front),
                corner(-b, half, kr, dr, rear),
                corner(-b, -half, kr, dr, rear),
            ],
        }
    }

    /// Rise w_i (m) and its rate ẇ_i (m/s) of corner `i` for state `s`.
    pub fn corner_motion(&self, s: &[f64], i: usize) -> (f64, f64) {
        let c = &self.corners[i];
        (
            s[0] + c.y * s[1] - c.x * s[2],
            s[3] + c.y * s[4] - c.x * s[5],
        )
    }

    /// The wheel loads F_i ≥ 0 (N) for state `s`.
    pub fn wheel_loads(&self, s: &[f64]) -> [f64; 4] {
        let mut f = [0.0; 4];
        for (i, (fi, c)) in f.iter_mut().zip(&self.corners).enumerate() {
            let (w, rate) = self.corner_motion(s, i);
            *fi = (c.static_load - c.rate * w - c.damping * rate).max(0.0);
        }
        f
    }

    /// Writes ds/dt for state `s`, chassis-frame accelerations `a_x`, `a_y` (m/s²) and further
    /// moments `moment_roll` M_x, `moment_pitch` M_y (N·m) about the ground point. No allocation.
    pub fn derivative(
        &self,
        s: &[f64],
        a_x: f64,
        a_y: f64,
        moment_roll: f64,
        moment_pitch: f64,
        out: &mut [f64],
    ) {
        let loads = self.wheel_loads(s);
        let (mut f, mut mx, mut my) = (0.0, moment_roll, moment_pitch);
        for (c, load) in self.corners.iter().zip(loads) {
            let df = load - c.static_load;
            f += df;
            mx += c.y * df;
            my -= c.x * df;
        }
        let mh = self.mass * self.cog_height;
        out[..3].copy_from_slice(&s[3..6]);
        out[3] = f / self.mass;
        out[4] = (mx + mh * a_y) / self.roll_inertia;
        out[5] = (my - mh * a_x) / self.pitch_inertia;
    }
}
