//! Loads and step semantics: gravity, follower pressure, tabular amplitudes, OP=NEW release
//! of a boundary condition, moments on a 6-DOF node, LU path, and serial/parallel parity.

mod common;

use common::*;
use seatlab_fem::element::shape::face_nodes;
use seatlab_fem::{
    Contribution, ContributionError, DofMap, PressureStiffness, Recorder, Sink, SolverParams,
    State, solve, solve_with,
};
use seatlab_materials::{Law, homogeneous};
use seatlab_model::{Amplitude, CLoad, DLoad, ElementKind, FaceRef, MaterialLaw, Model, Op};

/// Element faces whose nodes all lie on z = `z`.
fn faces_on_z(m: &Model, z: f64) -> Vec<FaceRef> {
    let mut out = Vec::new();
    for (i, e) in m.elements.iter().enumerate() {
        let nf = if matches!(e.kind, ElementKind::Hex8 | ElementKind::Hex8FBar) {
            6
        } else {
            4
        };
        for face in 1..=nf {
            let f = face_nodes(e.kind, face).unwrap();
            if f.iter().all(|&a| (m.nodes[e.nodes[a]][2] - z).abs() < 1e-9) {
                out.push(FaceRef { elem: i, face });
            }
        }
    }
    out
}

/// A column of height H under its own weight (ν = 0, small strain): the base reaction is
/// ρ g V and the top settles ρ g H² / (2E), exactly at the nodes for Hex8 (1-D linear elements
/// are nodally exact) and everywhere for Tet10 (quadratic field).
#[test]
fn gravity_column_matches_closed_form() {
    let (rho, g, e, h) = (2.0e-3, 9.81, 50.0, 2.0);
    for kind in [ElementKind::Hex8, ElementKind::Tet10] {
        let mut m = block([1, 1, 4], [1.0, 1.0, h], kind);
        with_material(&mut m, MaterialLaw::LinearElastic { e, nu: 0.0 }, Some(rho));
        let mut s = step(false, 1.0, symmetry(&m));
        s.dloads.push(DLoad::Gravity {
            elems: (0..m.elements.len()).collect(),
            g,
            dir: [0.0, 0.0, -1.0],
            amplitude: None,
            op: Op::Mod,
        });
        m.steps.push(s);
        let mut rec = Recorder::default();
        solve(&m, &SolverParams::default(), &mut rec).unwrap();
        let fr = rec.frames.last().unwrap();
        let base: f64 = on_plane(&m, 2, 0.0).iter().map(|&n| fr.rf[3 * n + 2]).sum();
        assert!(
            (base - rho * g * h).abs() < 1e-9 * rho * g * h,
            "{kind:?}: base reaction {base}"
        );
        let top = on_plane(&m, 2, h);
        let exact = -rho * g * h * h / (2.0 * e);
        for n in top {
            assert!(
                (fr.u[3 * n + 2] - exact).abs() < 1e-9 * exact.abs(),
                "{kind:?}: top {} vs {exact}",
                fr.u[3 * n + 2]
            );
        }
    }
}

/// Follower pressure p on the top of a compressible Neo-Hookean cube: uniaxial Cauchy
/// stress σ₃₃ = −p on the *current* area. The stretch comes from seatlab-materials'
/// homogeneous uniaxial solution, found by bisection on σ(λ) = −p.
#[test]
fn follower_pressure_gives_uniaxial_cauchy_stress() {
    let law = MaterialLaw::NeoHooke { c10: 0.5, d1: 1.0 };
    let p = 0.4;
    let l = Law::from_model(&law, true).unwrap();
    let (mut lo, mut hi) = (0.3, 1.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if homogeneous::uniaxial(&l, mid).unwrap().cauchy[0] < -p {
            lo = mid
        } else {
            hi = mid
        }
    }
    let lam = 0.5 * (lo + hi);
    for (kind, stiffness) in [
        (ElementKind::Hex8, PressureStiffness::Symmetric),
        (ElementKind::Tet10, PressureStiffness::Full),
        (ElementKind::Tet10M, PressureStiffness::Symmetric),
    ] {
        let mut m = block([1, 1, 1], [1.0; 3], kind);
        with_material(&mut m, law.clone(), None);
        let mut s = step(true, 0.25, symmetry(&m));
        s.dloads.push(DLoad::Pressure {
            faces: faces_on_z(&m, 1.0),
            p,
            amplitude: None,
            op: Op::Mod,
        });
        m.steps.push(s);
        let mut rec = Recorder::default();
        let params = SolverParams {
            pressure_stiffness: stiffness,
            ..Default::default()
        };
        let info = solve(&m, &params, &mut rec).unwrap();
        let fr = rec.frames.last().unwrap();
        for n in on_plane(&m, 2, 1.0) {
            assert!(
                (fr.u[3 * n + 2] - (lam - 1.0)).abs() < 1e-4,
                "{kind:?}: u3 {} vs {}",
                fr.u[3 * n + 2],
                lam - 1.0
            );
        }
        for el in &fr.elements {
            assert!(
                (el.stress[2] + p).abs() < 1e-3 * p,
                "{kind:?}: σ33 {}",
                el.stress[2]
            );
        }
        // The exact load stiffness is unsymmetric: LU or (default) preconditioned GMRES.
        assert_eq!(
            info.lu + info.gmres > 0,
            stiffness == PressureStiffness::Full,
            "{kind:?}: unsymmetric solves: {} LU, {} GMRES",
            info.lu,
            info.gmres
        );
    }
}

