//! Runs every example and prints a table of what each produced (the README's main command).

use clap::Parser;
use examples::cli::{Example, ExampleArgs};

fn main() -> std::process::ExitCode {
    let args = ExampleArgs::parse();
    let examples: [(&str, Example); 2] = [
        ("spur_gear", examples::models::spur_gear::run),
        ("epicyclic", examples::models::epicyclic::run),
    ];
    println!(
        "{:<12} {:>8} {:>10} {:>8} {:>8}  output",
        "example", "rows", "wall [s]", "steps", "events"
    );
    let mut failed = false;
    for (name, run) in examples {
        let started = std::time::Instant::now();
        match run(&args) {
            Ok(r) => println!(
                "{name:<12} {:>8} {:>10.3} {:>8} {:>8}  {}",
                r.time.len(),
                started.elapsed().as_secs_f64(),
                r.statistics.steps,
                r.events.len(),
                args.out.join(format!("{name}.csv")).display()
            ),
            Err(e) => {
                eprintln!("{name}: {e}");
                failed = true;
            }
        }
    }
    if failed {
        std::process::ExitCode::FAILURE
    } else {
        std::process::ExitCode::SUCCESS
    }
}
