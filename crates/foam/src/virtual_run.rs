//! Running the virtual ISO 3386-1 test: with seatlab's FE solver, or as a deck for CalculiX.
//!
//! The test curve is the plate force over the loaded area against the plate travel over the
//! height: nominal stress σ = −ΣRF₃(TOP)/A₀ (kPa, compression positive) and nominal strain
//! ε = −u₃(TOP)/h₀, one point per converged increment, for the compress and return steps.

use std::path::Path;

use seatlab_fem::{Frame, Observer, SolveInfo, SolverParams};
use seatlab_model::Model;

use crate::FoamError;
use crate::card::FoamCard;
use crate::virtual_plate::{PLATE_REF, SLAVE};
use crate::virtual_test::{Plates, TOP, VirtualTest};

/// The curve of a virtual (or ccx) test: strain (fraction), stress (kPa), compression positive.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct TestCurve {
    pub strain: Vec<f64>,
    pub stress_kpa: Vec<f64>,
    /// Step of each point: 0 compress, 1 return.
    pub step: Vec<usize>,
}

impl TestCurve {
    /// Points of one step, as (strain, stress) pairs.
    pub fn branch(&self, step: usize) -> Vec<(f64, f64)> {
        (0..self.strain.len())
            .filter(|&i| self.step[i] == step)
            .map(|i| (self.strain[i], self.stress_kpa[i]))
            .collect()
    }
}

struct Collect<'a> {
    /// Nodes whose mean u₃ is the plate travel: the top nodes (bonded; their RF₃ sum is the
    /// plate force) or the plate's reference node (contact: the force is `CFN@TOPFACE`).
    top: &'a [usize],
    contact: bool,
    area: f64,
    height: f64,
    curve: TestCurve,
}

impl Observer for Collect<'_> {
    fn increment(&mut self, f: &Frame) -> Result<(), String> {
        let u3: f64 =
            self.top.iter().map(|&n| f.displacement(n)[2]).sum::<f64>() / self.top.len() as f64;
        let force = if self.contact {
            let key = format!("CFN@{SLAVE}");
            let h = f.history.iter().find(|(k, _)| *k == key);
            h.map(|h| h.1)
                .ok_or_else(|| format!("no {key} in the contact history"))?
        } else {
            -self.top.iter().map(|&n| f.reaction(n)[2]).sum::<f64>()
        };
        self.curve.strain.push(-u3 / self.height);
        self.curve.stress_kpa.push(force / self.area * 1e3);
        self.curve.step.push(f.step);
        Ok(())
    }
}

impl VirtualTest {
    /// The model for `card` (μᵢ converted from kPa to MPa, density to tonne/mm³).
    pub fn model_for(&self, card: &FoamCard) -> Model {
        self.model(
            card.params.to_law(1e-3),
            card.density_kg_m3.map(|r| r * 1e-12),
        )
    }

    /// Solves the test with seatlab's FE solver.
    pub fn run(
        &self,
        card: &FoamCard,
        params: &SolverParams,
    ) -> Result<(TestCurve, SolveInfo), FoamError> {
        card.params.law()?;
        let m = self.model_for(card);
        let contact = matches!(self.plates, Plates::Frictional { .. });
        let set = if contact { PLATE_REF } else { TOP };
        let mut obs = Collect {
            top: &m.node_sets[set],
            contact,
            area: self.specimen.area(),
            height: self.specimen.height,
            curve: TestCurve::default(),
        };
        let pairs =
            seatlab_contact::build_pairs(&m).map_err(|e| FoamError::Solve(e.to_string()))?;
        let contribs: Vec<Box<dyn seatlab_fem::Contribution>> = pairs
            .into_iter()
            .map(|p| Box::new(p.pair) as Box<dyn seatlab_fem::Contribution>)
            .collect();
        let info = seatlab_fem::solve_with(&m, contribs, params, &mut obs)
            .map_err(|e| FoamError::Solve(e.to_string()))?;
        let mut curve = obs.curve;
        // the undeformed state starts each branch of the plot
        curve.strain.insert(0, 0.0);
        curve.stress_kpa.insert(0, 0.0);
        curve.step.insert(0, 0);
        Ok((curve, info))
    }

    /// The deck as `.inp` text (seatlab-io writer), for ccx or Abaqus. The writer does not write
    /// contact, so the deck is always the bonded-plate variant (its header says so).
    pub fn deck(&self, card: &FoamCard) -> Result<String, FoamError> {
        let bonded = VirtualTest {
            plates: Plates::Bonded,
            ..*self
        };
        let mut text = seatlab_io::write_inp(&bonded.model_for(card))
            .map_err(|e| FoamError::Solve(e.to_string()))?;
        text.insert_str(
            0,
            &format!(
                "** {}\n** material: {}\n",
                bonded.plates.describe(),
                card.source.replace('\n', " ")
            ),
        );
        Ok(text)
    }
}

/// Reads the curve from a ccx `.dat` of the deck ([`VirtualTest::deck`]): `*NODE PRINT` of U and
/// RF on TOP per increment; total time ≤ 1 is the compress step, > 1 the return step.
pub fn read_ccx_dat(path: &Path, vt: &VirtualTest) -> Result<TestCurve, FoamError> {
    let text = std::fs::read_to_string(path).map_err(|source| FoamError::Io {
        file: path.to_path_buf(),
        source,
    })?;
    let blocks =
        seatlab_io::ccx::parse_dat(&text, path).map_err(|e| FoamError::Solve(e.to_string()))?;
    let t = seatlab_io::ccx::dat_table(&blocks);
    let col = |c: &str| {
        t.column(c).ok_or_else(|| FoamError::Data {
            file: path.to_path_buf(),
            msg: format!("no {c} column: the .dat lacks *NODE PRINT of U and RF on TOP"),
        })
    };
    let (time, u3, rf3) = (col("time")?, col("U3@TOP")?, col("RF3@TOP")?);
    let mut c = TestCurve {
        strain: vec![0.0],
        stress_kpa: vec![0.0],
        step: vec![0],
    };
    for i in 0..time.len() {
        c.strain.push(-u3[i] / vt.specimen.height);
        c.stress_kpa.push(-rf3[i] / vt.specimen.area() * 1e3);
        c.step.push(usize::from(time[i] > 1.0 + 1e-9));
    }
    Ok(c)
}
