//! The two substitutions of a tree-parallel solve, over the task tree of `plan`.
//!
//! - Forward L y = b, per supernode: z = [x_s; 0]; for j < w: z_j /= L_jj,
//!   z_{j+1..} −= L_{j+1..,j} z_j (one pass down each column); then x_s = z_{..w} and z_{w..}
//!   is added into the rows P_s (through the task's targets: its own rows or its buffer,
//!   which the parent adds in after the join, child 0 first).
//! - Backward Lᵀ x = y, per supernode (reverse order): z = [y_s; x_{P_s}]; for j = w−1…0:
//!   z_j = (z_j − L_{j+1..,j} · z_{j+1..}) / L_jj; x_s = z_{..w}. It reads only rows of
//!   ancestors, which are final, and writes only its own columns.

use super::{TreeSolve, Value, kernel};
use crate::sparse::SharedMut;

impl TreeSolve {
    pub(super) fn forward<V: Value>(&self, t: usize, l: &[V], work: SharedMut) {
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

    pub(super) fn backward<V: Value>(&self, t: usize, l: &[V], work: SharedMut) {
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
