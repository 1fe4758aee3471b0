//! A contact pair as a term of the Newton system: surface-to-surface (Gauss points of the
//! slave facets) or node-to-surface contact of a slave surface against a deformable or
//! rigid master, through `seatlab_fem::Contribution`.
//!
//! Per Newton iteration the pairing is searched ([`crate::geom::search`]) and each contact
//! point evaluated by [`crate::kernel`]. "Hard" contact is enforced by augmented Lagrangian
//! (Simo & Laursen 1992): when the solver has converged, points whose penetration exceeds
//! the tolerance update λ ← p and the pair vetoes convergence (Uzawa loop). Points whose
//! open/closed status flips more than [`CHATTER_FLIPS`] times in one increment are held
//! closed (chatter control); a held point that ends in tension is released and the
//! increment iterates again. First-touch stabilisation adds a traction −c·Δ opposing the
//! incremental relative motion of paired points, with c ramped linearly to zero over the
//! step (as Abaqus `*CONTACT CONTROLS, STABILIZE` does), so the step's end state is
//! unaffected.

use crate::geom::facet::{boundary_edges, project};
use crate::geom::search::{BucketGrid, bounding_box};
use crate::kernel::{Master, PointInput, PointOutput, RigidPlacement, eval, eval_with_tangent};
use crate::law::{LawParams, Status};
use crate::node_area::NodeAreas;
use crate::results::{PairResults, ResultsHandle, summarize};
use crate::rotation;
use crate::surface::Facet;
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
/// the buffered tangent blocks to a few MB).
const ASSEMBLY_CHUNK: usize = 2048;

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

