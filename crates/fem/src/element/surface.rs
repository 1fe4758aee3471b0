//! Follower pressure on element faces and gravity body force.
//!
//! Pressure p (positive pushes into the element) on a face of current position **x**(ξ, η):
//! f_a = p ∫ N_a (**x**,ξ × **x**,η) dξ dη, with the face nodes ordered so that **x**,ξ × **x**,η
//! points into the element (Abaqus face convention). Its load stiffness (Hibbitt 1979;
//! Bonet & Wood 2008, eq. 8.46) is
//!   ∂f_a/∂**u**_b = p ∫ N_a ( N_b,η [**x**,ξ]ₓ − N_b,ξ [**x**,η]ₓ ) dξ dη,
//! with [**v**]ₓ the cross-product matrix ([**v**]ₓ**w** = **v** × **w**).
//!
//! **Tet10M** (the role of Abaqus C3D10M): the consistent split of a uniform pressure on a
//! 6-node triangle gives the corners zero force (and gravity on a Tet10 negative corner
//! forces), which node-to-surface contact cannot use. Tet10M is therefore the *composite*
//! tetrahedron (the idea of Thoutireddy, Molinari & Repetto 2002, IJNME 53:1337, without their
//! assumed-strain enrichment): displacement linear on each of 8 sub-tetrahedra (see
//! [`shape::tet10m_sub_tets`]). Its consistent loads are the linear ones of the pieces — a face
//! splits into 4 sub-triangles (corner–mid–mid ×3 and mid–mid–mid), each giving p·A/3 to its
//! nodes: corners A/12, mid-sides A/4 of a flat face's load, never zero or negative; the weight
//! is V_sub/4 per node of each sub-tet (corners V/32). Stiffness and loads stay consistent,
//! so it passes the patch test; it is stiffer than Tet10 in bending (linear pieces).

use super::shape::{self, MAX_NODES};
use seatlab_model::ElementKind;

/// The 4 sub-triangles of a 6-node face (face-local indices: corners 0–2, mids 3 (0–1),
/// 4 (1–2), 5 (2–0)), each ordered like the face.
const SUB_TRIANGLES: [[usize; 3]; 4] = [[0, 3, 5], [3, 1, 4], [5, 4, 2], [3, 4, 5]];

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// [v]ₓ as a row-major 3×3 matrix.
fn skew(v: [f64; 3]) -> [[f64; 3]; 3] {
    [[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]]
}

/// Adds the pressure force of face `face` of an element with current nodal positions `x`
/// to `f` (3·nn, node-major, external force) and, if given, ∂f/∂u to `k` (row-major).
/// Returns false if the face number does not exist for the kind.
pub fn pressure(
    kind: ElementKind,
    x: &[[f64; 3]],
    face: u8,
    p: f64,
    f: &mut [f64],
    k: Option<&mut [f64]>,
) -> bool {
    let Some(fnodes) = shape::face_nodes(kind, face) else {
        return false;
    };
    let nd = 3 * kind.num_nodes();
    if kind == ElementKind::Tet10M {
        let mut k = k;
        for sub in SUB_TRIANGLES {
            let nodes = sub.map(|i| fnodes[i]);
            face_load(x, &nodes, p, nd, f, k.as_deref_mut());
        }
    } else {
        face_load(x, fnodes, p, nd, f, k);
    }
    true
}

/// Pressure load of one face given by element-local node indices (4, 3 or 6 nodes).
fn face_load(
    x: &[[f64; 3]],
    nodes: &[usize],
    p: f64,
    nd: usize,
    f: &mut [f64],
    mut k: Option<&mut [f64]>,
) {
    let nn = nodes.len();
    let (mut n, mut dn) = ([0.0; MAX_NODES], [[0.0; 2]; MAX_NODES]);
    for gp in shape::face_gauss(nn) {
        shape::face_shape(nn, [gp[0], gp[1]], &mut n, &mut dn);
        let (mut xr, mut xs) = ([0.0; 3], [0.0; 3]);
        for (a, &na) in nodes.iter().enumerate() {
            for d in 0..3 {
                xr[d] += x[na][d] * dn[a][0];
                xs[d] += x[na][d] * dn[a][1];
            }
        }
        let nrm = cross(xr, xs);
        let w = p * gp[2];
        for (a, &na) in nodes.iter().enumerate() {
            for d in 0..3 {
                f[3 * na + d] += w * n[a] * nrm[d];
            }
        }
        let Some(k) = k.as_deref_mut() else { continue };
        let (sr, ss) = (skew(xr), skew(xs));
        for (a, &na) in nodes.iter().enumerate() {
            for (b, &nb) in nodes.iter().enumerate() {
                for i in 0..3 {
                    for j in 0..3 {
                        k[(3 * na + i) * nd + 3 * nb + j] +=
                            w * n[a] * (dn[b][1] * sr[i][j] - dn[b][0] * ss[i][j]);
                    }
                }
            }
        }
    }
}

