//! Runs the `spur_gear` example (see `examples::models::spur_gear`).

use clap::Parser;
use examples::cli::ExampleArgs;

fn main() -> std::process::ExitCode {
    let args = ExampleArgs::parse();
    let started = std::time::Instant::now();
    match examples::models::spur_gear::run(&args) {
        Ok(run) => {
            println!(
                "spur_gear: {} rows in {:.3} s wall; {}",
                run.time.len(),
                started.elapsed().as_secs_f64(),
                run.statistics
            );
            println!("wrote {}", args.out.join("spur_gear.csv").display());
            std::process::ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("spur_gear: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
