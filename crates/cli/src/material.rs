//! `seatlab material deck.inp [-o DIR]`: evaluates the hyperelastic materials of a deck as Abaqus
//! does for a hyperelastic material: initial moduli, the first Drucker-unstable nominal strain of
//! the uniaxial, equibiaxial, planar and volumetric tests (tension up to ε = 10, compression
//! down to ε = −0.9) and, with `-o`, `DIR/<MATERIAL>.csv` with the nominal stress–strain curves
//! (columns `nominal_strain,uniaxial,equibiaxial,planar,volumetric`, stresses in deck units).

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::{Context, bail};
use seatlab_materials::evaluation::{Evaluation, curves};
use seatlab_materials::{Hyperelastic, Law};

#[derive(clap::Args)]
pub struct MaterialArgs {
    /// The Abaqus-style deck (.inp) whose *MATERIAL definitions are evaluated.
    pub deck: PathBuf,
    /// Evaluate only this material (case-insensitive).
    #[arg(long)]
    pub material: Option<String>,
    /// Write DIR/<MATERIAL>.csv with the nominal stress–strain curves (created if missing).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Curve points, evenly spaced over nominal strain −0.9..1.0.
    #[arg(long, default_value_t = 191)]
    pub points: usize,
    /// Samples per side of the stability check (resolution 10/steps in tension, 0.9/steps in
    /// compression).
    #[arg(long, default_value_t = 1000)]
    pub steps: usize,
}

pub fn run(a: MaterialArgs) -> anyhow::Result<()> {
    if a.points < 2 || a.steps == 0 {
        bail!("--points must be at least 2 and --steps at least 1");
    }
    let model = seatlab_io::read_inp(&a.deck).with_context(|| format!("reading {:?}", a.deck))?;
    let wanted = a.material.as_ref().map(|m| m.to_ascii_uppercase());
    let mut mats: Vec<_> = model
        .materials
        .values()
        .filter(|m| {
            wanted
                .as_ref()
                .is_none_or(|w| &m.name.to_ascii_uppercase() == w)
        })
        .collect();
    mats.sort_by(|x, y| x.name.cmp(&y.name));
    if mats.is_empty() {
        bail!(
            "{:?}: no material {}",
            a.deck,
            wanted.map_or("defined".into(), |w| format!("named {w}"))
        );
    }
    if let Some(dir) = &a.output {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {dir:?}"))?;
    }
    for m in mats {
        let Some(law) = &m.law else {
            println!("material {}: no elastic law, skipped", m.name);
            continue;
        };
        let law = Law::from_model(law, true).with_context(|| format!("material {}", m.name))?;
        let ev = Evaluation::of(&law, a.steps).with_context(|| format!("material {}", m.name))?;
        print!("{}", report(&m.name, &law, &ev));
        if let Some(dir) = &a.output {
            let strains: Vec<f64> = (0..a.points)
                .map(|k| -0.9 + 1.9 * k as f64 / (a.points - 1) as f64)
                .collect();
            let rows =
                curves(&law, &strains).with_context(|| format!("material {} curves", m.name))?;
            let mut csv = String::from("nominal_strain,uniaxial,equibiaxial,planar,volumetric\n");
            for (e, r) in strains.iter().zip(rows) {
                writeln!(csv, "{e},{},{},{},{}", r[0], r[1], r[2], r[3])?;
            }
            let path = dir.join(format!("{}.csv", m.name));
            std::fs::write(&path, csv).with_context(|| format!("writing {path:?}"))?;
            println!("  curves: {}", path.display());
        }
    }
    Ok(())
}

fn report(name: &str, law: &Law, ev: &Evaluation) -> String {
    let kind = match law {
        Law::LinearElastic(_) => "linear elastic",
        Law::StVenantKirchhoff(_) => "St Venant-Kirchhoff (*ELASTIC under NLGEOM)",
        Law::NeoHooke(_) => "Neo-Hooke",
        Law::Ogden(_) => "Ogden",
        Law::Hyperfoam(_) => "hyperfoam",
    };
    let m = law.initial_moduli();
    let mut s = format!("material {name}: {kind}\n");
    let _ = writeln!(
        s,
        "  initial moduli: shear {:.6e}, bulk {:.6e}, Young {:.6e}, Poisson {:.6}",
        m.shear,
        m.bulk,
        m.young(),
        m.poisson()
    );
    let _ = writeln!(
        s,
        "  Drucker stability (first unstable nominal strain; checked {} .. {}):",
        Evaluation::COMPRESSION,
        Evaluation::TENSION
    );
    let show = |x: Option<f64>| x.map_or("stable".to_string(), |e| format!("{e:.4}"));
    for l in &ev.limits {
        let mode = format!("{:?}", l.mode).to_ascii_lowercase();
        let _ = writeln!(
            s,
            "    {mode:<12} tension {:>8}   compression {:>8}",
            show(l.tension),
            show(l.compression)
        );
    }
    s
}
