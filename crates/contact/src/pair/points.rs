//! Where the points of a pair are and what they touch: slave and master coordinates at the
//! current state, the closest-facet search, and the per-point data the kernel reads.

use super::{ContactPair, MasterSide, RigidShape, SlaveSide, pos};
use crate::geom::facet::{boundary_edges, project};
use crate::geom::search::{BucketGrid, bounding_box};
use crate::kernel::{Master, PointInput, PointOutput, RigidPlacement, eval, eval_with_tangent};
use crate::node_area::FacetAreas;
use crate::rotation;
use crate::surface::Facet;
use rayon::prelude::*;
use seatlab_fem::{DofMap, State};

/// Euclidean distance from `p` to the axis-aligned box `b` (0 inside).
fn box_distance(b: &([f64; 3], [f64; 3]), p: &[f64; 3]) -> f64 {
    let d: [f64; 3] = std::array::from_fn(|i| (b.0[i] - p[i]).max(p[i] - b.1[i]).max(0.0));
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
}

impl ContactPair {
    /// Number of slave point owners (facets, or nodes of a node slave).
    pub(crate) fn owners(&self) -> usize {
        match &self.slave {
            SlaveSide::Facets(f) => f.len(),
            SlaveSide::Nodes(n) => n.len(),
        }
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

    /// The preconditioner's part of [`ContactPair::coupling_group`]: the owner's own slave
    /// nodes with the master side, without the other nodes of a node slave's area ring
    /// (the area derivative's couplings, ∂A/∂x: weak, and on a surface they couple each
    /// node to its 5 × 5 neighbourhood — a quarter of the 50 k indenter's factor).
    pub(crate) fn core_group(&self, dofs: &DofMap, sf: usize, mf: usize) -> Vec<usize> {
        let mut g: Vec<usize> = Vec::new();
        for &n in self.slave_nodes(sf) {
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
            (SlaveSide::Nodes(_), Some(a)) => a.nodes_of(owner).to_vec(),
            _ => self.slave_nodes(owner).to_vec(),
        }
    }

    /// Point k's residual and, if `tangent`, tangent block at `st` (`None` if unpaired).
    pub(super) fn block(
        &self,
        st: &State,
        k: usize,
        tangent: bool,
        fa: Option<&FacetAreas>,
    ) -> Option<Block> {
        let mut g = self.gather(st, k, fa)?;
        self.reproject(st, k, &mut g);
        let inp = self.input(k, &g);
        let nq = g.q.len();
        Some(if tangent {
            let (out, kk) = eval_with_tangent(&inp, &g.q);
            let r = out.r[..nq].to_vec();
            self.with_area_derivative(st, k, g.dofs, r, kk, fa)
        } else {
            let out = eval::<f64>(&inp, &g.q);
            Block {
                dofs: g.dofs,
                rows: nq,
                r: out.r[..nq].to_vec(),
                k: Vec::new(),
            }
        })
    }

    /// The slave facets' area elements at the current state (with their derivatives if
    /// `derivatives`), for a node slave with current areas; `None` otherwise.
    pub(crate) fn facet_areas(&self, st: &State, derivatives: bool) -> Option<FacetAreas> {
        let (SlaveSide::Nodes(_), Some(a)) = (&self.slave, &self.node_areas) else {
            return None;
        };
        Some(a.facet_areas(|n| pos(st.model.nodes[n], st.u, st.dofs, n), derivatives))
    }

    /// Point k's block with the area derivative of a node point: with r = A r̂ (the
    /// kernel's residual at weight A), ∂r/∂x_b += r̂ ⊗ ∂A/∂x_b over the nodes b of the
    /// node's facets, which join the block's columns (not its rows: their residual and
    /// tangent rows are zero). `fa`: the facet areas at `st` with derivatives.
    pub(super) fn with_area_derivative(
        &self,
        st: &State,
        k: usize,
        dofs: Vec<usize>,
        r: Vec<f64>,
        kk: Vec<f64>,
        fa: Option<&FacetAreas>,
    ) -> Block {
        let n0 = dofs.len();
        let (Some(a), Some(fa)) = (&self.node_areas, fa) else {
            return Block {
                dofs,
                rows: n0,
                r,
                k: kk,
            };
        };
        let (area, grad) = a.gradient(self.points[k].owner, fa);
        if area <= 0.0 {
            return Block {
                dofs,
                rows: n0,
                r,
                k: kk,
            };
        }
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
        let mut km = vec![0.0; n0 * m];
        for i in 0..n0 {
            km[i * m..i * m + n0].copy_from_slice(&kk[i * n0..(i + 1) * n0]);
            let rh = r[i] / area;
            for &(j, g) in &cols {
                for d in 0..3 {
                    km[i * m + j + d] += rh * g[d];
                }
            }
        }
        Block {
            dofs: all,
            rows: n0,
            r,
            k: km,
        }
    }

    /// Current position of a contact point.
    pub(super) fn point_position(&self, st: &State, k: usize) -> [f64; 3] {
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
    pub(super) fn placement(&self, st: &State, ref_node: usize) -> (RigidPlacement, [f64; 6]) {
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
    pub(super) fn master_facet_x(&self, st: &State, f: &Facet) -> Vec<[f64; 3]> {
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

    pub(super) fn master_facets(&self) -> Option<&[Facet]> {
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
    ///
    /// A point whose master facet changes as often as its status may flip ([`super::CHATTER_FLIPS`],
    /// [`ContactPair::set_chatter_control`]) within one increment keeps
    /// its facet for the rest of the increment (it is *pinned*; the closest point on that
    /// facet still moves with the iterate), the chatter control of the open/closed status
    /// applied to the pairing. A slave node pressed into a convex edge of a faceted master
    /// lies near the bisector of the two facets' planes, the medial axis where the closest
    /// facet is ambiguous: its gap is continuous across the bisector but the facet normal,
    /// and with it the direction of the contact force, jumps by the edge angle, so Newton's
    /// iterates alternate between the two facets with a residual that cannot fall
    /// (measured on the 50 k indenter deck: one rim node switched facet at every
    /// evaluation of increment 8 until the rate check cut the increment back). The pin
    /// lasts one increment and is never set in an increment that pairs without switching.
    pub(super) fn search(&mut self, st: &State) {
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
            .zip(&self.state)
            .map(|(p, s)| {
                if let (true, Some((f, ..))) = (s.pinned, s.pairing) {
                    let pr = project(facets[f].kind, &xs[f], *p);
                    if pr.dist <= r {
                        return Some((f, pr.xi, pr.on_edge));
                    }
                }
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
        let limit = self.ctl.chatter_flips;
        for (s, p) in self.state.iter_mut().zip(pairings) {
            if let (Some((old, ..)), Some((new, ..))) = (s.pairing, p)
                && old != new
            {
                s.switches += 1;
                s.pinned |= limit.is_some_and(|n| s.switches >= n);
            }
            s.pairing = p;
        }
    }

    /// Local DOF values, global DOF numbers and reference/converged coordinates of point k.
    /// `fa`: the facet areas at `st` ([`Self::facet_areas`]), if the pair has them.
    pub(super) fn gather(&self, st: &State, k: usize, fa: Option<&FacetAreas>) -> Option<Gathered> {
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
        g.weight = match (&self.node_areas, fa) {
            (Some(a), Some(fa)) => a.area_from(pt.owner, fa),
            _ => self.node_area(st, k).unwrap_or(pt.weight),
        };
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

    pub(super) fn input<'a>(&'a self, k: usize, g: &'a Gathered) -> PointInput<'a> {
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
    pub(super) fn reproject(&self, st: &State, k: usize, g: &mut Gathered) {
        if let Some(f) = self.master_facets() {
            let x = self.master_facet_x(st, &f[g.master_facet]);
            let pr = project(f[g.master_facet].kind, &x, self.point_position(st, k));
            g.xi = pr.xi;
            g.on_edge = pr.on_edge;
        }
    }

    /// Evaluates every paired point in f64 at the current state.
    pub(crate) fn evaluate_all(&self, st: &State) -> Vec<Option<PointOutput<f64>>> {
        let fa = self.facet_areas(st, false);
        (0..self.points.len())
            .into_par_iter()
            .map(|k| {
                let mut g = self.gather(st, k, fa.as_ref())?;
                self.reproject(st, k, &mut g);
                Some(eval::<f64>(&self.input(k, &g), &g.q))
            })
            .collect()
    }
}

/// A point's entries: the residual `r` on `dofs[..rows]` and the tangent (row-major,
/// `rows` × `dofs.len()`, empty without the tangent) of those rows over all `dofs`.
pub(crate) struct Block {
    pub(super) dofs: Vec<usize>,
    pub(super) rows: usize,
    pub(super) r: Vec<f64>,
    pub(super) k: Vec<f64>,
}

/// Per-point gathered data.
#[derive(Default)]
pub(crate) struct Gathered {
    pub(super) dofs: Vec<usize>,
    pub(super) q: Vec<f64>,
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
