//! The channel contract: an element records exactly as many values as it names channels —
//! one that does not would shift every later column of a result file — and a simulation of
//! such an element fails at once, naming it. (Every element type of the library holds the
//! contract: gearsim's `tests/channel_contract.rs` runs a model with all of them.)

use planar_mech::{
    simulate, BodySpec, BodyTable, ChannelSpec, ElementContext, ElementError, ForceElement, Loads,
    ModelBuilder, ModelError, SimulationError, SimulationOptions,
};

/// Names two channels, records one.
#[derive(Debug, Clone)]
struct Miscounted;

impl ForceElement for Miscounted {
    fn name(&self) -> &str {
        "miscounted"
    }

    fn bind(&mut self, _bodies: &BodyTable) -> Result<(), ModelError> {
        Ok(())
    }

    fn apply(&self, _ctx: &ElementContext, _loads: &mut Loads) -> Result<(), ElementError> {
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        vec![
            ChannelSpec::new("miscounted.a", "1"),
            ChannelSpec::new("miscounted.b", "1"),
        ]
    }

    fn record(&self, _ctx: &ElementContext, out: &mut Vec<f64>) {
        out.push(1.0);
    }
}

#[test]
fn an_element_that_records_fewer_values_than_channels_fails_the_run() {
    let mut m = ModelBuilder::new();
    m.body(BodySpec::shaft("shaft", 1.0)).element(Miscounted);
    let err = simulate(m.build().unwrap(), &SimulationOptions::new(0.1, 0.01)).unwrap_err();
    match &err {
        SimulationError::Element { element, cause, .. } => {
            assert_eq!(element, "miscounted");
            assert!(
                cause.contains("records 1 values for its 2 channels"),
                "{cause}"
            );
        }
        other => panic!("{other}"),
    }
}
