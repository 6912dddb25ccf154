//! Design studies: one base model file, axes over any of its fields, measures of every run
//! (docs/sweeps.md).
//!
//! ```json
//! {
//!   "base": "../models/figures/nominal_driveshafts/din3990_backlash.json",
//!   "axes": [{"name": "hold", "paths": ["/components/0/run/configuration/friction/minimum_sum_velocity"],
//!             "values": {"list": [0.684, 0.1, 0.01]}}],
//!   "measures": [{"name": "oscillation", "value": {"measure": "oscillation",
//!                 "channel": "driveshaft_rr.tau", "window": 0.2, "from": 2.0}}]
//! }
//! ```
//!
//! [`Study::read`] checks the file (every path exists in the resolved base model, every axis
//! has values); [`Study::run`] runs the cases of a shard in parallel (rayon), each into
//! `DIR/cases/<n>.json`, skipping cases already there, and writes `DIR/table.csv`;
//! [`merge`] joins the case files of several shard directories.

pub mod axis;
pub mod measure;
mod plots;
pub mod signal;
mod table;

use std::path::{Path, PathBuf};
use std::time::Instant;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use serde_json::Value;

pub use axis::{Axis, Sampling, Values};
pub use measure::{Measure, NamedMeasure, Observed};
pub use plots::PlotSpec;
pub use table::{case_file, merge, write_case, CaseResult, Table};

use crate::error::GearsimError;
use crate::model::LoadedModel;
use crate::source::{FieldPath, Format, Source};

/// Overrides that turn a case into its baseline (e.g. the *Fixed eta* laws), for the axes
/// the baseline shares with the case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Baseline {
    /// The name of the baseline (in the table's `baseline.csv`).
    pub name: String,
    /// Fields set on the base model (JSON pointer and value).
    pub set: Vec<FieldValue>,
    /// The axes whose values the baseline takes from the case (the others keep the base
    /// model's values): one baseline run per distinct combination.
    pub axes: Vec<String>,
}

/// A field and its value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FieldValue {
    /// JSON pointer into the resolved model.
    pub path: String,
    /// The value.
    pub value: Value,
}

/// A class rule: the label of every case whose measures satisfy all conditions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClassRule {
    /// The class.
    pub label: String,
    /// The conditions (all must hold; none = always).
    #[serde(default)]
    pub when: Vec<Condition>,
}

/// `column` above and/or below a threshold.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Condition {
    /// A measure column (or `<measure>_relative`).
    pub column: String,
    /// The value must be > this.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub above: Option<f64>,
    /// The value must be < this.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub below: Option<f64>,
}

/// A study file.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    /// What the study asks (free text).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// The base model file, relative to the study file.
    pub base: PathBuf,
    /// Fields set on the base model for every case (e.g. a longer end time, fewer output
    /// channels).
    #[serde(default)]
    pub set: Vec<FieldValue>,
    /// The axes.
    pub axes: Vec<Axis>,
    /// How the axes combine (default: a grid).
    #[serde(default)]
    pub sampling: Sampling,
    /// Measures of every case.
    pub measures: Vec<NamedMeasure>,
    /// A baseline for relative measures.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub baseline: Option<Baseline>,
    /// Class rules, first match wins; a failed case is `failed`.
    #[serde(default)]
    pub classes: Vec<ClassRule>,
    /// Figures of the table.
    #[serde(default)]
    pub plots: Vec<PlotSpec>,
    /// The end time of `--quick` runs, s (default: the base model's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quick_end_time: Option<f64>,
}

/// One run of a study: its number, axis values and model.
#[derive(Debug, Clone)]
pub struct Case {
    /// `n` of `cases/<n>.json`; baseline cases are `b<k>`.
    pub id: String,
    /// The axis values (as set), in axis order; for a baseline, `null` where it keeps the base.
    pub values: Vec<Value>,
    /// The model as JSON.
    pub model: Value,
}

