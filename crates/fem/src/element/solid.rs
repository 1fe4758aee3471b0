//! Internal force and consistent tangent of the solid elements (total Lagrangian, finite
//! strain), written with spatial quantities at each integration point.
//!
//! With g_a = ∂N_a/∂**X**, **F** = **I** + Σ **u**_a ⊗ g_a, b_a = **F**⁻ᵀ g_a (= ∂N_a/∂**x**) and the
//! Kirchhoff stress τ = **F S F**ᵀ from the law's **S**(**C**), the internal force and tangent are
//! (Bonet & Wood 2008, eqs. 8.8 and 8.31, written per reference volume)
//!
//!   f_a = Σ_gp τ b_a w J₀,   K_ab = Σ_gp [ Bᵀ_a 𝕔 B_b + (b_a · τ b_b) **I** ] w J₀,
//!
//! where 𝕔_ijkl = F_iI F_jJ F_kK F_lL ℂ_IJKL is the push-forward of ℂ = 2∂**S**/∂**C** and B_a the
//! spatial symmetric-gradient operator (engineering shears, Voigt 11, 22, 33, 12, 23, 13).
//!
//! **F-bar** (Hex8FBar; de Souza Neto, Perić, Dutko & Owen 1996, eq. 5) replaces **F** by
//! **F̄** = (J₀/J)^⅓ **F**, J₀ = det **F** at the element centre, so that the volume change is
//! sampled once per element and near-incompressible materials do not lock. Instead of the
//! original unsymmetric weak form we take the variationally consistent one: the internal
//! force is the gradient of Π = Σ_gp W(**F̄**) w J₀ (the F-bar energy; cf. Elguedj et al. 2008
//! for the same choice with B̄), so that the tangent is its Hessian and stays symmetric
//! (Cholesky applies). With h_a = (b⁰_a − b_a)/3 and τ̄ = **F̄ S̄ F̄**ᵀ:
//!
//!   f_a = Σ_gp [ τ̄ b_a + tr(τ̄) h_a ] w J₀,
//!   K_ai,bk = Σ_gp [ B̄ᵀ_ai 𝕔̄ B̄_bk + δ_ik b_a·τ̄b_b + 2h_bk(τ̄b_a)_i + 2h_ai(τ̄b_b)_k
//!                   + 2h_ai h_bk tr τ̄ + (tr τ̄/3)(b_bi b_ak − b⁰_bi b⁰_ak) ] w J₀,
//!
//! where B̄_ai is the Voigt form of sym(**e**_i ⊗ b_a) + h_ai **I** (derived here from
//! δ**F̄ F̄**⁻¹ = ∇ₓδ**u** + δ(ln θ) **I**, θ = (J₀/J)^⅓). For θ = 1, h = 0 it reduces to the
//! standard element. Small-strain (non-NLGEOM) steps use the same operators at **F** = **I**
//! with ℂ evaluated at the undeformed state (the F-bar element then becomes B-bar).

// Index loops below mirror the index notation of the equations above (a, b nodes; i, k
// directions; α Voigt components), which iterator chains would obscure.
#![allow(clippy::needless_range_loop)]

use super::shape::{self, MAX_GP, MAX_NODES};
use crate::error::ElementError;
use crate::output::ElementResult;
use nalgebra::{Matrix3, Matrix6, Vector3};
use seatlab_materials::{Hyperelastic, MaterialError};
use seatlab_model::ElementKind;

/// b⁰_a and J₀ at the element centre (F-bar).
type Centre = ([Vector3<f64>; MAX_NODES], f64);

/// Largest element DOF count.
pub const MAX_DOF: usize = 3 * MAX_NODES;

/// One element's data for the kernel.
pub struct SolidInput<'a> {
    pub kind: ElementKind,
    pub label: i64,
    /// Reference coordinates and total displacements of the element's nodes.
    pub x0: &'a [[f64; 3]],
    pub u: &'a [[f64; 3]],
    pub law: &'a dyn Hyperelastic,
    /// Finite strain (NLGEOM) or small strain with ℂ at **F** = **I** (`c0`).
    pub nlgeom: bool,
    pub c0: &'a Matrix6<f64>,
}

