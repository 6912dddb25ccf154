//! Runs the torque vectoring drive on its test rig (see `examples::models::tvd_rig`).

fn main() -> std::process::ExitCode {
    examples::cli::example_main("tvd_rig", examples::models::tvd_rig::run)
}
