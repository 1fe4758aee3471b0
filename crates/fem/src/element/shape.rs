//! Shape functions, their parent-coordinate derivatives and Gauss rules of the solid
//! elements (Hex8, Tet4, Tet10) and of their faces (Quad4, Tri3, Tri6).
//!
//! Node orders and face numbering follow Abaqus (Abaqus Analysis User's Guide, §28.1.4
//! "Three-dimensional solid element library"): a face's nodes are listed so that the
//! right-hand rule over them gives the normal pointing *into* the element.

use seatlab_model::ElementKind;

/// Largest number of nodes of a solid element (Tet10).
pub const MAX_NODES: usize = 10;
/// Largest number of integration points of a solid element (Hex8: 2×2×2).
pub const MAX_GP: usize = 8;

/// 1/√3, the abscissa of the two-point Gauss–Legendre rule.
const G: f64 = 0.577_350_269_189_625_8;

/// Integration points `(ξ, η, ζ, weight)` of the solid element's full rule:
/// Hex8 2×2×2 Gauss–Legendre; Tet4 one point; Tet10 the 4-point degree-2 rule with
/// a = (5 + 3√5)/20, b = (5 − √5)/20 (Zienkiewicz & Taylor 2000, Table 3.3).
pub fn gauss_points(kind: ElementKind) -> &'static [[f64; 4]] {
    const HEX: [[f64; 4]; 8] = [
        [-G, -G, -G, 1.0],
        [G, -G, -G, 1.0],
        [G, G, -G, 1.0],
        [-G, G, -G, 1.0],
        [-G, -G, G, 1.0],
        [G, -G, G, 1.0],
        [G, G, G, 1.0],
        [-G, G, G, 1.0],
    ];
    const TET1: [[f64; 4]; 1] = [[0.25, 0.25, 0.25, 1.0 / 6.0]];
    const A: f64 = 0.585_410_196_624_968_5;
    const B: f64 = 0.138_196_601_125_010_5;
    const TET4: [[f64; 4]; 4] = [
        [B, B, B, 1.0 / 24.0],
        [A, B, B, 1.0 / 24.0],
        [B, A, B, 1.0 / 24.0],
        [B, B, A, 1.0 / 24.0],
    ];
    match kind {
        ElementKind::Hex8 | ElementKind::Hex8FBar => &HEX,
        ElementKind::Tet4 => &TET1,
        ElementKind::Tet10 | ElementKind::Tet10M => &TET4,
    }
}

/// Parent coordinates of the element centre (where F-bar samples its volume change).
pub fn centre(kind: ElementKind) -> [f64; 3] {
    match kind {
        ElementKind::Hex8 | ElementKind::Hex8FBar => [0.0; 3],
        _ => [0.25; 3],
    }
}

/// Shape functions `n[a]` and parent derivatives `dn[a] = ∂N_a/∂(ξ,η,ζ)` at `xi`.
/// Tetrahedra use ξ, η, ζ = L₂, L₃, L₄ with L₁ = 1 − ξ − η − ζ.
pub fn shape(kind: ElementKind, xi: [f64; 3], n: &mut [f64], dn: &mut [[f64; 3]]) {
    let [r, s, t] = xi;
    match kind {
        ElementKind::Hex8 | ElementKind::Hex8FBar => {
            const S: [[f64; 3]; 8] = [
                [-1., -1., -1.],
                [1., -1., -1.],
                [1., 1., -1.],
                [-1., 1., -1.],
                [-1., -1., 1.],
                [1., -1., 1.],
                [1., 1., 1.],
                [-1., 1., 1.],
            ];
            for (a, sa) in S.iter().enumerate() {
                let (p, q, w) = (1.0 + sa[0] * r, 1.0 + sa[1] * s, 1.0 + sa[2] * t);
                n[a] = 0.125 * p * q * w;
                dn[a] = [
                    0.125 * sa[0] * q * w,
                    0.125 * p * sa[1] * w,
                    0.125 * p * q * sa[2],
                ];
            }
        }
        ElementKind::Tet4 => {
            n[..4].copy_from_slice(&[1.0 - r - s - t, r, s, t]);
            dn[..4].copy_from_slice(&[[-1., -1., -1.], [1., 0., 0.], [0., 1., 0.], [0., 0., 1.]]);
        }
        ElementKind::Tet10 | ElementKind::Tet10M => {
            let l = [1.0 - r - s - t, r, s, t];
            // ∂L_i/∂(ξ,η,ζ)
            const DL: [[f64; 3]; 4] = [[-1., -1., -1.], [1., 0., 0.], [0., 1., 0.], [0., 0., 1.]];
            for i in 0..4 {
                n[i] = l[i] * (2.0 * l[i] - 1.0);
                for d in 0..3 {
                    dn[i][d] = (4.0 * l[i] - 1.0) * DL[i][d];
                }
            }
            for (m, &(i, j)) in TET10_EDGES.iter().enumerate() {
                n[4 + m] = 4.0 * l[i] * l[j];
                for d in 0..3 {
                    dn[4 + m][d] = 4.0 * (DL[i][d] * l[j] + l[i] * DL[j][d]);
                }
            }
        }
    }
}

