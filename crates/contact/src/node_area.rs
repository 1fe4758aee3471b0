//! Current tributary areas of the slave nodes of a node-to-surface pair, and their
//! derivatives with respect to the slave-surface nodes.
//!
//! A slave node a carries the area Aₐ(x) = Σ_f Σ_q Nₐ(η_q) w_q |x,₁ × x,₂|(η_q) over the
//! slave facets f around it (2×2 Gauss, exact for bilinear quads and flat triangles), from
//! the **current** coordinates x = X + u. The nodal force of the penalty law is
//! F = p n Aₐ with p = K·(overclosure), so CPRESS = |F|/Aₐ is the Cauchy contact pressure
//! (force per current area), as in CalculiX, whose `gencontelem_n2f` recomputes each slave
//! node's area from its adjacent faces' current geometry (co + vold) whenever it builds the
//! contact elements (Dhondt 2004, *The Finite Element Method for Three-Dimensional
//! Thermomechanical Applications*, §6.3; Abaqus 2014, *Analysis User's Guide* §38.1.2:
//! CPRESS is a force per current area). The force on node a then depends on its
//! neighbours' positions: ∂F/∂x_b = (F/Aₐ) ⊗ ∂Aₐ/∂x_b, the "area derivative" that the
//! surface-to-surface kernel gets from ∂(w J)/∂x (units: area = length²).

use crate::geom::facet::{self, FacetKind};
use crate::scalar::{Dual, Real, V3, cross, norm, seed};
use crate::surface::Facet;
use rayon::prelude::*;

/// Gauss points of a slave facet's area integral (2×2 for a quad, 3 for a triangle).
const MAX_POINTS: usize = 4;

/// Slave facets around each slave node: (facet index, local node index).
#[derive(Clone, Debug)]
pub(crate) struct NodeAreas {
    facets: Vec<Facet>,
    around: Vec<Vec<(usize, usize)>>,
    /// The nodes of each slave node's facets, sorted ([`Self::nodes_of`]).
    nodes: Vec<Vec<usize>>,
    quad: Rule,
    tri: Rule,
}

/// A facet kind's Gauss rule of order 2: points η_q and the weights Nₐ(η_q) w_q of node a.
#[derive(Clone, Debug)]
struct Rule {
    eta: Vec<[f64; 2]>,
    nw: [[f64; MAX_POINTS]; 4],
}

impl Rule {
    fn new(kind: FacetKind) -> Self {
        let g = kind.gauss(2);
        assert!(
            g.len() <= MAX_POINTS,
            "order-2 facet rule has at most 4 points"
        );
        let mut nw = [[0.0; MAX_POINTS]; 4];
        for (q, (eta, w)) in g.iter().enumerate() {
            let n = facet::shape::<f64>(kind, *eta).0;
            for (a, row) in nw.iter_mut().enumerate().take(kind.num_nodes()) {
                row[q] = n[a] * w;
            }
        }
        Rule {
            eta: g.into_iter().map(|(eta, _)| eta).collect(),
            nw,
        }
    }
}

/// The area elements J_q = |x,₁ × x,₂|(η_q) of every slave facet at one configuration,
/// and with `derivatives` the same as dual numbers over the facet's 12 (or 9) node
/// coordinates: computed once per facet, then shared by the areas of all its nodes.
pub(crate) struct FacetAreas {
    j: Vec<[f64; MAX_POINTS]>,
    dj: Vec<[Dual<12>; MAX_POINTS]>,
}

/// Area element |x,₁ × x,₂| at the points of `rule` on facet `fc` with nodes at `x`.
fn jacobians<T: Real>(fc: &Facet, rule: &Rule, x: &[V3<T>]) -> [T; MAX_POINTS] {
    let mut j = [T::from(0.0); MAX_POINTS];
    for (q, eta) in rule.eta.iter().enumerate() {
        let e = [T::from(eta[0]), T::from(eta[1])];
        let (t1, t2) = facet::tangents(fc.kind, x, e);
        j[q] = norm(&cross(&t1, &t2));
    }
    j
}

