//! The paper's full model (vehicle + TVD + motors, free steering) under its maneuver. (The
//! figure runs' own tests, on their model files, are in `examples/tests/car_figures.rs`.)

use planar_mech::{simulate, SimulationOptions};
use vehicle::tvd::{TvdCarRun, TvdParameters};

/// The paper's own friction, the Forward / Stuck / Backward machine of the unregularised
/// Table 1 *DIN 3990 with backlash* laws, in the full car: the Ravigneaux meshes stick and
/// slip together as one gear set (per-mesh machines chattered at 1.014 s, docs/decisions.md
/// §15), so 3 s of the maneuver run through the T_d step at 2 s; the differential sticks and
/// breaks away, and every mesh's friction dissipates. (Power flows in only briefly: on the
/// signed load s·F inside the 0.1 N load-direction hysteresis, docs/decisions.md §9, and
/// while a set mesh the lock does not hold still creeps against the set's slide just after
/// a break-away — at most a few % of the mesh's peak loss.)
#[test]
fn the_car_runs_the_unregularised_state_machine() {
    let drive = TvdParameters::shipped().unwrap();
    let (_, din) = vehicle::tvd::table1()
        .unwrap()
        .into_iter()
        .find(|(stem, _)| *stem == "din3990_backlash")
        .unwrap();
    let (model, ports) = TvdCarRun::paper_maneuver(din).model(&drive).unwrap();
    let options = SimulationOptions {
        rtol: 1e-6,
        atol: 1e-9,
        ..SimulationOptions::new(3.0, 1e-3)
    };
    let result = simulate(model, &options).unwrap();
    let modes: Vec<&str> = result
        .events
        .iter()
        .filter(|e| e.element == "tvd.rav")
        .map(|e| e.mode)
        .collect();
    println!(
        "{} events, {} of the Ravigneaux set; {}",
        result.events.len(),
        modes.len(),
        result.statistics
    );
    assert!(modes.contains(&"stuck"));
    assert!(modes.iter().any(|m| matches!(*m, "forward" | "backward")));
    for mesh in &ports.meshes {
        let power = result.channel(&format!("{mesh}.loss_power")).unwrap();
        let (least, most) = power
            .iter()
            .fold((0.0f64, 0.0f64), |(l, m), &p| (l.min(p), m.max(p)));
        let dissipated: f64 = power.iter().sum::<f64>() * 1e-3;
        println!("{mesh}: loss power {least:.2e} … {most:.3} W, {dissipated:.3} J");
        assert!(dissipated > 0.0, "{mesh}: {dissipated} J");
        assert!(
            least > -0.05 * most,
            "{mesh}: {least} W against a peak of {most} W"
        );
    }
}