/// Which cases a process runs: shard `index` of `count` takes the cases whose number modulo
/// `count` is `index` (baselines by their own numbering).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 0-based index.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

impl Shard {
    /// All cases.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// `I/N` as text (0 ≤ I < N).
    pub fn parse(text: &str) -> Result<Self, String> {
        let (i, n) = text
            .split_once('/')
            .ok_or_else(|| format!("shard `{text}`: expected I/N"))?;
        let (index, count) = (i.trim().parse::<usize>(), n.trim().parse::<usize>());
        match (index, count) {
            (Ok(index), Ok(count)) if index < count => Ok(Self { index, count }),
            _ => Err(format!("shard `{text}`: expected I/N with 0 ≤ I < N")),
        }
    }

    /// From the environment of an array job: Slurm's `SLURM_ARRAY_TASK_ID` and
    /// `SLURM_ARRAY_TASK_COUNT`, or Kubernetes' `JOB_COMPLETION_INDEX` with
    /// `GEARSIM_SHARD_COUNT` (an Indexed Job's completions).
    pub fn from_environment() -> Result<Option<Self>, String> {
        let var = |k: &str| std::env::var(k).ok();
        let pair = match (var("SLURM_ARRAY_TASK_ID"), var("SLURM_ARRAY_TASK_COUNT")) {
            (Some(i), Some(n)) => Some((i, n)),
            _ => match (var("JOB_COMPLETION_INDEX"), var("GEARSIM_SHARD_COUNT")) {
                (Some(i), Some(n)) => Some((i, n)),
                _ => None,
            },
        };
        pair.map(|(i, n)| Self::parse(&format!("{i}/{n}")))
            .transpose()
    }

    fn takes(&self, n: usize) -> bool {
        n % self.count == self.index
    }
}

/// A study read and checked, with its cases.
#[derive(Debug, Clone)]
pub struct Study {
    /// The study file's text.
    pub source: Source,
    /// The base model file's text (with `source`, all a machine needs to rebuild the study:
    /// [`Study::new`]).
    pub base_source: Source,
    /// The parsed study.
    pub file: StudyFile,
    /// The resolved base model as JSON (every default written out).
    pub base: Value,
    /// The cases, in table order.
    pub cases: Vec<Case>,
    /// The baseline cases.
    pub baselines: Vec<Case>,
}

impl Study {
    /// Reads a study file and its base model and expands the cases; errors name the field.
    pub fn read(path: &Path) -> Result<Self, GearsimError> {
        let source = Source::read(path)?;
        let file: StudyFile = source.parse()?;
        let base_path = path.parent().unwrap_or(Path::new(".")).join(&file.base);
        Self::new(source, Source::read(&base_path)?)
    }

