//! The plan of a tree-parallel solve: the task tree and the forward targets, computed once
//! per symbolic factor.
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

use super::TreeSolve;
use faer::sparse::linalg::cholesky::{SymbolicCholesky, SymbolicCholeskyRaw};

/// A node of the task tree.
pub(super) struct Task {
    /// Supernodes solved by this task itself, ascending.
    pub(super) own: Vec<usize>,
    /// The two child tasks (none for a leaf).
    pub(super) children: Option<[usize; 2]>,
    /// Buffer for the updates of the external rows: work[buf..buf + add_to.len()]; entry k
    /// is added to work[add_to[k]] by the parent.
    pub(super) buf: usize,
    pub(super) add_to: Vec<u32>,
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
