//! The paper's figures as examples: each runs its model and writes `<figure>.csv`, `.png`
//! and `.svg` (see [`gearsim::plot`]).

pub mod car_figures;
pub mod car_runs;
pub mod drawing;
pub mod fig05_epicyclic_geometry;
pub mod fig10_motor_torques;
pub use gearsim::study::signal as measures;
pub mod mesh_phase;
