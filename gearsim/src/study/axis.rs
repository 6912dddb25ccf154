//! The axes of a study: which model fields (JSON pointers into the resolved model) take which
//! values, and how the axes combine into cases — a grid over groups, zipped within a group,
//! or a seeded random / Latin-hypercube sample.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// The values an axis takes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Values {
    /// These values, in order (numbers, or any JSON value, e.g. a whole law object).
    List(Vec<Value>),
    /// `count` values evenly spaced from `from` to `to` (both included).
    Linear {
        /// First value.
        from: f64,
        /// Last value.
        to: f64,
        /// Number of values (≥ 2, or 1 for `from` alone).
        count: usize,
    },
    /// `count` values evenly spaced in log from `from` to `to` (both > 0).
    Log {
        /// First value.
        from: f64,
        /// Last value.
        to: f64,
        /// Number of values.
        count: usize,
    },
}

/// One axis of a study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    /// The axis's name (a table column).
    pub name: String,
    /// The model fields it sets, as JSON pointers into the resolved model
    /// (`/components/0/run/driveshaft/stiffness`); all take the same value.
    pub paths: Vec<String>,
    /// Its values.
    pub values: Values,
    /// Multiply the base model's values by the axis value instead of replacing them.
    #[serde(default)]
    pub scale: bool,
    /// Axes with the same group advance together (zipped, equal lengths); groups form a grid.
    /// Default: the axis is its own group.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub group: Option<String>,
    /// What tables and plots show instead of the values (one per value), e.g. a ratio that
    /// the values were computed from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub labels: Option<Vec<f64>>,
}

/// How the axes combine into cases.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(tag = "method", rename_all = "snake_case", deny_unknown_fields)]
pub enum Sampling {
    /// Every combination of the groups (axes of one group zipped).
    #[default]
    Grid,
    /// `count` cases, each axis drawn uniformly between its first and last value
    /// (log-uniformly for `log` axes), from the ChaCha8 stream of `seed`.
    Random {
        /// Number of cases.
        count: usize,
        /// Seed of the generator.
        seed: u64,
    },
    /// `count` cases, each axis's range cut into `count` strata visited once each in a
    /// seeded random order (Latin hypercube), a uniform point within each stratum.
    LatinHypercube {
        /// Number of cases.
        count: usize,
        /// Seed of the generator.
        seed: u64,
    },
}

impl Axis {
    /// The axis's values; an error says what is wrong with the definition.
    pub fn values(&self) -> Result<Vec<Value>, String> {
        let numbers = |v: Vec<f64>| v.into_iter().map(Value::from).collect::<Vec<_>>();
        let values = match &self.values {
            Values::List(v) => v.clone(),
            Values::Linear { from, to, count } => numbers(spaced(*from, *to, *count, false)?),
            Values::Log { from, to, count } => numbers(spaced(*from, *to, *count, true)?),
        };
        if values.is_empty() {
            return Err("the axis has no values".to_string());
        }
        if self.scale
            && values
                .iter()
                .any(|v| !v.as_f64().is_some_and(f64::is_finite))
        {
            return Err("a `scale` axis needs finite numbers".to_string());
        }
        if let Some(labels) = &self.labels {
            if labels.len() != values.len() {
                return Err(format!(
                    "{} labels for {} values",
                    labels.len(),
                    values.len()
                ));
            }
        }
        if self.paths.is_empty() {
            return Err("the axis sets no field (`paths` is empty)".to_string());
        }
        Ok(values)
    }

    /// The range `[low, high]` and whether it is logarithmic, for sampling.
    fn range(&self) -> Result<(f64, f64, bool), String> {
        match &self.values {
            Values::Linear { from, to, .. } => Ok((*from, *to, false)),
            Values::Log { from, to, .. } => Ok((*from, *to, true)),
            Values::List(v) => {
                let n: Vec<f64> = v.iter().filter_map(Value::as_f64).collect();
                match (n.first(), n.last()) {
                    (Some(&a), Some(&b)) if n.len() == v.len() => Ok((a, b, false)),
                    _ => Err("a sampled axis needs numbers".to_string()),
                }
            }
        }
    }
}

/// `count` evenly spaced values (in log if `log`) from `from` to `to`.
fn spaced(from: f64, to: f64, count: usize, log: bool) -> Result<Vec<f64>, String> {
    if count == 0 {
        return Err("`count` is 0".to_string());
    }
    if !(from.is_finite() && to.is_finite()) || (log && (from <= 0.0 || to <= 0.0)) {
        return Err(format!(
            "invalid range {from} … {to}{}",
            if log { " (log: both must be > 0)" } else { "" }
        ));
    }
    Ok((0..count)
        .map(|i| match i {
            0 => from,
            i if i == count - 1 => to,
            i => {
                let s = i as f64 / (count - 1) as f64;
                if log {
                    from * (to / from).powf(s)
                } else {
                    from + s * (to - from)
                }
            }
        })
        .collect())
}

/// The cases: for each case, the value index (grid) or value of every axis, in axis order.
/// An error names the axis (by index) and what is wrong.
pub fn cases(axes: &[Axis], sampling: &Sampling) -> Result<Vec<Vec<Value>>, (usize, String)> {
    let values: Vec<Vec<Value>> = axes
        .iter()
        .enumerate()
        .map(|(i, a)| a.values().map_err(|e| (i, e)))
        .collect::<Result<_, _>>()?;
    match sampling {
        Sampling::Grid => grid(axes, &values),
        Sampling::Random { count, seed } => sample(axes, *count, *seed, false),
        Sampling::LatinHypercube { count, seed } => sample(axes, *count, *seed, true),
    }
}

