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

/// The rig's model files hold the Table 1 configurations of `vehicle/data/` and the motor
/// torques of the paper's maneuver, exactly.
#[test]
fn the_model_files_hold_table_1_and_the_paper_maneuver() {
    use gearsim::model::{ComponentSpec, ElementSpec};
    use vehicle::tvd::{paper_maneuver, table1};
    for ((stem, config), (file_stem, file)) in
        table1().unwrap().into_iter().zip(tvd_rig::CONFIGURATIONS)
    {
        assert_eq!(stem, file_stem);
        let loaded = tvd_rig::load(file, None).unwrap();
        let m = &loaded.model;
        assert_eq!(m.simulation.end_time, 10.0, "{file}");
        let [ComponentSpec::Tvd(tvd)] = &m.components[..] else {
            panic!("{file}: one tvd component expected");
        };
        assert_eq!(
            serde_json::to_value(&tvd.configuration).unwrap(),
            serde_json::to_value(&config).unwrap(),
            "{file}"
        );
        assert_eq!(
            tvd_rig::configuration_name(&loaded),
            Some(config.name.as_str())
        );
        let motor = |name: &str| {
            m.elements
                .iter()
                .find_map(|e| match e {
                    ElementSpec::Motor(s) if s.name == name => Some(s.reference.clone()),
                    _ => None,
                })
                .unwrap()
        };
        assert_eq!(
            motor("main_motor"),
            paper_maneuver::main_motor_torque(),
            "{file}"
        );
        assert_eq!(
            motor("diff_motor"),
            paper_maneuver::diff_motor_torque(),
            "{file}"
        );
    }
}
