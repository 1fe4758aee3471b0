//! A contact pair as a term of the Newton system: surface-to-surface (Gauss points of the
//! slave facets) or node-to-surface contact of a slave surface against a deformable or
//! rigid master, through `seatlab_fem::Contribution`.
//!
//! Per Newton iteration the pairing is searched ([`crate::geom::search`]) and each contact
//! point evaluated by [`crate::kernel`]. "Hard" contact is enforced by augmented Lagrangian
//! (Simo & Laursen 1992): when the solver has converged, points whose penetration exceeds
//! the tolerance update λ ← p and the pair vetoes convergence (Uzawa loop). Points whose
//! open/closed status flips more than [`CHATTER_FLIPS`] times in one increment are held
//! closed, and points whose master facet changes as often keep it (chatter control); a
//! held point that ends in tension is released and the increment iterates again.
//! First-touch stabilisation adds a traction −c·Δ opposing the incremental relative motion
//! of paired points, with c ramped linearly to zero over the step (as Abaqus
//! `*CONTACT CONTROLS, STABILIZE` does), so the step's end state is unaffected.
//!
//! The parts: `couplings` (the DOF groups the points couple, for the sparsity pattern and
//! the preconditioner), `search` (current coordinates and the closest-facet search),
//! `points` (the data each point hands the kernel and the block it returns) and `nodal`
//! (nodal projections of point quantities, the stabilisation's ratio control).

mod couplings;
mod nodal;
mod points;
mod search;

use crate::law::{LawParams, Status};
use crate::node_area::NodeAreas;
use crate::results::{PairResults, ResultsHandle, summarize};
use crate::surface::Facet;
use points::Block;
use rayon::prelude::*;
use seatlab_fem::{Contribution, ContributionError, DofMap, Sink, State, Update, Verdict};
use seatlab_model::AnalyticSurface;
use std::collections::BTreeSet;

/// The history columns of a pair, each written `KEY@<slave surface>`: normal and shear force
/// magnitudes CFN, CFS; the resultant force on the slave CF1..3 and its centre of pressure
/// XN1..3 (Abaqus' CFN1..3 and XN1..3 of `*CONTACT OUTPUT`, here normal + shear); contact area;
/// peak nodal pressure; the first-touch stabilisation's force and dissipated energy; the
/// open/closed flips of the increment (chatter).
pub const HISTORY_KEYS: [&str; 13] = [
    "CFN",
    "CFS",
    "CF1",
    "CF2",
    "CF3",
    "XN1",
    "XN2",
    "XN3",
    "CAREA",
    "CPRESSMAX",
    "CSTAB",
    "CSTABE",
    "CFLIPS",
];

/// Contact points evaluated in parallel before their blocks are added to the system (bounds
/// the buffered tangent blocks to a few MB; small enough that adding a chunk overlaps the
/// evaluation of the next in a fine pipeline).
const ASSEMBLY_CHUNK: usize = 512;

/// Status flips of a point within one increment after which it is held closed.
pub const CHATTER_FLIPS: u32 = 4;
/// Augmentations per increment after which the pair accepts the remaining penetration.
pub const MAX_AUGMENTATIONS: u32 = 25;

/// The augmentation loop stops when an update shrinks the worst nodal gap by less than this
/// factor (it has converged as far as the nodal multipliers can).
pub const STAGNATION: f64 = 0.9;

/// Largest share of the normal contact force the stabilisation may carry before its
/// coefficient is reduced (Abaqus' default accuracy tolerance of adaptive stabilisation).
pub const STAB_RATIO: f64 = 0.05;

/// Controls of a pair (augmentation progress, chatter, stabilisation).
#[derive(Clone, Debug)]
pub(crate) struct Controls {
    /// Worst nodal gap at the last augmentation of this increment.
    pub(crate) last_gap: Option<f64>,
    /// Flips after which a point is held closed; `None`: chatter control off.
    pub(crate) chatter_flips: Option<u32>,
    /// Status flips of all points in this increment (diagnostics).
    pub(crate) flips: u32,
    /// Adaptive multiplier of the stabilisation coefficient (starts at 1, only shrinks).
    pub(crate) stab_scale: f64,
    /// Stabilisation force Σ c |Δ| w J at the last converged increment (force).
    pub(crate) stab_force: f64,
    /// Energy dissipated by the stabilisation over the analysis, Σ c |Δ|² w J (work).
    pub(crate) stab_energy: f64,
}

