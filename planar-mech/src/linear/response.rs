//! Frequency response of a linearisation: G(jω) = C (jωI − A)⁻¹ B + D from one input to one
//! output, as a Bode magnitude and (unwrapped) phase.

use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::Linearisation;
use crate::error::LinearError;

/// A frequency response from one input to one output.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrequencyResponse {
    /// The input (name, unit).
    pub input: (String, String),
    /// The output (name, unit).
    pub output: (String, String),
    /// Frequencies, Hz.
    pub frequency: Vec<f64>,
    /// |G(jω)| in output unit per input unit.
    pub magnitude: Vec<f64>,
    /// arg G(jω), degrees, unwrapped along the frequencies.
    pub phase: Vec<f64>,
}

impl Linearisation {
    /// G(jω) at each frequency (Hz) from input `input` (a column of B) to output `output` (a
    /// row of C), both by index.
    pub fn transfer(
        &self,
        input: usize,
        output: usize,
        frequencies: &[f64],
    ) -> Result<Vec<Complex<f64>>, LinearError> {
        if input >= self.b.ncols() || output >= self.c.nrows() {
            return Err(LinearError::InvalidOption {
                field: "input/output index",
                value: input.max(output) as f64,
                requirement: "an index of the linearisation's inputs and outputs",
            });
        }
        let n = self.a.nrows();
        let a = self.a.map(|v| Complex::new(v, 0.0));
        let b = DVector::from_fn(n, |i, _| Complex::new(self.b[(i, input)], 0.0));
        let c = DVector::from_fn(n, |i, _| Complex::new(self.c[(output, i)], 0.0));
        frequencies
            .iter()
            .map(|&f| {
                if !(f.is_finite() && f >= 0.0) {
                    return Err(LinearError::InvalidOption {
                        field: "frequency",
                        value: f,
                        requirement: "finite and >= 0 (Hz)",
                    });
                }
                let jw = Complex::new(0.0, std::f64::consts::TAU * f);
                let x = (DMatrix::identity(n, n) * jw - &a)
                    .lu()
                    .solve(&b)
                    .ok_or(LinearError::Singular { frequency: f })?;
                Ok(c.dot(&x) + self.d[(output, input)])
            })
            .collect()
    }

    /// The Bode response from the input named `input` to the output named `output` at
    /// `frequencies` (Hz).
    pub fn frequency_response(
        &self,
        input: &str,
        output: &str,
        frequencies: &[f64],
    ) -> Result<FrequencyResponse, LinearError> {
        let names = |list: &[(String, &'static str)]| list.iter().map(|(n, _)| n.clone()).collect();
        let i = self
            .inputs
            .iter()
            .position(|(n, _)| n == input)
            .ok_or_else(|| LinearError::UnknownInput {
                name: input.into(),
                known: names(&self.inputs),
            })?;
        let o = self
            .outputs
            .iter()
            .position(|(n, _)| n == output)
            .ok_or_else(|| LinearError::UnknownOutput {
                name: output.into(),
                known: names(&self.outputs),
            })?;
        let g = self.transfer(i, o, frequencies)?;
        let mut phase: Vec<f64> = g.iter().map(|c| c.arg().to_degrees()).collect();
        for k in 1..phase.len() {
            let jump = phase[k] - phase[k - 1];
            phase[k] -= 360.0 * (jump / 360.0).round();
        }
        let pair = |(n, u): &(String, &'static str)| (n.clone(), u.to_string());
        Ok(FrequencyResponse {
            input: pair(&self.inputs[i]),
            output: pair(&self.outputs[o]),
            frequency: frequencies.to_vec(),
            magnitude: g.iter().map(|c| c.norm()).collect(),
            phase,
        })
    }
}
