//! Admissible ranges of the seat's variables, checked before meshing so that a design that would
//! invert or badly distort elements is refused with the variable and its limit.
//!
//! The limits follow from the construction in `shape`: a bolster flank must fit inside its bolster
//! (flank width h/tan β ≤ 0.9 × bolster width, so the flat top keeps ≥ 10 % of it), a flank steeper
//! than 70° shears its elements below a scaled Jacobian of cos 70° ≈ 0.34, a concave profile must leave
//! at least 30 % of the nominal foam thickness, and the backrest must recline more than the pan tilts.

use crate::SeatError;
use crate::shape::Section;
use crate::spec::SeatSpec;

/// Steepest admissible bolster flank (degrees).
pub const MAX_BOLSTER_ANGLE: f64 = 70.0;
/// Share of the nominal foam thickness a concave profile must leave.
pub const MIN_FOAM_SHARE: f64 = 0.3;

fn limit(field: &str, value: f64, why: impl Into<String>, limit: impl Into<String>) -> SeatError {
    SeatError::Limit {
        field: field.to_string(),
        value,
        why: why.into(),
        limit: limit.into(),
    }
}

fn positive(field: &str, v: f64) -> Result<(), SeatError> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(limit(field, v, "must be a positive number", "> 0"))
    }
}

fn within(field: &str, v: f64, lo: f64, hi: f64, why: &str) -> Result<(), SeatError> {
    if v >= lo && v <= hi {
        Ok(())
    } else {
        Err(limit(field, v, why, format!("{lo:.4} ..= {hi:.4}")))
    }
}

/// Checks the bolster geometry of one part (`part` = "cushion" or "backrest").
fn bolster(part: &str, s: &Section) -> Result<(), SeatError> {
    let wb = s.bolster_width();
    if wb < 10.0 {
        return Err(limit(
            &format!("{part}.insert_width"),
            s.insert_width,
            "leaves bolsters narrower than 10 mm",
            format!("<= width - 20 = {}", s.width - 20.0),
        ));
    }
    let min = (s.bolster_height / (0.9 * wb)).atan().to_degrees();
    within(
        &format!("{part}.bolster_angle"),
        s.bolster_angle_deg,
        min,
        MAX_BOLSTER_ANGLE,
        "the flank must fit in the bolster and not be steeper than 70 degrees",
    )
}

/// Checks a profile amplitude pair against the foam thickness `t` (cover excluded).
fn profile(field: &str, v: f64, other: f64, t: f64) -> Result<(), SeatError> {
    let lo = -(1.0 - MIN_FOAM_SHARE) * t - other.min(0.0);
    within(
        field,
        v,
        lo,
        t,
        "a concave profile must leave 30 % of the foam, a convex one not exceed its thickness",
    )
}

/// Checks every variable of the seat; the first violation is returned.
pub fn check(spec: &SeatSpec) -> Result<(), SeatError> {
    let (cu, br, co, su) = (&spec.cushion, &spec.backrest, &spec.cover, &spec.suspension);
    for (f, v) in [
        ("cushion.length", cu.length),
        ("cushion.width", cu.width),
        ("cushion.thickness", cu.thickness),
        ("cushion.insert_width", cu.insert_width),
        ("cushion.bolster_height", cu.bolster_height),
        ("cushion.bolster_angle", cu.bolster_angle),
        ("backrest.height", br.height),
        ("backrest.width", br.width),
        ("backrest.thickness", br.thickness),
        ("backrest.insert_width", br.insert_width),
        ("backrest.bolster_height", br.bolster_height),
        ("backrest.bolster_angle", br.bolster_angle),
        ("cover.thickness", co.thickness),
        ("cover.youngs_modulus", co.youngs_modulus),
        ("suspension.cushion_stiffness", su.cushion_stiffness),
        ("suspension.backrest_stiffness", su.backrest_stiffness),
        ("suspension.layer_thickness", su.layer_thickness),
    ] {
        positive(f, v)?;
    }
    within(
        "cover.poisson",
        co.poisson,
        -0.99,
        0.49,
        "outside the isotropic range",
    )?;
    within(
        "cover.density",
        co.density,
        0.0,
        1e-8,
        "must be >= 0 (t/mm^3)",
    )?;
    let thinnest = cu.thickness.min(br.thickness);
    within(
        "cover.thickness",
        co.thickness,
        0.0,
        0.25 * thinnest,
        "must stay thin next to the foam",
    )?;
    within(
        "cushion.pan_angle",
        cu.pan_angle,
        -10.0,
        30.0,
        "outside the range of car seats",
    )?;
    within(
        "backrest.recline",
        br.recline,
        cu.pan_angle + 5.0,
        60.0,
        "must recline at least 5 degrees more than the seat pan tilts",
    )?;
    bolster("cushion", &crate::shape::cushion_section(cu))?;
    bolster("backrest", &crate::shape::backrest_section(br))?;
    let tc = cu.thickness - co.thickness;
    profile(
        "cushion.profile_along",
        cu.profile_along,
        cu.profile_across,
        tc,
    )?;
    profile(
        "cushion.profile_across",
        cu.profile_across,
        cu.profile_along,
        tc,
    )?;
    profile(
        "backrest.lumbar_profile",
        br.lumbar_profile,
        0.0,
        br.thickness - co.thickness,
    )?;
    within(
        "backrest.lumbar_height",
        br.lumbar_height,
        0.15 * br.height,
        0.85 * br.height,
        "the lumbar apex must lie inside the backrest",
    )?;
    Ok(())
}