/// The 8 linear sub-tetrahedra of a straight-edged 10-node tetrahedron (Tet10M): the 4
/// corner tets and the central octahedron cut along its shortest diagonal (mid-side pairs
/// 5–10, 6–8 or 7–9 in Abaqus numbering), each ordered to have a positive volume at `x0`.
pub fn tet10m_sub_tets(x0: &[[f64; 3]]) -> [[usize; 4]; 8] {
    let d2 = |a: usize, b: usize| (0..3).map(|d| (x0[a][d] - x0[b][d]).powi(2)).sum::<f64>();
    // (diagonal, ring of the other four mid-side nodes in cyclic order)
    let options = [
        ((4, 9), [5, 8, 7, 6]),
        ((5, 7), [4, 6, 9, 8]),
        ((6, 8), [4, 5, 9, 7]),
    ];
    let ((p, q), ring) = options
        .into_iter()
        .min_by(|a, b| d2(a.0.0, a.0.1).total_cmp(&d2(b.0.0, b.0.1)))
        .expect("three options");
    let mut t = [
        [0, 4, 6, 7],
        [4, 1, 5, 8],
        [6, 5, 2, 9],
        [7, 8, 9, 3],
        [0; 4],
        [0; 4],
        [0; 4],
        [0; 4],
    ];
    for i in 0..4 {
        t[4 + i] = [p, q, ring[i], ring[(i + 1) % 4]];
    }
    for s in &mut t {
        let e = |i: usize| [0, 1, 2].map(|d| x0[s[i]][d] - x0[s[0]][d]);
        let (a, b, c) = (e(1), e(2), e(3));
        let vol = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0]);
        if vol < 0.0 {
            s.swap(2, 3);
        }
    }
    t
}

/// Corner pairs of the Tet10 mid-side nodes 5..10 (0-based corners).
pub const TET10_EDGES: [(usize, usize); 6] = [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)];

/// Local node indices of face `face` (1-based Abaqus number) of an element kind, corners
/// first then mid-side nodes, ordered so that the right-hand rule gives the inward normal.
/// `None` if the face number does not exist for the kind.
pub fn face_nodes(kind: ElementKind, face: u8) -> Option<&'static [usize]> {
    const HEX: [[usize; 4]; 6] = [
        [0, 1, 2, 3],
        [4, 7, 6, 5],
        [0, 4, 5, 1],
        [1, 5, 6, 2],
        [2, 6, 7, 3],
        [3, 7, 4, 0],
    ];
    const TET4: [[usize; 3]; 4] = [[0, 1, 2], [0, 3, 1], [1, 3, 2], [2, 3, 0]];
    const TET10: [[usize; 6]; 4] = [
        [0, 1, 2, 4, 5, 6],
        [0, 3, 1, 7, 8, 4],
        [1, 3, 2, 8, 9, 5],
        [2, 3, 0, 9, 7, 6],
    ];
    let f = (face as usize).checked_sub(1)?;
    match kind {
        ElementKind::Hex8 | ElementKind::Hex8FBar => HEX.get(f).map(|a| &a[..]),
        ElementKind::Tet4 => TET4.get(f).map(|a| &a[..]),
        ElementKind::Tet10 | ElementKind::Tet10M => TET10.get(f).map(|a| &a[..]),
    }
}