/// A prescribed displacement with a tabular amplitude, fixed increments of 0.25: each frame
/// carries value × a(t) with a = (0, 0), (0.5, 1), (1, 0.5).
#[test]
fn tabular_amplitude_drives_prescribed_displacement() {
    let mut m = block([1, 1, 1], [1.0; 3], ElementKind::Hex8);
    with_material(&mut m, hyperfoam(0.05, 6.0, 0.0), None);
    m.amplitudes.insert(
        "A".into(),
        Amplitude {
            name: "A".into(),
            points: vec![(0.0, 0.0), (0.5, 1.0), (1.0, 0.5)],
            total_time: false,
        },
    );
    let mut bcs = symmetry(&m);
    let mut top = bc(on_plane(&m, 2, 1.0), 3, 3, -0.4);
    top.amplitude = Some("A".into());
    bcs.push(top);
    let mut s = step(true, 0.25, bcs);
    s.static_params.direct = true;
    m.steps.push(s);
    let mut rec = Recorder::default();
    solve(&m, &SolverParams::default(), &mut rec).unwrap();
    let a = |t: f64| if t <= 0.5 { 2.0 * t } else { 1.0 - (t - 0.5) };
    assert_eq!(rec.frames.len(), 4);
    for fr in &rec.frames {
        let n = on_plane(&m, 2, 1.0)[0];
        assert!(
            (fr.u[3 * n + 2] + 0.4 * a(fr.step_time)).abs() < 1e-12,
            "t = {}",
            fr.step_time
        );
    }
}

/// Step 1 compresses a cube by a boundary condition; step 2 redefines the boundary
/// conditions with OP=NEW without the top one: its reaction is ramped off and the cube
/// returns to its reference shape.
#[test]
fn op_new_releases_a_boundary_condition() {
    let mut m = block([1, 1, 1], [1.0; 3], ElementKind::Hex8);
    with_material(&mut m, MaterialLaw::NeoHooke { c10: 0.5, d1: 0.5 }, None);
    let mut b1 = symmetry(&m);
    b1.push(bc(on_plane(&m, 2, 1.0), 3, 3, -0.3));
    let mut b2 = symmetry(&m);
    for b in &mut b2 {
        b.op = Op::New;
    }
    m.steps = vec![step(true, 0.5, b1), step(true, 0.5, b2)];
    let mut rec = Recorder::default();
    solve(&m, &SolverParams::default(), &mut rec).unwrap();
    let n = on_plane(&m, 2, 1.0)[0];
    let f1 = rec.frames.iter().rfind(|f| f.step == 0).unwrap();
    assert!((f1.u[3 * n + 2] + 0.3).abs() < 1e-12 && f1.rf[3 * n + 2] < 0.0);
    let f2 = rec.frames.last().unwrap();
    assert!(
        f2.u[3 * n + 2].abs() < 1e-6,
        "released top at {}",
        f2.u[3 * n + 2]
    );
    assert_eq!(f2.rf[3 * n + 2], 0.0);
}

/// A torsional spring on rotation DOF 4 of a reference node with 6 DOFs (declared by the
/// contribution, which parametrises its rotations as angles about the global axes — the
/// default moment map): a *CLOAD moment on DOF 4 turns it by M/k; *BOUNDARY holds DOFs 1–3,
/// 5, 6. With `claims` false the node's rotations have no owner.
struct Torsion {
    node: usize,
    k: f64,
    claims: bool,
}

