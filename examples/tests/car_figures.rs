//! Fig. 11–16 and the stick-slip study: every figure with `--quick` writes its PNG, SVG and CSV
//! with one column per run; and the physics the figures rest on, on runs short enough for CI: the amplified torque
//! split of *Fixed eta* and the eccentricity's order in the wheel torque.

use examples::cli::ExampleArgs;
use examples::figures::car_figures::{column, uniform, Quantity, CAR_FIGURES, STICK_SLIP_STUDY};
use examples::figures::car_runs::{car_scenario, simulate_all, CarScenario, SCENARIOS};
use examples::figures::measures::order_amplitude;
use gearsim::model::{ComponentSpec, LoadedModel};
use planar_mech::{Run, SimulationOptions};
use vehicle::tvd::{ideal, TvdCarRun, TvdParameters};

fn scenario(stem: &str) -> &'static CarScenario {
    car_scenario(stem).unwrap()
}

/// The `tvd_car` run of a car model file.
fn car_run(file: &LoadedModel) -> &TvdCarRun {
    match &file.model.components[..] {
        [ComponentSpec::TvdCar(car)] => &car.run,
        _ => panic!("one tvd_car component expected"),
    }
}

/// The run file `file` of scenario `stem`, simulated for `end` seconds.
fn simulate_run_file(stem: &str, file: &str, end: f64) -> Run {
    let r = scenario(stem)
        .runs
        .iter()
        .find(|r| r.file.ends_with(file))
        .unwrap();
    let mut loaded = r.load().unwrap();
    loaded.model.simulation.end_time = end;
    loaded.run().unwrap()
}

#[test]
fn every_car_figure_quick_writes_png_svg_and_csv_with_a_column_per_run() {
    let out = std::env::temp_dir().join(format!("gear-car-figures-{}", std::process::id()));
    let args = ExampleArgs {
        out: out.clone(),
        quick: true,
    };
    for figure in CAR_FIGURES.into_iter().chain([STICK_SLIP_STUDY]) {
        let table = figure.run(&args).unwrap();
        let png = std::fs::read(out.join(format!("{}.png", figure.name))).unwrap();
        assert!(
            png.len() > 10_000 && png.starts_with(b"\x89PNG"),
            "{}",
            figure.name
        );
        let svg = std::fs::read_to_string(out.join(format!("{}.svg", figure.name))).unwrap();
        let csv = std::fs::read_to_string(out.join(format!("{}.csv", figure.name))).unwrap();
        let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
        let runs = scenario(figure.scenario).runs;
        let mut expected = vec!["time [s]".to_string()];
        for r in runs {
            expected.push(format!(
                "{} [{}]",
                column(r.label, figure.quantity),
                figure.quantity.unit()
            ));
            // The legend names the configuration as the paper does.
            assert!(
                svg.contains(r.label),
                "{}: legend lacks `{}`",
                figure.name,
                r.label
            );
        }
        assert_eq!(header, expected, "{}", figure.name);
        assert!(svg.contains("time [s]"), "{}", figure.name);
        // 0.3 s on the 1 ms grid, every value finite.
        assert_eq!(table.time.len(), 301, "{}", figure.name);
        assert!(table.columns.iter().flatten().all(|v| v.is_finite()));
    }
}

/// *Fixed eta*, nominal driveshafts, straight ahead: with T_d = 5 N·m (2–4 s) the wheel torque
/// difference T_rr − T_rl is the amplified split k_TV·T_d (k_TV = 2.85 for the ideal drive;
/// the mesh losses add a few per cent).
#[test]
fn fixed_eta_splits_the_wheel_torques_by_k_tv_times_the_differential_torque() {
    let s = scenario("nominal_driveshafts");
    assert_eq!(s.runs[0].label, "Fixed eta");
    let car = &simulate_all(&s.runs[..1], Some(4.0)).unwrap()[0];
    let (run, t_d) = (&car.run, car.diff_motor.value(3.5));
    assert_eq!(t_d, 5.0, "the maneuver's first T_d step");
    let (right, left) = (
        uniform(run, "driveshaft_rr.tau", 4.0).unwrap(),
        uniform(run, "driveshaft_rl.tau", 4.0).unwrap(),
    );
    let before = right.mean(1.5, 2.0) - left.mean(1.5, 2.0);
    let split = (right.mean(3.0, 4.0) - left.mean(3.0, 4.0)) / t_d;
    let k_tv = ideal::amplification(&TvdParameters::shipped().unwrap());
    println!("T_rr − T_rl: {before:.4} N·m before, {split:.4} × T_d with it (k_TV {k_tv})");
    assert!(before.abs() < 0.1, "{before}");
    assert!(
        (split / k_tv - 1.0).abs() < 0.06,
        "split {split} vs k_TV {k_tv}"
    );
}

