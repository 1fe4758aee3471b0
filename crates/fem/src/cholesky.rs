//! The symmetric factorisations of [`super::DirectSolver`]: METIS nested dissection
//! (`METIS_NodeND`, Karypis & Kumar 1998) on the *node* graph, weighted by the equations
//! of each node, expanded to the free equations of each node and handed to faer as a
//! custom permutation (measured 4–6× faster than AMD at 150 k DOFs:
//! `shared/reference/sparse-solvers.md`); faer's supernodal symbolic analysis
//! (low-level `faer::sparse::linalg::cholesky` API, faer's supernode relaxation: see
//! [`Symmetric::analyse`]) once per pattern,
//! and the numeric LLᵀ refactorised into the same buffers by [`trisolve::TreeFactor`]
//! (tree-parallel over the nested-dissection subtrees, in faer's layout; faer's own
//! numeric LLᵀ for a simplicial structure); on a non-positive pivot faer's intranodal
//! Bunch–Kaufman LBLᵀ on the same symbolic structure.
//!
//! A factor that only preconditions GMRES may be computed in single precision
//! ([`Precision::Single`]): the same LLᵀ in f32 halves the factor's memory and the memory
//! traffic of its triangular solves (which are bandwidth bound), while GMRES works in f64
//! on the true K (mixed-precision preconditioning: Higham 2002, *Accuracy and Stability
//! of Numerical Algorithms*, 2nd ed., §12.1 — the f32 factor of A is that of A + ΔA with
//! ‖ΔA‖ ≲ c n u₃₂ ‖L‖‖Lᵀ‖, a preconditioner still close to A unless A is ill conditioned
//! beyond 1/u₃₂ ≈ 1.7e7). An f32 LLᵀ that meets a non-positive pivot is not attempted
//! as LBLᵀ: the f64 route takes over.
//!
//! The triangular solves with an LLᵀ factor (f32 or f64) are [`trisolve`]'s, parallel over
//! the subtrees of the nested-dissection tree and the same bit for bit on any number of
//! threads; faer solves with an LBLᵀ factor and with a simplicial (non-supernodal) one.

#[path = "trisolve.rs"]
pub mod trisolve;

use crate::sparse::Pattern;
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, IntranodeLbltRef, LltRef, SymbolicCholesky, SymmetricOrdering,
    factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};
use trisolve::{TreeFactor, TreeSolve};

/// Which symmetric factor is held.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Llt,
    Lblt,
}

/// Arithmetic of a factorisation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    Single,
    Double,
}

/// The symbolic Cholesky of one pattern and the numeric factor last computed on it.
pub struct Symmetric {
    symbolic: SymbolicCholesky<usize>,
    /// The tree-parallel solve plan (`None` for a simplicial structure).
    tree: Option<TreeSolve>,
    /// The tree-parallel numeric factorisation's plan (with `tree`).
    tree_factor: Option<TreeFactor>,
    /// Factor values in f64 and f32 (each allocated on first use).
    l_values: Vec<f64>,
    l_single: Vec<f32>,
    /// The matrix and a right-hand side in f32, for the single-precision factor.
    a_single: Vec<f32>,
    x_single: Vec<f32>,
    subdiag: Vec<f64>,
    piv_fwd: Vec<usize>,
    piv_inv: Vec<usize>,
    mem: MemBuffer,
    par: Par,
    kind: Option<Kind>,
    precision: Precision,
}