impl Contribution for Torsion {
    fn name(&self) -> String {
        "torsion".into()
    }
    fn node_dofs(&self) -> Vec<(usize, u8)> {
        vec![(self.node, 6)]
    }
    fn rotation_nodes(&self) -> Vec<usize> {
        if self.claims { vec![self.node] } else { vec![] }
    }
    fn connectivity(&self, dofs: &DofMap, groups: &mut Vec<Vec<usize>>) {
        groups.push(vec![dofs.dof(self.node, 4).unwrap()]);
    }
    fn assemble(&self, s: &State, sink: &mut Sink) -> Result<(), ContributionError> {
        let d = s.dofs.dof(self.node, 4).unwrap();
        sink.add_block(&[d], &[self.k * s.rotation(self.node)[0]], &[self.k]);
        Ok(())
    }
}

#[test]
fn moment_on_a_six_dof_reference_node() {
    let mut m = block([1, 1, 1], [1.0; 3], ElementKind::Hex8);
    with_material(&mut m, MaterialLaw::LinearElastic { e: 1.0, nu: 0.2 }, None);
    m.nodes.push([5.0, 5.0, 5.0]);
    m.node_labels.push(1000);
    let r = m.nodes.len() - 1;
    let mut s = step(
        true,
        1.0,
        vec![
            bc((0..8).collect(), 1, 3, 0.0),
            bc(vec![r], 1, 3, 0.0),
            bc(vec![r], 5, 6, 0.0),
        ],
    );
    s.cloads.push(CLoad {
        nodes: vec![r],
        dof: 4,
        value: 3.0,
        amplitude: None,
        op: Op::Mod,
    });
    m.steps.push(s);
    let torsion = |claims| -> Vec<Box<dyn Contribution>> {
        vec![Box::new(Torsion {
            node: r,
            k: 12.0,
            claims,
        })]
    };
    let mut rec = Recorder::default();
    solve_with(&m, torsion(true), &SolverParams::default(), &mut rec).unwrap();
    let fr = rec.frames.last().unwrap();
    let dofs = DofMap::new(
        (0..m.nodes.len())
            .map(|n| if n == r { 6 } else { 3 })
            .collect(),
    );
    assert!((fr.u[dofs.dof(r, 4).unwrap()] - 0.25).abs() < 1e-12);
    // Nobody parametrises the node's rotations: the moment has no defined direction.
    let err = solve_with(
        &m,
        torsion(false),
        &SolverParams::default(),
        &mut Recorder::default(),
    )
    .unwrap_err();
    assert!(
        err.to_string()
            .contains("*CLOAD on DOF 4 of node 1000: no contribution parametrises"),
        "{err}"
    );
    // Two terms claiming the same rotations are rejected.
    let mut two = torsion(true);
    two.extend(torsion(true));
    let err = solve_with(&m, two, &SolverParams::default(), &mut Recorder::default()).unwrap_err();
    assert!(
        err.to_string()
            .contains("rotations of node 1000 are parametrised by both"),
        "{err}"
    );
    // A moment on a node with translations only is rejected with a clear message.
    m.steps[0].cloads[0].nodes = vec![0];
    let err = solve(&m, &SolverParams::default(), &mut Recorder::default()).unwrap_err();
    assert!(
        err.to_string().contains("*CLOAD on DOF 4 of node 1"),
        "{err}"
    );
}

/// The element colouring makes the assembly deterministic: one thread and two give the
/// same bits.
#[test]
fn serial_and_parallel_runs_agree_bitwise() {
    let mut m = block([3, 3, 2], [1.0, 1.0, 0.5], ElementKind::Hex8FBar);
    with_material(&mut m, hyperfoam(0.05, 6.0, 0.2), None);
    let mut bcs = vec![bc(on_plane(&m, 2, 0.0), 1, 3, 0.0)];
    bcs.push(bc(on_plane(&m, 2, 0.5), 3, 3, -0.2));
    bcs.push(bc(on_plane(&m, 2, 0.5), 1, 1, 0.05));
    m.steps.push(step(true, 0.5, bcs));
    let run = |threads| {
        let mut rec = Recorder::default();
        solve(
            &m,
            &SolverParams {
                threads,
                ..Default::default()
            },
            &mut rec,
        )
        .unwrap();
        rec.frames.last().unwrap().u.clone()
    };
    assert_eq!(run(1), run(2));
}
