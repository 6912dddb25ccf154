//! The fuzz harness: what the `cargo fuzz` targets in `fuzz/` run on each input, and what
//! the regression test replays on the inputs they found (docs/reliability.md).
//!
//! - [`model_file`]: bytes as a model file (JSON, or TOML when the first byte is odd) through
//!   parse, resolve and build — no simulation. Any outcome but a panic is fine.
//! - [`law_evaluation`]: bytes as a catalogued friction, stiffness or forcing law with
//!   parameters of any magnitude and finite inputs within physical ranges; a law that
//!   validates must return finite values. `Err` describes a law that did not.

use gear_core::catalogue::{forcing_errors, friction_laws, stiffness_laws};
use gear_core::{
    Compression, ForcingError, FrictionLaw, MeshState, PairGeometry, StiffnessLaw, WheelParameters,
};
use serde_json::Value;

use crate::model::LoadedModel;
use crate::source::{Format, Source};

/// Parses, resolves and builds `data` as a model file; errors are the expected outcome of most
/// inputs and are ignored.
pub fn model_file(data: &[u8]) {
    let Some((&first, text)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(text) else {
        return;
    };
    let format = if first % 2 == 1 {
        Format::Toml
    } else {
        Format::Json
    };
    if let Ok(model) = LoadedModel::parse(Source::new("fuzz", text, format)) {
        let _ = model.resolved();
        let _ = model.build();
    }
}

/// Reads numbers from the input, each within a range of magnitudes.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn byte(&mut self) -> u8 {
        let Some((&b, rest)) = self.0.split_first() else {
            return 0;
        };
        self.0 = rest;
        b
    }

    /// 0, or ± 10^e with e spread over [−15, `max_exponent`] by two bytes.
    fn number(&mut self, max_exponent: f64) -> f64 {
        let (a, b) = (self.byte(), self.byte());
        if a == 0 {
            return 0.0;
        }
        let sign = if a & 1 == 1 { -1.0 } else { 1.0 };
        let fraction = f64::from(u16::from_le_bytes([a, b])) / f64::from(u16::MAX);
        sign * 10f64.powf(-15.0 + fraction * (max_exponent + 15.0))
    }
}

/// The pairs the laws are evaluated in: an external 20/40 and an internal 18/60 pair.
fn pair(internal: bool) -> Option<PairGeometry> {
    let alpha = 20f64.to_radians();
    let (a, b) = if internal {
        let ring = WheelParameters::internal(60, 2e-3, alpha, 0.02);
        (WheelParameters::external(18, 2e-3, alpha, 0.02), ring)
    } else {
        let wheel = WheelParameters::external(40, 2e-3, alpha, 0.02);
        (WheelParameters::external(20, 2e-3, alpha, 0.02), wheel)
    };
    PairGeometry::new(a.build("a").ok()?, b.build("b").ok()?).ok()
}

/// Replaces the numbers of a law's default parameters by numbers from the input (where its
/// bit says so), magnitudes 1e-15 … 1e15.
fn mutate(value: &mut Value, bytes: &mut Bytes) {
    match value {
        Value::Number(_) if bytes.byte() & 1 == 1 => {
            if let Some(n) = serde_json::Number::from_f64(bytes.number(15.0)) {
                *value = Value::Number(n);
            }
        }
        Value::Array(items) => items.iter_mut().for_each(|v| mutate(v, bytes)),
        Value::Object(fields) => fields.values_mut().for_each(|v| mutate(v, bytes)),
        _ => {}
    }
}

/// A catalogued law with its parameters mutated, if it deserialises and validates.
fn law<L: ?Sized>(default: Box<L>, bytes: &mut Bytes) -> Option<(Box<L>, String)>
where
    Box<L>: serde::Serialize + serde::de::DeserializeOwned,
{
    let mut json = serde_json::to_value(default).ok()?;
    mutate(&mut json, bytes);
    let text = json.to_string();
    Some((serde_json::from_value(json).ok()?, text))
}

/// Evaluates a catalogued law chosen and parameterised by `data` at inputs from `data`;
/// `Err` names the law, its parameters, the inputs and the non-finite output.
pub fn law_evaluation(data: &[u8]) -> Result<(), String> {
    let mut bytes = Bytes(data);
    let (kind, index, internal) = (bytes.byte() % 3, bytes.byte(), bytes.byte() & 1 == 1);
    let Some(pair) = pair(internal) else {
        return Ok(());
    };
    let Ok(geometry) = pair.at_centre_distance(pair.nominal_centre_distance) else {
        return Ok(());
    };
    let constants = pair.constants;
    let pick = |n: usize| usize::from(index) % n.max(1);
    let check = |what: &str, law: &str, values: &[f64], inputs: String| {
        if values.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(format!("{law}: {what} {values:?} at {inputs}"))
        }
    };
    match kind {
        0 => {
            let entries = friction_laws();
            let Some(entry) = entries.get(pick(entries.len())) else {
                return Ok(());
            };
            let Some((law, text)) = law::<dyn FrictionLaw>((entry.default)(), &mut bytes) else {
                return Ok(());
            };
            if law.validate().is_err() {
                return Ok(());
            }
            let flank_force = bytes.number(9.0);
            let load_sign = if bytes.byte() & 1 == 1 { -1.0 } else { 1.0 };
            let speed_a = bytes.number(4.0);
            let speed_b = bytes.number(4.0);
            let pitch_line_speed = geometry.working_radius_a * speed_a;
            let sliding_speed = (speed_a - speed_b) * geometry.friction_lever;
            let direction = if sliding_speed < 0.0 { -1.0 } else { 1.0 };
            let mesh = MeshState {
                flank_force,
                friction_load: load_sign * flank_force,
                load_sign,
                pitch_line_speed,
                sliding_speed,
                direction,
                sum_velocity: 2.0 * pitch_line_speed.abs() * geometry.sin_pressure_angle,
                speed_a,
                speed_b,
                pair: constants,
                geometry,
            };
            let mut values = vec![law.sliding_force(&mesh)];
            values.extend(law.static_force(&mesh, direction));
            check("friction force", &text, &values, format!("{mesh:?}"))
        }
        1 => {
            let entries = stiffness_laws();
            let Some(entry) = entries.get(pick(entries.len())) else {
                return Ok(());
            };
            let Some((law, text)) = law::<dyn StiffnessLaw>((entry.default)(), &mut bytes) else {
                return Ok(());
            };
            if law.validate().is_err() || law.validate_for(&constants).is_err() {
                return Ok(());
            }
            let c = Compression {
                deformation: bytes.number(-2.0).abs(),
                rate: bytes.number(2.0),
                angle_a: bytes.number(6.0),
                angle_b: bytes.number(6.0),
                pair: constants,
                geometry,
            };
            let f = law.force(&c);
            check("force", &text, &[f.elastic, f.damping], format!("{c:?}"))
        }
        _ => {
            let entries = forcing_errors();
            let Some(entry) = entries.get(pick(entries.len())) else {
                return Ok(());
            };
            let Some((law, text)) = law::<dyn ForcingError>((entry.default)(), &mut bytes) else {
                return Ok(());
            };
            if law.validate().is_err() {
                return Ok(());
            }
            let (a, b) = (bytes.number(6.0), bytes.number(6.0));
            let v = law.evaluate(a, b, &constants);
            let values = [v.distance, v.d_angle_a, v.d_angle_b];
            check("forcing", &text, &values, format!("angles {a}, {b}"))
        }
    }
}