/// Eccentricity of the first stage: the wheel torque has an order-1 component of the main
/// motor shaft (the pinion's rotation frequency, rising with the car's speed) that the run
/// without eccentricity lacks.
#[test]
fn eccentricity_puts_the_first_stage_rotation_order_into_the_wheel_torque() {
    let s = scenario("eccentricity");
    let runs = simulate_all(&s.runs[..2], Some(4.0)).unwrap();
    let amplitude = |i: usize, order: f64| {
        let torque = uniform(&runs[i].run, Quantity::WheelTorque.channel(), 4.0).unwrap();
        let angle = uniform(&runs[i].run, "main_motor.w", 4.0)
            .unwrap()
            .integral();
        order_amplitude(&torque, &angle, order, 2.0, 4.0)
    };
    let (without, with) = (amplitude(0, 1.0), amplitude(1, 1.0));
    let neighbours = [0.8, 1.2].map(|o| amplitude(1, o));
    println!(
        "order 1: {with:.5} N·m with, {without:.2e} N·m without; orders 0.8/1.2: {neighbours:?}"
    );
    assert!(with > 10.0 * without, "{with} vs {without}");
    assert!(neighbours.iter().all(|&n| with > 4.0 * n), "{neighbours:?}");
}

/// Every run file of the car scenarios loads and builds the full car (ten meshes, the
/// chassis), its `tvd_car` run has the scenario's label, and it runs 10 s on the 1 ms grid at
/// rtol 1e-6, atol 1e-9; the eccentricity runs force the first spur stage.
#[test]
fn every_car_run_file_builds_the_car_under_its_label() {
    let drive = TvdParameters::shipped().unwrap();
    for s in SCENARIOS {
        assert_eq!(s.runs.len(), 3, "{}", s.stem);
        for r in s.runs {
            assert!(
                r.file.starts_with(&format!("figures/{}/", s.stem)),
                "{}",
                r.file
            );
            let file = r.load().unwrap();
            let car = car_run(&file);
            assert_eq!(car.label, r.label, "{}", r.file);
            let options = file.model.simulation.resolve();
            assert_eq!(
                options,
                SimulationOptions {
                    rtol: 1e-6,
                    atol: 1e-9,
                    ..SimulationOptions::new(10.0, 1e-3)
                },
                "{}",
                r.file
            );
            let (_, ports) = car.model(&drive).unwrap();
            assert_eq!(ports.meshes.len(), 10);
            let model = file.build().unwrap();
            assert!(model.body_names().contains(&"chassis"));
            let forced = car.configuration.forcing.contains_key("tvd.spur1");
            assert_eq!(forced, r.file.contains("/eccentricity_"), "{}", r.file);
        }
    }
}

/// The scenarios of Fig. 11–14 run the paper's maneuver from standstill, as
/// [`TvdCarRun::paper_maneuver`] builds it.
#[test]
fn the_figure_scenarios_run_the_paper_maneuver() {
    for stem in ["nominal_driveshafts", "stiff_driveshafts"] {
        for r in scenario(stem).runs {
            let file = r.load().unwrap();
            let car = car_run(&file);
            let m = TvdCarRun::paper_maneuver(car.configuration.clone());
            assert_eq!(car.main_motor, m.main_motor, "{}", r.file);
            assert_eq!(car.diff_motor, m.diff_motor, "{}", r.file);
            assert_eq!(car.initial_speed, 0.0, "{}", r.file);
        }
    }
}

/// The car starts from rest under the main motor's torque ramp and drives straight: the
/// wheels turn (nearly) equally, the differential motor stands, the car accelerates forwards.
#[test]
fn the_car_accelerates_straight_with_the_drive() {
    let run = simulate_run_file("nominal_driveshafts", "/fixed_eta.json", 0.2);
    let (vx, yaw) = (
        run.last("chassis.vx").unwrap(),
        run.last("chassis.w").unwrap(),
    );
    let (left, right) = (
        run.last("wheel_rl.w").unwrap(),
        run.last("wheel_rr.w").unwrap(),
    );
    println!(
        "v = {vx} m/s, yaw rate {yaw}, wheels {left} / {right}, {}",
        run.statistics
    );
    assert!(vx > 0.0 && vx.is_finite());
    // The lossy differential splits nearly evenly (its friction biases the split slightly).
    assert!(
        (left - right).abs() < 2e-2 * left.abs().max(1e-9),
        "{left} vs {right}"
    );
    assert!(yaw.abs() < 1e-3, "yaw rate {yaw}");
    assert!(
        run.last("diff_motor.w").unwrap().abs() < 1e-2 * run.last("main_motor.w").unwrap().abs()
    );
}

/// Through the main motor's torque ramp (0–1 s, the figure tolerances) BDF's Newton iteration
/// converges: with the forward-difference Jacobian it diverged on every other step here (12 350
/// failures in 22 254 steps, order 1, h ≈ 3e-5 s — docs/decisions.md §14); the central
/// difference leaves a handful.
#[test]
fn newton_converges_through_the_torque_ramp() {
    let s = simulate_run_file("nominal_driveshafts", "/fixed_eta.json", 1.0).statistics;
    println!("{s}");
    assert!(s.steps < 2000, "{} steps", s.steps);
    assert!(
        s.nonlinear_failures * 50 < s.steps,
        "{} Newton failures in {} steps",
        s.nonlinear_failures,
        s.steps
    );
}
