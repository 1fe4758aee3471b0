//! Tree-parallel triangular solves with a supernodal Cholesky factor of faer:
//! x = (L Lᵀ)⁻¹ b = P⁻¹ L⁻ᵀ L⁻¹ P b for one right-hand side, on the symbolic structure and
//! the values faer's `factorize_numeric_llt` wrote (faer's analysis and factorisation are
//! unchanged; only the two substitutions are replaced).
//!
//! Why not faer's own solve: it visits the supernodes one after the other, and its
//! parallel mode (`Par::rayon`) splits the small dense products *inside* a supernode, which
//! for one right-hand side costs more in synchronisation than it saves (measured on the
//! 50 k DOF contact deck: slower, 23 s of system time in spinning workers). The
//! elimination tree of a nested-dissection ordering is wide instead: below the top
//! separator the subtrees are independent (George 1973, *SIAM J. Numer. Anal.* 10:345;
//! the tree parallelism of sparse triangular solves: Liu 1990, *SIAM J. Matrix Anal.
//! Appl.* 11:134), so they are solved concurrently here (`rayon::join`). The dense
//! kernels are hand written for one right-hand side: faer's matmul/triangular-solve
//! dispatch has a fixed cost per call that dominates the many small supernodes, and it
//! has no tree parallelism.
//!
//! Supernode s holds columns [b_s, e_s) of L and the sorted off-diagonal rows P_s; its
//! values are one column-major block of (w + |P_s|) × w (w = e_s − b_s), the w × w lower
//! triangle on top (verified against faer's solve in `tests/trisolve.rs`).
//! - Forward L y = b, per supernode: z = [x_s; 0]; for j < w: z_j /= L_jj,
//!   z_{j+1..} −= L_{j+1..,j} z_j (one pass down each column); then x_s = z_{..w} and z_{w..}
//!   is added into the rows P_s.
//! - Backward Lᵀ x = y, per supernode (reverse order): z = [y_s; x_{P_s}]; for j = w−1…0:
//!   z_j = (z_j − L_{j+1..,j} · z_{j+1..}) / L_jj; x_s = z_{..w}. It reads only rows of
//!   ancestors, which are final, and writes only its own columns.
//!
//! Tasks: the supernodal elimination tree is split by subtree weight (factor entries) into
//! a binary tree of tasks, each a set of supernodes solved in order plus (except leaves)
//! two child tasks that run concurrently. A task's subtree is closed under descendants, so
//! in the forward pass the rows it updates are its own or rows outside its subtree (its
//! *external* rows E, all in the patterns of its top supernodes): those go to a private
//! buffer that the parent adds into its own rows or its own buffer after the join, child
//! 0 first. No two tasks write the same entry (no locks, no atomics), and the order of
//! every sum is fixed by the task tree, which depends only on the symbolic structure:
//! the result is the same bit for bit whatever the number of threads.
//!
//! Arithmetic: the right-hand side and all sums are in f64 whatever the precision of the
//! factor (an f32 value is widened when loaded). The solve is memory-bandwidth bound, so
//! f64 arithmetic costs nothing measurable, and the preconditioner applied is then
//! (L̃ L̃ᵀ)⁻¹ for the f32 factor L̃ to f64 round-off — a fixed linear operator, as GMRES
//! assumes — instead of an f32 substitution whose error grows with cond(K) · u₃₂.
//! Dot products use 8 fixed partial sums (vectorisable without reassociation), so the
//! vector width does not change the bits either.
//!
//! Measured (`examples/trisolve_time.rs`: 50 460 equations, f32 factor of 20.7 M entries,
//! 65 tasks; load average 2.0, medians of 21): faer 16.8 ms per solve, this solve 15.8 ms
//! on 1 thread and 9.0 ms on 2. The top separator's supernodes (10.8 % of the factor) run
//! on one thread, which bounds the speed-up on 2 threads at 1.8. On an oversubscribed
//! machine (load 5–7 on the 2 cores) the gain vanishes: a join then waits for a
//! descheduled worker.

use faer::sparse::linalg::cholesky::{SymbolicCholesky, SymbolicCholeskyRaw};

/// An entry of a factor: f32 or f64, widened to f64 for the arithmetic.
pub trait Value: Copy + Send + Sync {
    fn wide(self) -> f64;
}

impl Value for f32 {
    #[inline(always)]
    fn wide(self) -> f64 {
        f64::from(self)
    }
}

impl Value for f64 {
    #[inline(always)]
    fn wide(self) -> f64 {
        self
    }
}

