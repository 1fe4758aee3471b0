//! Building laws from the model's parameter records: the mapping, and typed errors for
//! inadmissible parameters.

use seatlab_materials::{Hyperelastic, Kinematics, Law, MaterialError};
use seatlab_model::{MaterialLaw, OgdenTerm};

fn t(mu: f64, alpha: f64) -> OgdenTerm {
    OgdenTerm { mu, alpha }
}

fn param_of(r: Result<Law, MaterialError>) -> String {
    match r {
        Err(MaterialError::InvalidParameter { param, .. }) => param,
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
}

#[test]
fn model_laws_map_to_laws() {
    let elastic = MaterialLaw::LinearElastic { e: 200.0, nu: 0.3 };
    let small = Law::from_model(&elastic, false).unwrap();
    assert!(matches!(small, Law::LinearElastic(_)));
    assert_eq!(small.kinematics(), Kinematics::Small);
    let large = Law::from_model(&elastic, true).unwrap();
    assert!(matches!(large, Law::StVenantKirchhoff(_)));
    assert_eq!(large.kinematics(), Kinematics::Finite);
    let foam = MaterialLaw::Hyperfoam {
        terms: vec![t(0.0025, 10.0), t(0.002, -2.0)],
        nu: vec![0.0, 0.1],
    };
    let law = Law::from_model(&foam, true).unwrap();
    let m = law.initial_moduli();
    assert!((m.shear - 0.0045).abs() < 1e-15);
    assert!((m.bulk - (2.0 * 0.0025 / 3.0 + 2.0 * 0.002 * (1.0 / 3.0 + 0.125))).abs() < 1e-15);
    let nh = MaterialLaw::NeoHooke { c10: 0.5, d1: 0.1 };
    assert!(matches!(
        Law::from_model(&nh, true).unwrap(),
        Law::NeoHooke(_)
    ));
    let og = MaterialLaw::Ogden {
        terms: vec![t(1.0, 2.0)],
        d: vec![0.1],
    };
    assert!(matches!(Law::from_model(&og, true).unwrap(), Law::Ogden(_)));
}

#[test]
fn inadmissible_parameters_are_typed_errors() {
    let le = |e, nu| Law::from_model(&MaterialLaw::LinearElastic { e, nu }, false);
    assert_eq!(param_of(le(-1.0, 0.3)), "E");
    assert_eq!(param_of(le(1.0, 0.5)), "NU");
    assert_eq!(param_of(le(1.0, -1.0)), "NU");
    let nh = |c10, d1| Law::from_model(&MaterialLaw::NeoHooke { c10, d1 }, true);
    assert_eq!(param_of(nh(0.0, 0.1)), "C10");
    assert_eq!(param_of(nh(1.0, 0.0)), "D1");
    let foam = |terms: Vec<OgdenTerm>, nu: Vec<f64>| {
        Law::from_model(&MaterialLaw::Hyperfoam { terms, nu }, true)
    };
    assert_eq!(param_of(foam(vec![t(1.0, 0.0)], vec![0.0])), "ALPHA1");
    assert_eq!(
        param_of(foam(vec![t(1.0, 2.0), t(1.0, 3.0)], vec![0.0, 0.5])),
        "NU2"
    );
    assert_eq!(
        param_of(foam(vec![t(-1.0, 2.0)], vec![0.0])),
        "MU0 = sum MU_i"
    );
    assert_eq!(param_of(foam(vec![t(f64::NAN, 2.0)], vec![0.0])), "MU1");
    let e = foam(vec![t(1.0, 2.0), t(1.0, 3.0)], vec![0.0, 0.1, 0.2]).unwrap_err();
    assert!(matches!(e, MaterialError::TermCount { .. }), "{e}");
    assert!(
        e.to_string()
            .contains("3 Poisson's ratios given for 2 terms"),
        "{e}"
    );
    let e = foam(vec![], vec![0.0]).unwrap_err();
    assert!(matches!(e, MaterialError::TermCount { .. }));
    let og = |terms: Vec<OgdenTerm>, d: Vec<f64>| {
        Law::from_model(&MaterialLaw::Ogden { terms, d }, true)
    };
    assert_eq!(param_of(og(vec![t(1.0, 2.0)], vec![0.0])), "D1");
    assert_eq!(
        param_of(og(vec![t(1.0, 2.0), t(1.0, 3.0)], vec![0.1, -1.0])),
        "D2"
    );
    assert_eq!(
        param_of(og(vec![t(-1.0, 2.0)], vec![0.1])),
        "MU0 = sum MU_i"
    );
    assert!(matches!(
        og(vec![t(1.0, 2.0)], vec![0.1, 0.1]),
        Err(MaterialError::TermCount { .. })
    ));
    // a zero D_k (k ≥ 2) omits that volumetric term
    assert!(og(vec![t(1.0, 2.0), t(0.1, -2.0)], vec![0.1, 0.0]).is_ok());
    let msg = le(1.0, 0.7).unwrap_err().to_string();
    assert_eq!(
        msg,
        "ELASTIC: parameter NU = 0.7 is not admissible (expected -1 < nu < 0.5)"
    );
}
