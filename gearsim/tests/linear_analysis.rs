//! The linear analysis of the paper's car against its own time-domain response: the lowest
//! driveline torsional mode against the spectrum of a torque-step response at the same
//! operating point, and the Campbell diagram's crossing of the pinion order with that mode
//! against the speed where a slow run-up's order-1 wheel torque peaks; and the three
//! commands' files and errors.

mod common;

use std::f64::consts::TAU;

use common::{examples_model, gearsim};
use gearsim::analysis::{self, CampbellOptions};
use gearsim::model::LoadedModel;
use gearsim::source::Format;
use gearsim::study::signal::{order_amplitude, Uniform};
use planar_mech::linear::ModalOptions;

fn shipped(path: &str) -> String {
    examples_model(path).to_string_lossy().into_owned()
}

/// The spectrum's largest peak (Hz) of `signal` over from ≤ t ≤ to, searched between `low`
/// and `high` Hz in 0.01 Hz steps (a DFT at each frequency: the order analysis of a shaft
/// turning once per second).
fn spectrum_peak(signal: &Uniform, from: f64, to: f64, low: f64, high: f64) -> f64 {
    let clock = Uniform {
        start: signal.start,
        step: signal.step,
        values: (0..signal.values.len())
            .map(|k| TAU * signal.time(k))
            .collect(),
    };
    let steps = ((high - low) / 0.01).round() as usize;
    (0..=steps)
        .map(|i| low + 0.01 * i as f64)
        .map(|f| (f, order_amplitude(signal, &clock, f, from, to)))
        .fold(
            (low, 0.0),
            |best, (f, a)| if a > best.1 { (f, a) } else { best },
        )
        .0
}

#[test]
fn the_lowest_driveline_mode_of_the_car_is_the_peak_of_its_torque_step_response() {
    let path = shipped("figures/nominal_driveshafts/fixed_eta.json");
    let (t0, end) = (4.5, 6.0);
    let base = LoadedModel::read(path.as_ref()).unwrap();
    let modes = analysis::modes(&base, t0, &ModalOptions::default()).unwrap();
    let mode = modes
        .oscillatory()
        .find(|m| {
            m.strain_energy
                .first()
                .is_some_and(|(e, _)| e.starts_with("driveshaft"))
        })
        .expect("a driveshaft mode");
    // The same car, with and without a 0.5 N·m step of the main motor at t0 (before the
    // differential motor's next step at 6 s).
    let mut json: serde_json::Value = serde_json::from_str(&base.source.text).unwrap();
    json["simulation"]["end_time"] = end.into();
    json["output"]["channels"] = serde_json::json!(["driveshaft_rl.tau"]);
    let run = |json: &serde_json::Value| {
        let text = json.to_string();
        LoadedModel::from_text("car.json", &text, Format::Json)
            .unwrap()
            .run()
            .unwrap()
    };
    let without = run(&json);
    let ramp = json["components"][0]["run"]["main_motor"].clone();
    json["components"][0]["run"]["main_motor"] = serde_json::json!({
        "signal": "sum",
        "terms": [ramp, {"signal": "step", "height": 0.5, "start_time": t0}]
    });
    let with = run(&json);
    let step = 1e-3;
    let torque = |r: &planar_mech::Run| {
        Uniform::resample(&r.time, r.channel("driveshaft_rl.tau").unwrap(), step, end)
    };
    let (a, b) = (torque(&with), torque(&without));
    // The rate of the step response is the impulse response: its spectrum is |H(jω)|.
    let rate = Uniform {
        start: a.start,
        step,
        values: (1..a.values.len())
            .map(|k| (a.values[k] - b.values[k] - a.values[k - 1] + b.values[k - 1]) / step)
            .collect(),
    };
    let peak = spectrum_peak(&rate, t0, end - step, 10.0, 40.0);
    println!(
        "lowest driveline mode {:.3} Hz (ζ = {:.3}, {}), spectrum peak {peak:.3} Hz",
        mode.natural_frequency, mode.damping_ratio, mode.strain_energy[0].0
    );
    assert!(
        (peak / mode.natural_frequency - 1.0).abs() < 0.02,
        "mode {} Hz, peak {peak} Hz",
        mode.natural_frequency
    );
}