/// A solve plan for one supernodal symbolic Cholesky factor.
pub struct TreeSolve {
    /// Fill-reducing permutation: row i of the factor is row `perm[i]` of the matrix.
    perm: Vec<usize>,
    /// Supernode s: columns begin[s]..begin[s + 1], values val[s]..val[s + 1], pattern
    /// rows[pat[s]..pat[s + 1]].
    begin: Vec<usize>,
    val: Vec<usize>,
    pat: Vec<usize>,
    rows: Vec<u32>,
    /// Forward pass: where the update of each pattern entry goes in `work` (its row, or
    /// the slot of that row in the buffer of the supernode's task).
    target: Vec<u32>,
    tasks: Vec<Task>,
    /// x in factor order (n entries), then the tasks' buffers.
    work: Vec<f64>,
    /// Longest supernode column (scratch per task).
    max_rows: usize,
}

/// A node of the task tree.
struct Task {
    /// Supernodes solved by this task itself, ascending.
    own: Vec<usize>,
    /// The two child tasks (none for a leaf).
    children: Option<[usize; 2]>,
    /// Buffer for the updates of the external rows: work[buf..buf + add_to.len()]; entry k
    /// is added to work[add_to[k]] by the parent.
    buf: usize,
    add_to: Vec<u32>,
}

/// Smallest task (factor entries) worth a `rayon::join`; the tree is cut into at most
/// about [`TASKS`] leaves.
const MIN_GRAIN: usize = 4096;
const TASKS: usize = 64;

impl TreeSolve {
    /// The plan for `symbolic`, or `None` if faer chose its simplicial (non-supernodal)
    /// structure or the work vector would need indices beyond u32.
    pub fn new(symbolic: &SymbolicCholesky<usize>) -> Option<TreeSolve> {
        let SymbolicCholeskyRaw::Supernodal(sn) = symbolic.raw() else {
            return None;
        };
        let n = sn.nrows();
        let ns = sn.n_supernodes();
        let mut begin = sn.supernode_begin().to_vec();
        begin.push(n);
        let val = sn.col_ptr_for_val().to_vec();
        let pat = sn.col_ptr_for_row_idx().to_vec();
        // Rows and work positions are u32 (half the index traffic of usize).
        u32::try_from(n).ok()?;
        let rows: Vec<u32> = sn.row_idx().iter().map(|&r| r as u32).collect();
        let perm = match symbolic.perm() {
            Some(p) => p.arrays().0.to_vec(),
            None => (0..n).collect(),
        };
        let mut of_col = vec![0usize; n];
        for s in 0..ns {
            of_col[begin[s]..begin[s + 1]].fill(s);
        }
        let parent: Vec<Option<usize>> = (0..ns)
            .map(|s| (pat[s] < pat[s + 1]).then(|| of_col[rows[pat[s]] as usize]))
            .collect();
        let mut kids: Vec<Vec<usize>> = vec![Vec::new(); ns];
        let mut weight: Vec<usize> = (0..ns).map(|s| val[s + 1] - val[s]).collect();
        let mut roots = Vec::new();
        for s in 0..ns {
            // A parent has a larger index: its columns follow the rows of s.
            match parent[s] {
                Some(p) => {
                    kids[p].push(s);
                    weight[p] += weight[s];
                }
                None => roots.push(s),
            }
        }
        let total: usize = roots.iter().map(|&r| weight[r]).sum();
        let tree = Tree {
            kids: &kids,
            weight: &weight,
            grain: (total / TASKS).max(MIN_GRAIN),
        };
        let mut tasks = Vec::new();
        tree.build(roots, &mut tasks);
        let mut plan = TreeSolve {
            perm,
            begin,
            val,
            pat,
            rows,
            target: vec![0; sn.row_idx().len()],
            tasks,
            work: Vec::new(),
            max_rows: 0,
        };
        plan.max_rows = (0..ns)
            .map(|s| plan.begin[s + 1] - plan.begin[s] + plan.pat[s + 1] - plan.pat[s])
            .max()
            .unwrap_or(0);
        let mut owner = vec![0usize; ns];
        for (t, task) in plan.tasks.iter().enumerate() {
            for &s in &task.own {
                owner[s] = t;
            }
        }
        let mut len = n;
        let root = plan.tasks.len() - 1;
        plan.buffers(root, &owner, &of_col, &mut len);
        u32::try_from(len).ok()?;
        plan.work = vec![0.0; len];
        Some(plan)
    }

