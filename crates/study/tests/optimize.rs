//! The optimisers against known Pareto fronts: ZDT1 (IGD bound) and the constrained BNH,
//! TNK and OSY problems (every reported design satisfies every constraint, re-checked
//! from the problem's formulas, and the BNH and TNK fronts are near the published ones).

use seatlab_study::bench::run_benchmark;
use seatlab_study::functions::TestFunction;
use seatlab_study::optimize::metrics::{igd, reference_front};
use seatlab_study::optimize::{Algorithm, Constraint, Objective, Problem, Sense, Settings, run};

#[test]
fn zdt1_front_is_found_by_both_algorithms() {
    // 100 designs x 100 generations, two seeds. Bound: IGD < 0.03 (the front spans
    // [0, 1] in both objectives; a random population has IGD > 2).
    for alg in [
        Algorithm::Moga2(Default::default()),
        Algorithm::Nsga2(Default::default()),
    ] {
        let r = run_benchmark("zdt1", &alg, 2, 100, 100).unwrap();
        for s in &r.seeds {
            assert_eq!(s.evaluations, 10_000);
            assert!(s.igd < 0.03, "{alg:?} seed {}: IGD {}", s.seed, s.igd);
            assert!(
                s.hypervolume > 0.84,
                "{alg:?} seed {}: HV {}",
                s.seed,
                s.hypervolume
            );
        }
    }
}

fn constrained(name: &str, alg: Algorithm) -> (TestFunction, Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let tf = TestFunction::by_name(name).unwrap();
    let p = Problem {
        variables: &tf.variables,
        evaluator: &tf,
        objectives: (0..2)
            .map(|k| Objective {
                output: k,
                sense: Sense::Minimize,
            })
            .collect(),
        constraints: (2..tf.outputs.len())
            .map(|k| Constraint {
                output: k,
                lower: None,
                upper: Some(0.0),
            })
            .collect(),
    };
    let s = Settings {
        population: 60,
        generations: 60,
        seed: 3,
        initial: None,
    };
    let out = run(&p, &alg, &s, &mut |_| {}).unwrap();
    let xs = out
        .archive_front
        .iter()
        .map(|&i| out.records[i].x.clone())
        .collect();
    let fs = out
        .archive_front
        .iter()
        .map(|&i| out.records[i].f.clone())
        .collect();
    (tf, xs, fs)
}

#[test]
fn constraints_are_respected_and_constrained_fronts_found() {
    // IGD bounds in objective units: BNH's f1 spans 0..136, TNK's objectives 0..1.05;
    // OSY (f1 spans ~270) is only checked for feasibility at this small budget.
    for (name, bound) in [("bnh", 1.5), ("tnk", 0.02), ("osy", f64::INFINITY)] {
        for alg in [
            Algorithm::Moga2(Default::default()),
            Algorithm::Nsga2(Default::default()),
        ] {
            let (tf, xs, fs) = constrained(name, alg.clone());
            assert!(xs.len() > 10, "{name}: {} designs", xs.len());
            for x in &xs {
                let y = tf.eval(x);
                assert!(
                    y[2..].iter().all(|&g| g <= 0.0),
                    "{name}: constraint violated at {x:?}: {y:?}"
                );
                for (v, xi) in tf.variables.iter().zip(x) {
                    let (lo, hi) = v.bounds();
                    assert!(*xi >= lo && *xi <= hi);
                }
            }
            let d = igd(&fs, &reference_front(name).unwrap());
            assert!(d < bound, "{name} {alg:?}: IGD {d}");
        }
    }
}

#[test]
fn maximisation_and_failed_evaluations() {
    // Maximise f = x(1 − x) and x² on [0, 1]: the trade-off is x ∈ [0.5, 1]. Designs
    // with x < 0.1 fail (the evaluator refuses them); the run goes on without them.
    struct Half;
    impl seatlab_study::evaluator::Evaluator for Half {
        fn output_names(&self) -> Vec<String> {
            vec!["a".into(), "b".into()]
        }
        fn evaluate(&self, x: &[f64]) -> Result<Vec<f64>, seatlab_study::EvalError> {
            if x[0] < 0.1 {
                return Err(seatlab_study::EvalError::Domain("x < 0.1".into()));
            }
            Ok(vec![x[0] * (1.0 - x[0]), x[0] * x[0]])
        }
    }
    let vars = vec![seatlab_study::Variable::continuous("x", 0.0, 1.0)];
    let p = Problem {
        variables: &vars,
        evaluator: &Half,
        objectives: vec![
            Objective {
                output: 0,
                sense: Sense::Maximize,
            },
            Objective {
                output: 1,
                sense: Sense::Maximize,
            },
        ],
        constraints: vec![],
    };
    for alg in [
        Algorithm::Moga2(Default::default()),
        Algorithm::Nsga2(Default::default()),
    ] {
        let out = run(
            &p,
            &alg,
            &Settings {
                population: 20,
                generations: 20,
                seed: 1,
                initial: None,
            },
            &mut |_| {},
        )
        .unwrap();
        assert!(
            out.records.iter().any(|r| r.outputs.is_err()),
            "no failed design was tried"
        );
        assert!(out.archive_front.len() > 5);
        for &i in &out.archive_front {
            let x = out.records[i].x[0];
            assert!(
                (0.5 - 1e-3..=1.0).contains(&x),
                "x = {x} is not Pareto-optimal"
            );
        }
    }
}