#[test]
fn the_pinion_order_peaks_where_the_campbell_diagram_crosses_it_with_the_driveline_mode() {
    let model = LoadedModel::read(shipped("eccentricity_speed_ramp.json").as_ref()).unwrap();
    let options = CampbellOptions {
        channel: "chassis.vx".into(),
        speeds: (0..=10).map(|i| 4.0 + 0.25 * f64::from(i)).collect(),
        max_frequency: 80.0,
        max_damping: 0.3,
        modal: ModalOptions::default(),
    };
    let campbell = analysis::campbell(&model, &options).unwrap();
    let crossing = campbell
        .crossings
        .iter()
        .find(|x| x.order == "tvd.main_pinion.order1" && x.mode.starts_with("driveshaft"))
        .expect("the pinion order crosses a driveshaft mode");
    // The order-1 amplitude of the wheel torque in 0.4 s windows of the run-up, every
    // 0.05 s; the peak's speed from a parabola through the largest and its neighbours.
    let run = model.run().unwrap();
    let end = model.model.simulation.end_time;
    let step = 5e-4;
    let grid = |name: &str| Uniform::resample(&run.time, run.channel(name).unwrap(), step, end);
    let (torque, angle, speed) = (
        grid("driveshaft_rl.tau"),
        grid("tvd.main_pinion.phi"),
        grid("chassis.vx"),
    );
    let windows: Vec<(f64, f64)> = (0..200)
        .map(|i| 1.0 + 0.05 * f64::from(i))
        .map(|from| {
            let to = from + 0.4;
            (
                order_amplitude(&torque, &angle, 1.0, from, to),
                speed.mean(from, to),
            )
        })
        .collect();
    let k = (1..windows.len() - 1)
        .max_by(|&i, &j| windows[i].0.total_cmp(&windows[j].0))
        .unwrap();
    let (low, top, high) = (windows[k - 1], windows[k], windows[k + 1]);
    let amplitude = top.0;
    // The vertex of the parabola through the three (speeds nearly evenly spaced).
    let shift = 0.5 * (low.0 - high.0) / (low.0 - 2.0 * top.0 + high.0);
    let at = top.1 + shift * 0.5 * (high.1 - low.1);
    println!(
        "crossing at {:.3} m/s ({:.3} Hz, {}), order-1 peak {amplitude:.3} N·m at {at:.3} m/s",
        crossing.speed, crossing.frequency, crossing.mode
    );
    assert!(
        (at / crossing.speed - 1.0).abs() < 0.05,
        "crossing {} m/s, peak at {at} m/s",
        crossing.speed
    );
}

#[test]
fn modes_campbell_and_bode_write_tables_and_figures_and_name_bad_inputs() {
    let out = std::env::temp_dir().join(format!("gearsim_linear_{}", std::process::id()));
    let model = shipped("spring_damper.json");
    let o = out.to_str().unwrap();
    let done = gearsim(&["modes", &model, "--out", o]);
    assert!(
        done.status.success(),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    for ext in ["csv", "json", "png", "svg"] {
        let file = format!("spring_damper_modes.{ext}");
        assert!(out.join(&file).is_file(), "{file}");
    }
    // A body of 0.5 kg on springs of 5 N/m and dampers of 1 N·s/m in x and y: two modes
    // of ω_n = √(c/m), ζ = d / (2 √(c m)).
    let json = std::fs::read_to_string(out.join("spring_damper_modes.json")).unwrap();
    let modes: planar_mech::linear::Modes = serde_json::from_str(&json).unwrap();
    let found: Vec<_> = modes.oscillatory().collect();
    assert_eq!(found.len(), 2);
    for m in found {
        // (the finite-difference A at a state of order 1 with gravity: 1e-8 relative)
        assert!((m.natural_frequency - 10f64.sqrt() / TAU).abs() < 1e-7 * m.natural_frequency);
        assert!((m.damping_ratio - 1.0 / (2.0 * 2.5f64.sqrt())).abs() < 1e-7);
    }
    let bode = gearsim(&[
        "bode",
        &model,
        "--input",
        "springDamper.fx",
        "--output",
        "body.x",
        "--out",
        o,
    ]);
    assert_eq!(bode.status.code(), Some(2), "the spring has no input");
    let bad = gearsim(&[
        "bode", &model, "--input", "nothing", "--output", "x", "--out", o,
    ]);
    assert_eq!(bad.status.code(), Some(2));
    let text = String::from_utf8_lossy(&bad.stderr);
    assert!(text.contains("unknown input `nothing`"), "{text}");
    let bad = gearsim(&[
        "campbell",
        &model,
        "--channel",
        "x",
        "--speeds",
        "1:2",
        "--out",
        o,
    ]);
    assert_eq!(bad.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&out);
}
