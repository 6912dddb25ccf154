//! The Ravigneaux differential: four contacts, one carrier with a long and a short pinion.

use super::assembly::Assembly;
use super::error::TvdError;
use super::parameters::{RavigneauxParameters, TvdParameters};

/// Bodies of the differential.
pub(crate) struct Ravigneaux {
    pub ring: String,
    pub carrier: String,
    pub large_sun: String,
    pub small_sun: String,
}

/// Adds the differential centred at `at`: `rav.sl_pl` (large sun – long pinion),
/// `rav.pl_r` (long pinion – ring, internal), `rav.ss_ps` (small sun – short pinion),
/// `rav.ps_pl` (short pinion – long pinion). The single modelled pinion pair stands for
/// `planet_sets` sets: its face widths (and those of the suns and ring, so the mesh stiffness
/// scales) and the pinions' masses are multiplied.
pub(crate) fn add(
    asm: &mut Assembly,
    all: &TvdParameters,
    at: [f64; 2],
) -> Result<Ravigneaux, TvdError> {
    let p: &RavigneauxParameters = &all.ravigneaux;
    let g = &p.gears;
    let n = f64::from(p.planet_sets);
    let ring = g.wheel("ravigneaux.ring", p.ring, true, n)?;
    let large_sun = g.wheel("ravigneaux.large_sun", p.large_sun, false, n)?;
    let small_sun = g.wheel("ravigneaux.small_sun", p.small_sun, false, n)?;
    let long_pinion = g.wheel("ravigneaux.long_pinion", p.long_pinion, false, n)?;
    let short_pinion = g.wheel("ravigneaux.short_pinion", p.short_pinion, false, n)?;
    let b = g.face_width;
    let (d_sun, d_long, arm) = all.short_pinion_triangle()?;
    let cos = (arm * arm + d_sun * d_sun - d_long * d_long) / (2.0 * arm * d_sun);
    let short_at = [d_sun * cos, d_sun * (1.0 - cos * cos).max(0.0).sqrt()];
    let housing = planar_mech::HOUSING;
    let ring_body = asm.body("ring", asm.annulus(&ring, b), housing, at);
    let carrier = asm.body("carrier", (p.carrier[0], p.carrier[1]), housing, at);
    let large = asm.body("sun_large", asm.disc(&large_sun, b), housing, at);
    let small = asm.body("sun_small", asm.disc(&small_sun, b), housing, at);
    let scaled = |(m, j): (f64, f64)| (n * m, n * j);
    let long = asm.body(
        "long_pinion",
        scaled(asm.disc(&long_pinion, b)),
        &carrier,
        [arm, 0.0],
    );
    let short = asm.body(
        "short_pinion",
        scaled(asm.disc(&short_pinion, b)),
        &carrier,
        short_at,
    );
    let meshes = vec![
        asm.gear_mesh(
            "rav.sl_pl",
            (&large, large_sun),
            (&long, long_pinion.clone()),
        )?,
        asm.gear_mesh("rav.pl_r", (&long, long_pinion.clone()), (&ring_body, ring))?,
        asm.gear_mesh(
            "rav.ss_ps",
            (&small, small_sun),
            (&short, short_pinion.clone()),
        )?,
        asm.gear_mesh("rav.ps_pl", (&short, short_pinion), (&long, long_pinion))?,
    ];
    asm.mesh_set("rav", meshes);
    Ok(Ravigneaux {
        ring: ring_body,
        carrier,
        large_sun: large,
        small_sun: small,
    })
}
