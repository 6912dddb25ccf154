//! A run that records some channels only: the same values, bit for bit, as the full run's
//! columns, in the order asked; an element none of whose channels is recorded is not asked
//! for its values (so the cost of a sample does not grow with the channels left out); an
//! unknown name is refused by name. A mesh recorded while it is applied (one evaluation a
//! sample) records what its `record` after the solve would, stuck or sliding. A selection
//! that needs nothing of the solve (no bearing force, no locked element, none that records
//! accelerations) is sampled from the kinematics alone, with the same values as the full
//! run's; one that does need it is sampled after the solve.

mod common;

use std::sync::atomic::{AtomicUsize, Ordering};

use common::{lossy_contact, pair, spur_bodies, stick_slip_flywheel, stick_slip_flywheel_builder};
use gear_friction::Coulomb;
use planar_mech::{
    simulate, simulate_recording, Anchor, AppliedTorque, BodyTable, ChannelSpec, Control,
    ElementContext, ElementError, ForceElement, GearMesh, GearSet, Loads, Model, ModelBuilder,
    ModelError, Run, Signal, SimulationError, SimulationOptions,
};

/// How often a [`Probe`] was asked for its channel.
static PROBED: AtomicUsize = AtomicUsize::new(0);

/// An element without loads whose one channel counts the times it is recorded.
#[derive(Debug, Clone)]
struct Probe;

impl ForceElement for Probe {
    fn name(&self) -> &str {
        "probe"
    }

    fn bind(&mut self, _bodies: &BodyTable) -> Result<(), ModelError> {
        Ok(())
    }

    fn apply(&self, _ctx: &ElementContext, _loads: &mut Loads) -> Result<(), ElementError> {
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        vec![ChannelSpec::new("probe.count", "1")]
    }

    fn record(&self, _ctx: &ElementContext, out: &mut Vec<f64>) {
        out.push(PROBED.fetch_add(1, Ordering::Relaxed) as f64);
    }
}

/// The stick-slip flywheel with the probe beside it.
fn probed_flywheel() -> Model {
    let mut m = stick_slip_flywheel_builder();
    m.element(Probe);
    m.build().unwrap()
}

fn options() -> SimulationOptions {
    SimulationOptions::new(2.0, 1e-3)
}

fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

#[test]
fn a_selected_run_holds_the_full_runs_columns_in_the_order_asked() {
    let full = simulate(stick_slip_flywheel(), &options()).unwrap();
    let asked = names(&["drive.tau", "flywheel.w"]);
    let selected = simulate_recording(stick_slip_flywheel(), &options(), &asked, &mut |_| {
        Control::Continue
    })
    .unwrap();
    let channels: Vec<&str> = selected.channels.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(channels, ["drive.tau", "flywheel.w"]);
    assert_eq!(selected.time, full.time);
    assert_eq!(selected.events, full.events);
    for name in &asked {
        assert_eq!(selected.channel(name), full.channel(name), "{name}");
    }
}

#[test]
fn an_element_left_out_is_not_asked_and_an_unknown_channel_is_refused() {
    let before = PROBED.load(Ordering::Relaxed);
    let run = simulate_recording(
        probed_flywheel(),
        &options(),
        &names(&["flywheel.w"]),
        &mut |_| Control::Continue,
    )
    .unwrap();
    assert!(run.time.len() > 2000);
    // Asked once only: by the channel-contract check at the start.
    assert_eq!(PROBED.load(Ordering::Relaxed) - before, 1);
    let err = simulate_recording(
        probed_flywheel(),
        &options(),
        &names(&["flywheel.w", "probe.cnt"]),
        &mut |_| Control::Continue,
    )
    .unwrap_err();
    assert!(
        matches!(&err, SimulationError::UnknownChannel { name } if name == "probe.cnt"),
        "{err}"
    );
}

/// An element recorded the default way, by `record` after the solve: everything else is the
/// element's own.
#[derive(Debug, Clone)]
struct RecordedAfterTheSolve<E>(E);

impl<E: ForceElement + Clone> ForceElement for RecordedAfterTheSolve<E> {
    fn name(&self) -> &str {
        self.0.name()
    }
    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        self.0.bind(bodies)
    }
    fn prepare(
        &mut self,
        reference: &ElementContext,
        initial: &ElementContext,
    ) -> Result<(), ModelError> {
        self.0.prepare(reference, initial)
    }
    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        self.0.apply(ctx, loads)
    }
    fn channels(&self) -> Vec<ChannelSpec> {
        self.0.channels()
    }
    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        self.0.record(ctx, out)
    }
    fn guard_count(&self) -> usize {
        self.0.guard_count()
    }
    fn guards(&self, ctx: &ElementContext, out: &mut [f64]) {
        self.0.guards(ctx, out)
    }
    fn update_mode(&mut self, ctx: &ElementContext) -> Option<&'static str> {
        self.0.update_mode(ctx)
    }
    fn settle_mode(&mut self, ctx: &ElementContext) -> bool {
        self.0.settle_mode(ctx)
    }
    fn mode_name(&self) -> &'static str {
        self.0.mode_name()
    }
    fn can_lock(&self) -> bool {
        self.0.can_lock()
    }
    fn lock(&self) -> Option<(Anchor, Anchor)> {
        self.0.lock()
    }
}

