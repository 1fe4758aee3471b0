//! Where a pair's points and its master are at the current state, and which master facet
//! each point pairs with (the closest-facet search).

use super::{ContactPair, MasterSide, RigidShape, SlaveSide, pos};
use crate::geom::facet::project;
use crate::geom::search::{BucketGrid, bounding_box};
use crate::kernel::RigidPlacement;
use crate::rotation;
use crate::surface::Facet;
use rayon::prelude::*;
use seatlab_fem::State;

/// Euclidean distance from `p` to the axis-aligned box `b` (0 inside).
fn box_distance(b: &([f64; 3], [f64; 3]), p: &[f64; 3]) -> f64 {
    let d: [f64; 3] = std::array::from_fn(|i| (b.0[i] - p[i]).max(p[i] - b.1[i]).max(0.0));
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
}

impl ContactPair {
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
}