impl Symmetric {
    /// Orders `pattern` with METIS on its node graph and runs the symbolic Cholesky.
    ///
    /// Supernodes are amalgamated by faer's default rule (two supernodes of n columns
    /// together merge if the merged block's fraction of explicit zeros is below 1.0, 0.8,
    /// 0.1, 0.05 for n ≤ 4, 16, 48, ∞). Tried and not adopted: 0.05 and 0.02 for the last
    /// two. On the 50 k DOF indenter's pattern (`gen_decks.py 33.1 57 4`, weighted order)
    /// the entries a triangular solve reads (the supernodes' lower trapezoids) fall 20.658 M
    /// → 20.547 M (exact nnz(L) 20.501 M), the factorisation's flops Σ (column length)²
    /// 1.4658e10 → 1.4575e10, but the f32 factor's rounding moved the run's counts against
    /// it: the 17 k DOF deck (`gen_decks.py 33.1 32 4`) took 1274 GMRES iterations and 30
    /// factorisations instead of 1216 and 31, the 50 k deck 110 Newton and 1363 GMRES
    /// iterations instead of 109 and 1357 (RF3 the same to 7 digits). No amalgamation at
    /// all: 20.501 M entries, but a slower factorisation (1 thread, load 3.4, median of 7:
    /// 325 ms against 302 ms).
    pub fn analyse(pattern: &Pattern, par: Par) -> Result<Self, String> {
        let n = pattern.n;
        let (fwd, inv) = nested_dissection(pattern)?;
        let perm = faer::perm::PermRef::new_checked(&fwd, &inv, n);
        let symbolic = factorize_symbolic_cholesky(
            symbolic_ref(pattern),
            Side::Lower,
            SymmetricOrdering::Custom(perm),
            CholeskySymbolicParams::default(),
        )
        .map_err(|e| format!("symbolic Cholesky: {e:?}"))?;
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_llt_scratch::<f64>(par, Default::default()),
            symbolic.factorize_numeric_intranode_lblt_scratch::<f64>(par, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, par),
            symbolic.factorize_numeric_llt_scratch::<f32>(par, Default::default()),
            symbolic.solve_in_place_scratch::<f32>(1, par),
        ]);
        let mem = MemBuffer::try_new(req).map_err(|_| "out of memory for factor workspace")?;
        let tree = TreeSolve::new(&symbolic);
        let tree_factor = tree.as_ref().and_then(|t| TreeFactor::new(t, pattern));
        Ok(Symmetric {
            tree,
            tree_factor,
            symbolic,
            l_values: Vec::new(),
            l_single: Vec::new(),
            a_single: Vec::new(),
            x_single: Vec::new(),
            subdiag: vec![0.0; n],
            piv_fwd: vec![0; n],
            piv_inv: vec![0; n],
            mem,
            par,
            kind: None,
            precision: Precision::Double,
        })
    }

    /// Whether LLᵀ factors are computed tree-parallel (`trisolve::TreeFactor`) rather than
    /// by faer (for `tests/factor.rs`: unused by the library).
    #[allow(dead_code)]
    pub fn tree_parallel(&self) -> bool {
        self.tree_factor.is_some()
    }

    /// Non-zeros of the factor.
    pub fn nnz(&self) -> usize {
        self.symbolic.len_val()
    }

    /// The factor held (`None` before the first factorisation) and its precision.
    pub fn kind(&self) -> Option<(Kind, Precision)> {
        self.kind.map(|k| (k, self.precision))
    }

    /// Factorises the matrix whose lower triangle is `values` on `pattern` in `precision`:
    /// LLᵀ, or (double only) LBLᵀ if LLᵀ meets a non-positive pivot. A single-precision
    /// LLᵀ that fails returns `None` and leaves no factor.
    pub fn factor(
        &mut self,
        pattern: &Pattern,
        values: &[f64],
        precision: Precision,
    ) -> Option<Kind> {
        self.kind = None;
        if precision == Precision::Single {
            self.l_single.resize(self.symbolic.len_val(), 0.0);
            let ok = if let (Some(tree), Some(plan)) = (&self.tree, &self.tree_factor) {
                plan.factor(tree, values, &mut self.l_single)
            } else {
                self.a_single.clear();
                self.a_single.extend(values.iter().map(|&v| v as f32));
                let a = SparseColMatRef::new(symbolic_ref(pattern), &self.a_single[..]);
                faer_llt(
                    &self.symbolic,
                    &mut self.l_single,
                    a,
                    self.par,
                    &mut self.mem,
                )
            };
            if !ok || self.l_single.iter().any(|v| !v.is_finite()) {
                return None;
            }
            self.precision = Precision::Single;
            self.kind = Some(Kind::Llt);
            return self.kind;
        }
        self.precision = Precision::Double;
        self.l_values.resize(self.symbolic.len_val(), 0.0);
        let a = SparseColMatRef::new(symbolic_ref(pattern), values);
        let ok = if let (Some(tree), Some(plan)) = (&self.tree, &self.tree_factor) {
            plan.factor(tree, values, &mut self.l_values)
        } else {
            faer_llt(
                &self.symbolic,
                &mut self.l_values,
                a,
                self.par,
                &mut self.mem,
            )
        };
        let kind = if ok {
            Kind::Llt
        } else {
            self.symbolic.factorize_numeric_intranode_lblt(
                &mut self.l_values,
                &mut self.subdiag,
                &mut self.piv_fwd,
                &mut self.piv_inv,
                a,
                Side::Lower,
                self.par,
                MemStack::new(&mut self.mem),
                Default::default(),
            );
            Kind::Lblt
        };
        self.kind = Some(kind);
        self.kind
    }

    /// Overwrites `rhs` with the solution by the last factor (no-op before any factor).
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        let n = rhs.len();
        if let (Some(tree), Some(Kind::Llt)) = (self.tree.as_mut(), self.kind) {
            match self.precision {
                Precision::Single => tree.solve(&self.l_single, rhs),
                Precision::Double => tree.solve(&self.l_values, rhs),
            }
            return;
        }
        if self.precision == Precision::Single && self.kind.is_some() {
            self.x_single.clear();
            self.x_single.extend(rhs.iter().map(|&v| v as f32));
            let b = MatMut::from_column_major_slice_mut(&mut self.x_single[..], n, 1);
            LltRef::new(&self.symbolic, &self.l_single).solve_in_place_with_conj(
                Conj::No,
                b,
                self.par,
                MemStack::new(&mut self.mem),
            );
            for (r, &x) in rhs.iter_mut().zip(&self.x_single) {
                *r = f64::from(x);
            }
            return;
        }
        let b = MatMut::from_column_major_slice_mut(rhs, n, 1);
        let stack = MemStack::new(&mut self.mem);
        match self.kind {
            Some(Kind::Llt) => LltRef::new(&self.symbolic, &self.l_values)
                .solve_in_place_with_conj(Conj::No, b, self.par, stack),
            Some(Kind::Lblt) => {
                let perm = faer::perm::PermRef::new_checked(&self.piv_fwd, &self.piv_inv, n);
                IntranodeLbltRef::new(&self.symbolic, &self.l_values, &self.subdiag, perm)
                    .solve_in_place_with_conj(Conj::No, b, self.par, stack)
            }
            None => {}
        }
    }
}

