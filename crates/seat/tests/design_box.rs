//! Morphing over the whole design box never yields an invalid mesh, and designs outside the limits
//! are refused with the variable and its limit.

use seatlab_seat::{Density, SeatError, SeatSpec, build};

/// Every corner of the thesis' design box (2⁶ = 64 designs) meshes with a minimum scaled Jacobian
/// above 0.5 (the refusal bound is 0.3), at coarse and default density, with an unchanged topology.
#[test]
fn all_design_box_corners_mesh_well_with_one_topology() {
    let base = SeatSpec::default();
    let vars = base.design_box();
    assert_eq!(vars.len(), 6);
    for density in [Density::Coarse, Density::Default] {
        let nominal = build(&base, density).unwrap();
        let mut worst = f64::INFINITY;
        for corner in 0..(1u32 << vars.len()) {
            let mut spec = base.clone();
            for (b, v) in vars.iter().enumerate() {
                let value = if corner >> b & 1 == 1 {
                    v.upper
                } else {
                    v.lower
                };
                spec = spec.with(&v.name, value).unwrap();
            }
            let s = build(&spec, density).unwrap_or_else(|e| panic!("corner {corner}: {e}"));
            assert_eq!(s.model.nodes.len(), nominal.model.nodes.len());
            assert!(
                s.model
                    .elements
                    .iter()
                    .zip(&nominal.model.elements)
                    .all(|(a, b)| a.nodes == b.nodes)
            );
            worst = worst.min(s.quality.all.min_scaled_jacobian);
        }
        assert!(
            worst > 0.5,
            "{density:?}: worst min scaled Jacobian {worst}"
        );
    }
}

#[test]
fn out_of_limit_designs_name_the_variable_and_limit() {
    let base = SeatSpec::default();
    // atan(35 / (0.9·100)) = 21.25°: a flatter flank does not fit in the bolster.
    let e = base
        .with("cushion.bolster_angle", 20.0)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("cushion.bolster_angle = 20"), "{e}");
    assert!(e.contains("limit: 21.2"), "{e}");
    let e = base
        .with("backrest.bolster_angle", 75.0)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("backrest.bolster_angle = 75") && e.contains("70.0000"),
        "{e}"
    );
    let e = base
        .with("cushion.profile_along", -70.0)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("cushion.profile_along = -70") && e.contains("limit: -61.6"),
        "{e}"
    );
    let e = base.with("backrest.recline", 10.0).unwrap_err().to_string();
    assert!(
        e.contains("backrest.recline = 10") && e.contains("limit: 17"),
        "{e}"
    );
    let e = base.with("cushion.length", -5.0).unwrap_err().to_string();
    assert!(
        e.contains("cushion.length = -5: must be a positive number"),
        "{e}"
    );
}

/// A design inside the per-variable limits whose mesh is still too distorted is refused by the
/// quality bound, naming a variable whose default value cures it.
#[test]
fn distorted_mesh_is_refused_with_its_cause() {
    let spec = SeatSpec::default()
        .with("cushion.length", 80.0)
        .and_then(|s| s.with("cushion.profile_along", 85.0))
        .unwrap();
    match build(&spec, Density::Default) {
        Err(SeatError::Distorted {
            min_sj, culprit, ..
        }) => {
            assert!(min_sj < seatlab_seat::MIN_SCALED_JACOBIAN);
            assert!(culprit.contains("caused by cushion."), "{culprit}");
        }
        other => panic!("expected a refusal, got {:?}", other.map(|s| s.quality.all)),
    }
}
