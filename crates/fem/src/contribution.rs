//! The hook through which terms that are not solid elements enter the Newton system:
//! contact pairs, rigid bodies, couplings, springs (seatlab-contact), or anything else that
//! adds forces and stiffness at the current configuration.
//!
//! # Sign convention
//! The solver drives the out-of-balance vector **r**(**u**) = **f**_int(**u**) − **f**_ext to
//! zero and solves **K** Δ**u** = −**r** with **K** = ∂**r**/∂**u**. A contribution adds its own
//! internal-force-like term **r**_c (e.g. a spring between nodes a and b adds
//! k(**u**_a − **u**_b) to node a and the opposite to node b) and its tangent ∂**r**_c/∂**u**.
//! Forces pushing on the body enter with a minus sign (they are external).
//!
//! # Life cycle (per analysis)
//! 1. [`Contribution::node_dofs`] once, before the DOF map is built: nodes that need DOFs
//!    (3 translations, or 6 for a rotating reference node whose DOFs 4–6 `*BOUNDARY` and
//!    `*CLOAD` can then address); then [`Contribution::rotation_nodes`]: the 6-DOF nodes
//!    whose rotations this term parametrises, so that the core applies a moment there
//!    through this term's [`Contribution::moment_load`] (see `moments` in the crate).
//! 2. [`Contribution::connectivity`] once, and again whenever [`Contribution::update`]
//!    returned [`Update::PatternChanged`]: the DOF groups the term couples. The solver
//!    rebuilds the sparsity pattern and the symbolic factorisation only then, and only if
//!    a group is not in the pattern yet: the pattern keeps every group declared in the step
//!    and the [`Contribution::candidate_connectivity`] groups.
//! 3. Per step: [`Contribution::begin_step`].
//! 4. Per increment: [`Contribution::begin_increment`]; per Newton iteration
//!    [`Contribution::update`] (e.g. contact search) then [`Contribution::assemble`]
//!    (residual, and tangent when the sink asks for it — line-search evaluations do not);
//!    when the solver's own tests pass, [`Contribution::check_convergence`] may veto
//!    (augmented-Lagrangian update, contact status change); then either
//!    [`Contribution::increment_converged`] (commit history, e.g. friction slip) or
//!    [`Contribution::increment_cut_back`] (restore the history of the last converged state).
//! 5. Each converged increment, [`Contribution::history`] adds named scalar outputs
//!    (e.g. `CFN@SEAT`) to the frame handed to the observer.

use crate::dofs::DofMap;
use crate::system::Target;
use seatlab_model::{Model, Step};

/// The configuration a contribution is evaluated at.
#[derive(Clone, Copy, Debug)]
pub struct State<'a> {
    pub model: &'a Model,
    pub dofs: &'a DofMap,
    /// Total displacement (rotation for DOFs 4–6) of every global DOF at the current iterate.
    pub u: &'a [f64],
    /// The same at the last converged increment.
    pub u_converged: &'a [f64],
    /// Index of the step (0-based) and increment (1-based) being solved.
    pub step: usize,
    pub increment: usize,
    /// Step time at the end of the increment, the increment size and the step period.
    pub step_time: f64,
    pub dt: f64,
    pub step_period: f64,
    /// Total time (all previous steps' periods plus `step_time`).
    pub total_time: f64,
}

impl<'a> State<'a> {
    /// The state at `u` (converged: `u_converged`) at the end of the first and only
    /// increment of a first step of period 1 (t = Δt = 1): the state a contribution sees
    /// in a one-increment static solve, for evaluating it outside the solver.
    pub fn unit_step(
        model: &'a Model,
        dofs: &'a DofMap,
        u: &'a [f64],
        u_converged: &'a [f64],
    ) -> Self {
        State {
            model,
            dofs,
            u,
            u_converged,
            step: 0,
            increment: 1,
            step_time: 1.0,
            dt: 1.0,
            step_period: 1.0,
            total_time: 1.0,
        }
    }

    /// Displacement of node `n` (zero for a node without DOFs).
    pub fn displacement(&self, n: usize) -> [f64; 3] {
        let r = self.dofs.node(n);
        if r.is_empty() {
            return [0.0; 3];
        }
        [self.u[r.start], self.u[r.start + 1], self.u[r.start + 2]]
    }

    /// Current position **x** = **X** + **u** of node `n`.
    pub fn position(&self, n: usize) -> [f64; 3] {
        let (x, u) = (self.model.nodes[n], self.displacement(n));
        [x[0] + u[0], x[1] + u[1], x[2] + u[2]]
    }

    /// Rotation vector (DOFs 4–6) of a 6-DOF node, zero otherwise.
    pub fn rotation(&self, n: usize) -> [f64; 3] {
        let r = self.dofs.node(n);
        if r.len() < 6 {
            return [0.0; 3];
        }
        [
            self.u[r.start + 3],
            self.u[r.start + 4],
            self.u[r.start + 5],
        ]
    }
}

