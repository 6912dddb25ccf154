//! Runs the torque vectoring drive on its test rig (see `examples::models::tvd_rig`).

fn main() -> std::process::ExitCode {
    examples::registry::main("tvd_rig")
}
