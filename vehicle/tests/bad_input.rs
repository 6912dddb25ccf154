//! Bad input gives a typed error naming the field and the value; never a panic.

use gear_core::InvalidParameter;
use planar_mech::{BodySpec, Joint, ModelBuilder, ModelError, Signal, HOUSING};
use vehicle::{
    DryFriction, MagicFormula, Maneuver, SlipBased, SteeringInput, TyreLaw, Vehicle, VehicleError,
    VehicleParameters, WheelRoad,
};

/// Builds the default vehicle with `change` applied and returns the error.
fn error_of(change: impl FnOnce(&mut VehicleParameters, &mut Maneuver)) -> VehicleError {
    let (mut p, mut m) = (VehicleParameters::default(), Maneuver::default());
    change(&mut p, &mut m);
    Vehicle::new(p, m).model().unwrap_err()
}

fn assert_names(e: &VehicleError, field: &str, value: f64) {
    match e {
        VehicleError::InvalidParameter(InvalidParameter {
            field: f, value: v, ..
        }) => {
            assert_eq!(f, field, "{e}");
            assert!(v == &value || (v.is_nan() && value.is_nan()), "{e}");
        }
        other => panic!("not an invalid parameter: {other}"),
    }
    let text = e.to_string();
    assert!(text.contains(field), "{text}");
}

#[test]
fn non_positive_sizes_are_rejected_by_name() {
    type Setter = fn(&mut VehicleParameters, f64);
    let cases: [(&str, f64, Setter); 6] = [
        ("vehicle.mass", 0.0, |p, v| p.mass = v),
        ("vehicle.mass", -1000.0, |p, v| p.mass = v),
        ("vehicle.wheel_radius", 0.0, |p, v| p.wheel_radius = v),
        ("vehicle.wheelbase", -2.6, |p, v| p.wheelbase = v),
        ("vehicle.track", 0.0, |p, v| p.track = v),
        ("vehicle.motor.time_constant", 0.0, |p, v| {
            p.motor.time_constant = v
        }),
    ];
    for (field, value, set) in cases {
        let e = error_of(|p, _| set(p, value));
        println!("{e}");
        assert_names(&e, field, value);
    }
    let e = error_of(|p, _| p.cog_to_front_axle = 3.0);
    assert_names(&e, "vehicle.cog_to_front_axle", 3.0);
}

#[test]
fn sliding_friction_above_adhesion_is_rejected_where_the_law_forbids_it() {
    let e = error_of(|p, _| {
        p.tyre = Box::new(SlipBased {
            mu_slide: 1.2,
            ..SlipBased::car_dry()
        })
    });
    println!("{e}");
    assert_names(&e, "vehicle.tyre.mu_slide", 1.2);
    let e = DryFriction::new(0.5, 0.9, 0.1, 0.3).unwrap_err();
    assert_names(&e, "mu_slide", 0.9);
    let e = DryFriction::new(0.8, 0.4, 0.3, 0.3).unwrap_err();
    assert_names(&e, "v_slide", 0.3);
    // The Magic Formula has no sliding coefficient; its shape must not reverse the force.
    let mf = MagicFormula {
        peak: 1.0,
        longitudinal: vehicle::MagicFormulaShape {
            shape: 2.5,
            ..vehicle::MagicFormulaShape::DRY_TARMAC
        },
        ..MagicFormula::default()
    };
    assert_names(&mf.validate().unwrap_err(), "longitudinal.shape", 2.5);
}

#[test]
fn negative_suspension_rates_are_rejected() {
    let e = error_of(|p, _| p.suspension.rear_rate = -24e3);
    println!("{e}");
    assert_names(&e, "vehicle.suspension.rear_rate", -24e3);
    let e = error_of(|p, _| p.suspension.front_damping = -1.0);
    assert_names(&e, "vehicle.suspension.front_damping", -1.0);
}

#[test]
fn nan_anywhere_is_rejected_by_name() {
    let e = error_of(|p, _| p.cog_height = f64::NAN);
    assert_names(&e, "vehicle.cog_height", f64::NAN);
    assert!(e.to_string().contains("NaN"), "{e}");
    let e = error_of(|p, _| p.aero.drag_coefficient = f64::NAN);
    assert_names(&e, "vehicle.aero.drag_coefficient", f64::NAN);
    let e = error_of(|_, m| m.initial_speed = f64::NAN);
    assert_names(&e, "maneuver.initial_speed", f64::NAN);
    let e = error_of(|_, m| {
        m.steering = SteeringInput::Angle {
            signal: Signal::Sum {
                terms: vec![Signal::constant(0.0), Signal::constant(f64::NAN)],
            },
        }
    });
    println!("{e}");
    assert_names(&e, "maneuver.steering.signal.terms[1].value", f64::NAN);
    let e = error_of(|p, _| {
        p.tyre = Box::new(SlipBased {
            s_adhesion: f64::NAN,
            ..SlipBased::default()
        })
    });
    assert_names(&e, "vehicle.tyre.s_adhesion", f64::NAN);
}

#[test]
fn a_wheel_element_names_its_bad_fields() {
    let build = |radius: f64, load: f64, law: Box<dyn TyreLaw>| {
        let mut m = ModelBuilder::new();
        m.body(BodySpec::new(
            "hub",
            1.0,
            1.0,
            HOUSING,
            Joint::Planar { offset: [0.0, 0.0] },
        ))
        .body(BodySpec::shaft("spin", 1.0))
        .element(WheelRoad::new("wheel", "hub", "spin", radius, law, load));
        m.build().unwrap_err()
    };
    let e = build(0.0, 100.0, Box::<DryFriction>::default());
    assert_eq!(
        e,
        ModelError::InvalidParameter(InvalidParameter::new("wheel.radius", 0.0, "finite and > 0"))
    );
    let e = build(0.3, f64::NAN, Box::<DryFriction>::default()).to_string();
    assert!(
        e.contains("wheel.normal_load.value") && e.contains("NaN"),
        "{e}"
    );
    let bad = DryFriction {
        mu_slide: 0.9,
        ..DryFriction::default()
    };
    let e = build(0.3, 100.0, Box::new(bad)).to_string();
    assert!(e.contains("wheel.law.mu_slide") && e.contains("0.9"), "{e}");
    let e = serde_json::from_str::<VehicleParameters>(r#"{"mass": 1000, "masss": 2}"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("masss"), "{e}");
}