/// What [`Contribution::update`] found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Update {
    /// Same DOF coupling as before.
    Same,
    /// [`Contribution::connectivity`] now returns different groups.
    PatternChanged,
}

/// The answer of [`Contribution::check_convergence`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Verdict {
    Accept,
    /// Keep iterating (the reason is recorded in the iteration history).
    Continue(String),
}

/// A failure inside a contribution.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{name}: {message}")]
pub struct ContributionError {
    /// The contribution's name.
    pub name: String,
    pub message: String,
    /// True if a smaller increment may cure it (the solver cuts back), false if fatal.
    pub recoverable: bool,
}

/// Where a contribution adds its residual and tangent entries (global DOF indices).
///
/// Entries on prescribed DOFs are taken care of by the solver (they become reactions and
/// right-hand-side corrections). A tangent entry outside the pattern (the declared and
/// candidate connectivity, see [`Contribution::candidate_connectivity`]) is an error, so
/// that a missing [`Update::PatternChanged`] cannot go unnoticed.
pub struct Sink<'a> {
    residual: &'a mut [f64],
    tangent: Tangent<'a>,
    missed: Option<(usize, usize)>,
}

/// Where a [`Sink`]'s tangent entries go.
enum Tangent<'a> {
    /// Residual-only evaluation.
    Off,
    /// A caller's function per entry ([`Sink::new`]).
    Entry(&'a mut dyn FnMut(usize, usize, f64) -> bool),
    /// The solver's system: blocks are scattered a column at a time, without a call per entry.
    System(Target<'a>),
}

impl<'a> Sink<'a> {
    /// A sink over caller-owned storage: `tangent(row, col, value)` returns false for an entry
    /// outside the pattern. The solver builds its own; this lets a contribution be
    /// finite-difference-checked on its own in unit tests.
    pub fn new(
        residual: &'a mut [f64],
        tangent: Option<&'a mut dyn FnMut(usize, usize, f64) -> bool>,
    ) -> Self {
        Sink {
            residual,
            tangent: tangent.map_or(Tangent::Off, Tangent::Entry),
            missed: None,
        }
    }

    /// The solver's sink: the residual by global DOF and, for a tangent evaluation, the
    /// system's matrix.
    pub(crate) fn with_target(residual: &'a mut [f64], target: Option<Target<'a>>) -> Self {
        Sink {
            residual,
            tangent: target.map_or(Tangent::Off, Tangent::System),
            missed: None,
        }
    }

    /// The first tangent entry that fell outside the pattern, if any.
    pub fn missed(&self) -> Option<(usize, usize)> {
        self.missed
    }

    /// True if the solver wants the tangent this time (false for residual-only evaluations).
    pub fn wants_tangent(&self) -> bool {
        !matches!(self.tangent, Tangent::Off)
    }

    /// Adds `value` to the residual at global DOF `dof`.
    pub fn add_residual(&mut self, dof: usize, value: f64) {
        self.residual[dof] += value;
    }

    /// Adds `value` to K[row, col] (= ∂r_row/∂u_col). Ignored when the tangent is not wanted.
    pub fn add_tangent(&mut self, row: usize, col: usize, value: f64) {
        let inside = match &mut self.tangent {
            Tangent::Off => true,
            Tangent::Entry(t) => t(row, col, value),
            Tangent::System(t) => t.add(row, col, value),
        };
        if !inside && self.missed.is_none() {
            self.missed = Some((row, col));
        }
    }

    /// Adds a dense block: `r[i]` to DOF `dofs[i]`, `k[i * n + j]` to K[dofs[i], dofs[j]]
    /// (`k` row-major, n = `dofs.len()`; pass an empty `k` to add residuals only).
    pub fn add_block(&mut self, dofs: &[usize], r: &[f64], k: &[f64]) {
        self.add_rows(dofs, dofs, r, k);
    }

    /// Adds a dense rectangular block: `r[i]` to DOF `rows[i]`, `k[i * n + j]` to
    /// K[rows[i], cols[j]] (`k` row-major, n = `cols.len()`; pass an empty `k` to add
    /// residuals only) — for a block whose other rows are zero, which need no additions.
    pub fn add_rows(&mut self, rows: &[usize], cols: &[usize], r: &[f64], k: &[f64]) {
        for (i, &di) in rows.iter().enumerate() {
            self.add_residual(di, r[i]);
        }
        let n = cols.len();
        if k.len() != rows.len() * n || !self.wants_tangent() {
            return;
        }
        if let Tangent::System(t) = &mut self.tangent {
            let missed = t.add_block(rows, cols, k);
            self.missed = self.missed.or(missed);
            return;
        }
        // Column by column: a compressed-column search then finds each entry next to the
        // previous one.
        for (j, &dj) in cols.iter().enumerate() {
            for (i, &di) in rows.iter().enumerate() {
                self.add_tangent(di, dj, k[i * n + j]);
            }
        }
    }
}

/// An external term of the Newton system (contact pair, rigid body, coupling, spring, …).
/// See the module documentation for the life cycle and the sign convention.
pub trait Contribution: Send {
    /// A short name for messages and history columns.
    fn name(&self) -> String;

    /// Nodes that need DOFs and how many (3 or 6), beyond those of the solid elements.
    fn node_dofs(&self) -> Vec<(usize, u8)> {
        Vec::new()
    }

    /// Nodes whose DOFs 4–6 this term parametrises as rotations (e.g. a rigid body's
    /// reference node, DOFs 4–6 its rotation vector). A concentrated moment there — a
    /// `*CLOAD` on DOFs 4–6, or a reaction released from them — is applied by the core with
    /// this term's [`Contribution::moment_load`]. At most one term may claim a node; a moment
    /// on a 6-DOF node that no term claims is an error. A term whose moment load stiffness is
    /// unsymmetric must answer [`Contribution::is_symmetric`] false while moments may act,
    /// and include the 3 × 3 rotation block of its nodes in [`Contribution::connectivity`].
    fn rotation_nodes(&self) -> Vec<usize> {
        Vec::new()
    }

    /// The generalised force **q** on DOFs 4–6 of `node` (one of [`Self::rotation_nodes`]) of
    /// the moment **m** fixed in global directions, at `state`, and ∂**q**/∂θ (row i:
    /// ∂q_i/∂θ_j): the work conjugate, **m**·δω = **q**·δθ with δω the spatial spin; **q** must
    /// be linear in **m**. The default reads DOFs 4–6 as angles about the fixed global axes
    /// (δω = δθ: **q** = **m**, no load stiffness), exact for a hinge about one global axis;
    /// a term with finite 3D rotations returns e.g. Λᵀ(θ)**m** for the rotation vector θ.
    fn moment_load(&self, _state: &State, _node: usize, m: [f64; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
        (m, [[0.0; 3]; 3])
    }

    /// The DOF groups this term couples at its current status: each group is a set of
    /// global DOFs whose tangent block may be non-zero.
    fn connectivity(&self, dofs: &DofMap, groups: &mut Vec<Vec<usize>>);

    /// DOF groups this term may couple later in the step beyond its current
    /// [`Contribution::connectivity`] (e.g. the slave–master pairs within a margin of the
    /// contact search radius). The solver builds them into the sparsity pattern at every
    /// rebuild, so that a coupling among them needs no new pattern and no new symbolic
    /// analysis when it appears; the entries stay stored zeros until then (extra fill in
    /// the factor only). Default: none.
    fn candidate_connectivity(&self, _dofs: &DofMap, _groups: &mut Vec<Vec<usize>>) {}

    /// The part of this term's current and candidate couplings that the GMRES
    /// preconditioner keeps, if smaller than all of them (`true` when it wrote `groups`).
    /// GMRES always solves with the whole tangent; its preconditioner, the factor of the
    /// symmetric part K_s, may drop weak couplings whose fill costs more than they help
    /// (the contact's area-derivative couplings: a quarter of the 50 k indenter's factor,
    /// no change in GMRES iterations). Default: all of them (`false`).
    fn preconditioner_connectivity(&self, _dofs: &DofMap, _groups: &mut Vec<Vec<usize>>) -> bool {
        false
    }

    /// True if the tangent this term adds is symmetric (false e.g. with friction). Any
    /// unsymmetric contribution makes the solver use an LU factorisation.
    fn is_symmetric(&self) -> bool {
        true
    }

    /// A step starts (activate, deactivate, read the step's data).
    fn begin_step(&mut self, _step_index: usize, _step: &Step) {}

    /// An increment starts from the last converged state `state`.
    fn begin_increment(&mut self, _state: &State) {}

    /// Called before every assembly at the new iterate (contact search, status update).
    fn update(&mut self, _state: &State) -> Result<Update, ContributionError> {
        Ok(Update::Same)
    }

    /// Adds the residual (and, if `sink.wants_tangent()`, the tangent) at `state`.
    fn assemble(&self, state: &State, sink: &mut Sink) -> Result<(), ContributionError>;

    /// Called when the solver's residual and correction tests pass; may veto.
    fn check_convergence(&mut self, _state: &State) -> Verdict {
        Verdict::Accept
    }

    /// The increment converged at `state`: commit history variables.
    fn increment_converged(&mut self, _state: &State) {}

    /// The increment is abandoned: restore the history of the last converged increment.
    fn increment_cut_back(&mut self) {}

    /// Named scalar outputs at a converged state (e.g. `("CFN@SEAT", 512.0)`).
    fn history(&self, _state: &State, _out: &mut Vec<(String, f64)>) {}
}
