//! `*MATERIAL` and its properties (`*ELASTIC`, `*HYPERELASTIC`, `*HYPERFOAM`, `*DENSITY`),
//! and `*SOLID SECTION`. Constants follow the Abaqus data-line order (Abaqus Keywords
//! Reference: `*HYPERELASTIC` OGDEN: μ₁, α₁, …, μₙ, αₙ, D₁, …, Dₙ; `*HYPERFOAM`: μ₁, α₁, …,
//! μₙ, αₙ, ν₁, …, νₙ), possibly spread over several lines of up to 8 values.

use seatlab_model::{Material, MaterialLaw, OgdenTerm, SolidSection};

use crate::inp::InpError;
use crate::inp::builder::Builder;
use crate::inp::card::{Card, parse_real};

/// Keywords that add a property to the last `*MATERIAL`.
pub const PROPERTIES: &[&str] = &["ELASTIC", "HYPERELASTIC", "HYPERFOAM", "DENSITY"];

/// `*MATERIAL, NAME=name`.
pub fn material(b: &mut Builder, card: &Card) -> Result<(), InpError> {
    card.allow_params(&["NAME"])?;
    card.no_data()?;
    let name = card.required_name("NAME")?;
    if b.model.materials.contains_key(&name) {
        return Err(card.err(format!("material '{name}' is defined twice")));
    }
    b.model.materials.insert(
        name.clone(),
        Material {
            name: name.clone(),
            law: None,
            density: None,
        },
    );
    b.material = Some(name);
    Ok(())
}

/// The material the property card belongs to.
fn current<'a>(b: &'a mut Builder, card: &Card) -> Result<&'a mut Material, InpError> {
    let name = b
        .material
        .clone()
        .ok_or_else(|| card.err("material property outside a *MATERIAL definition"))?;
    Ok(b.model
        .materials
        .get_mut(&name)
        .expect("current material exists"))
}

/// Sets the law, refusing a second one on the same material.
fn set_law(b: &mut Builder, card: &Card, law: MaterialLaw) -> Result<(), InpError> {
    let m = current(b, card)?;
    if m.law.is_some() {
        return Err(card.err(format!(
            "material '{}' already has a constitutive law",
            m.name
        )));
    }
    m.law = Some(law);
    Ok(())
}

/// Exactly `n` numbers from the card's data lines (blank trailing fields of a line are skipped).
fn constants(card: &Card, n: usize, what: &str) -> Result<Vec<f64>, InpError> {
    let mut out = Vec::with_capacity(n);
    for line in &card.data {
        for i in 0..line.count() {
            let f = line.field(i);
            let v = parse_real(f).ok_or_else(|| {
                card.err_at(
                    line,
                    format!("field {}: expected a number, found '{f}'", i + 1),
                )
            })?;
            out.push(v);
        }
    }
    if out.len() != n {
        return Err(card.err(format!(
            "expected {n} constants ({what}), found {}",
            out.len()
        )));
    }
    Ok(out)
}

/// `*ELASTIC[, TYPE=ISOTROPIC]`: `E, ν`.
pub fn elastic(b: &mut Builder, card: &Card) -> Result<(), InpError> {
    card.allow_params(&["TYPE"])?;
    if let Some(t) = card.name("TYPE")?
        && t != "ISOTROPIC"
    {
        return Err(card.err(format!("TYPE={t}: only ISOTROPIC is supported")));
    }
    let c = constants(card, 2, "E, nu")?;
    if c[0] <= 0.0 || !(-1.0..0.5).contains(&c[1]) {
        return Err(card.err(format!(
            "E = {}, nu = {}: expected E > 0 and -1 <= nu < 0.5",
            c[0], c[1]
        )));
    }
    set_law(b, card, MaterialLaw::LinearElastic { e: c[0], nu: c[1] })
}

/// The order `N=` (1..=6, default 1).
fn order(card: &Card) -> Result<usize, InpError> {
    let n = card.usize_param("N")?.unwrap_or(1);
    if !(1..=6).contains(&n) {
        return Err(card.err(format!("N={n}: expected 1..6")));
    }
    Ok(n)
}

fn terms(c: &[f64]) -> Vec<OgdenTerm> {
    c.chunks(2)
        .map(|p| OgdenTerm {
            mu: p[0],
            alpha: p[1],
        })
        .collect()
}