/// Reference-volume weights ∫ N_a dV₀ of each node (consistent; lumped for Tet10M, see the
/// module docs): the gravity force on node a is ρ g **d** times its weight.
pub fn volume_weights(kind: ElementKind, x0: &[[f64; 3]], out: &mut [f64]) {
    let nn = kind.num_nodes();
    out[..nn].fill(0.0);
    if kind == ElementKind::Tet10M {
        for t in shape::tet10m_sub_tets(x0) {
            let e = |i: usize| std::array::from_fn::<f64, 3, _>(|d| x0[t[i]][d] - x0[t[0]][d]);
            let c = cross(e(1), e(2));
            let v = (c[0] * e(3)[0] + c[1] * e(3)[1] + c[2] * e(3)[2]) / 6.0;
            for a in t {
                out[a] += v / 4.0;
            }
        }
        return;
    }
    let (mut n, mut dn) = ([0.0; MAX_NODES], [[0.0; 3]; MAX_NODES]);
    for gp in shape::gauss_points(kind) {
        shape::shape(kind, [gp[0], gp[1], gp[2]], &mut n, &mut dn);
        let mut jac = [[0.0; 3]; 3];
        for a in 0..nn {
            for i in 0..3 {
                for j in 0..3 {
                    jac[i][j] += x0[a][i] * dn[a][j];
                }
            }
        }
        let det = jac[0][0] * (jac[1][1] * jac[2][2] - jac[1][2] * jac[2][1])
            - jac[0][1] * (jac[1][0] * jac[2][2] - jac[1][2] * jac[2][0])
            + jac[0][2] * (jac[1][0] * jac[2][1] - jac[1][1] * jac[2][0]);
        for a in 0..nn {
            out[a] += n[a] * det * gp[3];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TET10: [[f64; 3]; 10] = [
        [0., 0., 0.],
        [1., 0., 0.],
        [0., 1., 0.],
        [0., 0., 1.],
        [0.5, 0., 0.],
        [0.5, 0.5, 0.],
        [0., 0.5, 0.],
        [0., 0., 0.5],
        [0.5, 0., 0.5],
        [0., 0.5, 0.5],
    ];

    /// Uniform pressure on face S1 (z = 0, area 1/2) of a unit Tet10: consistent split gives
    /// zero corner forces; the Tet10M split gives A/12 at corners, A/4 at mid-sides, all
    /// pointing +z (into the element).
    #[test]
    fn tet10m_face_split_is_positive() {
        let p = 2.0;
        for (kind, corner, mid) in [
            (ElementKind::Tet10, 0.0, p * 0.5 / 3.0),
            (ElementKind::Tet10M, p * 0.5 / 12.0, p * 0.5 / 4.0),
        ] {
            let mut f = [0.0; 30];
            assert!(pressure(kind, &TET10, 1, p, &mut f, None));
            for a in [0, 1, 2] {
                assert!(
                    (f[3 * a + 2] - corner).abs() < 1e-14,
                    "{kind:?} corner {a}: {}",
                    f[3 * a + 2]
                );
            }
            for a in [4, 5, 6] {
                assert!((f[3 * a + 2] - mid).abs() < 1e-14, "{kind:?} mid {a}");
            }
            assert!((f.iter().sum::<f64>() - p * 0.5).abs() < 1e-14);
        }
    }

    /// Volume weights sum to V = 1/6; Tet10 has negative corners, Tet10M V/32 at corners and
    /// positive mid-sides.
    #[test]
    fn tet10m_volume_split_is_positive() {
        let v = 1.0 / 6.0;
        let mut w = [0.0; 10];
        volume_weights(ElementKind::Tet10, &TET10, &mut w);
        assert!((w.iter().sum::<f64>() - v).abs() < 1e-14);
        assert!((w[0] + v / 20.0).abs() < 1e-14, "consistent corner = -V/20");
        volume_weights(ElementKind::Tet10M, &TET10, &mut w);
        assert!((w.iter().sum::<f64>() - v).abs() < 1e-14);
        assert!((w[0] - v / 32.0).abs() < 1e-14 && w[4..].iter().all(|&x| x > v / 16.0));
    }
}