impl Default for Controls {
    fn default() -> Self {
        Controls {
            last_gap: None,
            chatter_flips: Some(CHATTER_FLIPS),
            flips: 0,
            stab_scale: 1.0,
            stab_force: 0.0,
            stab_energy: 0.0,
        }
    }
}

/// The slave side: facets with their Gauss points, or nodes (each with its current
/// tributary area when the nodes come from element faces, unit area otherwise).
#[derive(Clone, Debug)]
pub enum SlaveSide {
    Facets(Vec<Facet>),
    Nodes(Vec<usize>),
}

/// A rigid master: reference node and shape.
#[derive(Clone, Debug)]
pub enum RigidShape {
    Facets(Vec<Facet>),
    Analytic(AnalyticSurface),
}

/// The master side.
#[derive(Clone, Debug)]
pub enum MasterSide {
    Facets(Vec<Facet>),
    Rigid { ref_node: usize, shape: RigidShape },
}

/// How the normal constraint is enforced.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Enforcement {
    /// Augmented Lagrangian to |g| ≤ `gap_tol`.
    Augmented { gap_tol: f64 },
    /// Penalty only (λ = 0).
    Penalty,
}

/// A contact point: slave facet (or node) index, local coordinates, weight.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Point {
    pub(crate) owner: usize,
    pub(crate) eta: [f64; 2],
    pub(crate) weight: f64,
    pub(crate) law: LawParams,
    pub(crate) gap0: f64,
}

/// History and pairing of a contact point.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct PointState {
    pub(crate) lambda: f64,
    pub(crate) tau: [f64; 3],
    pub(crate) status: Status,
    /// Master facet (index; 0 for a rigid analytic master), ξ and edge flags.
    pub(crate) pairing: Option<(usize, [f64; 2], [bool; 2])>,
    pub(crate) flips: u32,
    pub(crate) held: bool,
    pub(crate) released: bool,
    /// Changes of the master facet within the increment, and whether the point now keeps
    /// its facet for the rest of the increment (see [`ContactPair::search`]).
    pub(crate) switches: u32,
    pub(crate) pinned: bool,
}

/// A contact pair contribution; build it with [`crate::build`].
pub struct ContactPair {
    pub(crate) name: String,
    pub(crate) slave: SlaveSide,
    pub(crate) master: MasterSide,
    /// Edges of each master facet shared with another master facet
    /// ([`crate::surface::shared_edges`]; empty for an analytical master).
    pub(crate) master_edges: Vec<[bool; 4]>,
    pub(crate) points: Vec<Point>,
    /// Current tributary areas of element-based node slaves (`None` otherwise: facet
    /// slaves integrate over the current area in the kernel, node-based ones have unit area).
    pub(crate) node_areas: Option<NodeAreas>,
    pub(crate) enforcement: Enforcement,
    /// Stabilisation: coefficient at the step start (pressure per length), 0 = off.
    pub(crate) stab0: f64,
    pub(crate) search_radius: f64,
    pub(crate) state: Vec<PointState>,
    pub(crate) converged: Vec<PointState>,
    pub(crate) u_last: Vec<f64>,
    /// (slave owner, master facet) couples paired so far; the master facet is 0 for a rigid
    /// master, whose every facet couples the slave to the same reference node.
    pub(crate) pattern: BTreeSet<(usize, usize)>,
    pub(crate) augmentations: u32,
    pub(crate) stab_now: f64,
    pub(crate) ctl: Controls,
    pub(crate) results: ResultsHandle,
    pub(crate) last: PairResults,
}

fn pos(model_x: [f64; 3], u: &[f64], dofs: &DofMap, n: usize) -> [f64; 3] {
    let r = dofs.node(n);
    if r.is_empty() {
        return model_x;
    }
    [
        model_x[0] + u[r.start],
        model_x[1] + u[r.start + 1],
        model_x[2] + u[r.start + 2],
    ]
}