    /// The study of the text `source` on the base model `base_source` (the file its `base`
    /// names, already read: a worker on another machine gets the two texts, not the files);
    /// errors name the field.
    pub fn new(source: Source, base_source: Source) -> Result<Self, GearsimError> {
        let file: StudyFile = source.parse()?;
        let base_model = LoadedModel::parse(base_source.clone())?;
        let mut base = serde_json::to_value(base_model.resolved()?)
            .map_err(|e| GearsimError::Simulation(e.to_string()))?;
        let at =
            |path: FieldPath, message: String| GearsimError::File(source.error_at(&path, message));
        for (i, f) in file.set.iter().enumerate() {
            let field = FieldPath::root().key("set").index(i).key("path");
            *base
                .pointer_mut(&f.path)
                .ok_or_else(|| at(field, format!("the base model has no field `{}`", f.path)))? =
                f.value.clone();
        }
        let axes = FieldPath::root().key("axes");
        for (i, a) in file.axes.iter().enumerate() {
            for (j, p) in a.paths.iter().enumerate() {
                let field = axes.index(i).key("paths").index(j);
                match base.pointer(p) {
                    None => return Err(at(field, format!("the base model has no field `{p}`"))),
                    Some(v) if a.scale && !v.is_number() => {
                        return Err(at(field, format!("`{p}` is not a number to scale")))
                    }
                    Some(_) => {}
                }
            }
        }
        let combos = axis::cases(&file.axes, &file.sampling)
            .map_err(|(i, e)| at(axes.index(i).key("values"), e))?;
        let cases = combos
            .into_iter()
            .enumerate()
            .map(|(n, values)| Case {
                id: n.to_string(),
                model: apply(&base, &file.axes, &values),
                values,
            })
            .collect::<Vec<_>>();
        let baselines = match &file.baseline {
            None => vec![],
            Some(b) => baselines(&base, &file.axes, &cases, b)
                .map_err(|(field, e)| at(FieldPath::root().key("baseline").join(&field), e))?,
        };
        let names: Vec<&str> = file.measures.iter().map(|m| m.name.as_str()).collect();
        for (i, c) in file.classes.iter().enumerate() {
            for (j, cond) in c.when.iter().enumerate() {
                let known = names.contains(&cond.column.as_str())
                    || cond
                        .column
                        .strip_suffix("_relative")
                        .is_some_and(|n| names.contains(&n));
                if !known {
                    let field = FieldPath::root()
                        .key("classes")
                        .index(i)
                        .key("when")
                        .index(j);
                    return Err(at(
                        field.key("column"),
                        format!("no measure `{}`", cond.column),
                    ));
                }
            }
        }
        Ok(Self {
            source,
            base_source,
            file,
            base,
            cases,
            baselines,
        })
    }

    /// Runs the cases of `shard` not yet in `out/cases/` (all of them in parallel on rayon's
    /// pool, with a progress bar on a terminal), then writes `out/table.csv` from every case
    /// file there and the figures if the table is complete. Returns the table.
    pub fn run(&self, out: &Path, shard: Shard, quick: bool) -> Result<Table, GearsimError> {
        self.run_until(out, shard, quick, &|| false)
    }

    /// [`Study::run`] that starts no further case once `stop` returns true (an interrupt):
    /// the cases running finish and are written, and the table has the cases done so far (a
    /// later run goes on from there).
    pub fn run_until(
        &self,
        out: &Path,
        shard: Shard,
        quick: bool,
        stop: &(dyn Fn() -> bool + Sync),
    ) -> Result<Table, GearsimError> {
        let cases_dir = out.join("cases");
        std::fs::create_dir_all(&cases_dir).map_err(|source| GearsimError::Write {
            file: cases_dir.clone(),
            source,
        })?;
        let mine: Vec<&Case> = self
            .cases
            .iter()
            .enumerate()
            .filter(|(n, _)| shard.takes(*n))
            .chain(
                self.baselines
                    .iter()
                    .enumerate()
                    .filter(|(k, _)| shard.takes(*k)),
            )
            .map(|(_, c)| c)
            .filter(|c| !table::case_file(&cases_dir, &c.id).exists())
            .collect();
        let bar = progress(mine.len());
        let end_time = self.end_time(quick);
        mine.par_iter().try_for_each(|case| {
            if stop() {
                return Ok(());
            }
            let result = self.run_case(case, end_time);
            bar.inc(1);
            table::write_case(&cases_dir, &result)
        })?;
        bar.finish_and_clear();
        let table = Table::collect(self, &[out.to_path_buf()])?;
        table.write(out)?;
        if table.is_complete(self) {
            plots::draw_all(self, &table, out)?;
        }
        Ok(table)
    }

    /// The end time a case runs to in place of its model's: the study's `quick_end_time` for
    /// a `--quick` run, `None` (the model's own) otherwise.
    pub fn end_time(&self, quick: bool) -> Option<f64> {
        if quick {
            self.file.quick_end_time
        } else {
            None
        }
    }

