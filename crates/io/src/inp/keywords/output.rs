//! `*OUTPUT`, `*NODE PRINT`/`*NODE OUTPUT`, `*EL PRINT`/`*ELEMENT OUTPUT`: output requests.
//!
//! Node requests with a node set become history-CSV columns (`U1@SET`, `RF3@SET`, see
//! [`crate::history`]); requests without a set select field output (VTU frames).

use seatlab_model::{OutputKind, OutputRequest};

use crate::inp::InpError;
use crate::inp::builder::Builder;
use crate::inp::card::Card;

/// Node variables the writers produce: displacement and reaction force.
const NODE_VARS: &[&str] = &["U", "RF"];
/// Element variables the writers produce: stress and strain.
const ELEM_VARS: &[&str] = &["S", "E"];

/// `*OUTPUT, FIELD|HISTORY[, FREQUENCY=n]`: sets the frequency inherited by the
/// `*NODE OUTPUT`/`*ELEMENT OUTPUT` cards that follow it.
pub fn output(b: &mut Builder, card: &Card) -> Result<(), InpError> {
    card.allow_params(&["FIELD", "HISTORY", "FREQUENCY"])?;
    card.no_data()?;
    if card.has("FIELD") == card.has("HISTORY") {
        return Err(card.err("expected exactly one of FIELD or HISTORY"));
    }
    b.step_mut(card)?;
    b.output_frequency = Some(frequency(card)?.unwrap_or(1));
    Ok(())
}

fn frequency(card: &Card) -> Result<Option<usize>, InpError> {
    let f = card.usize_param("FREQUENCY")?;
    if f == Some(0) {
        return Err(card.err("FREQUENCY=0 (no output): remove the request instead"));
    }
    Ok(f)
}

/// Reads a request: the set parameter, frequency and the variables on the data lines (or
/// the preselected ones for `VARIABLE=PRESELECT|ALL`).
fn request(b: &mut Builder, card: &Card, kind: OutputKind) -> Result<(), InpError> {
    let (set_key, vars) = match kind {
        OutputKind::Node => ("NSET", NODE_VARS),
        OutputKind::Element => ("ELSET", ELEM_VARS),
    };
    let printing = card.keyword.ends_with("PRINT");
    let mut allowed = vec![set_key, "FREQUENCY"];
    allowed.push(if printing { "TOTALS" } else { "VARIABLE" });
    if printing && kind == OutputKind::Element {
        allowed.pop();
    }
    card.allow_params(&allowed)?;
    if let Some(t) = card.name("TOTALS")?
        && !["YES", "NO", "ONLY"].contains(&t.as_str())
    {
        return Err(card.err(format!("TOTALS={t}: expected YES, NO or ONLY")));
    }
    let set = card.name(set_key)?;
    if let Some(s) = &set {
        let known = match kind {
            OutputKind::Node => b.model.node_sets.contains_key(s),
            OutputKind::Element => b.model.elem_sets.contains_key(s),
        };
        if !known {
            return Err(card.err(format!("{set_key}={s}: the set is not defined")));
        }
    }
    let mut variables: Vec<String> = Vec::new();
    for (f, line) in card.all_fields() {
        if f.is_empty() {
            continue;
        }
        let v = f.to_ascii_uppercase();
        if !vars.contains(&v.as_str()) {
            return Err(card.err_at(
                line,
                format!(
                    "output variable '{v}' is not supported (supported: {})",
                    vars.join(", ")
                ),
            ));
        }
        if !variables.contains(&v) {
            variables.push(v);
        }
    }
    match card.name("VARIABLE")?.as_deref() {
        None => {}
        Some("PRESELECT" | "ALL") if variables.is_empty() => {
            variables = vars.iter().map(|s| s.to_string()).collect();
        }
        Some(v) => {
            return Err(card.err(format!(
                "VARIABLE={v}: expected PRESELECT or ALL without data lines"
            )));
        }
    }
    if variables.is_empty() {
        return Err(card.err(format!(
            "no output variables (expected a data line such as {})",
            vars.join(", ")
        )));
    }
    let frequency = match frequency(card)? {
        Some(f) => f,
        None if printing => 1,
        None => b.output_frequency.unwrap_or(1),
    };
    b.step_mut(card)?.outputs.push(OutputRequest {
        kind,
        set,
        variables,
        frequency,
    });
    Ok(())
}

/// `*NODE PRINT[, NSET=name][, FREQUENCY=n][, TOTALS=…]` or
/// `*NODE OUTPUT[, NSET=name][, FREQUENCY=n][, VARIABLE=PRESELECT]`: `U, RF`.
pub fn node_print(b: &mut Builder, card: &Card) -> Result<(), InpError> {
    request(b, card, OutputKind::Node)
}

/// `*EL PRINT[, ELSET=name][, FREQUENCY=n]` or `*ELEMENT OUTPUT[, …]`: `S, E`.
pub fn el_print(b: &mut Builder, card: &Card) -> Result<(), InpError> {
    request(b, card, OutputKind::Element)
}
