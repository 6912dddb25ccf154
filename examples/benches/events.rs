//! Benchmark: the cost of located events. The shipped bench chain of N spur meshes
//! (`examples::models::scaling::chain`: the paper's 4e8 N/m and 4e5 N·s/m, fixed efficiency
//! under the Forward / Stuck / Backward machine, the first wheel driven, a load on the last),
//! 1 s with the default options, with and without 0.1 mm backlash on every mesh. Prints a
//! table: thread CPU time (median of 3 up to 20 meshes, one run above), steps, rejected steps,
//! Newton failures, event instants, events by kind (flank / friction / load direction), and
//! per event instant the steps, the steps beyond the run without backlash and the Newton
//! failures; then CPU(largest) / CPU(smallest) with backlash.
//!
//! Run with `cargo bench -p geardyn-examples --bench events [-- N...]` (default 10 100).

use planar_mech::{Model, Run, SimulationOptions};

#[path = "support/cpu_time.rs"]
mod cpu_time;
use cpu_time::thread_cpu_time;

/// The shipped bench chain (`examples::models::scaling::chain`) with `backlash` (m) on every mesh.
fn chain(meshes: usize, backlash: f64) -> Model {
    examples::models::scaling::chain(meshes, backlash).expect("valid chain")
}

/// One measured case: the median thread CPU time (s) and the last run.
fn measure(meshes: usize, backlash: f64) -> (f64, Run) {
    let options = SimulationOptions::default();
    let repeats = if meshes <= 20 { 3 } else { 1 };
    let mut times = vec![];
    let mut last = None;
    for _ in 0..repeats {
        let model = chain(meshes, backlash);
        let start = thread_cpu_time();
        let run = planar_mech::simulate(model, &options).expect("chain runs");
        times.push(thread_cpu_time() - start);
        last = Some(run);
    }
    times.sort_by(f64::total_cmp);
    (times[times.len() / 2], last.expect("one run at least"))
}

/// Event instants, flank events, friction events and load reversals of a run.
fn event_counts(run: &Run) -> (usize, usize, usize, usize) {
    let mut instants: Vec<f64> = run.events.iter().map(|e| e.time).collect();
    instants.dedup();
    let flank = ["separated", "drive flank", "coast flank"];
    let flank_events = run
        .events
        .iter()
        .filter(|e| flank.contains(&e.mode))
        .count();
    let load = run
        .events
        .iter()
        .filter(|e| e.mode == "load reversed")
        .count();
    (
        instants.len(),
        flank_events,
        run.events.len() - flank_events - load,
        load,
    )
}

fn main() {
    let sizes: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let sizes = if sizes.is_empty() {
        vec![10, 100]
    } else {
        sizes
    };
    println!(
        "| meshes | backlash | CPU s | steps | rejected | Newton failures | event instants | \
         flank / friction / load events | steps per instant | extra steps per instant | \
         Newton failures per instant |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let mut cpus = vec![];
    for &n in &sizes {
        let (wall0, base) = measure(n, 0.0);
        let (wall, run) = measure(n, 1e-4);
        cpus.push(wall);
        for (backlash, wall, run) in [("none", wall0, &base), ("0.1 mm", wall, &run)] {
            let s = &run.statistics;
            let (instants, flank, friction, load) = event_counts(run);
            let per = |x: f64| {
                if instants == 0 {
                    "–".to_string()
                } else {
                    format!("{:.1}", x / instants as f64)
                }
            };
            let extra = s.steps as f64 - base.statistics.steps as f64;
            println!(
                "| {n} | {backlash} | {wall:.3} | {} | {} | {} | {instants} | {flank} / {friction} / {load} | {} | {} | {} |",
                s.steps,
                s.rejected_steps,
                s.nonlinear_failures,
                per(s.steps as f64),
                per(extra),
                per(s.nonlinear_failures as f64),
            );
        }
    }
    if cpus.len() >= 2 {
        println!(
            "\nCPU({}) / CPU({}) with backlash: {:.1}",
            sizes[cpus.len() - 1],
            sizes[0],
            cpus[cpus.len() - 1] / cpus[0]
        );
    }
}
