//! A spur pair held by friction under a slowly ramped torque: with `Stribeck` it breaks away
//! when the lock moment reaches the static peak μ_S, then slides with μ(v) and approaches the
//! μ_C force for v ≫ v_S; with plain `coulomb` (μ = μ_C) it breaks away earlier, at μ_C.
//!
//! Set-up: pinion A (20 teeth) and wheel B (40 teeth) on fixed bearings, a constant load
//! L = 10 N·m on B (turning B forwards, i.e. A backwards) and a drive on A that starts at the
//! balancing torque τ₀ = L r_bA / r_bB and rises at c = 1 N·m/s. While stuck (ω_A = ω_B) the
//! pair only turns with the mesh deflection; the initial state is the exact quasi-static
//! solution, so the accelerations stay zero and the torque balance of each wheel gives
//!
//!   F (r_a + r_b) = τ_A + L,   M = τ_A − F r_a  (lock moment, N·m).
//!
//! The stuck mesh holds M ≤ q(μ) F with q(μ) = (1 − η) r_a r_b / (η r_b + r_a), η = 1 − μ H_V
//! (A drives, `MeshLosses`), so it breaks away at τ_A* = L (r_a + q) / (r_b − q).

use gear_core::{FrictionLaw, GearContact, MeshGeometry, PairGeometry, WheelParameters};
use gear_elasticity::Linear;
use gear_forcing::NoError;
use gear_friction::Coulomb;
use planar_mech::{
    simulate, AppliedTorque, BodySpec, GearMesh, Joint, ModelBuilder, Run, Signal,
    SimulationOptions, HOUSING,
};
use stribeck_friction::Stribeck;

const LOAD: f64 = 10.0;
const RATE: f64 = 1.0;
const END: f64 = 0.15;
const J_A: f64 = 1e-4;
const J_B: f64 = 4e-4;
const STIFFNESS: f64 = 1e8;
const DAMPING: f64 = 2e3;
const MU_S: f64 = 0.1;
const MU_C: f64 = 0.05;
const V_S: f64 = 1e-3;

struct Setup {
    pair: PairGeometry,
    mesh: MeshGeometry,
    r_a: f64,
    r_b: f64,
}

fn setup() -> Setup {
    let (alpha, module, width) = (20f64.to_radians(), 2e-3, 0.02);
    let a = WheelParameters::external(20, module, alpha, width)
        .build("a")
        .unwrap();
    let b = WheelParameters::external(40, module, alpha, width)
        .build("b")
        .unwrap();
    let pair = PairGeometry::new(a, b).unwrap();
    let mesh = pair
        .at_centre_distance(pair.nominal_centre_distance)
        .unwrap();
    let (r_a, r_b) = (pair.wheel_a.base_radius, pair.wheel_b.base_radius);
    Setup {
        pair,
        mesh,
        r_a,
        r_b,
    }
}

impl Setup {
    /// Moment factor q(μ): friction moment M = q |F| when A drives (N·m per N).
    fn q(&self, mu: f64) -> f64 {
        let eta = 1.0 - mu * self.mesh.loss_factor;
        (1.0 - eta) * self.r_a * self.r_b / (eta * self.r_b + self.r_a)
    }

    fn balancing_torque(&self) -> f64 {
        LOAD * self.r_a / self.r_b
    }

    /// The instant the lock moment reaches the static limit of coefficient `mu`.
    fn breakaway_time(&self, mu: f64) -> f64 {
        let q = self.q(mu);
        let torque = LOAD * (self.r_a + q) / (self.r_b - q);
        (torque - self.balancing_torque()) / RATE
    }

    fn simulate(&self, law: Box<dyn FrictionLaw>) -> Run {
        let width = self.pair.constants.face_width;
        let stiffness = Linear::new(STIFFNESS / width, DAMPING / width).unwrap();
        let contact = GearContact::new(
            self.pair.clone(),
            law,
            Box::new(stiffness) as Box<dyn gear_core::StiffnessLaw>,
            Box::new(NoError) as Box<dyn gear_core::ForcingError>,
        );
        // The quasi-static stuck solution at t = 0: both wheels turn at w0 (ω_A = ω_B) so that
        // the mesh force rises with the drive, F = (τ_A + L) / (r_a + r_b).
        let sum = self.r_a + self.r_b;
        let force0 = (self.balancing_torque() + LOAD) / sum;
        let rate = RATE / (STIFFNESS * sum);
        let deflection = (force0 - DAMPING * rate) / STIFFNESS;
        let (phi0, w0) = (deflection / sum, rate / sum);
        let mut m = ModelBuilder::new();
        m.body(
            BodySpec::new("a", 0.5, J_A, HOUSING, Joint::revolute(0.0, 0.0))
                .at(&[phi0])
                .moving(&[w0]),
        )
        .body(
            BodySpec::new(
                "b",
                1.0,
                J_B,
                HOUSING,
                Joint::revolute(self.pair.nominal_centre_distance, 0.0),
            )
            .at(&[phi0])
            .moving(&[w0]),
        )
        .element(GearMesh::new("mesh", "a", "b", contact))
        .element(AppliedTorque::new(
            "drive",
            "a",
            Signal::Ramp {
                height: RATE * END,
                duration: END,
                offset: self.balancing_torque(),
                start_time: 0.0,
            },
        ))
        .element(AppliedTorque::new("load", "b", Signal::constant(LOAD)));
        let options = SimulationOptions {
            rtol: 1e-9,
            atol: 1e-12,
            ..SimulationOptions::new(END, 1e-4)
        };
        simulate(m.build().unwrap(), &options).unwrap()
    }
}