fn grid(axes: &[Axis], values: &[Vec<Value>]) -> Result<Vec<Vec<Value>>, (usize, String)> {
    // Groups in order of first appearance, each with its axes and common length.
    let mut groups: Vec<(String, Vec<usize>)> = vec![];
    for (i, a) in axes.iter().enumerate() {
        let key = a.group.clone().unwrap_or_else(|| format!("\0{i}"));
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some((_, members)) => {
                let n = values[members[0]].len();
                if values[i].len() != n {
                    return Err((
                        i,
                        format!(
                            "group `{key}`: {} values, but `{}` has {n}",
                            values[i].len(),
                            axes[members[0]].name
                        ),
                    ));
                }
                members.push(i);
            }
            None => groups.push((key, vec![i])),
        }
    }
    let mut cases = vec![vec![Value::Null; axes.len()]];
    // The first group varies slowest.
    for (_, members) in &groups {
        let n = values[members[0]].len();
        cases = cases
            .into_iter()
            .flat_map(|case| {
                (0..n).map(move |k| {
                    let mut c = case.clone();
                    for &m in members {
                        c[m] = values[m][k].clone();
                    }
                    c
                })
            })
            .collect();
    }
    Ok(cases)
}

fn sample(
    axes: &[Axis],
    count: usize,
    seed: u64,
    latin: bool,
) -> Result<Vec<Vec<Value>>, (usize, String)> {
    if count == 0 {
        return Err((0, "`count` is 0".to_string()));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut columns = vec![];
    for (i, a) in axes.iter().enumerate() {
        let (low, high, log) = a.range().map_err(|e| (i, e))?;
        let mut strata: Vec<usize> = (0..count).collect();
        if latin {
            // Fisher–Yates with the study's stream: each stratum once, in random order.
            for k in (1..count).rev() {
                strata.swap(k, rng.random_range(0..=k));
            }
        }
        let column: Vec<Value> = strata
            .into_iter()
            .map(|s| {
                let u: f64 = rng.random();
                let s = if latin {
                    (s as f64 + u) / count as f64
                } else {
                    u
                };
                let x = if log {
                    (low.ln() + s * (high.ln() - low.ln())).exp()
                } else {
                    low + s * (high - low)
                };
                Value::from(x)
            })
            .collect();
        columns.push(column);
    }
    Ok((0..count)
        .map(|k| columns.iter().map(|c| c[k].clone()).collect())
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axis(name: &str, values: Values, group: Option<&str>) -> Axis {
        Axis {
            name: name.to_string(),
            paths: vec![format!("/{name}")],
            values,
            scale: false,
            group: group.map(String::from),
            labels: None,
        }
    }

    #[test]
    fn grids_zip_groups_and_space_values() {
        let axes = [
            axis(
                "a",
                Values::Linear {
                    from: 0.0,
                    to: 1.0,
                    count: 3,
                },
                None,
            ),
            axis("b", Values::List(vec![1.into(), 2.into()]), Some("g")),
            axis(
                "c",
                Values::Log {
                    from: 1.0,
                    to: 100.0,
                    count: 2,
                },
                Some("g"),
            ),
        ];
        let c = cases(&axes, &Sampling::Grid).unwrap();
        assert_eq!(c.len(), 6);
        assert_eq!(c[0], vec![Value::from(0.0), 1.into(), Value::from(1.0)]);
        assert_eq!(c[1], vec![Value::from(0.0), 2.into(), Value::from(100.0)]);
        assert_eq!(c[5], vec![Value::from(1.0), 2.into(), Value::from(100.0)]);
        let mut ragged = axes.clone();
        ragged[2].values = Values::List(vec![1.into()]);
        assert!(cases(&ragged, &Sampling::Grid)
            .unwrap_err()
            .1
            .contains("group `g`"));
    }

    #[test]
    fn latin_hypercubes_fill_every_stratum_once_and_repeat_with_the_seed() {
        let axes = [
            axis(
                "a",
                Values::Linear {
                    from: 0.0,
                    to: 1.0,
                    count: 2,
                },
                None,
            ),
            axis(
                "b",
                Values::Log {
                    from: 1.0,
                    to: 1e4,
                    count: 2,
                },
                None,
            ),
        ];
        let lhs = Sampling::LatinHypercube { count: 8, seed: 7 };
        let c = cases(&axes, &lhs).unwrap();
        assert_eq!(c, cases(&axes, &lhs).unwrap());
        let mut strata: Vec<usize> = c
            .iter()
            .map(|v| (v[0].as_f64().unwrap() * 8.0).floor() as usize)
            .collect();
        strata.sort();
        assert_eq!(strata, (0..8).collect::<Vec<_>>());
        let mut decades: Vec<usize> = c
            .iter()
            .map(|v| (v[1].as_f64().unwrap().log10() * 2.0).floor() as usize)
            .collect();
        decades.sort();
        assert_eq!(decades, (0..8).collect::<Vec<_>>());
        let other = cases(&axes, &Sampling::LatinHypercube { count: 8, seed: 8 }).unwrap();
        assert_ne!(c, other);
    }
}
