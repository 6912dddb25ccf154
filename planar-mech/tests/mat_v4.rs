//! MAT v4 results (Dymola / OpenModelica trajectory layout, docs/results.md): a reader written
//! from the format description round-trips runs written by `Run::write_mat` — names,
//! descriptions with units, values bit for bit — and checks the layout.

mod common;
mod support;

use common::*;
use planar_mech::{
    simulate, AppliedTorque, BodySpec, Joint, ModelBuilder, Motion, Run, Signal, SimulationOptions,
    HOUSING,
};
use support::mat_reader::{read_trajectory, Variable};

fn write_and_read(run: &Run, file: &str) -> Vec<Variable> {
    // One directory per file: the tests run in parallel threads of one process.
    let dir =
        std::env::temp_dir().join(format!("planar-mech-mat-v4-{}-{file}", std::process::id()));
    let path = dir.join(file);
    run.write_mat(&path).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    // The writer and write_mat_to give the same bytes.
    let mut buffer = vec![];
    run.write_mat_to(&mut buffer).unwrap();
    assert_eq!(buffer, bytes);
    std::fs::remove_dir_all(&dir).ok();
    read_trajectory(&bytes)
}

/// Every channel comes back with its name, unit and exact values.
fn assert_round_trip(run: &Run, vars: &[Variable]) {
    assert_eq!(vars.len(), 1 + run.channels.len());
    assert_eq!(vars[0].name, "time");
    assert_eq!(vars[0].unit, "s");
    assert_eq!(bits(&vars[0].values), bits(&run.time));
    for (var, ((name, unit), column)) in vars[1..].iter().zip(run.channels.iter().zip(&run.columns))
    {
        assert_eq!(&var.name, name);
        assert_eq!(&var.unit, unit, "{name}");
        assert_eq!(var.description, format!("[{unit}]"));
        assert_eq!(bits(&var.values), bits(column), "{name}");
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn a_hand_made_run_round_trips_with_constants_in_data_1() {
    let run = Run {
        channels: vec![
            ("a.phi".into(), "rad"),
            ("mesh.mode".into(), "1"),
            ("load.tau".into(), "N.m"),
            ("odd".into(), "m/s"),
            ("a_much_longer_channel_name.with.dots".into(), "W"),
        ],
        // An event at t = 0.2: two rows with the same time stamp.
        time: vec![0.0, 0.1, 0.2, 0.2, 0.3],
        columns: vec![
            vec![0.0, 1e-3, 2.5e-3, 2.5e-3, -7.0],
            vec![0.0, 0.0, 0.0, 1.0, 1.0],
            vec![20.0; 5],
            vec![f64::NAN, f64::INFINITY, -0.0, f64::MIN_POSITIVE, 1e300],
            vec![-3.25; 5],
        ],
        ..Run::default()
    };
    let vars = write_and_read(&run, "hand_made.mat");
    assert_round_trip(&run, &vars);
    let constant: Vec<&str> = vars
        .iter()
        .filter(|v| v.constant)
        .map(|v| v.name.as_str())
        .collect();
    assert_eq!(
        constant,
        ["load.tau", "a_much_longer_channel_name.with.dots"]
    );
    assert_eq!(vars[0].description, "Time [s]");
}

#[test]
fn a_simulated_spur_pair_round_trips() {
    let p = pair(20, 40, false);
    let a = p.nominal_centre_distance;
    let mut m = ModelBuilder::new();
    m.body(
        BodySpec::new("a", 0.5, 1e-4, HOUSING, Joint::revolute(0.0, 0.0)).driven(Motion::Speed {
            signal: Signal::constant(10.0),
        }),
    )
    .body(BodySpec::new("b", 1.0, 4e-4, HOUSING, Joint::revolute(a, 0.0)).moving(&[-5.0]))
    .element(mesh(contact(p, 4e8, 4e5)))
    .element(AppliedTorque::new("load", "b", Signal::constant(20.0)));
    let run = simulate(m.build().unwrap(), &SimulationOptions::new(0.02, 1e-3)).unwrap();
    let vars = write_and_read(&run, "spur_pair.mat");
    assert_round_trip(&run, &vars);
    let by_name = |n: &str| vars.iter().find(|v| v.name == n).unwrap();
    assert_eq!(by_name("a.w").unit, "rad/s");
    assert_eq!(by_name("mesh.tau_a").unit, "N.m");
    assert!(
        by_name("a.w").constant,
        "a prescribed constant speed goes to data_1"
    );
    assert!(!by_name("b.phi").constant);
    println!(
        "{} variables, {} time points, {} in data_1",
        vars.len(),
        run.time.len(),
        vars.iter().filter(|v| v.constant).count()
    );
}

#[test]
fn an_empty_run_writes_a_valid_file() {
    let run = Run {
        channels: vec![("x".into(), "m")],
        columns: vec![vec![]],
        ..Run::default()
    };
    let vars = write_and_read(&run, "empty.mat");
    assert_eq!(vars.len(), 2);
    assert!(vars.iter().all(|v| v.values.is_empty()));
}

#[test]
fn inconsistent_columns_are_an_error_not_a_panic() {
    let run = Run {
        channels: vec![("x".into(), "m")],
        time: vec![0.0, 1.0],
        columns: vec![vec![0.0]],
        ..Run::default()
    };
    let err = run.write_mat_to(Vec::new()).unwrap_err();
    assert_eq!(err.kind(), std::io::ErrorKind::InvalidInput);
    assert!(err.to_string().contains("`x`"), "{err}");
}