/// Per-integration-point kinematics.
struct Point {
    /// ∂N/∂X of each node, and w·J₀.
    g: [Vector3<f64>; MAX_NODES],
    wj: f64,
}

fn points(inp: &SolidInput, out: &mut [Point; MAX_GP]) -> Result<usize, ElementError> {
    let nn = inp.kind.num_nodes();
    let gps = shape::gauss_points(inp.kind);
    for (q, gp) in gps.iter().enumerate() {
        let (g, wj) = gradients(inp.kind, inp.x0, [gp[0], gp[1], gp[2]], inp.label)?;
        out[q].g[..nn].copy_from_slice(&g[..nn]);
        out[q].wj = wj * gp[3];
    }
    Ok(gps.len())
}

/// Reference gradients ∂N_a/∂X at parent point `xi` and det(∂X/∂ξ).
fn gradients(
    kind: ElementKind,
    x0: &[[f64; 3]],
    xi: [f64; 3],
    label: i64,
) -> Result<([Vector3<f64>; MAX_NODES], f64), ElementError> {
    let nn = kind.num_nodes();
    let (mut n, mut dn) = ([0.0; MAX_NODES], [[0.0; 3]; MAX_NODES]);
    shape::shape(kind, xi, &mut n, &mut dn);
    let mut jac = Matrix3::zeros();
    for a in 0..nn {
        for i in 0..3 {
            for j in 0..3 {
                jac[(i, j)] += x0[a][i] * dn[a][j];
            }
        }
    }
    let det = jac.determinant();
    let inv_t = match jac.try_inverse() {
        Some(inv) if det > 0.0 => inv.transpose(),
        _ => return Err(ElementError::BadGeometry { label, j: det }),
    };
    let mut g = [Vector3::zeros(); MAX_NODES];
    for a in 0..nn {
        g[a] = inv_t * Vector3::from(dn[a]);
    }
    Ok((g, det))
}

fn deformation_gradient(g: &[Vector3<f64>], u: &[[f64; 3]]) -> Matrix3<f64> {
    let mut f = Matrix3::identity();
    for (ga, ua) in g.iter().zip(u) {
        f += Vector3::from(*ua) * ga.transpose();
    }
    f
}

fn material_error(label: i64, point: usize, e: MaterialError) -> ElementError {
    match e {
        MaterialError::NonPositiveJacobian { j } => ElementError::Inverted { label, point, j },
        other => ElementError::Material {
            label,
            message: other.to_string(),
        },
    }
}

/// Voigt index pairs (11, 22, 33, 12, 23, 13).
const VOIGT: [(usize, usize); 6] = [(0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2)];

/// 𝕔 = push-forward of ℂ by F, as a 6×6 Voigt matrix of tensor components.
fn push_forward(f: &Matrix3<f64>, c: &Matrix6<f64>) -> Matrix6<f64> {
    let mut t = Matrix6::zeros();
    for (al, &(i, j)) in VOIGT.iter().enumerate() {
        for (be, &(ii, jj)) in VOIGT.iter().enumerate() {
            t[(al, be)] = if ii == jj {
                f[(i, ii)] * f[(j, ii)]
            } else {
                f[(i, ii)] * f[(j, jj)] + f[(i, jj)] * f[(j, ii)]
            };
        }
    }
    t * c * t.transpose()
}

/// Stress state at one integration point: τ (Kirchhoff; σ for small strain), 𝕔, spatial
/// gradients b_a and the F-bar vectors h_a (zero without F-bar).
struct PointState {
    tau: Matrix3<f64>,
    c: Matrix6<f64>,
    b: [Vector3<f64>; MAX_NODES],
    h: [Vector3<f64>; MAX_NODES],
    /// det F̄ (= J for standard elements) and F̄ (for strain output).
    jbar: f64,
    fbar: Matrix3<f64>,
}

