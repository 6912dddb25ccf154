//! The channel contract over every element type: a model file holding each element kind of
//! the format (gear mesh, gear set, bearing friction, rotational, translational and planar
//! spring-dampers, elasto-backlash, motor, applied torque and force, wheel on the road,
//! differential, brake) and the components (the drive and the vehicle, with their chassis,
//! tyres, steering and driveshafts) runs — the simulation checks that each element records as
//! many values as it names channels — and every column of the run is full.

use gearsim::model::LoadedModel;
use gearsim::source::Format;

const DEG20: &str = "0.3490658503988659";

fn model() -> String {
    let wheel = |body: &str, teeth: u32, toothing: &str| {
        format!(
            r#"{{"body": "{body}", "teeth": {teeth}, "module": 0.002, "pressure_angle": {DEG20}, "face_width": 0.02, "toothing": "{toothing}"}}"#
        )
    };
    let linear = r#"{"law": "linear", "stiffness_per_width": 2e10, "damping_per_width": 2e7}"#;
    let coulomb = r#"{"law": "coulomb", "mu": 0.05}"#;
    let revolute = |x: f64| format!(r#"{{"joint": "revolute", "offset": [{x}, 0.0]}}"#);
    format!(
        r#"{{
  "bodies": [
    {{"name": "sun", "mass": 0.3, "inertia": 1e-4, "parent": "housing", "joint": {r0}}},
    {{"name": "carrier", "mass": 0.5, "inertia": 5e-4, "parent": "housing", "joint": {r0}}},
    {{"name": "planet", "mass": 0.2, "inertia": 3e-5, "parent": "carrier", "joint": {r42}}},
    {{"name": "ring", "mass": 1.0, "inertia": 4e-3, "parent": "housing", "joint": {{"joint": "rigid", "offset": [0.0, 0.0]}}}},
    {{"name": "pinion", "mass": 0.2, "inertia": 4e-5, "parent": "housing", "joint": {r1}}},
    {{"name": "gear", "mass": 0.8, "inertia": 6e-4, "parent": "housing", "joint": {r16}}},
    {{"name": "slider", "mass": 1.0, "inertia": 0.1, "parent": "housing",
      "joint": {{"joint": "planar", "offset": [0.0, 2.0]}}}},
    {{"name": "hub", "mass": 10.0, "inertia": 1.0, "parent": "housing",
      "joint": {{"joint": "prismatic", "offset": [0.0, 5.0], "axis": [1.0, 0.0]}}}},
    {{"name": "spin", "mass": 0.0, "inertia": 1.0, "parent": "housing", "joint": {r0}}},
    {{"name": "ring_shaft", "mass": 0.0, "inertia": 0.01, "parent": "housing", "joint": {r0}}},
    {{"name": "left", "mass": 0.0, "inertia": 0.5, "parent": "housing", "joint": {r0}}},
    {{"name": "right", "mass": 0.0, "inertia": 0.5, "parent": "housing", "joint": {r0}}}
  ],
  "elements": [
    {{"element": "gear_set", "name": "set", "meshes": [
      {{"name": "sun_planet", "wheel_a": {sun}, "wheel_b": {planet}, "friction": {coulomb}, "stiffness": {linear}}},
      {{"name": "planet_ring", "wheel_a": {planet}, "wheel_b": {ring}, "friction": {coulomb}, "stiffness": {linear}}}],
      "lock_between": ["sun", "ring"]}},
    {{"element": "gear_mesh", "name": "pair", "wheel_a": {pinion}, "wheel_b": {gear}, "friction": {coulomb},
      "stiffness": {linear}, "backlash": 1e-4}},
    {{"element": "bearing_friction", "name": "bearing", "rotor": "sun", "table": [[0.0, 0.01], [10.0, 0.02]], "peak": 1.2}},
    {{"element": "rotational_spring_damper", "name": "shaft", "a": "carrier", "b": "left", "stiffness": 100.0, "damping": 1.0}},
    {{"element": "rotational_elasto_backlash", "name": "coupling", "a": "gear", "b": "right",
      "stiffness": 100.0, "damping": 1.0, "backlash": 0.01}},
    {{"element": "translational_spring_damper", "name": "spring", "a": "housing", "point_a": [0.0, 3.0],
      "b": "slider", "stiffness": 100.0, "damping": 1.0, "rest_length": 0.5}},
    {{"element": "planar_spring_damper", "name": "bushing", "a": "housing", "point_a": [0.0, 2.0], "b": "slider",
      "stiffness": [100.0, 100.0, 10.0], "damping": [1.0, 1.0, 0.1]}},
    {{"element": "motor", "name": "sun_motor", "rotor": "sun", "time_constant": 0.001,
      "reference": {{"signal": "ramp", "height": 1.0, "duration": 0.05}}}},
    {{"element": "applied_torque", "name": "drive", "body": "pinion", "torque": {{"signal": "constant", "value": 0.5}}}},
    {{"element": "applied_force", "name": "push", "body": "slider", "direction": [1.0, 0.0],
      "force": {{"signal": "sine", "amplitude": 1.0, "frequency": 5.0}}}},
    {{"element": "wheel_road", "name": "tyre", "hub": "hub", "wheel": "spin", "radius": 0.3,
      "tyre": {{"law": "dry_friction", "mu_adhesion": 0.8, "mu_slide": 0.4, "v_adhesion": 0.1, "v_slide": 0.3}},
      "normal_load": {{"signal": "constant", "value": 100.0}}}},
    {{"element": "applied_torque", "name": "spin_drive", "body": "spin", "torque": {{"signal": "constant", "value": 2.0}}}},
    {{"element": "differential", "name": "diff", "ring": "ring_shaft", "left": "left", "right": "right",
      "stiffness": 1e4, "damping": 10.0}},
    {{"element": "wheel_brake", "name": "brake", "wheel": "right", "torque": {{"signal": "constant", "value": 0.1}}}}
  ],
  "components": [
    {{"component": "tvd", "prefix": "tvd", "configuration": {{"name": "fixed eta",
      "friction": {{"law": "fixed_efficiency", "efficiency_a_to_b": 0.97, "efficiency_b_to_a": 0.97}},
      "stiffness": {linear}, "backlash": 5e-5}}}},
    {{"component": "vehicle", "maneuver": {{"drive": {{"drive": "central", "torque": {{"signal": "constant", "value": 50.0}}}}}}}}
  ],
  "simulation": {{"end_time": 0.05, "output_interval": 0.005}}
}}"#,
        r0 = revolute(0.0),
        r42 = revolute(0.042),
        r1 = revolute(1.0),
        r16 = revolute(1.06),
        sun = wheel("sun", 24, "external"),
        planet = wheel("planet", 18, "external"),
        ring = wheel("ring", 60, "internal"),
        pinion = wheel("pinion", 20, "external"),
        gear = wheel("gear", 40, "external"),
    )
}

#[test]
fn every_element_type_records_as_many_values_as_it_names_channels() {
    let loaded = LoadedModel::from_text("all.json", &model(), Format::Json).unwrap();
    let built = loaded.build().unwrap_or_else(|e| panic!("{e}"));
    let named = built.channels();
    let run = loaded.run().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(run.channels.len(), named.len());
    for ((name, values), (expected, _)) in run.channels.iter().zip(&run.columns).zip(&named) {
        assert_eq!(&name.0, expected);
        assert_eq!(values.len(), run.time.len(), "channel {}", name.0);
    }
    // One channel of each element kind is there, with a finite value.
    for c in [
        "set.mode",
        "sun_planet.force",
        "pair.flank",
        "bearing.loss_power",
        "shaft.tau",
        "coupling.flank",
        "spring.f",
        "bushing.fx",
        "motor.tau",
        "drive.tau",
        "push.f",
        "tyre.slip",
        "diff.tau",
        "brake.tau",
        "tvd.spur1.force",
        "chassis.vx",
    ] {
        let v = run.last(c).unwrap_or_else(|| panic!("no channel `{c}`"));
        assert!(v.is_finite(), "{c} = {v}");
    }
}