    /// Sets the forward targets of task `t`'s supernodes and the buffers of its subtree
    /// (after its children's); returns the external rows of t, sorted.
    fn buffers(
        &mut self,
        t: usize,
        owner: &[usize],
        of_col: &[usize],
        len: &mut usize,
    ) -> Vec<u32> {
        let mut child_ext = Vec::new();
        if let Some(c) = self.tasks[t].children {
            for k in c {
                child_ext.push((k, self.buffers(k, owner, of_col, len)));
            }
        }
        let inside = |r: u32| owner[of_col[r as usize]] == t;
        let mut ext: Vec<u32> = child_ext
            .iter()
            .flat_map(|(_, e)| e.iter().copied())
            .collect();
        for &s in &self.tasks[t].own {
            ext.extend(&self.rows[self.pat[s]..self.pat[s + 1]]);
        }
        ext.retain(|&r| !inside(r));
        ext.sort_unstable();
        ext.dedup();
        let buf = *len;
        *len += ext.len();
        let to = |r: u32| -> u32 {
            if inside(r) {
                r
            } else {
                (buf + ext.binary_search(&r).expect("external row")) as u32
            }
        };
        for (k, e) in child_ext {
            self.tasks[k].add_to = e.iter().map(|&r| to(r)).collect();
        }
        for i in 0..self.tasks[t].own.len() {
            let s = self.tasks[t].own[i];
            for p in self.pat[s]..self.pat[s + 1] {
                self.target[p] = to(self.rows[p]);
            }
        }
        self.tasks[t].buf = buf;
        ext
    }

    /// Number of equations.
    pub fn n(&self) -> usize {
        self.perm.len()
    }

    /// Number of tasks and the longest supernode column (rows), for `tests/trisolve.rs` and
    /// `examples/trisolve_time.rs` (which include this file: unused by the library).
    #[allow(dead_code)]
    pub fn tasks(&self) -> usize {
        self.tasks.len()
    }

    #[allow(dead_code)]
    pub fn max_column(&self) -> usize {
        self.max_rows
    }

    /// Overwrites `rhs` with (L Lᵀ)⁻¹ rhs (in the matrix's own order) for the factor
    /// `values` faer computed on the symbolic structure this plan was made for.
    pub fn solve<V: Value>(&mut self, values: &[V], rhs: &mut [f64]) {
        let n = self.n();
        assert!(rhs.len() == n && values.len() == self.val[self.val.len() - 1]);
        for (w, &p) in self.work.iter_mut().zip(&self.perm) {
            *w = rhs[p];
        }
        let work = Shared(self.work.as_mut_ptr(), self.work.len());
        let root = self.tasks.len() - 1;
        let plan = &*self;
        plan.forward(root, values, work);
        plan.backward(root, values, work);
        for (&w, &p) in self.work.iter().zip(&self.perm) {
            rhs[p] = w;
        }
    }

    fn forward<V: Value>(&self, t: usize, l: &[V], work: Shared) {
        let task = &self.tasks[t];
        // SAFETY: task t's buffer is its own until its parent reads it after the join.
        unsafe { work.slice(task.buf, task.add_to.len()) }.fill(0.0);
        if let Some([a, b]) = task.children {
            rayon::join(|| self.forward(a, l, work), || self.forward(b, l, work));
            for k in [a, b] {
                let c = &self.tasks[k];
                for (i, &to) in c.add_to.iter().enumerate() {
                    // SAFETY: the children are done; task t owns its rows and its buffer,
                    // which `add_to` points into, and reads its children's buffers.
                    unsafe { work.add(to as usize, work.get(c.buf + i)) };
                }
            }
        }
        let mut z = vec![0.0; self.max_rows];
        for &s in &task.own {
            let (b, w) = (self.begin[s], self.begin[s + 1] - self.begin[s]);
            let (p0, p1) = (self.pat[s], self.pat[s + 1]);
            let z = &mut z[..w + p1 - p0];
            // SAFETY: the columns of s belong to task t alone.
            let xs = unsafe { work.slice(b, w) };
            z[..w].copy_from_slice(xs);
            z[w..].fill(0.0);
            kernel::forward(&l[self.val[s]..self.val[s + 1]], w, z);
            xs.copy_from_slice(&z[..w]);
            for (&to, &u) in self.target[p0..p1].iter().zip(&z[w..]) {
                // SAFETY: a target is a row of task t or a slot of t's buffer.
                unsafe { work.add(to as usize, u) };
            }
        }
    }