/// Evaluates one integration point; `centre` holds (b⁰_a, J₀) for F-bar.
fn point_state(
    inp: &SolidInput,
    p: &Point,
    q: usize,
    centre: Option<&Centre>,
    tangent: bool,
) -> Result<PointState, ElementError> {
    let nn = inp.kind.num_nodes();
    let mut h = [Vector3::zeros(); MAX_NODES];
    if !inp.nlgeom {
        // Small strain: ε = sym ∇u (with the B-bar volumetric part for F-bar), σ = ℂ₀ ε.
        let mut eps = [0.0; 6];
        if let Some((g0, _)) = centre {
            for a in 0..nn {
                h[a] = (g0[a] - p.g[a]) / 3.0;
            }
        }
        for a in 0..nn {
            let bv = bvec(&p.g[a], &h[a]);
            for (i, row) in bv.iter().enumerate() {
                for (al, e) in eps.iter_mut().enumerate() {
                    *e += row[al] * inp.u[a][i];
                }
            }
        }
        let s = inp.c0 * nalgebra::Vector6::from(eps);
        let tau = Matrix3::new(s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2]);
        return Ok(PointState {
            tau,
            c: *inp.c0,
            b: p.g,
            h,
            jbar: 1.0,
            fbar: deformation_gradient(&p.g[..nn], inp.u),
        });
    }
    let f = deformation_gradient(&p.g[..nn], inp.u);
    let j = f.determinant();
    if j <= 0.0 || !j.is_finite() {
        return Err(ElementError::Inverted {
            label: inp.label,
            point: q + 1,
            j,
        });
    }
    let f_inv_t = f.try_inverse().unwrap_or_else(Matrix3::zeros).transpose();
    let mut b = [Vector3::zeros(); MAX_NODES];
    for a in 0..nn {
        b[a] = f_inv_t * p.g[a];
    }
    let (fbar, jbar) = match centre {
        Some((b0, j0)) => {
            for a in 0..nn {
                h[a] = (b0[a] - b[a]) / 3.0;
            }
            (f * (j0 / j).cbrt(), *j0)
        }
        None => (f, j),
    };
    let law = |e| material_error(inp.label, q + 1, e);
    let (s, c) = if tangent {
        let r = inp.law.evaluate(&fbar).map_err(law)?;
        (r.s, push_forward(&fbar, &r.tangent))
    } else {
        (inp.law.stress(&fbar).map_err(law)?.s, Matrix6::zeros())
    };
    Ok(PointState {
        tau: fbar * s * fbar.transpose(),
        c,
        b,
        h,
        jbar,
        fbar,
    })
}

/// B̄ rows for node a: `out[i]` is the Voigt vector of sym(e_i ⊗ b) + h_i I.
fn bvec(b: &Vector3<f64>, h: &Vector3<f64>) -> [[f64; 6]; 3] {
    let mut out = [[0.0; 6]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for d in 0..3 {
            row[d] = h[i];
        }
        row[i] += b[i];
        for (al, &(p, q)) in VOIGT.iter().enumerate().skip(3) {
            if p == i {
                row[al] += b[q];
            }
            if q == i {
                row[al] += b[p];
            }
        }
    }
    out
}

/// For F-bar: b⁰_a = F₀⁻ᵀ ∂N_a/∂X and J₀ at the element centre (reference gradients and
/// J₀ = 1 in small strain).
fn centre_state(inp: &SolidInput) -> Result<Option<Centre>, ElementError> {
    if inp.kind != ElementKind::Hex8FBar {
        return Ok(None);
    }
    let nn = inp.kind.num_nodes();
    let (g0, _) = gradients(inp.kind, inp.x0, shape::centre(inp.kind), inp.label)?;
    if !inp.nlgeom {
        return Ok(Some((g0, 1.0)));
    }
    let f0 = deformation_gradient(&g0[..nn], inp.u);
    let j0 = f0.determinant();
    if j0 <= 0.0 || !j0.is_finite() {
        return Err(ElementError::Inverted {
            label: inp.label,
            point: 0,
            j: j0,
        });
    }
    let t = f0.try_inverse().unwrap_or_else(Matrix3::zeros).transpose();
    let mut b0 = [Vector3::zeros(); MAX_NODES];
    for a in 0..nn {
        b0[a] = t * g0[a];
    }
    Ok(Some((b0, j0)))
}

