//! The torque vectoring drive: Willis relations, the lossless torque split and k_TV, the
//! fixed-efficiency power path, and bad parameters.

use approx::assert_relative_eq;
use gear_core::{FrictionLaw, StiffnessLaw};
use gear_elasticity::Linear;
use gear_friction::{FixedEfficiency, NoFriction};
use planar_mech::{
    simulate, BodySpec, ModelBuilder, Motion, Motor, RotationalSpringDamper, Run, Signal,
    SimulationOptions, HOUSING,
};
use vehicle::tvd::{add_tvd, ideal, MeshConfiguration, TvdError, TvdParameters};

fn config(friction: Box<dyn FrictionLaw>) -> MeshConfiguration {
    let stiffness: Box<dyn StiffnessLaw> = Box::new(Linear::default());
    MeshConfiguration::uniform("test", friction, stiffness, 0.0)
}

/// The drive with its outputs coupled to shafts turning at prescribed speeds, torques
/// `main` and `diff` on the motors; returns the run at steady state.
fn rig(config: &MeshConfiguration, left: f64, right: f64, main: f64, diff: f64) -> Run {
    let p = TvdParameters::shipped().unwrap();
    let mut m = ModelBuilder::new();
    let ports = add_tvd(&mut m, &p, config, "tvd").unwrap();
    let ramp = |w: f64| Signal::Ramp {
        height: w,
        duration: 0.05,
        offset: 0.0,
        start_time: 0.0,
    };
    m.body(BodySpec::shaft("wheel_left", 1.0).driven(Motion::Speed { signal: ramp(left) }))
        .body(BodySpec::shaft("wheel_right", 1.0).driven(Motion::Speed {
            signal: ramp(right),
        }))
        .element(RotationalSpringDamper::new(
            "shaft_left",
            &ports.left_output,
            "wheel_left",
            1e6,
            1e3,
        ))
        .element(RotationalSpringDamper::new(
            "shaft_right",
            &ports.right_output,
            "wheel_right",
            1e6,
            1e3,
        ))
        .element(Motor::new(
            "main_motor",
            &ports.main_motor_shaft,
            HOUSING,
            Signal::constant(main),
            1e-3,
        ))
        .element(Motor::new(
            "diff_motor",
            &ports.diff_motor_shaft,
            HOUSING,
            Signal::constant(diff),
            1e-3,
        ));
    let options = SimulationOptions {
        rtol: 1e-9,
        atol: 1e-11,
        ..SimulationOptions::new(0.4, 1e-3)
    };
    simulate(m.build().unwrap(), &options).unwrap()
}

#[test]
fn parameters_assemble_and_ratios_are_in_range() {
    let p = TvdParameters::shipped().unwrap();
    let i = ideal::spur_ratio(&p);
    assert!((8.0..=11.0).contains(&i), "overall ratio {i}");
    assert_relative_eq!(
        ideal::small_sun_ratio(&p) - ideal::large_sun_ratio(&p),
        2.0,
        epsilon = 1e-12
    );
    println!("overall ratio {i}, k_TV = {}", ideal::amplification(&p));
}

#[test]
fn willis_relations_of_every_unit() {
    let p = TvdParameters::shipped().unwrap();
    for (left, right) in [(20.0, 20.0), (22.0, 18.0)] {
        let r = rig(&config(Box::new(NoFriction)), left, right, 0.0, 0.0);
        let w = |n: &str| r.last(n).unwrap();
        let ideal = ideal::speeds(&p, left, right);
        println!("{left}/{right}: {}", r.statistics);
        assert_relative_eq!(w("tvd.ring.w"), ideal.ring, max_relative = 1e-6);
        assert_relative_eq!(w("tvd.carrier.w"), ideal.carrier, max_relative = 1e-6);
        assert_relative_eq!(
            w("tvd.sup_ring.w"),
            ideal.superimposing_ring,
            max_relative = 1e-6
        );
        assert_relative_eq!(
            w("tvd.main_pinion.w"),
            ideal.main_motor,
            max_relative = 1e-6
        );
        if left == right {
            assert!(
                w("tvd.diff_motor.w").abs() <= 1e-9 * left,
                "diff motor {}",
                w("tvd.diff_motor.w")
            );
        } else {
            assert_relative_eq!(w("tvd.diff_motor.w"), ideal.diff_motor, max_relative = 1e-6);
        }
    }
}