/// Euclidean distance from `p` to the axis-aligned box `b` (0 inside).
fn box_distance(b: &([f64; 3], [f64; 3]), p: &[f64; 3]) -> f64 {
    let d: [f64; 3] = std::array::from_fn(|i| (b.0[i] - p[i]).max(p[i] - b.1[i]).max(0.0));
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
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
    /// increment is held closed (default [`CHATTER_FLIPS`]); `None` switches it off (for
    /// tests that show the chatter it prevents).
    pub fn set_chatter_control(&mut self, flips: Option<u32>) {
        self.ctl.chatter_flips = flips;
    }

    pub(crate) fn slave_nodes(&self, owner: usize) -> &[usize] {
        match &self.slave {
            SlaveSide::Facets(f) => f[owner].nodes(),
            SlaveSide::Nodes(n) => std::slice::from_ref(&n[owner]),
        }
    }

    /// Current tributary area of node point k (`None` unless an element-based node slave).
    pub(crate) fn node_area(&self, st: &State, k: usize) -> Option<f64> {
        let (SlaveSide::Nodes(_), Some(a)) = (&self.slave, &self.node_areas) else {
            return None;
        };
        Some(a.area(self.points[k].owner, |n| {
            pos(st.model.nodes[n], st.u, st.dofs, n)
        }))
    }

    /// The DOFs slave owner `sf` and master facet `mf` (0 for a rigid master) couple.
    pub(crate) fn coupling_group(&self, dofs: &DofMap, sf: usize, mf: usize) -> Vec<usize> {
        let mut g: Vec<usize> = Vec::new();
        for n in self.coupled_nodes(sf) {
            g.extend(dofs.node(n));
        }
        match &self.master {
            MasterSide::Facets(f) => f[mf].nodes().iter().for_each(|&n| g.extend(dofs.node(n))),
            MasterSide::Rigid { ref_node, .. } => g.extend(dofs.node(*ref_node)),
        }
        g
    }

    /// Slave nodes coupled to point owner `owner`: its own, and for a node slave with
    /// current areas the nodes of its facets.
    pub(crate) fn coupled_nodes(&self, owner: usize) -> Vec<usize> {
        match (&self.slave, &self.node_areas) {
            (SlaveSide::Nodes(_), Some(a)) => a.nodes_of(owner),
            _ => self.slave_nodes(owner).to_vec(),
        }
    }

    /// Adds the area derivative of node point k to its block: with r = A r̂ (the kernel's
    /// residual at weight A), ∂r/∂x_b += r̂ ⊗ ∂A/∂x_b over the nodes b of the node's facets.
    fn with_area_derivative(
        &self,
        st: &State,
        k: usize,
        dofs: Vec<usize>,
        r: Vec<f64>,
        kk: Vec<f64>,
    ) -> (Vec<usize>, Vec<f64>, Vec<f64>) {
        let (SlaveSide::Nodes(_), Some(a)) = (&self.slave, &self.node_areas) else {
            return (dofs, r, kk);
        };
        let (area, grad) = a.gradient(self.points[k].owner, |n| {
            pos(st.model.nodes[n], st.u, st.dofs, n)
        });
        if area <= 0.0 {
            return (dofs, r, kk);
        }
        let n0 = dofs.len();
        let mut all = dofs;
        let cols: Vec<(usize, [f64; 3])> = grad
            .iter()
            .map(|(n, g)| {
                let start = st.dofs.node(*n).start;
                let j = all.iter().position(|&d| d == start).unwrap_or_else(|| {
                    all.extend(start..start + 3);
                    all.len() - 3
                });
                (j, *g)
            })
            .collect();
        let m = all.len();
        let mut km = vec![0.0; m * m];
        for i in 0..n0 {
            km[i * m..i * m + n0].copy_from_slice(&kk[i * n0..(i + 1) * n0]);
            let rh = r[i] / area;
            for &(j, g) in &cols {
                for d in 0..3 {
                    km[i * m + j + d] += rh * g[d];
                }
            }
        }
        let mut rm = r;
        rm.resize(m, 0.0);
        (all, rm, km)
    }

    /// Current position of a contact point.
    fn point_position(&self, st: &State, k: usize) -> [f64; 3] {
        let pt = &self.points[k];
        let nodes = self.slave_nodes(pt.owner);
        let x: Vec<[f64; 3]> = nodes
            .iter()
            .map(|&n| pos(st.model.nodes[n], st.u, st.dofs, n))
            .collect();
        match &self.slave {
            SlaveSide::Facets(f) => {
                crate::geom::facet::position::<f64>(f[pt.owner].kind, &x, pt.eta)
            }
            SlaveSide::Nodes(_) => x[0],
        }
    }

    /// Rigid placement of the master's reference node (converged state = `u_last`).
    fn placement(&self, st: &State, ref_node: usize) -> (RigidPlacement, [f64; 6]) {
        let r = st.dofs.node(ref_node);
        let take = |u: &[f64]| -> [f64; 6] { std::array::from_fn(|i| u[r.start + i]) };
        let (now, conv) = (take(st.u), take(&self.u_last));
        (
            RigidPlacement {
                x_ref: st.model.nodes[ref_node],
                u_conv: [conv[0], conv[1], conv[2]],
                th_conv: [conv[3], conv[4], conv[5]],
            },
            now,
        )
    }

    /// Current coordinates of master facet `f`'s nodes.
    fn master_facet_x(&self, st: &State, f: &Facet) -> Vec<[f64; 3]> {
        match &self.master {
            MasterSide::Facets(_) => f
                .nodes()
                .iter()
                .map(|&n| pos(st.model.nodes[n], st.u, st.dofs, n))
                .collect(),
            MasterSide::Rigid { ref_node, .. } => {
                let (b, now) = self.placement(st, *ref_node);
                let th = [now[3], now[4], now[5]];
                f.nodes()
                    .iter()
                    .map(|&n| {
                        let x0 = st.model.nodes[n];
                        let d = [x0[0] - b.x_ref[0], x0[1] - b.x_ref[1], x0[2] - b.x_ref[2]];
                        let r = rotation::rotate(&th, &d);
                        std::array::from_fn(|i| b.x_ref[i] + now[i] + r[i])
                    })
                    .collect()
            }
        }
    }

    fn master_facets(&self) -> Option<&[Facet]> {
        match &self.master {
            MasterSide::Facets(f) => Some(f),
            MasterSide::Rigid {
                shape: RigidShape::Facets(f),
                ..
            } => Some(f),
            MasterSide::Rigid { .. } => None,
        }
    }

    /// Searches the closest master facet of every point at the current state.
    fn search(&mut self, st: &State) {
        let positions: Vec<[f64; 3]> = (0..self.points.len())
            .into_par_iter()
            .map(|k| self.point_position(st, k))
            .collect();
        let r = self.search_radius;
        let Some(facets) = self.master_facets() else {
            for s in &mut self.state {
                s.pairing = Some((0, [0.0; 2], [false; 2]));
            }
            return;
        };
        let xs: Vec<Vec<[f64; 3]>> = facets
            .par_iter()
            .map(|f| self.master_facet_x(st, f))
            .collect();
        let boxes: Vec<_> = xs.iter().map(|x| bounding_box(x)).collect();
        let grid = BucketGrid::new(&boxes, r);
        let pairings: Vec<_> = positions
            .par_iter()
            .map(|p| {
                let mut best: Option<(f64, usize, [f64; 2], [bool; 2])> = None;
                for &f in grid.candidates(p) {
                    // A bilinear facet lies inside its nodes' box, so the box distance bounds the
                    // projection distance from below: facets beyond the radius or the best score
                    // so far cannot win (the same pairing as projecting onto every candidate).
                    let lower = box_distance(&boxes[f], p);
                    if lower > r || best.is_some_and(|b| lower > b.0) {
                        continue;
                    }
                    let pr = project(facets[f].kind, &xs[f], *p);
                    // Interior projections win over edge projections at equal distance.
                    let score = pr.dist
                        + if pr.on_edge == [false, false] {
                            0.0
                        } else {
                            1e-9 * r
                        };
                    if pr.dist <= r && best.is_none_or(|b| score < b.0) {
                        best = Some((score, f, pr.xi, pr.on_edge));
                    }
                }
                best.map(|b| (b.1, b.2, b.3))
            })
            .collect();
        for (s, p) in self.state.iter_mut().zip(pairings) {
            s.pairing = p;
        }
    }

    /// Local DOF values, global DOF numbers and reference/converged coordinates of point k.
    fn gather(&self, st: &State, k: usize) -> Option<Gathered> {
        let s = &self.state[k];
        let (mf, xi, on_edge) = s.pairing?;
        let pt = &self.points[k];
        let mut g = Gathered::default();
        for &n in self.slave_nodes(pt.owner) {
            let r = st.dofs.node(n);
            g.dofs.extend(r.start..r.start + 3);
            g.q.extend((0..3).map(|i| st.u[r.start + i]));
            g.xs0.push(st.model.nodes[n]);
            g.xsn.push(pos(st.model.nodes[n], &self.u_last, st.dofs, n));
        }
        g.weight = self.node_area(st, k).unwrap_or(pt.weight);
        g.master_facet = mf;
        g.xi = xi;
        g.on_edge = on_edge;
        match &self.master {
            MasterSide::Facets(f) => {
                for &n in f[mf].nodes() {
                    let r = st.dofs.node(n);
                    g.dofs.extend(r.start..r.start + 3);
                    g.q.extend((0..3).map(|i| st.u[r.start + i]));
                    g.xm0.push(st.model.nodes[n]);
                    g.xmn.push(pos(st.model.nodes[n], &self.u_last, st.dofs, n));
                }
            }
            MasterSide::Rigid { ref_node, shape } => {
                let r = st.dofs.node(*ref_node);
                g.dofs.extend(r.start..r.start + 6);
                g.q.extend((0..6).map(|i| st.u[r.start + i]));
                g.body = Some(self.placement(st, *ref_node).0);
                if let RigidShape::Facets(f) = shape {
                    g.xm0 = f[mf].nodes().iter().map(|&n| st.model.nodes[n]).collect();
                }
            }
        }
        Some(g)
    }

    fn input<'a>(&'a self, k: usize, g: &'a Gathered) -> PointInput<'a> {
        let pt = &self.points[k];
        let s = &self.state[k];
        let kind = |f: &[Facet]| f[g.master_facet].kind;
        // The closest point lies on edges that are all shared: a kink inside the surface.
        let kink = |f: &[Facet]| {
            let on = boundary_edges(kind(f), g.xi, g.on_edge);
            let shared = self.master_edges[g.master_facet];
            on.iter().any(|&e| e) && (0..4).all(|i| !on[i] || shared[i])
        };
        let master = match &self.master {
            MasterSide::Facets(f) => Master::Facet {
                kind: kind(f),
                x0: &g.xm0,
                xn: &g.xmn,
                xi: g.xi,
                on_edge: g.on_edge,
                kink: kink(f),
            },
            MasterSide::Rigid { shape, .. } => {
                let body = g.body.expect("rigid master has a placement");
                match shape {
                    RigidShape::Facets(f) => Master::RigidFacet {
                        kind: kind(f),
                        x0: &g.xm0,
                        body,
                        xi: g.xi,
                        on_edge: g.on_edge,
                        kink: kink(f),
                    },
                    RigidShape::Analytic(surface) => Master::Analytic { surface, body },
                }
            }
        };
        PointInput {
            slave_kind: match &self.slave {
                SlaveSide::Facets(f) => Some(f[pt.owner].kind),
                SlaveSide::Nodes(_) => None,
            },
            xs0: &g.xs0,
            xsn: &g.xsn,
            eta: pt.eta,
            weight: g.weight,
            master,
            law: pt.law,
            lambda: s.lambda,
            tau_old: self.converged[k].tau,
            stab: self.stab_now,
            held_closed: s.held,
            gap0: pt.gap0,
        }
    }

    /// Re-projects point k onto its paired facet at the current state (the pairing is kept
    /// between searches; the closest point on that facet moves with the iterate).
    fn reproject(&self, st: &State, k: usize, g: &mut Gathered) {
        if let Some(f) = self.master_facets() {
            let x = self.master_facet_x(st, &f[g.master_facet]);
            let pr = project(f[g.master_facet].kind, &x, self.point_position(st, k));
            g.xi = pr.xi;
            g.on_edge = pr.on_edge;
        }
    }

    /// Lumped nodal projection of a point quantity over the slave nodes, interpolated back
    /// to the points: v_q ← Σₐ Nₐ(η_q) v̂ₐ with v̂ₐ = Σ_q Nₐ v_q w_q J_q / Σ_q Nₐ w_q J_q.
    /// Multipliers and gap checks live on the slave nodes (as in mortar methods, Puso &
    /// Laursen 2004, *CMAME* 193:601): Gauss-point multipliers outnumber the displacement
    /// DOFs and drift into a checkerboard under Uzawa updates.
    fn nodal(
        &self,
        out: &[Option<PointOutput<f64>>],
        val: impl Fn(&PointOutput<f64>) -> f64,
    ) -> Vec<f64> {
        let SlaveSide::Facets(facets) = &self.slave else {
            return out.iter().map(|o| o.as_ref().map_or(0.0, &val)).collect();
        };
        let mut nodes: Vec<usize> = facets.iter().flat_map(|f| f.nodes().to_vec()).collect();
        nodes.sort_unstable();
        nodes.dedup();
        let (mut num, mut den) = (vec![0.0; nodes.len()], vec![0.0; nodes.len()]);
        let shape = |k: usize| {
            let pt = &self.points[k];
            let f = &facets[pt.owner];
            (f, crate::geom::facet::shape::<f64>(f.kind, pt.eta).0)
        };
        for (k, o) in out.iter().enumerate() {
            let Some(o) = o else { continue };
            let (f, n) = shape(k);
            for (a, &nd) in f.nodes().iter().enumerate() {
                let i = nodes.binary_search(&nd).expect("slave node");
                num[i] += n[a] * o.area * val(o);
                den[i] += n[a] * o.area;
            }
        }
        let hat: Vec<f64> = num
            .iter()
            .zip(&den)
            .map(|(a, b)| if *b > 0.0 { a / b } else { 0.0 })
            .collect();
        (0..self.points.len())
            .map(|k| {
                let (f, n) = shape(k);
                f.nodes()
                    .iter()
                    .enumerate()
                    .map(|(a, nd)| n[a] * hat[nodes.binary_search(nd).expect("slave node")])
                    .sum()
            })
            .collect()
    }

    /// Evaluates every paired point in f64 at the current state.
    pub(crate) fn evaluate_all(&self, st: &State) -> Vec<Option<PointOutput<f64>>> {
        (0..self.points.len())
            .into_par_iter()
            .map(|k| {
                let mut g = self.gather(st, k)?;
                self.reproject(st, k, &mut g);
                Some(eval::<f64>(&self.input(k, &g), &g.q))
            })
            .collect()
    }
}

