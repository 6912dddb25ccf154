//! The DIN 3990 design maps (`examples/studies/din_*_map.json`): the standard-faithful column
//! — hold and static limit at 0.684 m/s — does not stick-slip: its wheel-torque oscillation
//! stays within 1.3× that of *Fixed eta* at the same driveshafts, nominal and stiff. With the
//! static limit at twice the sliding μ (beyond the standard, μ_s ≈ 0.23–0.32) the nominal
//! driveline stick-slips — ≥ 3 stick phases of the Ravigneaux set per second over 2–10 s,
//! oscillation ≥ 2× *Fixed eta* — and stiff, damped driveshafts remove it (≤ 1.3×).

use std::path::Path;

use gearsim::study::{CaseResult, Study};
use rayon::prelude::*;
use serde_json::Value;

fn study(name: &str) -> Study {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/studies")
        .join(name);
    Study::read(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// The value of measure `name` in `r`.
fn measure(s: &Study, r: &CaseResult, name: &str) -> f64 {
    let i = s.file.measures.iter().position(|m| m.name == name).unwrap();
    r.measures[i].unwrap_or_else(|| panic!("case {}: {}", r.id, r.error))
}

/// Runs, in parallel, the case of `study` at `first` (the first axis's value) and driveshaft
/// factors (k, d), and its *Fixed eta* baseline, for each of `shafts`; returns per shaft
/// column (DIN result, Fixed eta result).
fn run_column(s: &Study, first: f64, shafts: &[(f64, f64)]) -> Vec<(CaseResult, CaseResult)> {
    let numbers = |v: &[Value]| v.iter().map(Value::as_f64).collect::<Vec<_>>();
    let picks: Vec<_> = shafts
        .iter()
        .map(|&(k, d)| {
            let case = s
                .cases
                .iter()
                .find(|c| numbers(&c.values) == [Some(first), Some(k), Some(d)])
                .expect("the case");
            let baseline = s
                .baselines
                .iter()
                .find(|b| numbers(&b.values[1..]) == [Some(k), Some(d)])
                .expect("its Fixed eta baseline");
            (case, baseline)
        })
        .collect();
    picks
        .par_iter()
        .map(|(case, baseline)| (s.run_case(case, None), s.run_case(baseline, None)))
        .collect()
}

fn report(s: &Study, what: &str, (din, fixed): &(CaseResult, CaseResult)) -> (f64, f64) {
    let ratio = measure(s, din, "oscillation") / measure(s, fixed, "oscillation");
    let sticks = measure(s, din, "stick_phases_per_s");
    println!(
        "{what}: DIN oscillation {:.3} N·m, Fixed eta {:.3} N·m, ratio {ratio:.3}; stick phases \
         {sticks:.2}/s, stuck {:.2}, split {:.3}",
        measure(s, din, "oscillation"),
        measure(s, fixed, "oscillation"),
        measure(s, din, "stuck_fraction"),
        measure(s, din, "split"),
    );
    (ratio, sticks)
}

#[test]
fn the_standard_din_column_does_not_stick_slip() {
    let s = study("din_low_speed_map.json");
    let runs = run_column(&s, 0.684, &[(1.0, 1.0), (10.0, 10.0)]);
    for (what, r) in ["nominal shafts", "stiff shafts"].iter().zip(&runs) {
        let (ratio, _) = report(&s, what, r);
        assert!(ratio < 1.3, "{what}: {ratio}");
    }
}

#[test]
fn a_static_limit_twice_the_sliding_friction_stick_slips_until_the_shafts_are_stiff() {
    let s = study("din_static_ratio_map.json");
    let ratio_axis = &s.file.axes[0];
    let values = ratio_axis.values().unwrap();
    let labels = ratio_axis.labels.as_ref().unwrap();
    let twice = values[labels.iter().position(|&l| l == 2.0).unwrap()]
        .as_f64()
        .unwrap();
    let runs = run_column(&s, twice, &[(1.0, 1.0), (10.0, 10.0)]);
    let (nominal, sticks) = report(&s, "static 2× sliding, nominal shafts", &runs[0]);
    assert!(sticks >= 3.0 && nominal >= 2.0, "{sticks}/s, {nominal}×");
    let (stiff, _) = report(&s, "static 2× sliding, stiff shafts", &runs[1]);
    assert!(stiff <= 1.3, "{stiff}×");
}
