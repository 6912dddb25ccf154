//! Benchmark: how the cost of a run grows with the number of meshes. Generated models
//! (`examples::models::scaling`): a chain of N spur meshes (the paper's 4e8 N/m and
//! 4e5 N·s/m, fixed efficiency) and a chain of epicyclic stages of six meshes each; 1 s with
//! the default options (the sparse LU from 64 states on, the dense LU below) and with the
//! sparse LU forced. Prints thread CPU time (median of [`REPEATS`] runs, the small and the
//! large model's taken in turn), steps and events, and the ratio of the large to the small
//! model.
//!
//! `cargo bench -p geardyn-examples --bench scaling` — add `-- --backlash` for the chain with
//! 0.1 mm backlash on every mesh (slow: minutes at 100 meshes), `-- --large` for 200 meshes,
//! `-- --crossover` for the dense / sparse linear-solver crossover, `-- --without-output` to
//! sample only the start and the end (instead of every 1 ms).

use planar_mech::{simulate, LinearSolver, Model, SimulationOptions};

#[path = "support/cpu_time.rs"]
mod cpu_time;
use cpu_time::thread_cpu_time;

/// Thread CPU time (s) of one run of `model`, and its steps and events.
fn run_once(model: Model, options: &SimulationOptions) -> (f64, usize, usize) {
    let start = thread_cpu_time();
    let run = simulate(model, options).expect("the bench model runs");
    let time = thread_cpu_time() - start;
    (time, run.statistics.steps, run.events.len())
}

/// The median of `times`.
fn median(mut times: Vec<f64>) -> f64 {
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// Median thread CPU time (s) of `repeats` runs of `model()`, and the steps and events of a
/// run.
fn measure(
    model: &dyn Fn() -> Model,
    options: &SimulationOptions,
    repeats: usize,
) -> (f64, usize, usize) {
    let runs: Vec<_> = (0..repeats).map(|_| run_once(model(), options)).collect();
    let (_, steps, events) = runs[0];
    (median(runs.iter().map(|r| r.0).collect()), steps, events)
}

/// [`measure`] of two models, their runs taken in turn (small, large, small, …) so that a
/// change of the machine's load meets both alike.
fn measure_pair(
    small: &dyn Fn() -> Model,
    large: &dyn Fn() -> Model,
    options: &SimulationOptions,
    repeats: usize,
) -> [(f64, usize, usize); 2] {
    let runs: Vec<[(f64, usize, usize); 2]> = (0..repeats)
        .map(|_| [run_once(small(), options), run_once(large(), options)])
        .collect();
    [0, 1].map(|k| {
        let (_, steps, events) = runs[0][k];
        (median(runs.iter().map(|r| r[k].0).collect()), steps, events)
    })
}

fn format_time(t: f64) -> String {
    if t < 1.0 {
        format!("{:.1} ms", t * 1e3)
    } else {
        format!("{t:.2} s")
    }
}

type Generator = fn(usize) -> Model;

/// Runs per event-free case: the small models run in ≈ 10 ms, where a shared machine moves
/// single runs by ±30 %; the median of nine, the runs interleaved, holds the ratio to ≈ ±5 %.
const REPEATS: usize = 9;

fn chain(meshes: usize) -> Model {
    examples::models::scaling::chain(meshes, 0.0).expect("chain")
}

fn chain_backlash(meshes: usize) -> Model {
    examples::models::scaling::chain(meshes, 1e-4).expect("chain with backlash")
}

/// Stages of six meshes: `meshes` / 6, rounded up (12 → 2 stages, 102 → 17).
fn stages(meshes: usize) -> Model {
    examples::models::scaling::epicyclic_stages(meshes.div_ceil(6)).expect("stages")
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let flag = |f: &str| args.iter().any(|a| a == f);
    // With `--without-output` the grid has two points, the start and the end: the solver's
    // cost alone.
    let output_interval = if flag("--without-output") { 1.0 } else { 1e-3 };
    let options = SimulationOptions {
        output_interval,
        ..SimulationOptions::default()
    };
    let sparse = SimulationOptions {
        linear_solver: LinearSolver::Sparse,
        ..options.clone()
    };
    let mut rows: Vec<(&str, Generator, &SimulationOptions, [usize; 2], usize)> = vec![
        (
            "chain, no events",
            chain as Generator,
            &options,
            [10, 100],
            REPEATS,
        ),
        (
            "chain, no events, sparse LU",
            chain,
            &sparse,
            [10, 100],
            REPEATS,
        ),
        (
            "epicyclic stages (6 meshes each)",
            stages,
            &options,
            [12, 102],
            REPEATS,
        ),
        (
            "epicyclic stages, sparse LU",
            stages,
            &sparse,
            [12, 102],
            REPEATS,
        ),
    ];
    if flag("--backlash") {
        rows.insert(
            2,
            (
                "chain, 0.1 mm backlash on every mesh",
                chain_backlash,
                &options,
                [10, 100],
                1,
            ),
        );
    }
    println!("| model | small | steps, events | large | steps, events | large / small |");
    println!("|---|---|---|---|---|---|");
    for (name, generate, options, [small, large], repeats) in rows {
        let [(t_small, s_small, e_small), (t_large, s_large, e_large)] =
            measure_pair(&|| generate(small), &|| generate(large), options, repeats);
        println!(
            "| {name} | {small} meshes: {} | {s_small}, {e_small} | {large} meshes: {} | \
             {s_large}, {e_large} | {:.1}× |",
            format_time(t_small),
            format_time(t_large),
            t_large / t_small
        );
    }
    if flag("--large") {
        let (t, s, e) = measure(&|| chain(200), &options, 3);
        println!(
            "| chain, no events | 200 meshes: {} | {s}, {e} | | | |",
            format_time(t)
        );
    }
    if flag("--crossover") {
        println!();
        println!("| chain meshes | states | dense LU | sparse LU | sparse / dense |");
        println!("|---|---|---|---|---|");
        for meshes in [5, 10, 15, 20, 30, 40, 60] {
            let with = |solver| SimulationOptions {
                linear_solver: solver,
                ..SimulationOptions::default()
            };
            let (dense, ..) = measure(&|| chain(meshes), &with(LinearSolver::Dense), 3);
            let (sparse, ..) = measure(&|| chain(meshes), &with(LinearSolver::Sparse), 3);
            println!(
                "| {meshes} | {} | {} | {} | {:.2} |",
                2 * (meshes + 1),
                format_time(dense),
                format_time(sparse),
                sparse / dense
            );
        }
    }
}
