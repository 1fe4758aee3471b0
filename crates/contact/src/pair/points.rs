//! What each point of a pair hands the kernel and gets back: the gathered DOF values and
//! coordinates, the kernel's input, and the point's residual/tangent block (with the
//! derivative of a node's tributary area).

use super::{ContactPair, MasterSide, RigidShape, SlaveSide, pos};
use crate::geom::facet::{boundary_edges, project};
use crate::kernel::{Master, PointInput, PointOutput, RigidPlacement, eval, eval_with_tangent};
use crate::node_area::FacetAreas;
use crate::surface::Facet;
use rayon::prelude::*;
use seatlab_fem::State;

impl ContactPair {
    /// Current tributary area of node point k (`None` unless an element-based node slave).
    pub(crate) fn node_area(&self, st: &State, k: usize) -> Option<f64> {
        let (SlaveSide::Nodes(_), Some(a)) = (&self.slave, &self.node_areas) else {
            return None;
        };
        Some(a.area(self.points[k].owner, |n| {
            pos(st.model.nodes[n], st.u, st.dofs, n)
        }))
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
