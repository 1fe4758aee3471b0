//! Benchmark: a hyperfoam block compressed by prescribed displacement, to measure time per
//! Newton iteration split into assembly, factorisation and solve, the total analysis time
//! and the peak memory (VmHWM of /proc/self/status). `seatlab bench fem` exposes it.
//!
//! The block is n_x × n_y × n_z Hex8 elements of a 100 × 100 × 50 mm specimen (ISO 3386-1
//! geometry) glued to rigid platens (bottom fixed, top fixed laterally) and pressed down 30 %
//! of its height in one NLGEOM step, so that it barrels (inhomogeneous: Newton has real work).
//! Material: one-term hyperfoam with μ₁ = 0.03 MPa, α₁ = 8, ν₁ = 0.2 (modulus in the
//! engineering placeholder range of `shared/reference/domain-facts.md` §5.1; ν₁ > 0 because
//! with ν = 0 the glued block deforms homogeneously).

use crate::driver::solve;
use crate::error::SolveError;
use crate::output::Recorder;
use crate::params::{SolveInfo, SolverParams};
use seatlab_model::{
    Boundary, Element, ElementKind, Material, MaterialLaw, Model, OgdenTerm, SolidSection,
    StaticParams, Step,
};

/// A structured block of `n[0] × n[1] × n[2]` elements of `kind` (Hex8 or Hex8FBar) over
/// `[0, l[0]] × [0, l[1]] × [0, l[2]]`, with node sets BOTTOM (z = 0), TOP (z = l[2]), ORIGIN
/// (x = y = z = 0), XLINE (y = z = 0), YLINE (x = z = 0), X0 (x = 0), Y0 (y = 0), element set ALL.
/// No material, section or step.
pub fn hex_block(n: [usize; 3], l: [f64; 3], kind: ElementKind) -> Model {
    let id = |i: usize, j: usize, k: usize| (k * (n[1] + 1) + j) * (n[0] + 1) + i;
    let mut m = Model::default();
    let mut sets: std::collections::BTreeMap<&str, Vec<usize>> = Default::default();
    for k in 0..=n[2] {
        for j in 0..=n[1] {
            for i in 0..=n[0] {
                let p = [
                    l[0] * i as f64 / n[0] as f64,
                    l[1] * j as f64 / n[1] as f64,
                    l[2] * k as f64 / n[2] as f64,
                ];
                let idx = m.nodes.len();
                m.nodes.push(p);
                m.node_labels.push(idx as i64 + 1);
                for (name, on) in [
                    ("BOTTOM", k == 0),
                    ("TOP", k == n[2]),
                    ("ORIGIN", i == 0 && j == 0 && k == 0),
                    ("XLINE", j == 0 && k == 0),
                    ("YLINE", i == 0 && k == 0),
                    ("X0", i == 0),
                    ("Y0", j == 0),
                ] {
                    if on {
                        sets.entry(name).or_default().push(idx);
                    }
                }
            }
        }
    }
    for k in 0..n[2] {
        for j in 0..n[1] {
            for i in 0..n[0] {
                let nodes = vec![
                    id(i, j, k),
                    id(i + 1, j, k),
                    id(i + 1, j + 1, k),
                    id(i, j + 1, k),
                    id(i, j, k + 1),
                    id(i + 1, j, k + 1),
                    id(i + 1, j + 1, k + 1),
                    id(i, j + 1, k + 1),
                ];
                m.elements.push(Element {
                    label: m.elements.len() as i64 + 1,
                    kind,
                    nodes,
                });
            }
        }
    }
    for (k, v) in sets {
        m.node_sets.insert(k.to_string(), v);
    }
    m.elem_sets
        .insert("ALL".into(), (0..m.elements.len()).collect());
    m
}

