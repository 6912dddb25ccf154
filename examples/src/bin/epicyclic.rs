//! Runs the `epicyclic` example (see `examples::models::epicyclic`).

use clap::Parser;
use examples::cli::ExampleArgs;

fn main() -> std::process::ExitCode {
    let args = ExampleArgs::parse();
    let started = std::time::Instant::now();
    match examples::models::epicyclic::run(&args) {
        Ok(run) => {
            println!(
                "epicyclic: {} rows in {:.3} s wall; {}",
                run.time.len(),
                started.elapsed().as_secs_f64(),
                run.statistics
            );
            println!("wrote {}", args.out.join("epicyclic.csv").display());
            std::process::ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("epicyclic: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
