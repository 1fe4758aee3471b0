//! MOGA-II speed on a response surface: quadratic polynomials fitted to a 9-variable,
//! two-output DOE of 164 designs, then 100 generations × 100 designs (10,000 surrogate
//! evaluations): `cargo run --release -p seatlab-study --example moga2_speed`.
use seatlab_study::Variable;
use seatlab_study::doe::{latin_hypercube, realize};
use seatlab_study::optimize::{Algorithm, Objective, Problem, Sense, Settings, run};
use seatlab_study::rsm::{SurrogateSet, Technique, fit};

fn main() {
    let vars: Vec<Variable> = (1..=9)
        .map(|i| Variable::continuous(&format!("x{i}"), -1.0, 1.0))
        .collect();
    let x = realize(&vars, &latin_hypercube(164, 9, 1, None));
    let f1 = |p: &[f64]| p.iter().map(|v| (v - 0.3).powi(2)).sum::<f64>() + p[0] * p[1];
    let f2 = |p: &[f64]| p.iter().map(|v| (v + 0.3).powi(2)).sum::<f64>() - p[2] * p[3];
    let t = Technique::Polynomial { degree: 2 };
    let models = vec![
        fit(&t, &x, &x.iter().map(|p| f1(p)).collect::<Vec<_>>(), 0).unwrap(),
        fit(&t, &x, &x.iter().map(|p| f2(p)).collect::<Vec<_>>(), 0).unwrap(),
    ];
    let rsm = SurrogateSet {
        names: vec!["f1".into(), "f2".into()],
        models,
    };
    let p = Problem {
        variables: &vars,
        evaluator: &rsm,
        objectives: (0..2)
            .map(|k| Objective {
                output: k,
                sense: Sense::Minimize,
            })
            .collect(),
        constraints: vec![],
    };
    for _ in 0..3 {
        let s = Settings {
            population: 100,
            generations: 100,
            seed: 0,
            initial: None,
        };
        let out = run(&p, &Algorithm::Moga2(Default::default()), &s, &mut |_| {}).unwrap();
        println!(
            "{} evaluations in {:.3} s, {} Pareto designs",
            out.records.len(),
            out.seconds,
            out.archive_front.len()
        );
    }
}
