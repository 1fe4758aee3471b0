//! Analytical rigid surfaces — plane, sphere, circular cylinder — and the closest point of
//! a point on them, in closed form.
//!
//! Shapes are stated in the reference configuration ([`seatlab_model::AnalyticSurface`]);
//! a rigid body moves them as x = c + R (X − X_ref) with c the reference node's current
//! position ([`crate::rotation`]). Projection is done in the reference frame: the point is
//! pulled back, projected, and the closest point and normal pushed forward. The gap is
//! g = (p − q)·n, positive on the contact side (outside a sphere/cylinder unless `inside`).
//! All formulas are generic over [`Real`] so the contact tangent differentiates them.

use crate::scalar::{Real, V3, add, dot, lift, norm, scale, sub};
use seatlab_model::AnalyticSurface;

/// Closest point `q`, unit normal `n` (towards the contact side) and gap g = (p − q)·n.
#[derive(Clone, Copy, Debug)]
pub struct RigidProjection<T> {
    pub point: V3<T>,
    pub normal: V3<T>,
    pub gap: T,
}

/// Projects `p` (reference frame) onto the surface (reference frame). `None` only where the
/// normal is undefined (a point on a sphere's centre or a cylinder's axis).
pub fn project_analytic<T: Real>(s: &AnalyticSurface, p: &V3<T>) -> Option<RigidProjection<T>> {
    match *s {
        AnalyticSurface::Plane { point, normal } => {
            let n: V3<T> = lift(normal);
            let g = dot(&sub(p, &lift(point)), &n);
            Some(RigidProjection {
                point: sub(p, &scale(g, &n)),
                normal: n,
                gap: g,
            })
        }
        AnalyticSurface::Sphere {
            center,
            radius,
            inside,
        } => radial(&sub(p, &lift(center)), &lift(center), radius, inside),
        AnalyticSurface::Cylinder {
            point,
            axis,
            radius,
            inside,
        } => {
            let a: V3<T> = lift(axis);
            let d = sub(p, &lift(point));
            let foot = add(&lift(point), &scale(dot(&d, &a), &a));
            radial(&sub(p, &foot), &foot, radius, inside)
        }
    }
}

/// Closest point on a circle/sphere of `radius` about `c`, with `d = p − c`.
fn radial<T: Real>(d: &V3<T>, c: &V3<T>, radius: f64, inside: bool) -> Option<RigidProjection<T>> {
    let l = norm(d);
    if l.re() <= 1e-300 {
        return None;
    }
    let e = scale(l.recip(), d);
    let q = add(c, &scale(T::from(radius), &e));
    let (n, g) = if inside {
        (scale(T::from(-1.0), &e), T::from(radius) - l)
    } else {
        (e, l - T::from(radius))
    };
    Some(RigidProjection {
        point: q,
        normal: n,
        gap: g,
    })
}

/// Normalises the direction vectors of a surface and checks its data; `Err` says what is wrong.
pub fn validate(s: &AnalyticSurface) -> Result<AnalyticSurface, String> {
    let unit = |v: [f64; 3], what: &str| {
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if !(l > 0.0 && l.is_finite()) {
            Err(format!("{what} must be a non-zero vector, got {v:?}"))
        } else {
            Ok([v[0] / l, v[1] / l, v[2] / l])
        }
    };
    let radius_ok = |r: f64| {
        if r > 0.0 && r.is_finite() {
            Ok(())
        } else {
            Err(format!("radius must be positive, got {r}"))
        }
    };
    Ok(match *s {
        AnalyticSurface::Plane { point, normal } => AnalyticSurface::Plane {
            point,
            normal: unit(normal, "plane normal")?,
        },
        AnalyticSurface::Sphere { radius, .. } => {
            radius_ok(radius)?;
            *s
        }
        AnalyticSurface::Cylinder {
            point,
            axis,
            radius,
            inside,
        } => {
            radius_ok(radius)?;
            AnalyticSurface::Cylinder {
                point,
                axis: unit(axis, "cylinder axis")?,
                radius,
                inside,
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_and_cylinder_closest_points_are_at_radius_along_the_radial_line() {
        let s = AnalyticSurface::Sphere {
            center: [1.0, 2.0, 3.0],
            radius: 2.0,
            inside: false,
        };
        let pr = project_analytic::<f64>(&s, &[1.0, 2.0, 8.0]).unwrap();
        assert!((pr.gap - 3.0).abs() < 1e-14);
        assert!((pr.point[2] - 5.0).abs() < 1e-14);
        assert_eq!(pr.normal, [0.0, 0.0, 1.0]);
        let c = validate(&AnalyticSurface::Cylinder {
            point: [0.0; 3],
            axis: [0.0, 0.0, 5.0],
            radius: 1.0,
            inside: true,
        })
        .unwrap();
        let pr = project_analytic::<f64>(&c, &[0.6, 0.0, 7.0]).unwrap();
        assert!((pr.gap - 0.4).abs() < 1e-14);
        assert!((pr.point[0] - 1.0).abs() < 1e-14 && (pr.point[2] - 7.0).abs() < 1e-14);
        assert_eq!(pr.normal, [-1.0, 0.0, 0.0]);
        assert!(
            validate(&AnalyticSurface::Plane {
                point: [0.0; 3],
                normal: [0.0; 3]
            })
            .is_err()
        );
    }
}
