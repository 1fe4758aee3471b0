//! Linear extrapolation of the solution at the start of each increment (`*STEP,
//! EXTRAPOLATION=LINEAR`, the default) against the converged-state start (`NO`): a unit cube
//! of hyperfoam with ν = 0.3 compressed to λ = 0.5 in ten fixed increments (`DIRECT`), whose
//! lateral expansion is nonlinear in the stroke. Both must give the homogeneous solution of
//! seatlab-materials (lateral stress zero solved in 1-D; nominal stress × A₀ = reaction)
//! at every increment; the extrapolated start must need fewer iterations, and the first
//! increment (nothing to extrapolate from) the same ones.

mod common;

use common::*;
use seatlab_fem::{Recorder, SolveInfo, SolverParams, solve};
use seatlab_model::{ElementKind, Extrapolation, Model};

fn cube(extrapolation: Extrapolation) -> Model {
    let law = hyperfoam(0.02, 5.0, 0.3);
    let mut m = block([1, 1, 1], [1.0; 3], ElementKind::Hex8);
    with_material(&mut m, law, None);
    let mut bcs = symmetry(&m);
    bcs.push(bc(on_plane(&m, 2, 1.0), 3, 3, -0.5));
    m.node_sets.insert("TOPZ".into(), on_plane(&m, 2, 1.0));
    let mut s = step(true, 0.1, bcs);
    s.static_params.direct = true;
    s.extrapolation = extrapolation;
    m.steps.push(s);
    m
}

fn run(extrapolation: Extrapolation) -> (Model, Recorder, SolveInfo) {
    let m = cube(extrapolation);
    let mut rec = Recorder::default();
    let info = solve(&m, &SolverParams::default(), &mut rec).unwrap();
    (m, rec, info)
}

#[test]
fn extrapolated_starts_reach_the_homogeneous_solution_in_fewer_iterations() {
    let (m, rec_no, no) = run(Extrapolation::No);
    let (_, rec_lin, lin) = run(Extrapolation::Linear);
    let law = seatlab_materials::Law::from_model(&hyperfoam(0.02, 5.0, 0.3), true).unwrap();
    for rec in [&rec_no, &rec_lin] {
        assert_eq!(rec.frames.len(), 10);
        for f in &rec.frames {
            let lam = 1.0 - 0.5 * f.step_time;
            let p = seatlab_materials::homogeneous::uniaxial(&law, lam)
                .unwrap()
                .nominal[0];
            let rf: f64 = m.node_sets["TOPZ"].iter().map(|&n| f.rf[3 * n + 2]).sum();
            assert!(((rf - p) / p).abs() < 1e-3, "λ {lam}: RF {rf} vs {p}");
        }
    }
    for (a, b) in rec_no.frames.iter().zip(&rec_lin.frames) {
        let d =
            a.u.iter()
                .zip(&b.u)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        assert!(
            d < 1e-6,
            "t = {}: displacements differ by {d:e}",
            a.step_time
        );
    }
    assert_eq!(
        no.increments[0], lin.increments[0],
        "the first increment is not extrapolated"
    );
    println!(
        "iterations: NO {}, LINEAR {}",
        no.iterations(),
        lin.iterations()
    );
    assert!(
        lin.iterations() * 10 <= no.iterations() * 8,
        "LINEAR {} vs NO {} iterations",
        lin.iterations(),
        no.iterations()
    );
}