impl ContactPair {
    /// After a converged increment: books the stabilisation force F_s = Σ c |Δ| w J and the
    /// dissipated energy Σ c |Δ|² w J, and shrinks the coefficient for the next increments
    /// when F_s exceeds [`STAB_RATIO`] of the normal contact force F_c:
    /// c ← c · clamp(STAB_RATIO · F_c / F_s, 0.1, 1), or · ½ while nothing is in contact —
    /// the ratio control of Abaqus' adaptive automatic stabilisation (Abaqus 2014, *Analysis
    /// User's Guide* §7.1.1, "Adaptive automatic stabilization", ALLSD/ALLIE ≤ 0.05), so that
    /// the damping cannot act as a glue that carries the load in place of the contact.
    fn adapt_stabilisation(&mut self, out: &[Option<PointOutput<f64>>]) {
        let c = self.stab_now;
        let (mut f, mut e) = (0.0, 0.0);
        for o in out.iter().flatten() {
            let d = crate::scalar::norm(&o.delta);
            f += c * d * o.area;
            e += c * d * d * o.area;
        }
        self.ctl.stab_force = f;
        self.ctl.stab_energy += e;
        let fc = self.last.normal_force;
        if c > 0.0 && f > STAB_RATIO * fc {
            self.ctl.stab_scale *= if fc > 0.0 {
                (STAB_RATIO * fc / f).clamp(0.1, 1.0)
            } else {
                0.5
            };
        }
    }
}

