//! Solver verification: homogeneous hyperfoam compression against the closed form,
//! quadratic Newton convergence, a spring through the Contribution hook, cut-backs and the
//! unrecoverable-inversion error, and a load/unload history over two steps.

mod common;

use common::*;
use seatlab_fem::{
    Contribution, ContributionError, DofMap, Recorder, Sink, SolveError, SolverParams, State,
    solve, solve_with,
};
use seatlab_model::{CLoad, ElementKind, MaterialLaw, Model, Op};

/// Unit cube of `kind`, symmetry BCs on x=0, y=0, z=0, top z=1 moved by `uz`.
fn cube(kind: ElementKind, law: MaterialLaw, uz: f64, initial: f64) -> Model {
    let mut m = block([1, 1, 1], [1.0; 3], kind);
    with_material(&mut m, law, None);
    let mut bcs = symmetry(&m);
    bcs.push(bc(on_plane(&m, 2, 1.0), 3, 3, uz));
    m.node_sets.insert("TOPZ".into(), on_plane(&m, 2, 1.0));
    m.steps.push(step(true, initial, bcs));
    m
}

/// Uniaxial compression to λ = 0.3 (70 %) of a hyperfoam with ν = 0: the lateral stretches
/// stay 1 and the axial Cauchy stress is σ = (2μ/α)(λ^α − 1)/λ (from τ_i = 2μ/α (λ_i^α − 1),
/// Abaqus Theory Manual 4.6.1 with β = 0); the reaction on the top face is σ·A₀.
#[test]
fn hyperfoam_uniaxial_compression_to_70_percent() {
    let (mu, alpha) = (0.02, 5.0);
    let lam: f64 = 0.3;
    let exact = 2.0 * mu / alpha * (lam.powf(alpha) - 1.0) / lam;
    for kind in [ElementKind::Hex8, ElementKind::Hex8FBar, ElementKind::Tet10] {
        let m = cube(kind, hyperfoam(mu, alpha, 0.0), lam - 1.0, 0.1);
        let mut rec = Recorder::default();
        let info = solve(&m, &SolverParams::default(), &mut rec).unwrap();
        let fr = rec.frames.last().unwrap();
        let s33 = fr.elements.iter().map(|e| e.stress[2]).sum::<f64>() / fr.elements.len() as f64;
        let rf: f64 = m.node_sets["TOPZ"].iter().map(|&n| fr.rf[3 * n + 2]).sum();
        assert!(
            ((s33 - exact) / exact).abs() < 1e-3,
            "{kind:?}: σ33 {s33} vs {exact}"
        );
        assert!(
            ((rf - exact) / exact).abs() < 1e-3,
            "{kind:?}: RF {rf} vs {exact}"
        );
        assert!(info.increments.len() > 1);
    }
}

/// Same with ν = 0.3 against the semi-analytical response of seatlab-materials' homogeneous
/// module (lateral stress zero solved in 1-D), nominal stress × A₀ = reaction.
#[test]
fn hyperfoam_uniaxial_with_poisson_matches_homogeneous_solution() {
    let law = hyperfoam(0.02, 5.0, 0.3);
    let lam = 0.3;
    let m = {
        let mut m = cube(ElementKind::Hex8, law.clone(), lam - 1.0, 0.1);
        m.steps[0].static_params.min = 1e-8;
        m
    };
    let mut rec = Recorder::default();
    solve(&m, &SolverParams::default(), &mut rec).unwrap();
    let fr = rec.frames.last().unwrap();
    let rf: f64 = m.node_sets["TOPZ"].iter().map(|&n| fr.rf[3 * n + 2]).sum();
    let l = seatlab_materials::Law::from_model(&law, true).unwrap();
    let h = seatlab_materials::homogeneous::uniaxial(&l, lam).unwrap();
    let p = h.nominal[0];
    assert!(((rf - p) / p).abs() < 1e-3, "RF {rf} vs nominal stress {p}");
}

/// The largest residual falls quadratically near the solution: with residuals relative to the
/// first one, log r_{k+1} / log r_k ≥ 1.8 for every pair with r_k < 1e-3 and r_{k+1} above the
/// round-off floor 1e-12 (a linearly converging method gives ≈ 1).
fn assert_quadratic(m: &Model, what: &str) {
    let params = SolverParams {
        residual_tolerance: 1e-10,
        linear_tolerance: 1e-10,
        correction_tolerance: 1e-9,
        ..Default::default()
    };
    let mut rec = Recorder::default();
    let info = solve(m, &params, &mut rec).unwrap_or_else(|e| panic!("{what}: {e}"));
    let inc = info
        .increments
        .iter()
        .find(|i| i.converged && i.iterations.len() >= 4)
        .unwrap_or_else(|| panic!("{what}: no increment with ≥ 4 iterations"));
    let r: Vec<f64> = inc
        .iterations
        .iter()
        .map(|i| i.residual / inc.iterations[0].residual)
        .collect();
    let etas: Vec<f64> = inc.iterations.iter().map(|i| i.line_search).collect();
    // The asymptotic pairs: below 1e-3 of the first residual, above the round-off floor.
    let pairs: Vec<f64> = r
        .windows(2)
        .filter(|w| w[0] < 1e-3 && w[1] > 1e-12)
        .map(|w| w[1].ln() / w[0].ln())
        .collect();
    assert!(
        !pairs.is_empty(),
        "{what}: no iteration in the asymptotic range: {r:?}"
    );
    for rate in pairs {
        assert!(
            rate > 1.8,
            "{what}: residuals {r:?}, rate {rate}, line search {etas:?}"
        );
    }
}