#[test]
fn lossless_torque_split_and_amplification() {
    let p = TvdParameters::shipped().unwrap();
    let k_tv = ideal::amplification(&p);
    let (main, w) = (10.0, 20.0);
    let even = rig(&config(Box::new(NoFriction)), w, w, main, 0.0);
    // The coupling's τ acts −τ on the wheel shaft (its second body).
    let wheel = |run: &Run, side: &str| -run.last(&format!("shaft_{side}.tau")).unwrap();
    let (l, r) = (wheel(&even, "left"), wheel(&even, "right"));
    assert_relative_eq!(l, r, max_relative = 1e-4);
    assert_relative_eq!(l + r, main * ideal::spur_ratio(&p), max_relative = 1e-4);
    let diff = 2.0;
    let shifted = rig(&config(Box::new(NoFriction)), w, w, main, diff);
    let (l, r) = (wheel(&shifted, "left"), wheel(&shifted, "right"));
    let ratio = (l - r) / diff;
    println!("ΔT/T_d = {ratio}, k_TV = {k_tv}");
    assert_relative_eq!(ratio.abs(), k_tv, max_relative = 1e-3);
    // Power balance: motors in = wheels out (lossless, steady, diff motor at rest).
    let p_in =
        main * shifted.last("main_motor.w").unwrap() + diff * shifted.last("diff_motor.w").unwrap();
    let p_out = l * w + r * w;
    assert_relative_eq!(p_in, p_out, max_relative = 1e-4);
}

#[test]
fn fixed_efficiency_power_path() {
    let w = 20.0;
    let r = rig(
        &config(Box::new(FixedEfficiency::default())),
        w,
        w,
        10.0,
        0.0,
    );
    let p_in = 10.0 * r.last("main_motor.w").unwrap();
    let p_out = -(r.last("shaft_left.tau").unwrap() + r.last("shaft_right.tau").unwrap()) * w;
    println!("efficiency {}", p_out / p_in);
    // Two spur stages on the power path; the differential turns as a block, the
    // superimposing gear carries no torque.
    assert_relative_eq!(p_out / p_in, 0.97 * 0.97, epsilon = 1e-3);
}

#[test]
fn bad_parameters_are_named() {
    let good = TvdParameters::shipped().unwrap();
    let mut p = good.clone();
    p.ravigneaux.long_pinion = 15;
    assert!(
        matches!(
            p.validate(),
            Err(TvdError::PlanetDoesNotFit {
                field: "long_pinion",
                ..
            })
        ),
        "{:?}",
        p.validate()
    );
    let mut p = good.clone();
    p.superimposing.planet_sets = 5;
    assert!(
        matches!(
            p.validate(),
            Err(TvdError::CannotAssemble { planets: 5, .. })
        ),
        "{:?}",
        p.validate()
    );
    let mut p = good.clone();
    p.ravigneaux.gears.face_width = 0.0;
    assert!(p
        .validate()
        .unwrap_err()
        .to_string()
        .contains("ravigneaux.gears.face_width"));
    let mut p = good.clone();
    p.coupling.stiffness = -1e7;
    let e = p.validate().unwrap_err().to_string();
    assert!(
        e.contains("coupling.stiffness") && e.contains("-10000000"),
        "{e}"
    );
    let mut p = good;
    p.superimposing.planet_sets = 4;
    assert!(matches!(
        p.validate(),
        Err(TvdError::PlanetDoesNotFit { .. }) | Err(TvdError::CannotAssemble { .. })
    ));
    let e = TvdParameters::from_json("x.json", "{\"spur_train\": 3}")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("x.json:1:"), "{e}");
}