impl NodeAreas {
    /// Adjacency of the sorted slave `nodes` to their `facets`.
    pub(crate) fn new(nodes: &[usize], facets: &[Facet]) -> Self {
        let mut around = vec![Vec::new(); nodes.len()];
        for (f, fc) in facets.iter().enumerate() {
            for (a, n) in fc.nodes().iter().enumerate() {
                let i = nodes.binary_search(n).expect("slave node of its facets");
                around[i].push((f, a));
            }
        }
        let nodes = around
            .iter()
            .map(|ar: &Vec<(usize, usize)>| {
                let mut v: Vec<usize> = ar
                    .iter()
                    .flat_map(|&(f, _)| facets[f].nodes().to_vec())
                    .collect();
                v.sort_unstable();
                v.dedup();
                v
            })
            .collect();
        NodeAreas {
            facets: facets.to_vec(),
            around,
            nodes,
            quad: Rule::new(FacetKind::Quad4),
            tri: Rule::new(FacetKind::Tri3),
        }
    }

    fn rule(&self, kind: FacetKind) -> &Rule {
        match kind {
            FacetKind::Quad4 => &self.quad,
            FacetKind::Tri3 => &self.tri,
        }
    }

    /// Nodes whose positions enter slave node i's area (i's facets' nodes).
    pub(crate) fn nodes_of(&self, i: usize) -> &[usize] {
        &self.nodes[i]
    }

    /// Area contribution Σ_q Nₐ(η_q) w_q J_q of facet f to its local node a.
    fn share<T: Real>(&self, f: usize, a: usize, j: &[T; MAX_POINTS]) -> T {
        let rule = self.rule(self.facets[f].kind);
        let mut s = T::from(0.0);
        for (q, jq) in j.iter().enumerate().take(rule.eta.len()) {
            s = s + *jq * T::from(rule.nw[a][q]);
        }
        s
    }

    /// The facets' area elements at node positions `x(n)` (in parallel over the facets).
    pub(crate) fn facet_areas(
        &self,
        x: impl Fn(usize) -> [f64; 3] + Sync,
        derivatives: bool,
    ) -> FacetAreas {
        let j = self
            .facets
            .par_iter()
            .map(|fc| {
                let xs: Vec<V3<f64>> = fc.nodes().iter().map(|&n| x(n)).collect();
                jacobians(fc, self.rule(fc.kind), &xs)
            })
            .collect();
        let dj = if derivatives {
            self.facets
                .par_iter()
                .map(|fc| {
                    let flat: Vec<f64> = fc.nodes().iter().flat_map(|&n| x(n)).collect();
                    let q: [Dual<12>; 12] = seed(&flat);
                    let xs: Vec<V3<Dual<12>>> = (0..fc.nodes().len())
                        .map(|b| [q[3 * b], q[3 * b + 1], q[3 * b + 2]])
                        .collect();
                    jacobians(fc, self.rule(fc.kind), &xs)
                })
                .collect()
        } else {
            Vec::new()
        };
        FacetAreas { j, dj }
    }

    /// Area Aᵢ = Σ_f Σ_q Nₐ(η_q) w_q J_q of slave node i at node positions `x(n)`.
    pub(crate) fn area(&self, i: usize, x: impl Fn(usize) -> [f64; 3]) -> f64 {
        self.around[i]
            .iter()
            .map(|&(f, a)| {
                let fc = &self.facets[f];
                let xs: Vec<V3<f64>> = fc.nodes().iter().map(|&n| x(n)).collect();
                self.share(f, a, &jacobians(fc, self.rule(fc.kind), &xs))
            })
            .sum()
    }

    /// Area Aᵢ from the facets' area elements `fa` (the same bits as [`Self::area`] at the
    /// positions `fa` was computed at).
    pub(crate) fn area_from(&self, i: usize, fa: &FacetAreas) -> f64 {
        self.around[i]
            .iter()
            .map(|&(f, a)| self.share(f, a, &fa.j[f]))
            .sum()
    }

