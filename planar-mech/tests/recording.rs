//! A run that records some channels only: the same values, bit for bit, as the full run's
//! columns, in the order asked; an element none of whose channels is recorded is not asked
//! for its values (so the cost of a sample does not grow with the channels left out); an
//! unknown name is refused by name.

mod common;

use std::sync::atomic::{AtomicUsize, Ordering};

use common::{stick_slip_flywheel, stick_slip_flywheel_builder};
use planar_mech::{
    simulate, simulate_recording, BodyTable, ChannelSpec, Control, ElementContext, ElementError,
    ForceElement, Loads, Model, ModelError, SimulationError, SimulationOptions,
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