/// Two wheels held by a Coulomb mesh (μ = 0.1) under 10 N·m on A until a ramp on B breaks
/// the mesh away (at ≈ 19 N·m); the mesh as `mesh`, built by `wrap`.
fn stuck_then_sliding(wrap: impl FnOnce(GearMesh) -> Box<dyn ForceElement>) -> Model {
    stuck_then_sliding_builder(wrap).build().unwrap()
}

/// [`stuck_then_sliding`], not built yet.
fn stuck_then_sliding_builder(
    wrap: impl FnOnce(GearMesh) -> Box<dyn ForceElement>,
) -> ModelBuilder {
    let (k, p) = (1e8, pair(20, 40, false));
    let force = 10.0 / (p.wheel_a.base_radius + p.wheel_b.base_radius);
    let a = p.nominal_centre_distance;
    let law = Box::new(Coulomb::new(0.1, 1.0).unwrap());
    let [wheel_a, wheel_b] = spur_bodies(a, 1e-4, 4e-4);
    let mut m = ModelBuilder::new();
    m.body(wheel_a.at(&[force / k / p.wheel_a.base_radius]))
        .body(wheel_b)
        .boxed_element(wrap(GearMesh::new(
            "mesh",
            "a",
            "b",
            lossy_contact(p, law, k, 2e3),
        )))
        .element(AppliedTorque::new("drive", "a", Signal::constant(10.0)))
        .element(AppliedTorque::new(
            "hold",
            "b",
            Signal::Ramp {
                height: 40.0,
                duration: 0.1,
                offset: 0.0,
                start_time: 0.0,
            },
        ));
    m
}

#[test]
fn a_mesh_recorded_while_applied_records_what_it_would_after_the_solve() {
    recorded_alike(|m| m, "mesh.mode");
}

/// The same for a gear set: stuck (recorded after the solve, from its lock moment) and then
/// sliding (recorded from its meshes' applied evaluations).
#[test]
fn a_gear_set_recorded_while_applied_records_what_it_would_after_the_solve() {
    recorded_alike(|m| GearSet::new("set", vec![m]), "set.mode");
}

/// Runs [`stuck_then_sliding`] with its mesh made into `element`, recorded the element's way
/// and after the solve: `mode` switches, and every channel is the same bit for bit.
fn recorded_alike<E: ForceElement + Clone + 'static>(element: impl Fn(GearMesh) -> E, mode: &str) {
    let options = SimulationOptions::new(0.1, 1e-3);
    let early = simulate(stuck_then_sliding(|m| Box::new(element(m))), &options).unwrap();
    let after = simulate(
        stuck_then_sliding(|m| Box::new(RecordedAfterTheSolve(element(m)))),
        &options,
    )
    .unwrap();
    let modes = early.channel(mode).unwrap();
    assert!(
        modes.contains(&0.0) && modes.iter().any(|&m| m != 0.0),
        "{modes:?}"
    );
    assert_eq!(early.time, after.time);
    for ((name, _), (column, other)) in early
        .channels
        .iter()
        .zip(early.columns.iter().zip(&after.columns))
    {
        let bits = |c: &[f64]| c.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(column), bits(other), "{name}");
    }
}

/// An element without loads that records wheel B's angular acceleration, which only the
/// solve gives: it says so.
#[derive(Debug, Clone)]
struct AccelerationProbe(Anchor);

impl ForceElement for AccelerationProbe {
    fn name(&self) -> &str {
        "probe"
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        self.0 = bodies.resolve("probe", "b")?;
        Ok(())
    }

    fn apply(&self, _ctx: &ElementContext, _loads: &mut Loads) -> Result<(), ElementError> {
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        vec![ChannelSpec::new("probe.b_acceleration", "rad/s2")]
    }

    fn records_accelerations(&self) -> bool {
        true
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        out.push(ctx.acceleration(self.0).z);
    }
}

#[test]
fn a_selection_is_sampled_with_the_full_runs_values_with_or_without_the_solve() {
    let model = || {
        let mut m = stuck_then_sliding_builder(|m| Box::new(m));
        m.element(AccelerationProbe(Anchor::Housing));
        m.build().unwrap()
    };
    let options = SimulationOptions::new(0.1, 1e-3);
    let full = simulate(model(), &options).unwrap();
    let modes = full.channel("mesh.mode").unwrap();
    assert!(
        modes.contains(&0.0) && modes.iter().any(|&m| m != 0.0),
        "stuck, then sliding: {modes:?}"
    );
    let bits = |run: &Run, name: &str| -> Vec<u64> {
        run.channel(name)
            .unwrap()
            .iter()
            .map(|v| v.to_bits())
            .collect()
    };
    for asked in [
        // the kinematics alone: a wheel's speed and an applied torque
        &["b.w", "hold.tau"][..],
        // the stuck mesh's friction is its lock moment, from the solve
        &["mesh.friction", "mesh.tau_a"],
        // an acceleration and a bearing force, from the solve
        &["probe.b_acceleration"],
        &["a.bearing.fx", "b.bearing.fy"],
    ] {
        let selected =
            simulate_recording(model(), &options, &names(asked), &mut |_| Control::Continue)
                .unwrap();
        assert_eq!(selected.time, full.time);
        for name in asked {
            assert_eq!(bits(&selected, name), bits(&full, name), "{name}");
        }
    }
    // the solved values are not the zeros a sample without the solve would hold
    for name in ["mesh.friction", "probe.b_acceleration", "a.bearing.fx"] {
        assert!(
            full.channel(name).unwrap().iter().any(|&v| v != 0.0),
            "{name}"
        );
    }
}