    fn backward<V: Value>(&self, t: usize, l: &[V], work: Shared) {
        let task = &self.tasks[t];
        let mut z = vec![0.0; self.max_rows];
        for &s in task.own.iter().rev() {
            let (b, w) = (self.begin[s], self.begin[s + 1] - self.begin[s]);
            let (p0, p1) = (self.pat[s], self.pat[s + 1]);
            let z = &mut z[..w + p1 - p0];
            for (zi, &r) in z[w..].iter_mut().zip(&self.rows[p0..p1]) {
                // SAFETY: rows of ancestors: final, and written by nobody any more.
                *zi = unsafe { work.get(r as usize) };
            }
            // SAFETY: the columns of s belong to task t alone.
            let xs = unsafe { work.slice(b, w) };
            z[..w].copy_from_slice(xs);
            kernel::backward(&l[self.val[s]..self.val[s + 1]], w, z);
            xs.copy_from_slice(&z[..w]);
        }
        if let Some([a, b]) = task.children {
            rayon::join(|| self.backward(a, l, work), || self.backward(b, l, work));
        }
    }
}

/// The work vector shared by the tasks, which write disjoint entries (see the module doc).
#[derive(Clone, Copy)]
struct Shared(*mut f64, usize);

// SAFETY: tasks running at the same time access disjoint entries (module documentation).
unsafe impl Send for Shared {}
unsafe impl Sync for Shared {}

impl Shared {
    /// # Safety
    /// No other thread may write entry i concurrently.
    #[inline(always)]
    unsafe fn get(self, i: usize) -> f64 {
        assert!(i < self.1);
        // SAFETY: in bounds; no concurrent writer (caller).
        unsafe { *self.0.add(i) }
    }

    /// # Safety
    /// No other thread may access entry i concurrently.
    #[inline(always)]
    unsafe fn add(self, i: usize, v: f64) {
        assert!(i < self.1);
        // SAFETY: in bounds; exclusive (caller).
        unsafe { *self.0.add(i) += v }
    }

    /// # Safety
    /// No other thread may access entries start..start + len while the slice lives.
    #[inline(always)]
    #[allow(clippy::mut_from_ref)]
    unsafe fn slice<'a>(self, start: usize, len: usize) -> &'a mut [f64] {
        assert!(start + len <= self.1);
        // SAFETY: in bounds; exclusive (caller).
        unsafe { std::slice::from_raw_parts_mut(self.0.add(start), len) }
    }
}

/// The split of the supernodal elimination tree into tasks.
struct Tree<'a> {
    kids: &'a [Vec<usize>],
    /// Factor entries of each supernode's subtree.
    weight: &'a [usize],
    grain: usize,
}

impl Tree<'_> {
    /// Builds the task for the forest `roots` (its children first) and returns its index.
    /// A root holding more than half of the forest's weight is taken into the task itself
    /// and replaced by its children (the separators of nested dissection), until the
    /// forest splits into two groups of similar weight (largest first, each to the lighter
    /// group) or is lighter than the grain.
    fn build(&self, mut roots: Vec<usize>, tasks: &mut Vec<Task>) -> usize {
        let mut own = Vec::new();
        let sum = |r: &[usize]| r.iter().map(|&s| self.weight[s]).sum::<usize>();
        loop {
            let total = sum(&roots);
            if total <= self.grain || roots.is_empty() {
                let mut stack = roots;
                while let Some(s) = stack.pop() {
                    own.push(s);
                    stack.extend(&self.kids[s]);
                }
                own.sort_unstable();
                tasks.push(Task {
                    own,
                    children: None,
                    buf: 0,
                    add_to: Vec::new(),
                });
                return tasks.len() - 1;
            }
            let (i, &h) = roots
                .iter()
                .enumerate()
                .max_by_key(|&(_, &s)| (self.weight[s], s))
                .expect("non-empty");
            if 2 * self.weight[h] <= total {
                break;
            }
            roots.swap_remove(i);
            own.push(h);
            roots.extend(&self.kids[h]);
        }
        roots.sort_unstable_by_key(|&s| (std::cmp::Reverse(self.weight[s]), s));
        let mut groups = [Vec::new(), Vec::new()];
        let mut load = [0usize; 2];
        for s in roots {
            let g = usize::from(load[1] < load[0]);
            load[g] += self.weight[s];
            groups[g].push(s);
        }
        let [g0, g1] = groups;
        let a = self.build(g0, tasks);
        let b = self.build(g1, tasks);
        own.sort_unstable();
        tasks.push(Task {
            own,
            children: Some([a, b]),
            buf: 0,
            add_to: Vec::new(),
        });
        tasks.len() - 1
    }
}

/// The dense kernels of one supernode, compiled twice: for the baseline x86-64 target and
/// with AVX2 + FMA, chosen at run time (the same bits either way: no fused multiply-adds
/// are formed without being asked for, and the partial sums are fixed in the source).
mod kernel {
    use super::Value;

    /// Lanes of a dot product's partial sums.
    const LANES: usize = 8;

