//! The Jacobian on its structural pattern by compressed central differences (one pair of
//! right-hand sides per colour) equals the column-by-column central difference — the test
//! oracle — to 1e-8 relative on the paper's car, on the generated bench models and on the
//! epicyclic set, to the bit on the lossy-gear demos; every entry outside the pattern is
//! exactly zero; and a run with the sparse LU takes the steps of the dense one.

use examples::model_files;
use examples::models::scaling;
use planar_mech::{operating_points, simulate, Dynamics, LinearSolver, Model, SimulationOptions};

/// The dense Jacobian column by column: one central difference per unit vector.
fn dense_jacobian(dynamics: &mut Dynamics, t: f64, x: &[f64]) -> Vec<Vec<f64>> {
    let n = x.len();
    let mut columns = vec![vec![0.0; n]; n];
    let mut unit = vec![0.0; n];
    for (j, column) in columns.iter_mut().enumerate() {
        unit[j] = 1.0;
        dynamics.jacobian_vector(t, x, &unit, column);
        unit[j] = 0.0;
    }
    columns
}

/// Runs `model` for `time` s, then compares the compressed Jacobian with the dense one at
/// the state reached; returns (states, colours).
fn assert_compressed_equals_dense(model: Model, time: f64) -> (usize, usize) {
    let options = SimulationOptions::new(time, time / 10.0);
    let (_, points) = operating_points(model, &options, &[time]).unwrap();
    let point = &points[0];
    let (t, x) = (point.time(), point.state().to_vec());
    let mut dynamics = point.dynamics().clone();
    let pattern = dynamics.jacobian_pattern();
    let mut values = vec![0.0; pattern.entries().len()];
    dynamics.compressed_jacobian(t, &x, &pattern, &mut values);
    let dense = dense_jacobian(&mut dynamics, t, &x);
    for (&(row, column), &value) in pattern.entries().iter().zip(&values) {
        let d = dense[column][row];
        let scale = d.abs().max(value.abs());
        assert!(
            (value - d).abs() <= 1e-8 * scale,
            "entry ({row}, {column}): compressed {value}, dense {d}"
        );
    }
    for (column, entries) in dense.iter().enumerate() {
        for (row, &d) in entries.iter().enumerate() {
            assert!(
                d == 0.0 || pattern.contains(row, column),
                "entry ({row}, {column}) = {d} lies outside the pattern"
            );
        }
    }
    (x.len(), pattern.colour_count())
}

/// The paper's car of Fig. 11 (*Fixed eta*, nominal driveshafts), 0.5 s into the maneuver.
#[test]
fn the_cars_compressed_jacobian_is_the_dense_one() {
    let model = model_files::model("figures/nominal_driveshafts/fixed_eta.json").unwrap();
    let (states, colours) = assert_compressed_equals_dense(model, 0.5);
    assert!(
        colours < states / 2,
        "{colours} colours for {states} states"
    );
}

/// The car with *DIN 3990 with backlash* under the state machine (the Ravigneaux gear set
/// can lock): the locks couple its members' blocks, and the pattern holds that too.
#[test]
fn the_state_machine_cars_compressed_jacobian_is_the_dense_one() {
    let car = examples::models::rolling_car::din3990_state_machine_car().unwrap();
    assert_compressed_equals_dense(car, 0.05);
}

/// The lossy-gear demos (MSL LossyGearDemo1 and 3, four states, a mesh that sticks and rolls
/// on; their own options): every 2.5 ms of their runs, stuck phases included, the compressed
/// Jacobian is the column-by-column one to the bit — every column has a colour of its own, as
/// all share the rates' rows — so they take the steps diffsol's column-by-column Jacobian gave.
#[test]
fn the_lossy_gear_demos_compressed_jacobian_is_the_dense_one_to_the_bit() {
    for name in ["lossy_gear_demo1.json", "lossy_gear_demo3.json"] {
        let file = model_files::load(name).unwrap();
        let options = file.model.simulation.resolve();
        let times: Vec<f64> = (0..=400)
            .map(|k| options.end_time * f64::from(k) / 400.0)
            .collect();
        let (_, points) = operating_points(file.build().unwrap(), &options, &times).unwrap();
        let mut stuck = 0;
        for point in &points {
            let (t, x) = (point.time(), point.state().to_vec());
            let mut dynamics = point.dynamics().clone();
            stuck += usize::from(dynamics.modes().iter().any(|(_, m)| *m == "stuck"));
            let pattern = dynamics.jacobian_pattern();
            assert_eq!(pattern.colour_count(), x.len(), "{name}");
            let mut values = vec![0.0; pattern.entries().len()];
            dynamics.compressed_jacobian(t, &x, &pattern, &mut values);
            let dense = dense_jacobian(&mut dynamics, t, &x);
            for (&(row, column), &value) in pattern.entries().iter().zip(&values) {
                assert_eq!(
                    value, dense[column][row],
                    "{name} at {t}: ({row}, {column})"
                );
            }
        }
        assert!(
            stuck > 0 && stuck < points.len(),
            "{name}: {stuck} stuck points"
        );
    }
}