/// Per-point gathered data.
#[derive(Default)]
pub(crate) struct Gathered {
    dofs: Vec<usize>,
    q: Vec<f64>,
    xs0: Vec<[f64; 3]>,
    xsn: Vec<[f64; 3]>,
    xm0: Vec<[f64; 3]>,
    xmn: Vec<[f64; 3]>,
    body: Option<RigidPlacement>,
    master_facet: usize,
    xi: [f64; 2],
    on_edge: [bool; 2],
    /// Point weight: the node's current tributary area for node slaves with facets.
    weight: f64,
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
    /// order (the same sums as a serial loop).
    fn assemble(&self, st: &State, sink: &mut Sink) -> Result<(), ContributionError> {
        let tangent = sink.wants_tangent();
        let n = self.points.len();
        for start in (0..n).step_by(ASSEMBLY_CHUNK) {
            let blocks: Vec<_> = (start..n.min(start + ASSEMBLY_CHUNK))
                .into_par_iter()
                .filter_map(|k| {
                    let mut g = self.gather(st, k)?;
                    self.reproject(st, k, &mut g);
                    let inp = self.input(k, &g);
                    let nq = g.q.len();
                    Some(if tangent {
                        let (out, kk) = eval_with_tangent(&inp, &g.q);
                        self.with_area_derivative(st, k, g.dofs, out.r[..nq].to_vec(), kk)
                    } else {
                        let out = eval::<f64>(&inp, &g.q);
                        (g.dofs, out.r[..nq].to_vec(), Vec::new())
                    })
                })
                .collect();
            for (dofs, r, k) in &blocks {
                sink.add_block(dofs, r, k);
            }
        }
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