    /// z ← [L_ss⁻¹ z_s; z_b − L_b L_ss⁻¹ z_s] for the column-major block `l` of z.len() rows
    /// and w columns (z_b is zero on entry: the update of the pattern rows).
    #[inline(always)]
    fn forward_in<V: Value>(l: &[V], w: usize, z: &mut [f64]) {
        let m = z.len();
        for j in 0..w {
            let col = &l[j * m..(j + 1) * m];
            let zj = z[j] / col[j].wide();
            z[j] = zj;
            for (zi, &lij) in z[j + 1..].iter_mut().zip(&col[j + 1..]) {
                *zi -= lij.wide() * zj;
            }
        }
    }

    /// z_s ← L_ssᵀ⁻¹ (z_s − L_bᵀ z_b) for the block `l` (see [`forward_in`]): first the
    /// off-diagonal rows, column after column in memory order (so that the hardware
    /// prefetcher streams the block), then the triangle from its last column up.
    #[inline(always)]
    fn backward_in<V: Value, const SIMD: bool>(l: &[V], w: usize, z: &mut [f64]) {
        let m = z.len();
        let (zs, zb) = z.split_at_mut(w);
        for (j, zj) in zs.iter_mut().enumerate() {
            *zj -= dot::<V, SIMD>(&l[j * m + w..(j + 1) * m], zb);
        }
        for j in (0..w).rev() {
            let col = &l[j * m..j * m + w];
            let (head, tail) = zs.split_at_mut(j + 1);
            head[j] = (head[j] - dot::<V, SIMD>(&col[j + 1..], tail)) / col[j].wide();
        }
    }

    /// Σ a_i b_i in [`LANES`] partial sums (a_i into sum i mod 8), then
    /// ((s₀ + s₄) + (s₂ + s₆)) + ((s₁ + s₅) + (s₃ + s₇)); `SIMD` computes the same sums
    /// with AVX registers (the autovectoriser chose 128-bit ones here).
    #[inline(always)]
    fn dot<V: Value, const SIMD: bool>(a: &[V], b: &[f64]) -> f64 {
        let (ac, ar) = a.as_chunks::<LANES>();
        let (bc, br) = b.as_chunks::<LANES>();
        let mut acc = [0.0f64; LANES];
        #[cfg(target_arch = "x86_64")]
        if SIMD {
            use std::arch::x86_64::*;
            // SAFETY: SIMD is only set in the functions compiled with AVX2; the loads read
            // 4 f64 of a local array and of a chunk of 8.
            unsafe {
                let (mut lo, mut hi) = (_mm256_setzero_pd(), _mm256_setzero_pd());
                for (x, y) in ac.iter().zip(bc) {
                    let xw: [f64; LANES] = std::array::from_fn(|k| x[k].wide());
                    let p = y.as_ptr();
                    lo = _mm256_add_pd(
                        lo,
                        _mm256_mul_pd(_mm256_loadu_pd(xw.as_ptr()), _mm256_loadu_pd(p)),
                    );
                    hi = _mm256_add_pd(
                        hi,
                        _mm256_mul_pd(
                            _mm256_loadu_pd(xw.as_ptr().add(4)),
                            _mm256_loadu_pd(p.add(4)),
                        ),
                    );
                }
                _mm256_storeu_pd(acc.as_mut_ptr(), lo);
                _mm256_storeu_pd(acc.as_mut_ptr().add(4), hi);
            }
        }
        if !SIMD {
            for (x, y) in ac.iter().zip(bc) {
                for k in 0..LANES {
                    acc[k] += x[k].wide() * y[k];
                }
            }
        }
        for (k, (x, y)) in ar.iter().zip(br).enumerate() {
            acc[k] += x.wide() * y;
        }
        let [a0, a1, a2, a3, a4, a5, a6, a7] = acc;
        ((a0 + a4) + (a2 + a6)) + ((a1 + a5) + (a3 + a7))
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn forward_avx2<V: Value>(l: &[V], w: usize, z: &mut [f64]) {
        forward_in(l, w, z)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn backward_avx2<V: Value>(l: &[V], w: usize, z: &mut [f64]) {
        backward_in::<V, true>(l, w, z)
    }

    pub fn forward<V: Value>(l: &[V], w: usize, z: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: the CPU has the features the function is compiled for.
            return unsafe { forward_avx2(l, w, z) };
        }
        forward_in(l, w, z)
    }

    pub fn backward<V: Value>(l: &[V], w: usize, z: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: the CPU has the features the function is compiled for.
            return unsafe { backward_avx2(l, w, z) };
        }
        backward_in::<V, false>(l, w, z)
    }
}
