//! Results streamed to an [`Observer`] as increments converge.
//!
//! Each converged increment yields a [`Frame`]: nodal displacements and reaction forces,
//! element Cauchy stress σ and logarithmic strain ln **V** (Abaqus `S` and `LE`; ε in
//! small-strain steps), both volume averages over the element, in Voigt order 11, 22, 33, 12,
//! 23, 13 as tensor components, the element status (smallest volume ratio J over its
//! integration points, > 0 for a valid element) and the contributions' history scalars.

use crate::dofs::DofMap;
use crate::params::{IncrementRecord, IterationRecord};
use seatlab_model::Step;

/// Results of one element at a converged increment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElementResult {
    /// Volume-averaged Cauchy stress (consistent units, e.g. MPa).
    pub stress: [f64; 6],
    /// Volume-averaged logarithmic strain (dimensionless; tensor shear components).
    pub strain: [f64; 6],
    /// Smallest det F̄ over the integration points (element status: > 0 valid).
    pub j_min: f64,
}

/// The state at the end of a converged increment.
#[derive(Clone, Copy, Debug)]
pub struct Frame<'a> {
    /// Step index (0-based) and name; increment number (1-based within the step).
    pub step: usize,
    pub step_name: &'a str,
    pub increment: usize,
    pub step_time: f64,
    pub total_time: f64,
    pub dt: f64,
    /// Newton iterations of the converged attempt and cut-backs before it.
    pub iterations: usize,
    pub cutbacks: usize,
    /// Largest residual, last correction and the force scale q̃ at convergence.
    pub residual: f64,
    pub correction: f64,
    pub force_scale: f64,
    /// True for the step's last increment.
    pub last_in_step: bool,
    pub dofs: &'a DofMap,
    /// Total displacement of every global DOF (see [`DofMap`]).
    pub u: &'a [f64],
    /// Reaction force of every global DOF (zero on free DOFs).
    pub rf: &'a [f64],
    /// Per element (model order).
    pub elements: &'a [ElementResult],
    /// Named scalars from the contributions (e.g. `CFN@SEAT`).
    pub history: &'a [(String, f64)],
}

impl Frame<'_> {
    fn node3(&self, v: &[f64], n: usize) -> [f64; 3] {
        let r = self.dofs.node(n);
        if r.is_empty() {
            return [0.0; 3];
        }
        [v[r.start], v[r.start + 1], v[r.start + 2]]
    }

    /// Displacement of node `n` (zero for nodes without DOFs).
    pub fn displacement(&self, n: usize) -> [f64; 3] {
        self.node3(self.u, n)
    }

    /// Reaction force on node `n`.
    pub fn reaction(&self, n: usize) -> [f64; 3] {
        self.node3(self.rf, n)
    }
}

/// Receives progress and results while the solver runs (`Send`: the solver may run inside
/// its own thread pool).
pub trait Observer: Send {
    /// A step begins.
    fn step_started(&mut self, _index: usize, _step: &Step) {}
    /// A Newton iteration finished.
    fn iteration(&mut self, _step: usize, _increment: usize, _record: &IterationRecord) {}
    /// An increment attempt was abandoned and will be retried smaller.
    fn cutback(&mut self, _record: &IncrementRecord) {}
    /// An increment converged; returning `Err` stops the analysis.
    fn increment(&mut self, frame: &Frame) -> Result<(), String>;
}

/// An observer that ignores everything.
impl Observer for () {
    fn increment(&mut self, _frame: &Frame) -> Result<(), String> {
        Ok(())
    }
}

/// An owned copy of a frame's main data.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameRecord {
    pub step: usize,
    pub increment: usize,
    pub step_time: f64,
    pub total_time: f64,
    pub iterations: usize,
    pub u: Vec<f64>,
    pub rf: Vec<f64>,
    pub elements: Vec<ElementResult>,
    pub history: Vec<(String, f64)>,
}

/// An observer that keeps every frame (for tests and small models).
#[derive(Clone, Debug, Default)]
pub struct Recorder {
    pub frames: Vec<FrameRecord>,
    pub cutbacks: Vec<IncrementRecord>,
}

impl Observer for Recorder {
    fn cutback(&mut self, record: &IncrementRecord) {
        self.cutbacks.push(record.clone());
    }
    fn increment(&mut self, f: &Frame) -> Result<(), String> {
        self.frames.push(FrameRecord {
            step: f.step,
            increment: f.increment,
            step_time: f.step_time,
            total_time: f.total_time,
            iterations: f.iterations,
            u: f.u.to_vec(),
            rf: f.rf.to_vec(),
            elements: f.elements.to_vec(),
            history: f.history.to_vec(),
        });
        Ok(())
    }
}
