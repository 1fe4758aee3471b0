//! Sparse direct solution of the Newton system K Δu = b.
//!
//! - Ordering: METIS nested dissection (`METIS_NodeND`, Karypis & Kumar 1998) on the *node*
//!   graph, expanded to the free equations of each node, handed to faer as a custom
//!   permutation (measured 4–6× faster than AMD at 150 k DOFs: `shared/reference/sparse-solvers.md`).
//! - Symmetric tangent: faer's supernodal LLᵀ (low-level `faer::sparse::linalg::cholesky` API),
//!   symbolic analysis once per sparsity pattern, numeric refactorisation into the same buffers
//!   every iteration. A non-positive pivot (indefinite tangent: buckling, softening) falls back
//!   to the intranodal Bunch–Kaufman LBLᵀ on the same symbolic structure.
//! - Unsymmetric tangent (friction, full pressure load stiffness): faer's sparse LU.

use crate::sparse::Pattern;
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::linalg::solvers::SolveCore;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, SymbolicCholesky, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMat, SparseColMatRef, SymbolicSparseColMat, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

/// Which factorisation solved the last system.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Factorisation {
    Cholesky,
    Lblt,
    Lu,
}

/// The symbolic analysis of one sparsity pattern and the numeric buffers reused with it.
pub struct DirectSolver {
    symbolic: SymbolicCholesky<usize>,
    l_values: Vec<f64>,
    subdiag: Vec<f64>,
    piv_fwd: Vec<usize>,
    piv_inv: Vec<usize>,
    mem: MemBuffer,
    par: Par,
}

/// Equations above which faer's factorisation runs on all threads (below it one thread was
/// measured faster: `shared/reference/sparse-solvers.md`).
const PARALLEL_FROM: usize = 60_000;

impl DirectSolver {
    /// Orders the pattern with METIS on its node graph and runs the symbolic Cholesky.
    pub fn new(pattern: &Pattern) -> Result<Self, String> {
        let n = pattern.n;
        let (fwd, inv) = nested_dissection(pattern)?;
        let perm = faer::perm::PermRef::new_checked(&fwd, &inv, n);
        let a = symbolic_ref(pattern);
        let symbolic = factorize_symbolic_cholesky(
            a,
            Side::Lower,
            SymmetricOrdering::Custom(perm),
            CholeskySymbolicParams::default(),
        )
        .map_err(|e| format!("symbolic Cholesky: {e:?}"))?;
        let par = if n >= PARALLEL_FROM {
            Par::rayon(0)
        } else {
            Par::Seq
        };
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_llt_scratch::<f64>(par, Default::default()),
            symbolic.factorize_numeric_intranode_lblt_scratch::<f64>(par, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, par),
        ]);
        let mem = MemBuffer::try_new(req).map_err(|_| "out of memory for factor workspace")?;
        let len = symbolic.len_val();
        Ok(DirectSolver {
            symbolic,
            l_values: vec![0.0; len],
            subdiag: vec![0.0; n],
            piv_fwd: vec![0; n],
            piv_inv: vec![0; n],
            mem,
            par,
        })
    }

    /// Non-zeros of the Cholesky factor.
    pub fn factor_nnz(&self) -> usize {
        self.symbolic.len_val()
    }

    /// Factorises `values` (on `pattern`) and overwrites `rhs` with the solution.
    /// `symmetric` selects LLᵀ (falling back to LBLᵀ) or LU; returns the one used and the
    /// time split (factorisation, solve).
    pub fn solve(
        &mut self,
        pattern: &Pattern,
        values: &[f64],
        symmetric: bool,
        rhs: &mut [f64],
    ) -> Result<(Factorisation, std::time::Duration, std::time::Duration), String> {
        let t0 = std::time::Instant::now();
        let a = SparseColMatRef::new(symbolic_ref(pattern), values);
        let n = pattern.n;
        let b = MatMut::from_column_major_slice_mut(rhs, n, 1);
        if !symmetric {
            let owned = SparseColMat::new(
                SymbolicSparseColMat::new_checked(
                    n,
                    n,
                    pattern.colptr.clone(),
                    None,
                    pattern.rowidx.clone(),
                ),
                values.to_vec(),
            );
            let lu = owned.sp_lu().map_err(|e| format!("sparse LU: {e:?}"))?;
            let t1 = std::time::Instant::now();
            lu.solve_in_place_with_conj(Conj::No, b);
            return Ok((Factorisation::Lu, t1 - t0, t1.elapsed()));
        }
        let stack = MemStack::new(&mut self.mem);
        let llt = self.symbolic.factorize_numeric_llt(
            &mut self.l_values,
            a,
            Side::Lower,
            LltRegularization::default(),
            self.par,
            stack,
            Default::default(),
        );
        if let Ok(llt) = llt {
            let t1 = std::time::Instant::now();
            llt.solve_in_place_with_conj(Conj::No, b, self.par, MemStack::new(&mut self.mem));
            return Ok((Factorisation::Cholesky, t1 - t0, t1.elapsed()));
        }
        let lblt = self.symbolic.factorize_numeric_intranode_lblt(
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
        let t1 = std::time::Instant::now();
        lblt.solve_in_place_with_conj(Conj::No, b, self.par, MemStack::new(&mut self.mem));
        if rhs.iter().any(|v| !v.is_finite()) {
            return Err("singular tangent (LBLᵀ gave a non-finite solution)".into());
        }
        Ok((Factorisation::Lblt, t1 - t0, t1.elapsed()))
    }
}

fn symbolic_ref(p: &Pattern) -> SymbolicSparseColMatRef<'_, usize> {
    SymbolicSparseColMatRef::new_checked(p.n, p.n, &p.colptr, None, &p.rowidx)
}

/// METIS nested dissection of the node graph, expanded to equations: returns the
/// equation permutation `fwd` (new → old) and its inverse.
fn nested_dissection(p: &Pattern) -> Result<(Vec<usize>, Vec<usize>), String> {
    let nv = p.node_eqs.len();
    let mut order: Vec<usize> = (0..nv).collect();
    if nv > 1 && !p.node_adjncy.is_empty() {
        let mut nvtxs = nv as metis_sys::idx_t;
        let xadj: Vec<metis_sys::idx_t> = p.node_xadj.iter().map(|&v| v as _).collect();
        let mut adjncy: Vec<metis_sys::idx_t> = p.node_adjncy.iter().map(|&v| v as _).collect();
        let mut xadj = xadj;
        let mut perm = vec![0 as metis_sys::idx_t; nv];
        let mut iperm = vec![0 as metis_sys::idx_t; nv];
        let mut options = [0 as metis_sys::idx_t; metis_sys::METIS_NOPTIONS as usize];
        // SAFETY: the arrays have the sizes METIS_NodeND documents (xadj nv+1, adjncy
        // xadj[nv], perm/iperm nv, options METIS_NOPTIONS); null vwgt means unit weights.
        let status = unsafe {
            metis_sys::METIS_SetDefaultOptions(options.as_mut_ptr());
            metis_sys::METIS_NodeND(
                &mut nvtxs,
                xadj.as_mut_ptr(),
                adjncy.as_mut_ptr(),
                std::ptr::null_mut(),
                options.as_mut_ptr(),
                perm.as_mut_ptr(),
                iperm.as_mut_ptr(),
            )
        };
        if status != metis_sys::rstatus_et_METIS_OK {
            return Err(format!("METIS_NodeND failed with status {status}"));
        }
        // METIS: row i of the permuted matrix is row perm[i] of the original.
        order = perm.iter().map(|&v| v as usize).collect();
    }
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
