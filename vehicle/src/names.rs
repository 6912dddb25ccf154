//! Names of the bodies and elements the vehicle assembly creates (channel prefixes).

/// The chassis body (planar joint to the housing: x, y, yaw; origin at the CoG).
pub const CHASSIS: &str = "chassis";
/// The [`crate::Chassis`] element (sprung mass, tyres, drag, rolling resistance).
pub const VEHICLE: &str = "vehicle";
/// Hub bodies (where the tyre forces act), front left, front right, rear left, rear right.
pub const HUBS: [&str; 4] = ["hub_fl", "hub_fr", "hub_rl", "hub_rr"];
/// Spin shafts of the wheels, in the same order.
pub const WHEELS: [&str; 4] = ["wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"];
/// Steering knuckles (revolute joints at the front axle ends), left and right.
pub const KNUCKLES: [&str; 2] = ["knuckle_fl", "knuckle_fr"];
/// Drive output shafts, rear left and rear right (where motors or a TVD connect).
pub const DRIVES: [&str; 2] = ["drive_rl", "drive_rr"];
/// Driveshaft couplings from the drive outputs to the rear wheels.
pub const DRIVESHAFTS: [&str; 2] = ["driveshaft_rl", "driveshaft_rr"];
/// The two rear motors of [`crate::DriveInput::TwoMotors`].
pub const MOTORS: [&str; 2] = ["motor_rl", "motor_rr"];
/// The main motor of [`crate::DriveInput::Central`].
pub const MAIN_MOTOR: &str = "motor";
/// The ring (input) shaft of the central differential.
pub const RING: &str = "drive_ring";
/// The central differential element.
pub const DIFFERENTIAL: &str = "differential";
/// The wheel brakes, in [`WHEELS`] order.
pub const BRAKES: [&str; 4] = ["brake_fl", "brake_fr", "brake_rl", "brake_rr"];
/// The tie rod coupling the knuckles (free steering).
pub const TIE_ROD: &str = "tie_rod";
/// King-pin dampers of the knuckles (free steering with damping).
pub const KING_PIN_DAMPERS: [&str; 2] = ["king_pin_fl", "king_pin_fr"];