impl ContactPair {
    /// Chatter control: a point whose open/closed status flips `flips` times within one
    /// increment is held closed, and one whose master facet changes `flips` times keeps
    /// that facet for the rest of the increment (default [`CHATTER_FLIPS`]); `None`
    /// switches both off (for tests that show the chatter they prevent).
    pub fn set_chatter_control(&mut self, flips: Option<u32>) {
        self.ctl.chatter_flips = flips;
    }
}

impl Contribution for ContactPair {
    fn name(&self) -> String {
        format!("contact pair {}", self.name)
    }

    fn node_dofs(&self) -> Vec<(usize, u8)> {
        match &self.master {
            MasterSide::Rigid { ref_node, .. } => vec![(*ref_node, 6)],
            MasterSide::Facets(_) => Vec::new(),
        }
    }

    fn connectivity(&self, dofs: &DofMap, groups: &mut Vec<Vec<usize>>) {
        groups.extend(
            self.pattern
                .iter()
                .map(|&(sf, mf)| self.coupling_group(dofs, sf, mf)),
        );
    }

    /// The paired couples' neighbours ([`crate::candidates`]).
    fn candidate_connectivity(&self, dofs: &DofMap, groups: &mut Vec<Vec<usize>>) {
        self.candidate_groups(dofs, groups);
    }

    /// The paired and candidate couples' core groups ([`ContactPair::core_group`]): a node
    /// slave's area-ring couplings are left to GMRES. On the 50 k indenter the factor
    /// shrinks by a quarter and GMRES needs as many iterations.
    fn preconditioner_connectivity(&self, dofs: &DofMap, groups: &mut Vec<Vec<usize>>) -> bool {
        if self.node_areas.is_none() {
            return false;
        }
        let couples = self.pattern.iter().copied().chain(self.candidate_couples());
        groups.extend(couples.map(|(sf, mf)| self.core_group(dofs, sf, mf)));
        true
    }

    /// Never: even frictionless, the consistent tangent of a traction integrated over the
    /// current slave area (∂(w J)/∂x, or ∂Aₐ/∂x of a node's tributary area) and of a
    /// curved master is unsymmetric.
    fn is_symmetric(&self) -> bool {
        false
    }

    fn begin_increment(&mut self, st: &State) {
        self.u_last = st.u.to_vec();
        self.state = self.converged.clone();
        for s in &mut self.state {
            s.flips = 0;
            s.held = false;
            s.released = false;
            s.switches = 0;
            s.pinned = false;
        }
        self.augmentations = 0;
        self.ctl.last_gap = None;
        self.ctl.flips = 0;
        self.stab_now = self.stab0
            * self.ctl.stab_scale
            * (1.0 - (st.step_time / st.step_period).clamp(0.0, 1.0));
    }

    fn update(&mut self, st: &State) -> Result<Update, ContributionError> {
        if self.u_last.len() != st.u.len() {
            self.u_last = st.u_converged.to_vec();
        }
        let before: Vec<bool> = self
            .state
            .iter()
            .map(|s| s.status != Status::Open)
            .collect();
        self.search(st);
        let out = self.evaluate_all(st);
        let mut changed = false;
        let rigid = matches!(self.master, MasterSide::Rigid { .. });
        for (k, o) in out.iter().enumerate() {
            let closed = o.as_ref().is_some_and(|o| o.status != Status::Open);
            let s = &mut self.state[k];
            if closed != before[k] {
                s.flips += 1;
                self.ctl.flips += 1;
                if self.ctl.chatter_flips.is_some_and(|n| s.flips >= n) && !s.released {
                    s.held = true;
                }
            }
            s.status = o.as_ref().map_or(Status::Open, |o| o.status);
            if let Some((mf, ..)) = s.pairing {
                let mf = if rigid { 0 } else { mf };
                changed |= self.pattern.insert((self.points[k].owner, mf));
            }
        }
        Ok(if changed {
            Update::PatternChanged
        } else {
            Update::Same
        })
    }