/// `*HYPERELASTIC, NEO HOOKE` (`C10, D1`) or `*HYPERELASTIC, OGDEN, N=n`
/// (`μ₁, α₁, …, μₙ, αₙ, D₁, …, Dₙ`).
pub fn hyperelastic(b: &mut Builder, card: &Card) -> Result<(), InpError> {
    card.allow_params(&["NEO HOOKE", "OGDEN", "N"])?;
    let law = match (card.has("NEO HOOKE"), card.has("OGDEN")) {
        (true, false) => {
            if card.has("N") {
                return Err(card.err("N= is not used with NEO HOOKE"));
            }
            let c = constants(card, 2, "C10, D1")?;
            MaterialLaw::NeoHooke {
                c10: c[0],
                d1: c[1],
            }
        }
        (false, true) => {
            let n = order(card)?;
            let c = constants(card, 3 * n, "mu_i, alpha_i for each term, then D_i")?;
            MaterialLaw::Ogden {
                terms: terms(&c[..2 * n]),
                d: c[2 * n..].to_vec(),
            }
        }
        _ => {
            return Err(card.err(
                "expected exactly one of NEO HOOKE or OGDEN (other hyperelastic forms are not supported)",
            ));
        }
    };
    let d_neg = match &law {
        MaterialLaw::NeoHooke { d1, .. } => *d1 < 0.0,
        MaterialLaw::Ogden { d, .. } => d.iter().any(|&x| x < 0.0),
        _ => false,
    };
    if d_neg {
        return Err(card.err("the compressibility constants D must be >= 0"));
    }
    set_law(b, card, law)
}

/// `*HYPERFOAM[, N=n][, POISSON=ν]`: `μ₁, α₁, …, μₙ, αₙ, ν₁, …, νₙ`, or only the μ, α pairs
/// when `POISSON=` gives one ν for all terms.
pub fn hyperfoam(b: &mut Builder, card: &Card) -> Result<(), InpError> {
    card.allow_params(&["N", "POISSON"])?;
    let n = order(card)?;
    let poisson = match card.value("POISSON")? {
        None => None,
        Some(v) => {
            Some(parse_real(v).ok_or_else(|| card.err(format!("POISSON={v}: expected a number")))?)
        }
    };
    let (t, nu) = match poisson {
        Some(nu) => (
            constants(card, 2 * n, "mu_i, alpha_i for each term")?,
            vec![nu; n],
        ),
        None => {
            let c = constants(card, 3 * n, "mu_i, alpha_i for each term, then nu_i")?;
            (c[..2 * n].to_vec(), c[2 * n..].to_vec())
        }
    };
    if let Some(bad) = nu.iter().find(|v| !(-1.0..0.5).contains(*v)) {
        return Err(card.err(format!("nu = {bad}: expected -1 <= nu < 0.5")));
    }
    if t.chunks(2).any(|p| p[1] == 0.0) {
        return Err(card.err("alpha_i = 0 is not allowed"));
    }
    set_law(
        b,
        card,
        MaterialLaw::Hyperfoam {
            terms: terms(&t),
            nu,
        },
    )
}

/// `*DENSITY`: `ρ` (mass per volume, in the deck's units, e.g. tonne/mm³).
pub fn density(b: &mut Builder, card: &Card) -> Result<(), InpError> {
    card.allow_params(&[])?;
    let c = constants(card, 1, "density")?;
    if c[0] <= 0.0 {
        return Err(card.err(format!("density {}: expected > 0", c[0])));
    }
    let m = current(b, card)?;
    if m.density.is_some() {
        return Err(card.err(format!("material '{}' already has a density", m.name)));
    }
    m.density = Some(c[0]);
    Ok(())
}

/// `*SOLID SECTION, ELSET=name, MATERIAL=name`; an optional data line (thickness, unused
/// for 3-D solids) may be blank or hold one number.
pub fn solid_section(b: &mut Builder, card: &Card) -> Result<(), InpError> {
    card.allow_params(&["ELSET", "MATERIAL"])?;
    let elset = card.required_name("ELSET")?;
    let material = card.required_name("MATERIAL")?;
    if !b.model.elem_sets.contains_key(&elset) {
        return Err(card.err(format!("element set '{elset}' is not defined")));
    }
    if card.data.len() > 1 {
        return Err(card.err_at(&card.data[1], "expected at most one data line"));
    }
    if let Some(l) = card.data.first() {
        l.at_most(card, 1)?;
        l.opt_real(card, 0, "a thickness")?;
    }
    b.refer(card, "material", &material);
    b.model.sections.push(SolidSection { elset, material });
    Ok(())
}
