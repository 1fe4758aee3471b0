//! The discrete system: DOF map, equation numbering, element patches and the evaluation
//! of the residual **r** = **f**_int − **f**_ext and the tangent K_ff = ∂**r**_f/∂**u**_f at a
//! displacement, in parallel over coloured element patches.
//!
//! Prescribed DOFs are eliminated: in the first iteration of an increment their change
//! Δ**u**_p enters the right-hand side as −K_fp Δ**u**_p (Abaqus' linear extrapolation of the
//! prescribed motion), so that the Newton system is **K**_ff Δ**u**_f = −**r**_f − **K**_fp Δ**u**_p.
//!
//! Parts: `pattern` (sparsity pattern and its rebuilds as contact couplings appear),
//! `patches` (the parallel schedule), `evaluate` (elements, loads and contributions),
//! `scatter` (element blocks and contribution entries into the value array),
//! `element_part` (the last element loop, reused at the same displacement).

mod element_part;
mod evaluate;
mod patches;
mod pattern;
mod scatter;

pub use element_part::ElementPart;
pub(crate) use scatter::Target;

use crate::contribution::{Contribution, ContributionError};
use crate::dofs::DofMap;
use crate::element::solid::{self, SolidInput};
use crate::element::surface;
use crate::error::{ElementError, SolveError};
use crate::moments::NodeMoment;
use crate::output::ElementResult;
use crate::params::PressureStiffness;
use crate::sparse::{BlockMap, PRESCRIBED, Pattern, SubPattern};
use nalgebra::{Matrix3, Matrix6};
use patches::{PATCH_SIZE, Patches};
use rayon::prelude::*;
use seatlab_materials::{Hyperelastic, Law};
use seatlab_model::Model;

/// Why an evaluation failed.
#[derive(Debug)]
pub enum EvalError {
    Element(ElementError),
    Contribution(ContributionError),
}

/// Residual, reactions and tangent at one displacement.
pub struct Eval {
    pub fint: Vec<f64>,
    pub fext: Vec<f64>,
    /// −r_f − K_fp Δu_p per equation.
    pub rhs: Vec<f64>,
    pub values: Vec<f64>,
    /// The last element loop with the tangent, and whether this evaluation reused it.
    pub part: ElementPart,
}

/// External loads at one time: dead loads per DOF, follower pressure per element and
/// moments on rotations a contribution parametrises ([`crate::moments`]).
pub struct LoadsAt {
    pub dead: Vec<f64>,
    pub moments: Vec<NodeMoment>,
    /// `press_ptr[e]..press_ptr[e+1]` index `press` (face, p) of element e.
    pub press_ptr: Vec<usize>,
    pub press: Vec<(u8, f64)>,
}

/// The model discretised: everything that depends on topology, not on the state.
pub struct System<'m> {
    pub model: &'m Model,
    pub dofs: DofMap,
    pub elem_law: Vec<usize>,
    pub laws: Vec<Law>,
    pub c0: Vec<Matrix6<f64>>,
    pub nlgeom: bool,
    patches: Patches,
    pub eq: Vec<usize>,
    /// First free equation among each node's translations ([`PRESCRIBED`] if none).
    first: Vec<usize>,
    pub pattern: Pattern,
    /// The preconditioner's part of `pattern`, if the contributions keep less than all of
    /// it ([`Contribution::preconditioner_connectivity`]).
    pub precond: Option<SubPattern>,
    /// The element blocks' value positions on `pattern`.
    blocks: BlockMap,
    /// Node groups the contributions declared since the last [`System::constrain`].
    coupled: Vec<Vec<usize>>,
    pub pressure_stiffness: PressureStiffness,
    /// Nodes of at least one solid element.
    on_element: Vec<bool>,
    /// Bumped whenever the value layout, the equations or the laws change (an
    /// [`ElementPart`] of an older generation is stale).
    generation: u64,
}

impl<'m> System<'m> {
    /// DOF map and element patches; equations and pattern are set by [`System::constrain`].
    pub fn new(model: &'m Model, contribs: &[Box<dyn Contribution>]) -> Result<Self, SolveError> {
        model
            .check_topology()
            .map_err(|e| SolveError::Model(e.to_string()))?;
        let mats = model
            .element_materials()
            .map_err(|e| SolveError::Model(e.to_string()))?;
        let mut names: Vec<&str> = Vec::new();
        let elem_law = mats
            .iter()
            .map(|m| match names.iter().position(|n| *n == m.name) {
                Some(i) => i,
                None => {
                    names.push(&m.name);
                    names.len() - 1
                }
            })
            .collect();
        let mut count = vec![0u8; model.num_nodes()];
        for e in &model.elements {
            for &n in &e.nodes {
                count[n] = 3;
            }
        }
        let on_element = count.iter().map(|&c| c > 0).collect();
        for c in contribs {
            for (n, k) in c.node_dofs() {
                if n >= count.len() || !(k == 3 || k == 6) {
                    return Err(SolveError::Model(format!(
                        "{} asks for {k} DOFs on node index {n} (expected 3 or 6 on one of {} nodes)",
                        c.name(),
                        count.len()
                    )));
                }
                count[n] = count[n].max(k);
            }
        }
        let lists: Vec<&[usize]> = model.elements.iter().map(|e| &e.nodes[..]).collect();
        let patches = Patches::build(model.num_nodes(), &lists, PATCH_SIZE);
        Ok(System {
            model,
            dofs: DofMap::new(count),
            elem_law,
            laws: Vec::new(),
            c0: Vec::new(),
            nlgeom: true,
            patches,
            eq: Vec::new(),
            first: Vec::new(),
            pattern: Pattern::build(&[], |_| 0..0, 0, std::iter::empty()),
            precond: None,
            blocks: BlockMap::default(),
            coupled: Vec::new(),
            pressure_stiffness: PressureStiffness::Symmetric,
            on_element,
            generation: 0,
        })
    }