/// faer's LLᵀ (supernodal or simplicial, as analysed) of the lower triangle `a` into `l`; false on a
/// non-positive pivot.
fn faer_llt<T: faer::traits::RealField>(
    symbolic: &SymbolicCholesky<usize>,
    l: &mut [T],
    a: SparseColMatRef<'_, usize, T>,
    par: Par,
    mem: &mut MemBuffer,
) -> bool {
    symbolic
        .factorize_numeric_llt(
            l,
            a,
            Side::Lower,
            LltRegularization::default(),
            par,
            MemStack::new(mem),
            Default::default(),
        )
        .is_ok()
}

pub fn symbolic_ref(p: &Pattern) -> SymbolicSparseColMatRef<'_, usize> {
    SymbolicSparseColMatRef::new_checked(p.n, p.n, &p.colptr, None, &p.rowidx)
}

/// METIS nested dissection of the node graph, expanded to equations: returns the
/// equation permutation `fwd` (new → old) and its inverse.
///
/// Dense vertices — more than max(16, 10√n) neighbours, AMD's rule (Amestoy, Davis & Duff
/// 2004, §3) — such as a rigid body's reference node coupled to a whole contact surface,
/// are taken out of the graph METIS orders and numbered last: eliminated first they would
/// fill their neighbours into a clique, numbered last they add only their own rows to L,
/// and the order of the rest no longer depends on which of their couplings are declared.
pub fn nested_dissection(p: &Pattern) -> Result<(Vec<usize>, Vec<usize>), String> {
    let nv = p.node_eqs.len();
    let dense_from = 16.max((10.0 * (nv as f64).sqrt()) as usize);
    let dense: Vec<bool> = (0..nv)
        .map(|v| p.node_xadj[v + 1] - p.node_xadj[v] > dense_from)
        .collect();
    let kept: Vec<usize> = (0..nv).filter(|&v| !dense[v]).collect();
    let mut order = metis_order(p, &kept, &dense)?;
    order.extend((0..nv).filter(|&v| dense[v]));
    let mut fwd = Vec::with_capacity(p.n);
    for v in order {
        fwd.extend(p.node_eqs[v].clone());
    }
    let mut inv = vec![0; p.n];
    for (new, &old) in fwd.iter().enumerate() {
        inv[old] = new;
    }
    Ok((fwd, inv))
}

