//! A stiction mesh that starts unloaded takes the direction of its first load without an
//! event (docs/decisions.md §31): on the shipped bench chain every mesh starts at its
//! kinematic speeds with zero force, and every second one is then loaded backwards (its
//! wheel B drives), which used to cost a load-reversal event each.

use examples::models::scaling;
use planar_mech::{simulate, SimulationOptions};

/// Ten meshes, 0.1 s sampled every 10 µs: no load-reversal event, and no mesh's friction
/// ever feeds power into the motion (loss power ≥ 0 at every sample, the first microseconds
/// included, while each load builds up through zero); every mesh carries the load torque's
/// share in the end (its force well above the 11 N at which the direction is decided).
#[test]
fn the_chain_starts_without_load_reversals_and_its_friction_never_feeds_power() {
    let run = simulate(
        scaling::chain(10, 0.0).unwrap(),
        &SimulationOptions::new(0.1, 1e-5),
    )
    .unwrap();
    let reversals: Vec<_> = run
        .events
        .iter()
        .filter(|e| e.mode == "load reversed")
        .collect();
    println!(
        "{} events, {} load reversals",
        run.events.len(),
        reversals.len()
    );
    assert!(reversals.is_empty(), "{reversals:?}");
    for m in 0..10 {
        let loss = run.channel(&format!("m{m}.loss_power")).unwrap();
        let least = loss.iter().copied().fold(f64::INFINITY, f64::min);
        let force = run.last(&format!("m{m}.force")).unwrap();
        println!("m{m}: least loss power {least:e} W, final force {force:.1} N");
        assert!(least >= 0.0, "m{m}: friction fed {least:e} W in");
        assert!(force.abs() > 100.0, "m{m}: {force} N");
    }
}
