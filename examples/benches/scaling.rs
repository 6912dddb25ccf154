//! Benchmark: how the cost of a run grows with the number of meshes. Generated models
//! (`examples::models::scaling`): a chain of N spur meshes (the paper's 4e8 N/m and
//! 4e5 N·s/m, fixed efficiency) and a chain of epicyclic stages of six meshes each; 1 s with
//! the default options (the sparse LU from 64 states on, the dense LU below) and with the
//! sparse LU forced. Prints thread CPU time (median of 3), steps and events, and the ratio of
//! the large to the small model.
//!
//! `cargo bench -p geardyn-examples --bench scaling` — add `-- --backlash` for the chain with
//! 0.1 mm backlash on every mesh (slow: minutes at 100 meshes), `-- --large` for 200 meshes,
//! `-- --crossover` for the dense / sparse linear-solver crossover.

use planar_mech::{simulate, LinearSolver, Model, SimulationOptions};

#[path = "support/cpu_time.rs"]
mod cpu_time;
use cpu_time::thread_cpu_time;

/// Median thread CPU time (s) of `repeats` runs of `model()`, and the steps and events of a
/// run.
fn measure(
    model: &dyn Fn() -> Model,
    options: &SimulationOptions,
    repeats: usize,
) -> (f64, usize, usize) {
    let mut times = vec![];
    let (mut steps, mut events) = (0, 0);
    for _ in 0..repeats {
        let m = model();
        let start = thread_cpu_time();
        let run = simulate(m, options).expect("the bench model runs");
        times.push(thread_cpu_time() - start);
        steps = run.statistics.steps;
        events = run.events.len();
    }
    times.sort_by(f64::total_cmp);
    (times[times.len() / 2], steps, events)
}

fn format_time(t: f64) -> String {
    if t < 1.0 {
        format!("{:.1} ms", t * 1e3)
    } else {
        format!("{t:.2} s")
    }
}

type Generator = fn(usize) -> Model;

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
    let options = SimulationOptions::default();
    let sparse = SimulationOptions {
        linear_solver: LinearSolver::Sparse,
        ..SimulationOptions::default()
    };
    let mut rows: Vec<(&str, Generator, &SimulationOptions, [usize; 2], usize)> = vec![
        (
            "chain, no events",
            chain as Generator,
            &options,
            [10, 100],
            3,
        ),
        ("chain, no events, sparse LU", chain, &sparse, [10, 100], 3),
        (
            "epicyclic stages (6 meshes each)",
            stages,
            &options,
            [12, 102],
            3,
        ),
        ("epicyclic stages, sparse LU", stages, &sparse, [12, 102], 3),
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
        let (t_small, s_small, e_small) = measure(&|| generate(small), options, repeats);
        let (t_large, s_large, e_large) = measure(&|| generate(large), options, repeats);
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