/// One METIS call at a time in the process. METIS 5 draws its random numbers from state
/// shared by the whole process (GKlib's generator, seeded at each call), so orderings
/// computed at the same time in two threads — tests, or design points solved side by side
/// — interleave their draws and come out different (valid, but different factors and so
/// different bits): measured with 4 threads ordering one 2028-equation mesh 200 times each,
/// 538 of 800 orders differed from the first without the lock, none with it.
static METIS: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// METIS_NodeND order of the vertices `kept` of the node graph (the subgraph without the
/// `dense` ones), as original vertex numbers. Each vertex weighs its number of equations
/// (1–3: a node with prescribed DOFs is a smaller part of a separator), so METIS balances
/// and minimises separators in equations, the unknowns of the factor. Measured on the 50 k
/// DOF indenter's pattern (46 516 equations on 16 819 nodes: 12 996 with 3 equations, 3705
/// with 2, 118 with 1): exact nnz(L) 20.619 M → 20.501 M (−0.6 %), flops 1.4715e10 →
/// 1.4555e10 (−1.1 %), ordering 0.23 → 0.17 s; the entries a triangular solve reads (the
/// supernodes' lower trapezoids) 20.794 M → 20.658 M; the run (HEAD 3ed8b32, counts) 23
/// increments, 109 Newton iterations, 39 factorisations and 1203 GMRES iterations against
/// 23, 109, 38, 1205 unweighted, RF3 the same to 7 digits. The other METIS options were tried on the
/// same pattern (unweighted; exact nnz(L) in M): NSEPS 2/4/8 20.60/20.54/20.58 (ordering
/// 0.40/0.57/1.04 s), UFACTOR 1/30/100/400 20.59/20.59/20.57/20.70, CCORDER 20.60, CTYPE
/// RM 20.56; NITER 30, COMPRESS 0, NO2HOP, RTYPE SEP1SIDED, IPTYPE EDGE no change. With
/// faer's default relaxation, entries of the supernodes' lower trapezoids (in M): seeds
/// 0–23 20.69–20.79 (the default seed 20.79); weighted 20.66, weighted with seeds 0–11
/// 20.65–20.70, NSEPS 2/4 20.71/20.68, UFACTOR 30/100 20.71/20.71, CTYPE RM 20.655,
/// CCORDER 20.66. At ≈ 0.3 s per extra ordering and ≈ 0.28 s of the run per 1 % of the
/// factor, no option and no best-of-several order pays for itself.
fn metis_order(p: &Pattern, kept: &[usize], dense: &[bool]) -> Result<Vec<usize>, String> {
    let mut local = vec![usize::MAX; dense.len()];
    for (i, &v) in kept.iter().enumerate() {
        local[v] = i;
    }
    let mut xadj: Vec<metis_sys::idx_t> = vec![0];
    let mut adjncy: Vec<metis_sys::idx_t> = Vec::new();
    let mut vwgt: Vec<metis_sys::idx_t> = Vec::with_capacity(kept.len());
    for &v in kept {
        vwgt.push(p.node_eqs[v].len() as _);
        let nbrs = &p.node_adjncy[p.node_xadj[v]..p.node_xadj[v + 1]];
        adjncy.extend(
            nbrs.iter()
                .filter(|&&w| !dense[w])
                .map(|&w: &usize| local[w] as metis_sys::idx_t),
        );
        xadj.push(adjncy.len() as _);
    }
    let nv = kept.len();
    if nv <= 1 || adjncy.is_empty() {
        return Ok(kept.to_vec());
    }
    let perm = metis_node_nd(&mut xadj, &mut adjncy, Some(&mut vwgt))?;
    Ok(perm.iter().map(|&v| kept[v as usize]).collect())
}

/// `METIS_NodeND` of the graph (`xadj`, `adjncy`) with vertex weights `vwgt` (unit weights
/// if `None`), one call at a time ([`METIS`]): the permutation, row i of the permuted
/// matrix being row perm[i] of the original.
pub fn metis_node_nd(
    xadj: &mut [metis_sys::idx_t],
    adjncy: &mut [metis_sys::idx_t],
    vwgt: Option<&mut [metis_sys::idx_t]>,
) -> Result<Vec<metis_sys::idx_t>, String> {
    let nv = xadj.len() - 1;
    let mut nvtxs = nv as metis_sys::idx_t;
    let mut perm = vec![0 as metis_sys::idx_t; nv];
    let mut iperm = vec![0 as metis_sys::idx_t; nv];
    let mut options = [0 as metis_sys::idx_t; metis_sys::METIS_NOPTIONS as usize];
    let vwgt = vwgt.map_or(std::ptr::null_mut(), |w| w.as_mut_ptr());
    let _alone = METIS
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    // SAFETY: the arrays have the sizes METIS_NodeND documents (xadj nv+1, adjncy
    // xadj[nv], perm/iperm nv, vwgt nv or null for unit weights, options METIS_NOPTIONS).
    let status = unsafe {
        metis_sys::METIS_SetDefaultOptions(options.as_mut_ptr());
        metis_sys::METIS_NodeND(
            &mut nvtxs,
            xadj.as_mut_ptr(),
            adjncy.as_mut_ptr(),
            vwgt,
            options.as_mut_ptr(),
            perm.as_mut_ptr(),
            iperm.as_mut_ptr(),
        )
    };
    if status != metis_sys::rstatus_et_METIS_OK {
        return Err(format!("METIS_NodeND failed with status {status}"));
    }
    Ok(perm)
}
