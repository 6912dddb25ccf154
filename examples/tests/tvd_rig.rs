//! The TVD rig: every Table 1 configuration loads from its file and runs the paper's maneuver;
//! in the DIN 3990 configuration the differential sticks at low speed under preload.

use examples::cli::ExampleArgs;
use examples::models::tvd_rig;
use examples::reference::Trajectories;

#[test]
fn configurations_run_and_the_din3990_differential_sticks() {
    let args = ExampleArgs {
        out: std::env::temp_dir().join(format!("gear-tvd-rig-{}", std::process::id())),
        quick: true,
    };
    let din = tvd_rig::run(&args).unwrap();
    // Statistics and events are reported for every mesh element: the two spur stages, the
    // four superimposing meshes and the Ravigneaux set (its four meshes stick together).
    assert!(din.statistics.steps > 0);
    let elements: Vec<&str> = din
        .statistics
        .events_per_element
        .iter()
        .map(|(n, _)| n.as_str())
        .filter(|n| n.starts_with("tvd."))
        .collect();
    assert_eq!(elements.len(), 7, "{elements:?}");
    assert!(elements.contains(&"tvd.rav"));
    let stuck: Vec<_> = din
        .events
        .iter()
        .filter(|e| e.element == "tvd.rav" && e.mode == "stuck")
        .collect();
    println!("differential entering stuck: {} times", stuck.len());
    assert!(!stuck.is_empty(), "the differential never stuck");
    for file in [
        "tvd_rig.csv",
        "tvd_rig_fixed_eta.csv",
        "tvd_rig_fixed_eta_backlash.csv",
    ] {
        let csv = Trajectories::read(&args.out.join(file)).unwrap();
        for name in [
            "main_motor.w",
            "diff_motor.w",
            "wheel_left.w",
            "wheel_right.w",
            "wheel_left.tau",
            "wheel_right.tau",
            "tvd.rav.sl_pl.mode",
            "tvd.rav.mode",
        ] {
            assert!(csv.signal(name).is_some(), "{file} lacks {name}");
        }
        let modes = csv.names.iter().filter(|n| n.ends_with(".mode")).count();
        assert_eq!(
            modes, 11,
            "{file}: one mode column per contact and the set's"
        );
    }
}