/// The time of the first "forward" event of the mesh and the row index just before it.
fn breakaway(run: &Run) -> (f64, usize) {
    let event = run
        .events
        .iter()
        .find(|e| e.element == "mesh" && e.mode == "forward")
        .expect("the mesh never broke away");
    let row = run
        .time
        .iter()
        .position(|&t| t == event.time)
        .expect("no rows at the event");
    (event.time, row)
}

fn channel<'a>(run: &'a Run, name: &str) -> &'a [f64] {
    run.channel(name)
        .unwrap_or_else(|| panic!("no channel {name}"))
}

#[test]
fn stribeck_breaks_away_at_the_static_peak_and_slides_towards_mu_c() {
    let s = setup();
    let law = Stribeck::new(MU_S, MU_C, V_S).unwrap();
    let stribeck = s.simulate(Box::new(law));
    let coulomb = s.simulate(Box::new(Coulomb::new(MU_C, 1.0).unwrap()));
    println!("Stribeck: {}", stribeck.statistics);
    println!("Coulomb:  {}", coulomb.statistics);

    // Breakaway instants: Stribeck at μ_S, Coulomb (μ = μ_C) earlier, at μ_C.
    let (t_s, row_s) = breakaway(&stribeck);
    let (t_c, row_c) = breakaway(&coulomb);
    let (expected_s, expected_c) = (s.breakaway_time(MU_S), s.breakaway_time(MU_C));
    println!(
        "breakaway: Stribeck {t_s:.9} s (predicted {expected_s:.9} s, error {:.1e} s), \
         Coulomb {t_c:.9} s (predicted {expected_c:.9} s, error {:.1e} s)",
        t_s - expected_s,
        t_c - expected_c
    );
    assert!(
        (t_s - expected_s).abs() < 1e-9 * expected_s,
        "{t_s} vs {expected_s}"
    );
    assert!(
        (t_c - expected_c).abs() < 1e-9 * expected_c,
        "{t_c} vs {expected_c}"
    );
    assert!(t_c < 0.6 * t_s);

    for (run, row, mu, name) in [
        (&stribeck, row_s, MU_S, "Stribeck"),
        (&coulomb, row_c, MU_C, "Coulomb"),
    ] {
        let (mode, wa, wb) = (
            channel(run, "mesh.mode"),
            channel(run, "a.w"),
            channel(run, "b.w"),
        );
        let (force, friction) = (channel(run, "mesh.force"), channel(run, "mesh.friction"));
        // Held until then: stuck, no relative rotation.
        assert!(mode[..row].iter().all(|&m| m == 0.0), "{name}: not stuck");
        assert!(wa[..row]
            .iter()
            .zip(&wb[..row])
            .all(|(a, b)| (a - b).abs() < 1e-9));
        // At breakaway the friction (the lock moment / ḡ) is the static limit of μ_S (μ_C).
        let limit = s.q(mu) * force[row].abs() / s.mesh.friction_lever;
        println!(
            "{name}: friction at breakaway {:.6} N, static limit {limit:.6} N, normal force {:.3} N",
            friction[row], force[row]
        );
        assert!((friction[row] - limit).abs() < 1e-6 * limit);
        // And the mesh slides forwards to the end.
        assert!(
            mode[row + 1..].iter().all(|&m| m == 1.0),
            "{name}: not sliding"
        );
    }

    // While sliding the friction force is exactly μ(v)'s, v = |ω_A − ω_B| ḡ.
    let (wa, wb) = (channel(&stribeck, "a.w"), channel(&stribeck, "b.w"));
    let (force, friction) = (
        channel(&stribeck, "mesh.force"),
        channel(&stribeck, "mesh.friction"),
    );
    let lever = s.mesh.friction_lever;
    let mut worst = 0.0f64;
    for i in row_s + 1..stribeck.time.len() {
        let v = (wa[i] - wb[i]).abs() * lever;
        let expected = s.q(law.mu(v)) * force[i].abs() / lever;
        worst = worst.max((friction[i] - expected).abs() / expected);
    }
    println!("sliding rows: max relative deviation from μ(v) {worst:e}");
    assert!(worst < 1e-9);

    // At the end v ≫ v_S: the Stribeck friction is the μ_C force, as Coulomb's.
    let last = stribeck.time.len() - 1;
    let v_end = (wa[last] - wb[last]).abs() * lever;
    let per_newton = |run: &Run| {
        let i = run.time.len() - 1;
        channel(run, "mesh.friction")[i] / channel(run, "mesh.force")[i].abs()
    };
    let mu_c_force = s.q(MU_C) / lever;
    println!(
        "end: v = {v_end:.4} m/s = {:.1} v_S, μ(v) − μ_C = {:e}, F_t/F_n Stribeck {:.9}, \
         Coulomb {:.9}, μ_C formula {mu_c_force:.9}; F_t Stribeck {:.6} N",
        v_end / V_S,
        law.mu(v_end) - MU_C,
        per_newton(&stribeck),
        per_newton(&coulomb),
        friction[last]
    );
    assert!(v_end > 10.0 * V_S);
    assert!((per_newton(&stribeck) - mu_c_force).abs() < 1e-12 * mu_c_force);
    assert!((per_newton(&coulomb) - mu_c_force).abs() < 1e-12 * mu_c_force);
    // Just after breakaway the Stribeck friction is still close to the peak: well above μ_C.
    let early = s.q(MU_C) * force[row_s + 1].abs() / lever;
    assert!(friction[row_s + 1] > 1.5 * early);
}