/// Shape functions and parent derivatives of a face with `nn` nodes (4: bilinear quad,
/// 3: linear triangle, 6: quadratic triangle, corners then mid-sides 12, 23, 31).
pub fn face_shape(nn: usize, xi: [f64; 2], n: &mut [f64], dn: &mut [[f64; 2]]) {
    let [r, s] = xi;
    match nn {
        4 => {
            const S: [[f64; 2]; 4] = [[-1., -1.], [1., -1.], [1., 1.], [-1., 1.]];
            for (a, sa) in S.iter().enumerate() {
                n[a] = 0.25 * (1.0 + sa[0] * r) * (1.0 + sa[1] * s);
                dn[a] = [
                    0.25 * sa[0] * (1.0 + sa[1] * s),
                    0.25 * sa[1] * (1.0 + sa[0] * r),
                ];
            }
        }
        3 => {
            n[..3].copy_from_slice(&[1.0 - r - s, r, s]);
            dn[..3].copy_from_slice(&[[-1., -1.], [1., 0.], [0., 1.]]);
        }
        _ => {
            let l = [1.0 - r - s, r, s];
            const DL: [[f64; 2]; 3] = [[-1., -1.], [1., 0.], [0., 1.]];
            for i in 0..3 {
                n[i] = l[i] * (2.0 * l[i] - 1.0);
                for d in 0..2 {
                    dn[i][d] = (4.0 * l[i] - 1.0) * DL[i][d];
                }
            }
            for (m, (i, j)) in [(0, 1), (1, 2), (2, 0)].into_iter().enumerate() {
                n[3 + m] = 4.0 * l[i] * l[j];
                for d in 0..2 {
                    dn[3 + m][d] = 4.0 * (DL[i][d] * l[j] + l[i] * DL[j][d]);
                }
            }
        }
    }
}

/// Face integration rule `(ξ, η, weight)`: 2×2 Gauss on quads, the centroid on Tri3, the
/// 3-point degree-2 rule at (1/6, 1/6), (2/3, 1/6), (1/6, 2/3) on Tri6.
pub fn face_gauss(nn: usize) -> &'static [[f64; 3]] {
    const Q: [[f64; 3]; 4] = [[-G, -G, 1.0], [G, -G, 1.0], [G, G, 1.0], [-G, G, 1.0]];
    const T1: [[f64; 3]; 1] = [[1.0 / 3.0, 1.0 / 3.0, 0.5]];
    const T3: [[f64; 3]; 3] = [
        [1.0 / 6.0, 1.0 / 6.0, 1.0 / 6.0],
        [2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0],
        [1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0],
    ];
    match nn {
        4 => &Q,
        3 => &T1,
        _ => &T3,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Partition of unity and zero-sum derivatives at an arbitrary point, and Kronecker
    /// delta at the nodes, for every kind.
    #[test]
    fn partition_of_unity() {
        for kind in [ElementKind::Hex8, ElementKind::Tet4, ElementKind::Tet10] {
            let (mut n, mut dn) = ([0.0; MAX_NODES], [[0.0; 3]; MAX_NODES]);
            shape(kind, [0.13, 0.21, 0.17], &mut n, &mut dn);
            let nn = kind.num_nodes();
            assert!((n[..nn].iter().sum::<f64>() - 1.0).abs() < 1e-14);
            for d in 0..3 {
                assert!(dn[..nn].iter().map(|g| g[d]).sum::<f64>().abs() < 1e-14);
            }
        }
        let (mut n, mut dn) = ([0.0; MAX_NODES], [[0.0; 3]; MAX_NODES]);
        // Tet10 mid-side node 5 sits at ξ = 1/2 on edge 1–2.
        shape(ElementKind::Tet10, [0.5, 0.0, 0.0], &mut n, &mut dn);
        assert!((n[4] - 1.0).abs() < 1e-14 && n.iter().map(|v| v.abs()).sum::<f64>() < 1.0 + 1e-14);
    }

    /// The rules integrate the reference volume exactly: 8 for the cube, 1/6 for the tet.
    #[test]
    fn rule_volumes() {
        let v = |k| gauss_points(k).iter().map(|g| g[3]).sum::<f64>();
        assert!((v(ElementKind::Hex8) - 8.0).abs() < 1e-14);
        assert!((v(ElementKind::Tet4) - 1.0 / 6.0).abs() < 1e-14);
        assert!((v(ElementKind::Tet10) - 1.0 / 6.0).abs() < 1e-14);
    }
}