/// The benchmark model with about `target_dofs` unknowns.
pub fn foam_block_model(target_dofs: usize) -> Model {
    // 100 × 100 × 50 block with n × n × n/2 elements: DOFs ≈ 3 (n+1)² (n/2+1).
    let n = (1..400)
        .find(|&n| 3 * (n + 1) * (n + 1) * (n / 2 + 1) >= target_dofs)
        .unwrap_or(400);
    let (nx, nz) = (n, (n / 2).max(1));
    let mut m = hex_block([nx, nx, nz], [100.0, 100.0, 50.0], ElementKind::Hex8);
    m.materials.insert(
        "FOAM".into(),
        Material {
            name: "FOAM".into(),
            law: Some(MaterialLaw::Hyperfoam {
                terms: vec![OgdenTerm {
                    mu: 0.03,
                    alpha: 8.0,
                }],
                nu: vec![0.2],
            }),
            density: None,
        },
    );
    m.sections.push(SolidSection {
        elset: "ALL".into(),
        material: "FOAM".into(),
    });
    let bc = |set: &str, first, last, value| Boundary {
        nodes: m.node_sets[set].clone(),
        first,
        last,
        value,
        amplitude: None,
        op: Default::default(),
    };
    let boundaries = vec![
        bc("BOTTOM", 1, 3, 0.0),
        bc("TOP", 1, 2, 0.0),
        bc("TOP", 3, 3, -15.0),
    ];
    m.steps.push(Step {
        name: "COMPRESS".into(),
        nlgeom: true,
        max_increments: 100,
        static_params: StaticParams {
            initial: 0.25,
            total: 1.0,
            min: 1e-4,
            max: 0.5,
            direct: false,
        },
        boundaries,
        ..Default::default()
    });
    m
}

/// Peak resident memory of this process in MiB (VmHWM), if the OS reports it.
pub fn peak_memory_mib() -> Option<f64> {
    process_peak_memory_mib("self")
}

/// Peak resident memory in MiB (VmHWM of `/proc/<process>/status`) of a process named as
/// `/proc` names it: a pid, or `self`. None when the OS does not report it.
pub fn process_peak_memory_mib(process: &str) -> Option<f64> {
    let s = std::fs::read_to_string(format!("/proc/{process}/status")).ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

/// What one benchmark run measured.
#[derive(Clone, Debug)]
pub struct BenchReport {
    pub dofs: usize,
    pub equations: usize,
    pub elements: usize,
    pub info: SolveInfo,
    /// Summed reaction force on TOP at the end (N), as a sanity value.
    pub top_force: f64,
    pub peak_memory_mib: Option<f64>,
}

impl std::fmt::Display for BenchReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let t = &self.info.timings;
        let it = self.info.iterations().max(1) as f64;
        writeln!(
            f,
            "hyperfoam block: {} elements, {} DOFs, {} equations, nnz(L) = {}",
            self.elements, self.dofs, self.equations, self.info.factor_nnz
        )?;
        writeln!(
            f,
            "  {} increments, {} Newton iterations, {} cut-backs",
            self.info.increments.len(),
            self.info.iterations(),
            self.info.cutbacks
        )?;
        writeln!(
            f,
            "  per iteration: assembly {:.3} s, factorisation {:.3} s, solve {:.3} s (symbolic once: {:.3} s)",
            t.assembly.as_secs_f64() / it,
            t.factorisation.as_secs_f64() / it,
            t.solve.as_secs_f64() / it,
            t.symbolic.as_secs_f64()
        )?;
        writeln!(
            f,
            "  total {:.2} s, top reaction {:.4} N",
            t.total.as_secs_f64(),
            self.top_force
        )?;
        match self.peak_memory_mib {
            Some(m) => write!(f, "  peak memory (VmHWM) {m:.0} MiB"),
            None => write!(f, "  peak memory unavailable"),
        }
    }
}

/// Builds the block with about `target_dofs` DOFs and solves it.
pub fn run(target_dofs: usize, params: &SolverParams) -> Result<BenchReport, SolveError> {
    let m = foam_block_model(target_dofs);
    let mut rec = Recorder::default();
    let info = solve(&m, params, &mut rec)?;
    let top_force = rec.frames.last().map_or(0.0, |fr| {
        m.node_sets["TOP"].iter().map(|&n| fr.rf[3 * n + 2]).sum()
    });
    Ok(BenchReport {
        dofs: info.num_dofs,
        equations: info.num_equations,
        elements: m.elements.len(),
        info,
        top_force,
        peak_memory_mib: peak_memory_mib(),
    })
}
