//! The stick-slip study (`examples/models/figures/stick_slip_study/*.json`, not a paper
//! figure): a tooth friction that falls with speed inside the differential's sliding range
//! (Stribeck, μ_S = 0.2 → μ_C = 0.05 at v_S = 0.1 mm/s) makes the pre-loaded Ravigneaux set stick and slip against
//! the elastic driveshafts — a saw-tooth wheel torque; the same sliding friction without the
//! static peak (Coulomb μ = 0.05) slides steadily; ten times stiffer, damped driveshafts
//! shrink the oscillation.

use examples::figures::car_figures::uniform;
use examples::figures::car_runs::{car_scenario, simulate_all};

#[test]
fn friction_falling_with_speed_makes_the_differential_stick_slip_against_elastic_driveshafts() {
    let scenario = car_scenario("stick_slip_study").unwrap();
    let end = 4.0;
    let runs = simulate_all(scenario.runs, Some(end)).unwrap();
    let measures: Vec<(usize, f64)> = runs
        .iter()
        .map(|r| {
            // Stick phases of the Ravigneaux set while T_d = 5 N·m (2–4 s).
            let sticks = r
                .run
                .events
                .iter()
                .filter(|e| e.element == "tvd.rav" && e.mode == "stuck" && e.time > 2.05)
                .count();
            // The wheel torque's oscillation about its 0.2 s moving mean, clear of the T_d step.
            let torque = uniform(&r.run, "driveshaft_rr.tau", end).unwrap();
            let oscillation = torque.oscillation(0.2, 2.2, 3.9);
            println!(
                "{}: {sticks} stick phases, oscillation {oscillation:.3} N·m",
                r.label
            );
            (sticks, oscillation)
        })
        .collect();
    let [(coulomb_sticks, coulomb), (stribeck_sticks, stribeck), (_, stiff)] = measures[..] else {
        panic!("three runs expected, got {}", measures.len());
    };
    assert!(stribeck_sticks >= 8, "{stribeck_sticks} stick phases");
    assert!(coulomb_sticks <= 1, "{coulomb_sticks} stick phases");
    assert!(stribeck > 5.0 * coulomb, "{stribeck} vs {coulomb} N·m");
    assert!(stiff < stribeck / 3.0, "{stiff} vs {stribeck} N·m");
}