/// A chain's Jacobian is banded: the colours do not grow with its length.
#[test]
fn chains_and_stages_have_a_bounded_number_of_colours() {
    let (_, short) = assert_compressed_equals_dense(scaling::chain(10, 0.0).unwrap(), 0.01);
    let (_, long) = assert_compressed_equals_dense(scaling::chain(40, 0.0).unwrap(), 0.01);
    assert_eq!(short, long);
    let (_, two) = assert_compressed_equals_dense(scaling::epicyclic_stages(2).unwrap(), 0.01);
    let (_, five) = assert_compressed_equals_dense(scaling::epicyclic_stages(5).unwrap(), 0.01);
    assert_eq!(two, five);
    let epicyclic = model_files::model("epicyclic.json").unwrap();
    assert_compressed_equals_dense(epicyclic, 0.01);
}

/// The sparse LU gives the dense LU's steps, and its states to 1e-7 of each channel's
/// range (the LUs round differently; the tolerance is rtol = 1e-6).
#[test]
fn the_sparse_lu_takes_the_dense_lus_steps() {
    let with = |linear_solver| SimulationOptions {
        linear_solver,
        ..SimulationOptions::new(0.2, 1e-3)
    };
    let dense = simulate(scaling::chain(20, 0.0).unwrap(), &with(LinearSolver::Dense)).unwrap();
    let sparse = simulate(
        scaling::chain(20, 0.0).unwrap(),
        &with(LinearSolver::Sparse),
    )
    .unwrap();
    assert_eq!(dense.statistics.steps, sparse.statistics.steps);
    for (d, s) in dense.columns.iter().zip(&sparse.columns) {
        let scale = d.iter().fold(1e-12f64, |m, v| m.max(v.abs()));
        for (a, b) in d.iter().zip(s) {
            assert!((a - b).abs() <= 1e-7 * scale, "{a} vs {b}");
        }
    }
}

/// The sparse matrix's pattern, the lock envelope taken at the start (each lockable element
/// locked alone beside the current modes), covers the Jacobian's pattern at every point of
/// the lossy-gear demos, stuck phases included; and the sparse LU follows the dense LU
/// through their stick-slip, to the channels of the dense run within 1e-6 of each channel's
/// range (or of 1e-9).
#[test]
fn the_lock_envelope_covers_the_stuck_patterns_and_the_sparse_lu_follows_the_dense() {
    for name in ["lossy_gear_demo1.json", "lossy_gear_demo3.json"] {
        let file = model_files::load(name).unwrap();
        let options = file.model.simulation.resolve();
        let times: Vec<f64> = (0..=100)
            .map(|k| options.end_time * f64::from(k) / 100.0)
            .collect();
        let (_, points) = operating_points(file.build().unwrap(), &options, &times).unwrap();
        let envelope = Dynamics::new(file.build().unwrap()).jacobian_lock_envelope();
        for point in &points {
            let pattern = point.dynamics().jacobian_pattern();
            assert!(envelope.covers(&pattern), "{name} at {}", point.time());
        }
        let with = |linear_solver| SimulationOptions {
            linear_solver,
            ..options.clone()
        };
        let dense = simulate(file.build().unwrap(), &with(LinearSolver::Dense)).unwrap();
        let sparse = simulate(file.build().unwrap(), &with(LinearSolver::Sparse)).unwrap();
        println!(
            "{name}: steps dense {} sparse {}, events {} / {}",
            dense.statistics.steps,
            sparse.statistics.steps,
            dense.events.len(),
            sparse.events.len()
        );
        assert_eq!(dense.events.len(), sparse.events.len(), "{name}");
        // A channel that stays below 1e-9 in its SI unit is rounding: the locked mesh's
        // damping power of ≈ 1e-13 W in LossyGearDemo3.
        for (d, s) in dense.columns.iter().zip(&sparse.columns) {
            let scale = d.iter().fold(1e-9f64, |m, v| m.max(v.abs()));
            for (a, b) in d.iter().zip(s) {
                assert!((a - b).abs() <= 1e-6 * scale, "{name}: {a} vs {b}");
            }
        }
    }
}