/// A cube sheared and compressed in one increment (inhomogeneous because only the bottom is fixed).
fn sheared_block(kind: ElementKind, law: MaterialLaw) -> Model {
    let mut m = block([2, 2, 2], [1.0; 3], kind);
    with_material(&mut m, law, None);
    let bottom: Vec<usize> = (0..m.nodes.len())
        .filter(|&n| m.nodes[n][2] < 1e-9)
        .collect();
    let top: Vec<usize> = (0..m.nodes.len())
        .filter(|&n| m.nodes[n][2] > 1.0 - 1e-9)
        .collect();
    let bcs = vec![
        bc(bottom, 1, 3, 0.0),
        bc(top.clone(), 3, 3, -0.3),
        bc(top, 1, 1, 0.2),
    ];
    m.steps.push(step(true, 1.0, bcs));
    m
}

#[test]
fn newton_converges_quadratically() {
    assert_quadratic(
        &sheared_block(ElementKind::Hex8, hyperfoam(0.05, 6.0, 0.2)),
        "hyperfoam Hex8",
    );
    assert_quadratic(
        &sheared_block(
            ElementKind::Tet10,
            MaterialLaw::NeoHooke { c10: 0.5, d1: 0.2 },
        ),
        "Neo-Hooke Tet10",
    );
    assert_quadratic(
        &sheared_block(
            ElementKind::Hex8FBar,
            MaterialLaw::NeoHooke { c10: 0.5, d1: 0.01 },
        ),
        "F-bar, K/μ = 400",
    );
}

/// A linear spring k between two nodes, through the Contribution hook.
struct Spring {
    a: usize,
    b: usize,
    k: f64,
}

impl Contribution for Spring {
    fn name(&self) -> String {
        "spring".into()
    }
    fn node_dofs(&self) -> Vec<(usize, u8)> {
        vec![(self.a, 3), (self.b, 3)]
    }
    fn connectivity(&self, dofs: &DofMap, groups: &mut Vec<Vec<usize>>) {
        groups.push(dofs.node(self.a).chain(dofs.node(self.b)).collect());
    }
    fn assemble(&self, s: &State, sink: &mut Sink) -> Result<(), ContributionError> {
        let (ua, ub) = (s.displacement(self.a), s.displacement(self.b));
        let dofs: Vec<usize> = s.dofs.node(self.a).chain(s.dofs.node(self.b)).collect();
        let mut r = [0.0; 6];
        let mut k = [0.0; 36];
        for d in 0..3 {
            r[d] = self.k * (ua[d] - ub[d]);
            r[3 + d] = -r[d];
            k[d * 6 + d] = self.k;
            k[(3 + d) * 6 + 3 + d] = self.k;
            k[d * 6 + 3 + d] = -self.k;
            k[(3 + d) * 6 + d] = -self.k;
        }
        sink.add_block(&dofs, &r, &k);
        Ok(())
    }
    fn history(&self, s: &State, out: &mut Vec<(String, f64)>) {
        out.push((
            "SPRING_F3".into(),
            self.k * (s.displacement(self.b)[2] - s.displacement(self.a)[2]),
        ));
    }
}