    /// Runs one case; a failure is recorded in the result, never returned.
    pub fn run_case(&self, case: &Case, end_time: Option<f64>) -> CaseResult {
        let started = Instant::now();
        let outcome = (|| -> Result<(planar_mech::Run, f64), String> {
            let mut model = case.model.clone();
            if let Some(t) = end_time {
                model["simulation"]["end_time"] = Value::from(t);
            }
            let text = serde_json::to_string(&model).map_err(|e| e.to_string())?;
            let name = format!("{}#case{}", self.source.name, case.id);
            let loaded =
                LoadedModel::from_text(&name, &text, Format::Json).map_err(|e| e.to_string())?;
            let step = loaded.model.simulation.resolve().output_interval;
            Ok((loaded.run().map_err(|e| e.to_string())?, step))
        })();
        let wall = started.elapsed().as_secs_f64();
        let mut result = CaseResult {
            id: case.id.clone(),
            values: case.values.clone(),
            measures: vec![None; self.file.measures.len()],
            error: String::new(),
            wall_time: wall,
            steps: 0,
            events: 0,
        };
        match outcome {
            Ok((run, step)) => {
                result.steps = run.statistics.steps;
                result.events = run.events.len();
                let observed = Observed {
                    run: &run,
                    step,
                    wall,
                };
                for (slot, m) in result.measures.iter_mut().zip(&self.file.measures) {
                    match m.value.evaluate(&observed) {
                        Ok(v) => *slot = Some(v),
                        Err(e) if result.error.is_empty() => {
                            result.error = format!("measure `{}`: {e}", m.name)
                        }
                        Err(_) => {}
                    }
                }
            }
            Err(e) => result.error = e,
        }
        result
    }
}

/// The progress bar of a study (hidden when stderr is not a terminal).
fn progress(n: usize) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(n as u64);
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{bar:40} {pos}/{len} cases, {elapsed} elapsed, ETA {eta}",
    ) {
        bar.set_style(style);
    }
    bar
}

/// The base model with the axis values set (or scaled) at their paths.
fn apply(base: &Value, axes: &[Axis], values: &[Value]) -> Value {
    let mut model = base.clone();
    for (a, v) in axes.iter().zip(values) {
        if v.is_null() {
            continue;
        }
        for p in &a.paths {
            if let Some(field) = model.pointer_mut(p) {
                *field = match (a.scale, field.as_f64(), v.as_f64()) {
                    (true, Some(x), Some(k)) => Value::from(x * k),
                    _ => v.clone(),
                };
            }
        }
    }
    model
}

/// One baseline case per distinct combination of the baseline's axes among the cases.
fn baselines(
    base: &Value,
    axes: &[Axis],
    cases: &[Case],
    b: &Baseline,
) -> Result<Vec<Case>, (FieldPath, String)> {
    let mut shared = vec![];
    for (i, name) in b.axes.iter().enumerate() {
        let k = axes.iter().position(|a| a.name == *name).ok_or_else(|| {
            (
                FieldPath::root().key("axes").index(i),
                format!("no axis `{name}`"),
            )
        })?;
        shared.push(k);
    }
    let mut model = base.clone();
    for (i, f) in b.set.iter().enumerate() {
        let field = model.pointer_mut(&f.path).ok_or_else(|| {
            (
                FieldPath::root().key("set").index(i).key("path"),
                format!("the base model has no field `{}`", f.path),
            )
        })?;
        *field = f.value.clone();
    }
    let mut out: Vec<Case> = vec![];
    for case in cases {
        let values: Vec<Value> = (0..axes.len())
            .map(|k| {
                if shared.contains(&k) {
                    case.values[k].clone()
                } else {
                    Value::Null
                }
            })
            .collect();
        if !out.iter().any(|c| c.values == values) {
            out.push(Case {
                id: format!("b{}", out.len()),
                model: apply(&model, axes, &values),
                values,
            });
        }
    }
    Ok(out)
}
