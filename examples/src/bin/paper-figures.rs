//! Runs every example and prints a table of what each produced, with a progress bar (the
//! README's main command). The car figures share their simulations: Fig. 11/12, 13/14 and
//! 15/16 run each scenario once. Last, the stick-slip study (not a paper figure).

use clap::Parser;
use examples::cli::ExampleArgs;
use indicatif::{ProgressBar, ProgressStyle};

fn main() -> std::process::ExitCode {
    let args = ExampleArgs::parse();
    let examples = examples::registry::EXAMPLES;
    let progress = ProgressBar::new(examples.len() as u64).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed} {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    // The table goes to stdout (also when it is not a terminal and the bar is hidden).
    let say = |line: String| progress.suspend(|| println!("{line}"));
    say(format!(
        "{:<36} {:>8} {:>10} {:>8} {:>8}  output",
        "example", "rows", "wall [s]", "steps", "events"
    ));
    let mut failed = false;
    for &(name, run) in examples {
        progress.set_message(name);
        let started = std::time::Instant::now();
        // The bar is hidden while an example runs, so the lines it prints stay whole.
        match progress.suspend(|| run(&args)) {
            Ok(r) => {
                // A figure's table has no event log of its own: its runs' events are in the
                // statistics.
                let counted: usize = r.statistics.events_per_element.iter().map(|(_, n)| n).sum();
                say(format!(
                    "{name:<36} {:>8} {:>10.3} {:>8} {:>8}  {}",
                    r.time.len(),
                    started.elapsed().as_secs_f64(),
                    r.statistics.steps,
                    r.events.len().max(counted),
                    args.out.join(format!("{name}.csv")).display()
                ))
            }
            Err(e) => {
                progress.suspend(|| eprintln!("{name}: {e}"));
                failed = true;
            }
        }
        progress.inc(1);
    }
    progress.finish_with_message("done");
    if failed {
        std::process::ExitCode::FAILURE
    } else {
        std::process::ExitCode::SUCCESS
    }
}