/// In series: a linear-elastic unit cube (stiffness E A / L) with its top
/// joined by a spring to a free node that is pulled. Force = δ / (1/k + L/(EA)) (ν = 0).
#[test]
fn spring_contribution_in_series_with_a_cube() {
    let mut m = block([1, 1, 1], [1.0; 3], ElementKind::Hex8);
    with_material(
        &mut m,
        MaterialLaw::LinearElastic { e: 10.0, nu: 0.0 },
        None,
    );
    m.nodes.push([0.5, 0.5, 2.0]);
    m.node_labels.push(99);
    let free = m.nodes.len() - 1;
    let top: Vec<usize> = (0..8).filter(|&n| m.nodes[n][2] > 0.5).collect();
    let bottom: Vec<usize> = (0..8).filter(|&n| m.nodes[n][2] < 0.5).collect();
    // Top nodes tied together in x, y (fixed) so the cube is in uniaxial strain along z.
    let mut bcs = vec![
        bc(bottom, 1, 3, 0.0),
        bc(top.clone(), 1, 2, 0.0),
        bc(vec![free], 1, 2, 0.0),
        bc(vec![free], 3, 3, 0.01),
    ];
    bcs.retain(|b| !b.nodes.is_empty());
    m.steps.push(step(false, 1.0, bcs));
    let k = 5.0;
    let springs: Vec<Box<dyn Contribution>> = top
        .iter()
        .map(|&t| {
            Box::new(Spring {
                a: t,
                b: free,
                k: k / 4.0,
            }) as Box<dyn Contribution>
        })
        .collect();
    let mut rec = Recorder::default();
    solve_with(&m, springs, &SolverParams::default(), &mut rec).unwrap();
    let fr = rec.frames.last().unwrap();
    let exact = 0.01 / (1.0 / k + 1.0 / 10.0);
    let rf = fr.rf[3 * free + 2];
    assert!(
        ((rf - exact) / exact).abs() < 1e-9,
        "spring force {rf} vs {exact}"
    );
    let h: f64 = fr
        .history
        .iter()
        .filter(|(n, _)| n == "SPRING_F3")
        .map(|(_, v)| v)
        .sum();
    assert!(((h - exact) / exact).abs() < 1e-9);
}

/// Pulling one node of a soft cube far through its opposite face inverts an element: the solver
/// cuts back, delivers the frames it converged, then fails naming the element and the step.
#[test]
fn inversion_cuts_back_then_fails_with_element_and_frames() {
    let mut m = block([1, 1, 1], [1.0; 3], ElementKind::Hex8);
    with_material(&mut m, MaterialLaw::NeoHooke { c10: 0.5, d1: 0.2 }, None);
    let bcs = vec![
        bc(vec![0, 1, 2, 3], 1, 3, 0.0),
        bc(vec![4, 5, 7], 1, 3, 0.0),
        bc(vec![6], 3, 3, -2.5),
        bc(vec![6], 1, 2, 0.0),
    ];
    m.steps.push(step(true, 0.2, bcs));
    m.steps[0].static_params.min = 1e-3;
    let mut rec = Recorder::default();
    let err = solve(&m, &SolverParams::default(), &mut rec).unwrap_err();
    match &err {
        SolveError::NoConvergence {
            step,
            element,
            cause,
            ..
        } => {
            assert_eq!(*step, 1);
            assert_eq!(*element, Some(1), "cause: {cause}");
            assert!(err.to_string().contains("element 1 is inverted"), "{err}");
        }
        other => panic!("unexpected {other}"),
    }
    assert!(
        !rec.frames.is_empty(),
        "earlier frames must have been delivered"
    );
    assert!(rec.cutbacks.len() >= 2);
}

/// Step 1 pulls a cube with a nodal force; step 2 removes it (OP=NEW): the cube returns to
/// the reference state and reactions vanish. Step 1's end displacement is the linear one.
#[test]
fn load_then_unload_over_two_steps() {
    let mut m = block([1, 1, 1], [1.0; 3], ElementKind::Hex8);
    with_material(&mut m, MaterialLaw::NeoHooke { c10: 1.0, d1: 0.5 }, None);
    let bcs = symmetry(&m);
    let top = on_plane(&m, 2, 1.0);
    let mut s1 = step(true, 0.25, bcs);
    s1.cloads.push(CLoad {
        nodes: top.clone(),
        dof: 3,
        value: 0.25,
        amplitude: None,
        op: Op::Mod,
    });
    let mut s2 = step(true, 0.5, Vec::new());
    s2.cloads.push(CLoad {
        nodes: Vec::new(),
        dof: 3,
        value: 0.0,
        amplitude: None,
        op: Op::New,
    });
    m.steps = vec![s1, s2];
    let mut rec = Recorder::default();
    solve(&m, &SolverParams::default(), &mut rec).unwrap();
    let end1 = rec.frames.iter().rfind(|f| f.step == 0).unwrap();
    let end2 = rec.frames.last().unwrap();
    let uz1 = end1.u[3 * top[0] + 2];
    assert!(uz1 > 0.1, "loaded stretch {uz1}");
    assert!(end2.step == 1 && end2.total_time > 1.99);
    assert!(
        end2.u.iter().all(|v| v.abs() < 1e-6),
        "unloaded: max |u| {}",
        end2.u.iter().fold(0.0f64, |a, v| a.max(v.abs()))
    );
    // Reaction on the bottom balances the applied load in step 1.
    let bottom = on_plane(&m, 2, 0.0);
    let rb: f64 = bottom.iter().map(|&n| end1.rf[3 * n + 2]).sum();
    assert!((rb + 1.0).abs() < 1e-6, "bottom reaction {rb}");
}