/// The Tet4 input of one sub-tetrahedron of a Tet10M (see the `surface` module docs).
fn sub_input<'a>(
    inp: &SolidInput<'a>,
    x: &'a [[f64; 3]; 4],
    u: &'a [[f64; 3]; 4],
) -> SolidInput<'a> {
    SolidInput {
        kind: ElementKind::Tet4,
        label: inp.label,
        x0: x,
        u,
        law: inp.law,
        nlgeom: inp.nlgeom,
        c0: inp.c0,
    }
}

/// Tet10M: the sum of its 8 linear sub-tetrahedra.
fn internal_composite(
    inp: &SolidInput,
    f: &mut [f64],
    mut k: Option<&mut [f64]>,
) -> Result<(), ElementError> {
    let (mut f4, mut k4) = ([0.0; 12], [0.0; 144]);
    for t in shape::tet10m_sub_tets(inp.x0) {
        let (x, u) = (t.map(|a| inp.x0[a]), t.map(|a| inp.u[a]));
        internal(
            &sub_input(inp, &x, &u),
            &mut f4,
            k.is_some().then_some(&mut k4[..]),
        )?;
        for (a, &na) in t.iter().enumerate() {
            for i in 0..3 {
                f[3 * na + i] += f4[3 * a + i];
            }
        }
        if let Some(k) = k.as_deref_mut() {
            for (a, &na) in t.iter().enumerate() {
                for (b, &nb) in t.iter().enumerate() {
                    for i in 0..3 {
                        for j in 0..3 {
                            k[(3 * na + i) * 30 + 3 * nb + j] += k4[(3 * a + i) * 12 + 3 * b + j];
                        }
                    }
                }
            }
        }
    }
    Ok(())
}

/// Internal force `f` (3·nn, node-major) and, if given, the tangent `k` (row-major
/// 3nn × 3nn), both overwritten.
pub fn internal(
    inp: &SolidInput,
    f: &mut [f64],
    mut k: Option<&mut [f64]>,
) -> Result<(), ElementError> {
    let nn = inp.kind.num_nodes();
    let nd = 3 * nn;
    f[..nd].fill(0.0);
    if let Some(k) = k.as_deref_mut() {
        k[..nd * nd].fill(0.0);
    }
    if inp.kind == ElementKind::Tet10M {
        return internal_composite(inp, f, k);
    }
    let mut pts: [Point; MAX_GP] = std::array::from_fn(|_| Point {
        g: [Vector3::zeros(); MAX_NODES],
        wj: 0.0,
    });
    let ng = points(inp, &mut pts)?;
    let centre = centre_state(inp)?;
    for (q, p) in pts[..ng].iter().enumerate() {
        let st = point_state(inp, p, q, centre.as_ref(), k.is_some())?;
        let tr = st.tau.trace();
        for a in 0..nn {
            let fa = (st.tau * st.b[a] + st.h[a] * tr) * p.wj;
            for i in 0..3 {
                f[3 * a + i] += fa[i];
            }
        }
        let Some(k) = k.as_deref_mut() else { continue };
        let mut bm = [[[0.0; 6]; 3]; MAX_NODES];
        let mut cb = [[[0.0; 6]; 3]; MAX_NODES];
        for a in 0..nn {
            bm[a] = bvec(&st.b[a], &st.h[a]);
            for i in 0..3 {
                let v = st.c * nalgebra::Vector6::from(bm[a][i]);
                cb[a][i] = v.into();
            }
        }
        let tb: [Vector3<f64>; MAX_NODES] = std::array::from_fn(|a| st.tau * st.b[a]);
        let geo = inp.nlgeom;
        // K is symmetric (the Hessian of Σ W w J₀): fill the blocks b ≥ a and mirror them.
        for a in 0..nn {
            for b in a..nn {
                let btb = st.b[a].dot(&tb[b]);
                for i in 0..3 {
                    for kk in 0..3 {
                        let mut v = 0.0;
                        for al in 0..6 {
                            v += bm[a][i][al] * cb[b][kk][al];
                        }
                        if geo {
                            if i == kk {
                                v += btb;
                            }
                            if let Some((b0, _)) = centre.as_ref() {
                                let (ha, hb) = (st.h[a][i], st.h[b][kk]);
                                v +=
                                    2.0 * hb * tb[a][i] + 2.0 * ha * tb[b][kk] + 2.0 * ha * hb * tr;
                                v += tr / 3.0 * (st.b[b][i] * st.b[a][kk] - b0[b][i] * b0[a][kk]);
                            }
                        }
                        k[(3 * a + i) * nd + 3 * b + kk] += v * p.wj;
                    }
                }
            }
        }
    }
    if let Some(k) = k {
        for r in 0..nd {
            for c in 0..r {
                k[r * nd + c] = k[c * nd + r];
            }
        }
    }
    Ok(())
}

