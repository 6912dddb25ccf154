//! Property tests of the forcing-error laws: finite output, exact derivatives, continuity.

use std::f64::consts::TAU;

use gear_core::{
    ForcingError, ForcingValue, PairConstants, PairGeometry, WheelParameters, WheelSide,
};
use gear_forcing::{Eccentricity, Fourier, Interpolation, Misalignment, Order, Table};
use proptest::prelude::*;

fn pair() -> PairConstants {
    let alpha = 20f64.to_radians();
    let a = WheelParameters::external(20, 2e-3, alpha, 0.02)
        .build("a")
        .unwrap();
    let b = WheelParameters::external(40, 2e-3, alpha, 0.02)
        .build("b")
        .unwrap();
    PairGeometry::new(a, b).unwrap().constants
}

fn finite(v: &ForcingValue) -> bool {
    v.distance.is_finite() && v.d_angle_a.is_finite() && v.d_angle_b.is_finite()
}

/// |exact − central difference| of both partial derivatives, step h.
fn derivative_error(law: &dyn ForcingError, a: f64, b: f64, h: f64) -> f64 {
    let p = pair();
    let d = |x: f64, y: f64| law.evaluate(x, y, &p).distance;
    let v = law.evaluate(a, b, &p);
    let da = (d(a + h, b) - d(a - h, b)) / (2.0 * h);
    let db = (d(a, b + h) - d(a, b - h)) / (2.0 * h);
    (v.d_angle_a - da).abs().max((v.d_angle_b - db).abs())
}

fn wheel() -> impl Strategy<Value = WheelSide> {
    prop_oneof![Just(WheelSide::A), Just(WheelSide::B)]
}

fn eccentricity() -> impl Strategy<Value = Eccentricity> {
    (wheel(), 0.0..1e-3, -10.0..10.0, -3.2..3.2).prop_map(|(w, e, phase, psi)| {
        Eccentricity::new(w, e, phase)
            .and_then(|l| l.with_line_of_action_angle(psi))
            .unwrap()
    })
}

fn fourier() -> impl Strategy<Value = Fourier> {
    (
        wheel(),
        prop_oneof![Just(Order::Rotation), Just(Order::Mesh)],
        prop::collection::vec((-1e-4..1e-4, -10.0..10.0), 0..6),
    )
        .prop_map(|(w, order, terms)| {
            let (a, p) = terms.into_iter().unzip();
            Fourier::new(w, order, a, p).unwrap()
        })
}

/// Tables of 2–15 points, spaced at least half a nominal interval apart (≥ 0.2 rad).
fn table(interpolation: Interpolation) -> impl Strategy<Value = Table> {
    (wheel(), 2usize..16)
        .prop_flat_map(|(w, n)| {
            (
                Just(w),
                Just(n),
                prop::collection::vec((0.0..0.5, -1e-4..1e-4), n),
            )
        })
        .prop_map(move |(w, n, raw)| {
            let step = TAU / n as f64;
            let points = raw
                .iter()
                .enumerate()
                .map(|(i, (jitter, y))| [(i as f64 + jitter) * step, *y])
                .collect();
            Table::new(w, points, interpolation).unwrap()
        })
}

fn any_table() -> impl Strategy<Value = Table> {
    prop_oneof![table(Interpolation::Linear), table(Interpolation::Cubic)]
}

/// Distance from `x` to the nearest table angle, modulo one revolution.
fn distance_to_points(t: &Table, x: f64) -> f64 {
    t.points
        .iter()
        .map(|p| {
            let d = (x - p[0]).rem_euclid(TAU);
            d.min(TAU - d)
        })
        .fold(f64::INFINITY, f64::min)
}

/// Largest |Δ₀| of the table over the smallest spacing: a bound on its slope scale.
fn slope_scale(t: &Table) -> f64 {
    let y_max = t.points.iter().map(|p| p[1].abs()).fold(1e-12, f64::max);
    y_max / (0.5 * TAU / t.points.len() as f64)
}

