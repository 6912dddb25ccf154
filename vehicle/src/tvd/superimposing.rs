//! The superimposing gear: two simple planetary sets sharing one ring, four contacts.

use super::assembly::Assembly;
use super::error::TvdError;
use super::parameters::SuperimposingParameters;

/// Bodies of the superimposing gear the rest of the drive connects to.
pub(crate) struct Superimposing {
    pub motor_shaft: String,
    pub carrier_a: String,
    pub carrier_b: String,
}

/// Adds the gear centred at `at`: set A (`sup.a_sun`, `sup.a_ring`) with the differential
/// motor on its sun, set B (`sup.b_sun`, `sup.b_ring`) with its sun held by the housing; both
/// rings are one body X. The modelled planet of each set stands for `planet_sets` planets.
pub(crate) fn add(
    asm: &mut Assembly,
    p: &SuperimposingParameters,
    at: [f64; 2],
) -> Result<Superimposing, TvdError> {
    let g = &p.gears;
    let n = f64::from(p.planet_sets);
    let sun = g.wheel("superimposing.sun", p.sun, false, n)?;
    let ring = g.wheel("superimposing.ring", p.ring, true, n)?;
    let planet = g.wheel("superimposing.planet", p.planet, false, n)?;
    let b = g.face_width;
    let arm = 0.5 * g.module * f64::from(p.sun + p.planet);
    let housing = planar_mech::HOUSING;
    let (m_s, j_s) = asm.disc(&sun, b);
    let motor_shaft = asm.body("diff_motor", (m_s, j_s + p.motor_inertia), housing, at);
    let held_sun = asm.fixed_body("sup_sun_b", at);
    let (m_x, j_x) = asm.annulus(&ring, 2.0 * b);
    let ring_body = asm.body("sup_ring", (m_x, j_x), housing, at);
    let carrier_a = asm.body("sup_carrier_a", (p.carrier[0], p.carrier[1]), housing, at);
    let carrier_b = asm.body("sup_carrier_b", (p.carrier[0], p.carrier[1]), housing, at);
    let (m_p, j_p) = asm.disc(&planet, b);
    let planet_a = asm.body("sup_planet_a", (n * m_p, n * j_p), &carrier_a, [arm, 0.0]);
    let planet_b = asm.body("sup_planet_b", (n * m_p, n * j_p), &carrier_b, [arm, 0.0]);
    asm.mesh(
        "sup.a_sun",
        (&motor_shaft, sun.clone()),
        (&planet_a, planet.clone()),
    )?;
    asm.mesh(
        "sup.a_ring",
        (&planet_a, planet.clone()),
        (&ring_body, ring.clone()),
    )?;
    asm.mesh("sup.b_sun", (&held_sun, sun), (&planet_b, planet.clone()))?;
    asm.mesh("sup.b_ring", (&planet_b, planet), (&ring_body, ring))?;
    Ok(Superimposing {
        motor_shaft,
        carrier_a,
        carrier_b,
    })
}
