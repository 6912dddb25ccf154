//! The model files of `examples/models` that no example runs (`gearsim run` them): the spur
//! pairs `spur_pair_{coulomb,stribeck}.json` and the single car runs `tvd_car_*.json`.

use examples::model_files;
use gear_core::{PairGeometry, WheelParameters};
use planar_mech::Run;

/// Time and row of the last switch of `mesh.mode` from stuck (0) to forward (1).
fn breakaway(run: &Run) -> (f64, usize) {
    let mode = run.channel("mesh.mode").unwrap();
    let row = (1..mode.len())
        .rev()
        .find(|&i| mode[i - 1] == 0.0 && mode[i] == 1.0)
        .expect("the mesh never broke away");
    (run.time[row], row)
}

/// The breakaway instant for coefficient μ: the drive τ_A = τ₀ + c t (τ₀ = L r_a / r_b,
/// c = 1 N·m/s) reaches τ* = L (r_a + q) / (r_b − q) with the moment factor
/// q(μ) = (1 − η) r_a r_b / (η r_b + r_a), η = 1 − μ H_V (see the plugin's
/// tests/breakaway.rs for the derivation).
fn predicted_breakaway(mu: f64) -> f64 {
    let (alpha, module, width, load, rate) = (20f64.to_radians(), 2e-3, 0.02, 10.0, 1.0);
    let a = WheelParameters::external(20, module, alpha, width)
        .build("a")
        .unwrap();
    let b = WheelParameters::external(40, module, alpha, width)
        .build("b")
        .unwrap();
    let pair = PairGeometry::new(a, b).unwrap();
    let h_v = pair
        .at_centre_distance(pair.nominal_centre_distance)
        .unwrap()
        .loss_factor;
    let (r_a, r_b) = (pair.wheel_a.base_radius, pair.wheel_b.base_radius);
    let eta = 1.0 - mu * h_v;
    let q = (1.0 - eta) * r_a * r_b / (eta * r_b + r_a);
    (load * (r_a + q) / (r_b - q) - load * r_a / r_b) / rate
}

/// The spur pairs: a 20/40 pair under a 10 N·m load on B, the drive on A ramped at 1 N·m/s
/// from the balancing 5 N·m. The plugin law `stribeck_friction::Stribeck` runs from a model
/// file and differs from plain Coulomb (μ = μ_C) as μ(v) predicts: breakaway at the static
/// peak μ_S, sliding at μ_C far above v_S.
#[test]
fn stribeck_pair_breaks_away_at_mu_s_and_slides_at_mu_c_as_coulomb() {
    stribeck_friction::link();
    let run = |file: &str| model_files::load(file).unwrap().run().unwrap();
    let stribeck = run("spur_pair_stribeck.json");
    let coulomb = run("spur_pair_coulomb.json");
    let (mu_s, mu_c) = (0.1, 0.05);
    let (t_s, row_s) = breakaway(&stribeck);
    let (t_c, row_c) = breakaway(&coulomb);
    let (p_s, p_c) = (predicted_breakaway(mu_s), predicted_breakaway(mu_c));
    println!(
        "breakaway: Stribeck {t_s:.9} s (predicted {p_s:.9} s), Coulomb {t_c:.9} s (predicted {p_c:.9} s)"
    );
    // Event rows carry the located instant (the output grid is 1 ms); the start-up transient
    // of the undeformed mesh has died out long before.
    assert!((t_s - p_s).abs() < 1e-6 * p_s, "Stribeck {t_s} vs {p_s}");
    assert!((t_c - p_c).abs() < 1e-6 * p_c, "Coulomb {t_c} vs {p_c}");
    assert!(t_c < 0.6 * t_s);
    // At breakaway the Stribeck mesh holds the μ_S friction, about twice Coulomb's μ_C.
    let friction_at = |r: &Run, row: usize| r.channel("mesh.friction").unwrap()[row];
    let ratio = friction_at(&stribeck, row_s) / friction_at(&coulomb, row_c);
    assert!(
        ratio > 1.8 && ratio < 2.2,
        "friction ratio at breakaway {ratio}"
    );
    // Far above v_S both slide with the μ_C force.
    let (f_s, f_c) = (
        stribeck.last("mesh.friction").unwrap(),
        coulomb.last("mesh.friction").unwrap(),
    );
    assert!(stribeck.last("a.w").unwrap() > 100.0);
    assert!((f_s - f_c).abs() < 1e-6 * f_c, "{f_s} vs {f_c}");
}

/// The wheels' masses are those of steel discs of the reference radius (20 mm face width),
/// and wheel B sits at the nominal centre distance, exactly.
#[test]
fn the_pair_files_hold_steel_discs_at_the_nominal_centre_distance() {
    stribeck_friction::link();
    let a = WheelParameters::external(20, 2e-3, 20f64.to_radians(), 0.02)
        .build("a")
        .unwrap();
    let b = WheelParameters::external(40, 2e-3, 20f64.to_radians(), 0.02)
        .build("b")
        .unwrap();
    let masses =
        [a.reference_radius, b.reference_radius].map(|r| examples::models::steel_disc(r, 0.02).0);
    let centre = PairGeometry::new(a, b).unwrap().nominal_centre_distance;
    for file in ["spur_pair_coulomb.json", "spur_pair_stribeck.json"] {
        let bodies = model_files::load(file).unwrap().model.bodies;
        assert_eq!([bodies[0].mass, bodies[1].mass], masses, "{file}");
        assert_eq!(
            bodies[1].joint,
            planar_mech::Joint::revolute(centre, 0.0),
            "{file}"
        );
    }
}

/// The single car runs keep their output channels: *Fixed eta* (smoothed) rolls off without
/// a friction event; with the bare *DIN 3990* laws the Ravigneaux set sticks and slips through
/// the T_d step at 2 s.
#[test]
fn the_car_files_run_with_their_channels() {
    for (file, end) in [
        ("tvd_car_fixed_eta.json", 0.5),
        ("tvd_car_din3990_state_machine.json", 2.5),
    ] {
        let loaded = model_files::load(file).unwrap();
        assert_eq!(loaded.model.simulation.end_time, end, "{file}");
        let run = loaded.run().unwrap();
        let names: Vec<&str> = run.channels.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, loaded.model.output.channels, "{file}");
        assert_eq!(run.time.last(), Some(&end), "{file}");
        assert!(run.last("chassis.vx").unwrap() > 0.0, "{file}");
        let stuck = run
            .events
            .iter()
            .filter(|e| e.element == "tvd.rav" && e.mode == "stuck")
            .count();
        println!(
            "{file}: {} events, the set stuck {stuck} times",
            run.events.len()
        );
        if file.contains("din3990") {
            assert!(stuck > 0, "{file}");
        } else {
            assert!(run.events.is_empty(), "{file}");
        }
    }
}
