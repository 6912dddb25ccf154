//! The vehicle's right-hand side (chassis, tyres, suspension states) does not allocate.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use planar_mech::{Dynamics, Signal};
use vehicle::{DriveInput, Maneuver, SteeringInput, Vehicle, VehicleParameters};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Only the measuring thread counts (the test harness allocates on its own threads).
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn vehicle_rhs_and_jvp_do_not_allocate() {
    for (drive, steering) in [
        (
            DriveInput::TwoMotors {
                left: Signal::constant(100.0),
                right: Signal::constant(120.0),
            },
            SteeringInput::Free,
        ),
        (
            DriveInput::Central {
                torque: Signal::constant(200.0),
            },
            SteeringInput::Angle {
                signal: Signal::Sine {
                    amplitude: 0.05,
                    frequency: 1.0,
                    phase: 0.0,
                    offset: 0.0,
                    start_time: 0.0,
                },
            },
        ),
    ] {
        let m = Maneuver {
            drive,
            steering,
            brake: Some(Signal::constant(10.0)),
            initial_speed: 10.0,
            initial_roll: 0.01,
            ..Maneuver::default()
        };
        let model = Vehicle::new(VehicleParameters::default(), m)
            .model()
            .unwrap();
        let mut dynamics = Dynamics::new(model);
        let x = dynamics.initial_state();
        let (mut dx, mut jv) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        let v: Vec<f64> = (0..x.len())
            .map(|i| if i == 3 { 1.0 } else { 0.0 })
            .collect();
        dynamics.derivative(0.0, &x, &mut dx);
        dynamics.jacobian_vector(0.0, &x, &v, &mut jv);
        COUNTING.with(|c| c.set(true));
        let before = ALLOCATIONS.load(Ordering::Relaxed);
        for i in 0..1000 {
            dynamics.derivative(1e-4 * i as f64, &x, &mut dx);
            dynamics.jacobian_vector(1e-4 * i as f64, &x, &v, &mut jv);
        }
        let after = ALLOCATIONS.load(Ordering::Relaxed);
        COUNTING.with(|c| c.set(false));
        assert_eq!(
            after - before,
            0,
            "allocations in 1000 RHS + JVP evaluations"
        );
        assert!(dx.iter().all(|d| d.is_finite()));
    }
}
