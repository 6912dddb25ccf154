//! A solver failure names its time and cause, the last event, the modes of the switching
//! elements and the element whose force went non-finite; a monitor can stop a run.

mod common;

use common::*;
use gear_core::{FrictionLaw, GearError, MeshState};
use planar_mech::{
    simulate, simulate_with, AppliedTorque, Control, GearMesh, ModelBuilder, Signal,
    SimulationError, SimulationOptions, SolverContext,
};
use serde::{Deserialize, Serialize};

/// A broken user law: a constant friction force (with stiction) that turns NaN once the mesh
/// slides faster than `speed`.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct NanAbove {
    speed: f64,
}

#[typetag::serde(name = "test_nan_above")]
impl FrictionLaw for NanAbove {
    fn sliding_force(&self, mesh: &MeshState) -> f64 {
        if mesh.sliding_speed.abs() > self.speed {
            f64::NAN
        } else {
            1.0
        }
    }

    fn static_force(&self, _mesh: &MeshState, _direction: f64) -> Option<f64> {
        Some(1.0)
    }

    fn validate(&self) -> Result<(), GearError> {
        Ok(())
    }
}

#[test]
fn a_solver_failure_names_the_non_finite_element_the_last_event_and_the_modes() {
    let p = pair(20, 40, false);
    let [a, b] = spur_bodies(p.nominal_centre_distance, 1e-3, 4e-3);
    let law = Box::new(NanAbove { speed: 0.01 });
    let mut m = ModelBuilder::new();
    m.body(a)
        .body(b)
        .element(GearMesh::new(
            "mesh",
            "a",
            "b",
            lossy_contact(p, law, 1e8, 2e3),
        ))
        .element(AppliedTorque::new(
            "drive",
            "a",
            Signal::Ramp {
                height: 1.0,
                duration: 0.1,
                offset: 0.0,
                start_time: 0.0,
            },
        ));
    let err = simulate(m.build().unwrap(), &SimulationOptions::new(1.0, 1e-3)).unwrap_err();
    println!("{err}");
    let SimulationError::Solver { time, context, .. } = &err else {
        panic!("a solver failure expected: {err}");
    };
    let SolverContext {
        non_finite,
        last_event,
        modes,
    } = context.as_ref();
    // The mesh broke away (its only event), slid, and its friction went NaN.
    let event = last_event.as_ref().expect("the break-away");
    assert_eq!((event.element.as_str(), event.mode), ("mesh", "forward"));
    assert!(event.time < *time && *time < 1.0, "{time}");
    assert_eq!(modes, &[("mesh".to_string(), "forward")]);
    let culprit = non_finite.as_ref().expect("the element that gave NaN");
    assert_eq!(
        (culprit.element.as_str(), culprit.mode),
        ("mesh", "forward")
    );
    let text = err.to_string();
    assert!(
        text.contains("element `mesh` (forward) gave a non-finite force or torque"),
        "{text}"
    );
}

#[test]
fn a_monitor_sees_time_advance_and_stops_the_run_where_it_says() {
    let p = pair(20, 40, false);
    let [a, b] = spur_bodies(p.nominal_centre_distance, 1e-3, 4e-3);
    let law = Box::new(NanAbove {
        speed: f64::INFINITY,
    });
    let mut m = ModelBuilder::new();
    m.body(a)
        .body(b)
        .element(GearMesh::new(
            "mesh",
            "a",
            "b",
            lossy_contact(p, law, 1e8, 2e3),
        ))
        .element(AppliedTorque::new("drive", "a", Signal::constant(1.0)));
    let mut seen = vec![];
    let err = simulate_with(
        m.build().unwrap(),
        &SimulationOptions::new(1.0, 1e-3),
        &mut |t| {
            seen.push(t);
            if t > 0.01 {
                Control::Stop("enough".into())
            } else {
                Control::Continue
            }
        },
    )
    .unwrap_err();
    let SimulationError::Stopped { time, reason } = &err else {
        panic!("a stopped run expected: {err}");
    };
    assert_eq!(reason, "enough");
    assert!(*time > 0.01 && *time < 0.1, "{time}");
    assert!(
        seen.windows(2).all(|w| w[1] >= w[0]),
        "time never goes back"
    );
    assert_eq!(seen.last(), Some(time));
}