    /// Area Aᵢ and its gradient: (node, ∂Aᵢ/∂x_node) for every node of [`Self::nodes_of`],
    /// from the facets' area elements `fa` (computed with derivatives).
    pub(crate) fn gradient(&self, i: usize, fa: &FacetAreas) -> (f64, Vec<(usize, [f64; 3])>) {
        let nodes = self.nodes_of(i);
        let mut grad = vec![[0.0; 3]; nodes.len()];
        let mut total = 0.0;
        for &(f, a) in &self.around[i] {
            let fc = &self.facets[f];
            let s = self.share(f, a, &fa.dj[f]);
            total += s.re;
            for (b, n) in fc.nodes().iter().enumerate() {
                let j = nodes.binary_search(n).expect("node of the area");
                for d in 0..3 {
                    grad[j][d] += s.eps[3 * b + d];
                }
            }
        }
        (total, nodes.iter().copied().zip(grad).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::facet::FacetKind;

    /// Two unit quads and a triangle sharing node 1; positions of a non-uniform stretch.
    fn patch() -> (Vec<usize>, Vec<Facet>, Vec<[f64; 3]>) {
        let quad = |n: [usize; 4]| Facet {
            kind: FacetKind::Quad4,
            nodes: n,
            depth: 0.0,
            modulus: 0.0,
        };
        let mut tri = quad([1, 2, 6, 0]);
        tri.kind = FacetKind::Tri3;
        let facets = vec![quad([0, 1, 4, 3]), quad([1, 2, 5, 4]), tri];
        let x0 = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
            [2.0, 1.0, 0.0],
            [1.5, -1.0, 0.0],
        ];
        let x = x0
            .iter()
            .map(|p| {
                [
                    p[0] * (1.1 + 0.05 * p[1]),
                    p[1] * 0.95 + 0.1 * p[0],
                    0.2 * p[0] * p[1],
                ]
            })
            .collect();
        ((0..7).collect(), facets, x)
    }

    #[test]
    fn areas_sum_to_the_surface_area_and_a_square_splits_in_quarters() {
        let (nodes, facets, _) = patch();
        let a = NodeAreas::new(&nodes, &facets);
        let x0 = |n: usize| {
            [
                [0.0, 0.0],
                [1.0, 0.0],
                [2.0, 0.0],
                [0.0, 1.0],
                [1.0, 1.0],
                [2.0, 1.0],
                [1.5, -1.0],
            ][n]
        };
        let x = |n: usize| [x0(n)[0], x0(n)[1], 0.0];
        assert!((a.area(0, x) - 0.25).abs() < 1e-14);
        assert!((a.area(1, x) - (0.5 + 0.5 / 3.0)).abs() < 1e-14);
        let total: f64 = (0..7).map(|i| a.area(i, x)).sum();
        assert!((total - 2.5).abs() < 1e-13, "total {total}");
    }

    #[test]
    fn gradient_matches_central_differences() {
        let (nodes, facets, x) = patch();
        let a = NodeAreas::new(&nodes, &facets);
        let fa = a.facet_areas(|n| x[n], true);
        for i in 0..7 {
            let (area, grad) = a.gradient(i, &fa);
            assert!((area - a.area(i, |n| x[n])).abs() < 1e-14);
            // The shared facet area elements give the node-by-node area's very bits.
            assert_eq!(a.area_from(i, &fa).to_bits(), a.area(i, |n| x[n]).to_bits());
            assert_eq!(grad.len(), a.nodes_of(i).len());
            for (n, g) in grad {
                for d in 0..3 {
                    let h = 1e-6;
                    let at = |s: f64| {
                        a.area(i, |m| {
                            let mut p = x[m];
                            if m == n {
                                p[d] += s;
                            }
                            p
                        })
                    };
                    let fd = (at(h) - at(-h)) / (2.0 * h);
                    assert!(
                        (fd - g[d]).abs() < 1e-8,
                        "node {i} wrt {n}/{d}: {} vs {fd}",
                        g[d]
                    );
                }
            }
        }
    }
}