proptest! {
    #[test]
    fn finite_output_for_finite_input(
        e in eccentricity(),
        f in fourier(),
        t in any_table(),
        (radial, tangential, psi) in (-1e-3..1e-3, -1e-3..1e-3, -3.2..3.2),
        a in -1e6..1e6,
        b in -1e6..1e6,
    ) {
        let m = Misalignment::new(radial, tangential)
            .and_then(|l| l.with_line_of_action_angle(psi))
            .unwrap();
        let p = pair();
        let laws: [&dyn ForcingError; 4] = [&e, &f, &t, &m];
        for law in laws {
            let v = law.evaluate(a, b, &p);
            prop_assert!(finite(&v), "{law:?} at ({a}, {b}): {v:?}");
        }
        prop_assert_eq!(m.evaluate(a, b, &p).distance, m.distance());
    }

    #[test]
    fn eccentricity_derivative_matches_finite_difference(
        law in eccentricity(), a in -100.0..100.0, b in -100.0..100.0,
    ) {
        let err = derivative_error(&law, a, b, 1e-6);
        prop_assert!(err <= 1e-6 * law.eccentricity + 1e-20, "error {err}");
        let v = law.evaluate(a, b, &pair());
        prop_assert!(v.distance.abs() <= law.eccentricity);
    }

    #[test]
    fn fourier_derivative_matches_finite_difference(
        law in fourier(), a in -50.0..50.0, b in -50.0..50.0,
    ) {
        let p = pair();
        let n = match (law.order, law.wheel) {
            (Order::Rotation, _) => 1.0,
            (Order::Mesh, WheelSide::A) => p.teeth_a,
            (Order::Mesh, WheelSide::B) => p.teeth_b,
        };
        let scale: f64 = law
            .amplitudes
            .iter()
            .enumerate()
            .map(|(k, a)| a.abs() * (k + 1) as f64 * n)
            .sum();
        let err = derivative_error(&law, a, b, 1e-7);
        prop_assert!(err <= 1e-5 * scale + 1e-20, "error {err}, scale {scale}");
    }

    #[test]
    fn table_derivative_matches_finite_difference(
        law in any_table(), a in -20.0..20.0, b in -20.0..20.0,
    ) {
        // The linear table has kinks at its points: stay away from them.
        let x = law.wheel.pick(a, b);
        if law.interpolation == Interpolation::Linear {
            prop_assume!(distance_to_points(&law, x) > 1e-5);
        }
        let err = derivative_error(&law, a, b, 1e-7);
        prop_assert!(err <= 1e-5 * slope_scale(&law), "error {err}");
    }

    #[test]
    fn linear_table_is_continuous(law in table(Interpolation::Linear), x in -20.0..20.0) {
        let p = pair();
        let f = |phi: f64| law.evaluate(phi, phi, &p).distance;
        let delta = 1e-9;
        let bound = 4.0 * delta * slope_scale(&law) + 1e-18;
        // At a random angle, at every point and across the wrap at 0 = 2π.
        prop_assert!((f(x + delta) - f(x - delta)).abs() <= bound);
        for [angle, value] in &law.points {
            for turns in [-1.0, 0.0, 2.0] {
                let at = angle + turns * TAU;
                prop_assert!((f(at - delta) - value).abs() <= bound, "left of {at}");
                prop_assert!((f(at + delta) - value).abs() <= bound, "right of {at}");
            }
        }
        prop_assert!((f(-delta) - f(delta)).abs() <= bound);
        prop_assert!((f(TAU - delta) - f(TAU + delta)).abs() <= bound);
    }

    #[test]
    fn every_law_is_periodic_in_whole_revolutions(
        e in eccentricity(), t in any_table(), x in -10.0..10.0, turns in -5i32..5,
    ) {
        let p = pair();
        let shift = f64::from(turns) * TAU;
        let fo = Fourier::new(WheelSide::A, Order::Mesh, vec![1e-6, 2e-7], vec![0.3, 1.0]).unwrap();
        let laws: [&dyn ForcingError; 3] = [&e, &fo, &t];
        for law in laws {
            let (v0, v1) = (law.evaluate(x, x, &p), law.evaluate(x + shift, x + shift, &p));
            prop_assert!((v0.distance - v1.distance).abs() <= 1e-15, "{law:?}");
        }
    }
}