/// Element results: volume-averaged Cauchy stress σ = τ̄/J̄ and logarithmic strain
/// ln **V** = ½ ln(**F̄ F̄**ᵀ) (Abaqus LE; in small strain ε), Voigt 11, 22, 33, 12, 23, 13 as
/// tensor components, and the smallest det F̄ over the integration points.
pub fn fields(inp: &SolidInput) -> Result<ElementResult, ElementError> {
    if inp.kind == ElementKind::Tet10M {
        let (mut s, mut e, mut v, mut jmin) = ([0.0; 6], [0.0; 6], 0.0, f64::INFINITY);
        for t in shape::tet10m_sub_tets(inp.x0) {
            let (x, u) = (t.map(|a| inp.x0[a]), t.map(|a| inp.u[a]));
            let r = fields(&sub_input(inp, &x, &u))?;
            let (s4, e4, j4) = (r.stress, r.strain, r.j_min);
            let (_, vol) = gradients(ElementKind::Tet4, &x, [0.25; 3], inp.label)?;
            for c in 0..6 {
                s[c] += s4[c] * vol;
                e[c] += e4[c] * vol;
            }
            v += vol;
            jmin = jmin.min(j4);
        }
        return Ok(ElementResult {
            stress: s.map(|c| c / v),
            strain: e.map(|c| c / v),
            j_min: jmin,
        });
    }
    let mut pts: [Point; MAX_GP] = std::array::from_fn(|_| Point {
        g: [Vector3::zeros(); MAX_NODES],
        wj: 0.0,
    });
    let ng = points(inp, &mut pts)?;
    let centre = centre_state(inp)?;
    let (mut sig, mut eps, mut vol, mut jmin) =
        (Matrix3::zeros(), Matrix3::zeros(), 0.0, f64::INFINITY);
    for (q, p) in pts[..ng].iter().enumerate() {
        let st = point_state(inp, p, q, centre.as_ref(), false)?;
        sig += st.tau / st.jbar * p.wj;
        let strain = if inp.nlgeom {
            let e = (st.fbar * st.fbar.transpose()).symmetric_eigen();
            let ln = e.eigenvalues.map(|l| 0.5 * l.ln());
            e.eigenvectors * Matrix3::from_diagonal(&ln) * e.eigenvectors.transpose()
        } else {
            let g = st.fbar - Matrix3::identity();
            (g + g.transpose()) * 0.5
        };
        eps += strain * p.wj;
        vol += p.wj;
        jmin = f64::min(jmin, st.jbar);
    }
    let v = |m: Matrix3<f64>| VOIGT.map(|(i, j)| m[(i, j)] / vol);
    Ok(ElementResult {
        stress: v(sig),
        strain: v(eps),
        j_min: jmin,
    })
}