    /// Builds the laws for a step (NLGEOM decides what `*ELASTIC` means).
    pub fn set_kinematics(&mut self, nlgeom: bool) -> Result<(), SolveError> {
        let mats = self
            .model
            .element_materials()
            .map_err(|e| SolveError::Model(e.to_string()))?;
        let mut laws = vec![None; self.elem_law.iter().max().map_or(0, |m| m + 1)];
        for (e, &l) in self.elem_law.iter().enumerate() {
            if laws[l].is_none() {
                let m = mats[e];
                let law = m.law.as_ref().ok_or_else(|| {
                    SolveError::Model(format!("material '{}' has no elastic law", m.name))
                })?;
                let law = Law::from_model(law, nlgeom)
                    .map_err(|err| SolveError::Model(format!("material '{}': {err}", m.name)))?;
                laws[l] = Some(law);
            }
        }
        self.laws = laws.into_iter().flatten().collect();
        self.c0 = self
            .laws
            .iter()
            .map(|l| l.evaluate(&Matrix3::identity()).map(|r| r.tangent))
            .collect::<Result<_, _>>()
            .map_err(|e| SolveError::Model(format!("material at the undeformed state: {e}")))?;
        self.nlgeom = nlgeom;
        self.generation += 1;
        Ok(())
    }

    /// Numbers the free equations (all DOFs not in `prescribed`) and builds the pattern
    /// from the elements and the contributions' current (and candidate) connectivity.
    pub fn constrain(&mut self, prescribed: &[bool], contribs: &[Box<dyn Contribution>]) {
        let mut k = 0;
        self.eq = prescribed
            .iter()
            .map(|&p| {
                if p {
                    PRESCRIBED
                } else {
                    k += 1;
                    k - 1
                }
            })
            .collect();
        self.first = (0..self.dofs.num_nodes())
            .map(|n| {
                let r = self.dofs.node(n);
                let tr = r.start..r.end.min(r.start + 3);
                tr.map(|g| self.eq[g])
                    .find(|&e| e != PRESCRIBED)
                    .unwrap_or(PRESCRIBED)
            })
            .collect();
        self.coupled.clear();
        let groups = self.node_groups(contribs, |c, d, g| c.connectivity(d, g));
        self.build_pattern(groups, contribs, true);
    }

    /// Number of free equations.
    pub fn num_eq(&self) -> usize {
        self.pattern.n
    }

    fn input<'a>(&'a self, e: usize, x0: &'a [[f64; 3]], ue: &'a [[f64; 3]]) -> SolidInput<'a> {
        let el = &self.model.elements[e];
        SolidInput {
            kind: el.kind,
            label: el.label,
            x0,
            u: ue,
            law: &self.laws[self.elem_law[e]],
            nlgeom: self.nlgeom,
            c0: &self.c0[self.elem_law[e]],
        }
    }

    fn gather(
        &self,
        e: usize,
        u: &[f64],
        x0: &mut [[f64; 3]; 10],
        ue: &mut [[f64; 3]; 10],
    ) -> usize {
        let el = &self.model.elements[e];
        for (a, &n) in el.nodes.iter().enumerate() {
            x0[a] = self.model.nodes[n];
            let r = self.dofs.node(n);
            ue[a] = [u[r.start], u[r.start + 1], u[r.start + 2]];
        }
        el.nodes.len()
    }

    /// Element results (Cauchy stress, log strain, min J̄) at displacement `u`.
    pub fn fields(&self, u: &[f64]) -> Result<Vec<ElementResult>, ElementError> {
        (0..self.model.elements.len())
            .into_par_iter()
            .map(|e| {
                let (mut x0, mut ue) = ([[0.0; 3]; 10], [[0.0; 3]; 10]);
                let nn = self.gather(e, u, &mut x0, &mut ue);
                solid::fields(&self.input(e, &x0[..nn], &ue[..nn]))
            })
            .collect()
    }

    /// Gravity force per unit g of elements `elems` along `dir`, added to `out` × `g`.
    pub fn add_gravity(
        &self,
        elems: &[usize],
        dir: [f64; 3],
        g: f64,
        out: &mut [f64],
    ) -> Result<(), SolveError> {
        let mats = self
            .model
            .element_materials()
            .map_err(|e| SolveError::Model(e.to_string()))?;
        let mut w = [0.0; 10];
        for &e in elems {
            let el = &self.model.elements[e];
            let rho = mats[e].density.ok_or_else(|| {
                SolveError::Model(format!(
                    "gravity on element {} whose material '{}' has no *DENSITY",
                    el.label, mats[e].name
                ))
            })?;
            let x0: Vec<[f64; 3]> = el.nodes.iter().map(|&n| self.model.nodes[n]).collect();
            surface::volume_weights(el.kind, &x0, &mut w);
            for (a, &n) in el.nodes.iter().enumerate() {
                let r = self.dofs.node(n);
                for d in 0..3 {
                    out[r.start + d] += rho * g * dir[d] * w[a];
                }
            }
        }
        Ok(())
    }
}