    /// Points are evaluated in parallel, a chunk at a time, and added to the sink in point
    /// order (the same sums as a serial loop); a chunk is added while the next one is
    /// evaluated, so that the adding thread's serial work overlaps the other workers'.
    fn assemble(&self, st: &State, sink: &mut Sink) -> Result<(), ContributionError> {
        let tangent = sink.wants_tangent();
        let fa = self.facet_areas(st, tangent);
        let n = self.points.len();
        let evaluate = |start: usize| -> Vec<Block> {
            (start..n.min(start + ASSEMBLY_CHUNK))
                .into_par_iter()
                .filter_map(|k| self.block(st, k, tangent, fa.as_ref()))
                .collect()
        };
        let add = |sink: &mut Sink, blocks: &[Block]| {
            for b in blocks {
                sink.add_rows(&b.dofs[..b.rows], &b.dofs, &b.r, &b.k);
            }
        };
        let mut ready = evaluate(0);
        for start in (ASSEMBLY_CHUNK..n).step_by(ASSEMBLY_CHUNK) {
            let mut next = Vec::new();
            rayon::in_place_scope(|s| {
                s.spawn(|_| next = evaluate(start));
                add(sink, &ready);
            });
            ready = next;
        }
        add(sink, &ready);
        Ok(())
    }

    fn check_convergence(&mut self, st: &State) -> Verdict {
        let out = self.evaluate_all(st);
        let mut release = 0;
        for (k, o) in out.iter().enumerate() {
            let s = &mut self.state[k];
            if s.held && o.as_ref().is_none_or(|o| o.p < 0.0) {
                s.held = false;
                s.released = true;
                release += 1;
            }
        }
        if release > 0 {
            return Verdict::Continue(format!(
                "{}: {release} chattering point(s) released from held-closed",
                self.name
            ));
        }
        let Enforcement::Augmented { gap_tol } = self.enforcement else {
            return Verdict::Accept;
        };
        // Weighted nodal gaps of the loaded region must be within the tolerance.
        let gaps = self.nodal(&out, |o| if o.p > 0.0 { o.gap } else { 0.0 });
        let worst = gaps.iter().fold(0.0f64, |m, g| m.max(g.abs()));
        // Stagnation: the nodal multipliers reached their fixed point while nodes at the
        // contact boundary (or under a facet vertex) keep a weighted gap ≈ λ̂·(open share)/ε_N
        // that no further Uzawa update can remove; iterating on would only exhaust Newton.
        let stalled = self.ctl.last_gap.is_some_and(|g| worst > STAGNATION * g);
        self.ctl.last_gap = Some(worst);
        if worst <= gap_tol || stalled || self.augmentations >= MAX_AUGMENTATIONS {
            return Verdict::Accept;
        }
        self.augmentations += 1;
        let lambda = self.nodal(&out, |o| o.p.max(0.0));
        for (s, l) in self.state.iter_mut().zip(lambda) {
            s.lambda = l;
        }
        Verdict::Continue(format!(
            "{}: augmentation {} (gap {worst:.3e} > {gap_tol:.3e})",
            self.name, self.augmentations
        ))
    }

    fn increment_converged(&mut self, st: &State) {
        let out = self.evaluate_all(st);
        let lambda = self.nodal(&out, |o| o.p.max(0.0));
        for ((s, o), l) in self.state.iter_mut().zip(&out).zip(lambda) {
            match o {
                Some(o) => {
                    s.tau = o.tau;
                    s.status = o.status;
                    if let Enforcement::Augmented { .. } = self.enforcement {
                        s.lambda = l;
                    }
                }
                None => *s = PointState::default(),
            }
        }
        self.converged = self.state.clone();
        self.last = summarize(self, st, &out);
        self.adapt_stabilisation(&out);
        self.results.store(&self.last);
        self.u_last = st.u.to_vec();
    }

    fn increment_cut_back(&mut self) {
        self.state = self.converged.clone();
    }

    fn history(&self, _st: &State, out: &mut Vec<(String, f64)>) {
        let (r, c) = (&self.last, &self.ctl);
        let [f1, f2, f3] = r.force;
        let [x1, x2, x3] = r.centre;
        let values = [
            r.normal_force,
            r.shear_force,
            f1,
            f2,
            f3,
            x1,
            x2,
            x3,
            r.area,
            r.max_pressure,
            c.stab_force,
            c.stab_energy,
            c.flips as f64,
        ];
        for (key, v) in HISTORY_KEYS.iter().zip(values) {
            out.push((format!("{key}@{}", self.name), v));
        }
    }
}
