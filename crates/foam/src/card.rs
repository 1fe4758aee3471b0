//! Material cards: Abaqus/CalculiX `*HYPERFOAM` text and the seatlab TOML card.
//!
//! `.inp` data lines follow the Abaqus keyword manual (and ccx `rubber.f`): μ₁, α₁, μ₂, α₂, …,
//! ν₁, ν₂, … with at most 8 values per line (N = 3: μ₁ α₁ μ₂ α₂ μ₃ α₃ ν₁ ν₂ / ν₃). Cards are
//! written in the model units mm, N, MPa, tonne/mm³ (1 kPa = 1e-3 MPa, 1 kg/m³ = 1e-12 t/mm³).
//!
//! The TOML card states its unit:
//!
//! ```toml
//! name = "ID07"
//! law = "hyperfoam"
//! stress_unit = "MPa"
//! mu = [0.012, 0.0009]
//! alpha = [8.0, 2.0]
//! nu = [0.0, 0.0]
//! density = 5.0e-11          # tonne/mm³, optional
//! source = "where the numbers come from"
//! ```

use std::fmt::Write as _;
use std::path::Path;

use crate::FoamError;
use crate::params::FoamParams;

/// A named foam card: parameters in kPa internally, density in kg/m³.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FoamCard {
    pub name: String,
    pub params: FoamParams,
    pub density_kg_m3: Option<f64>,
    /// Where the numbers come from.
    pub source: String,
}

#[derive(serde::Serialize, serde::Deserialize)]
struct TomlCard {
    name: String,
    law: String,
    stress_unit: String,
    mu: Vec<f64>,
    alpha: Vec<f64>,
    nu: Vec<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    density: Option<f64>,
    #[serde(default)]
    source: String,
}

fn kpa_per(unit: &str) -> Option<f64> {
    match unit.to_ascii_lowercase().as_str() {
        "pa" => Some(1e-3),
        "kpa" => Some(1.0),
        "mpa" | "n/mm2" => Some(1e3),
        _ => None,
    }
}

impl FoamCard {
    /// `*MATERIAL` + `*HYPERFOAM` (+ `*DENSITY`) in mm, N, MPa, tonne/mm³.
    pub fn to_inp(&self) -> String {
        let p = &self.params;
        let mut o = String::new();
        let _ = writeln!(
            o,
            "** seatlab foam card {}: {}",
            self.name,
            self.source.replace('\n', " ")
        );
        let _ = writeln!(o, "** units mm, N, MPa, tonne/mm3");
        let _ = writeln!(o, "*MATERIAL, NAME={}", self.name.to_ascii_uppercase());
        let _ = writeln!(o, "*HYPERFOAM, N={}", p.order());
        let mut vals: Vec<f64> =
            p.mu.iter()
                .zip(&p.alpha)
                .flat_map(|(m, a)| [m * 1e-3, *a])
                .collect();
        vals.extend(&p.nu);
        for chunk in vals.chunks(8) {
            let line: Vec<String> = chunk.iter().map(|v| format!("{v:.8e}")).collect();
            let _ = writeln!(o, "{}", line.join(", "));
        }
        if let Some(rho) = self.density_kg_m3 {
            let _ = writeln!(o, "*DENSITY\n{:.6e}", rho * 1e-12);
        }
        o
    }

    /// The seatlab TOML card (stress unit MPa, density tonne/mm³).
    pub fn to_toml(&self) -> String {
        let t = TomlCard {
            name: self.name.clone(),
            law: "hyperfoam".into(),
            stress_unit: "MPa".into(),
            mu: self.params.mu.iter().map(|m| m * 1e-3).collect(),
            alpha: self.params.alpha.clone(),
            nu: self.params.nu.clone(),
            density: self.density_kg_m3.map(|r| r * 1e-12),
            source: self.source.clone(),
        };
        toml::to_string(&t).unwrap_or_default()
    }

    /// Reads a seatlab TOML card; errors name the file (and line for TOML syntax errors).
    pub fn from_toml(text: &str, file: &Path) -> Result<FoamCard, FoamError> {
        let bad = |line: usize, msg: String| FoamError::Input {
            file: file.to_path_buf(),
            line,
            msg,
        };
        let t: TomlCard = toml::from_str(text).map_err(|e| {
            let line = e.span().map_or(1, |s| {
                text[..s.start.min(text.len())].lines().count().max(1)
            });
            bad(line, e.message().to_string())
        })?;
        if !t.law.eq_ignore_ascii_case("hyperfoam") {
            return Err(bad(
                1,
                format!("law = '{}': only \"hyperfoam\" cards are foam cards", t.law),
            ));
        }
        let f = kpa_per(&t.stress_unit).ok_or_else(|| {
            bad(
                1,
                format!("stress_unit = '{}': expected Pa, kPa or MPa", t.stress_unit),
            )
        })?;
        let params = FoamParams {
            mu: t.mu.iter().map(|m| m * f).collect(),
            alpha: t.alpha,
            nu: t.nu,
        };
        params.law().map_err(|e| bad(1, e.to_string()))?;
        Ok(FoamCard {
            name: t.name,
            params,
            density_kg_m3: t.density.map(|r| r * 1e12),
            source: t.source,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn card(n: usize) -> FoamCard {
        FoamCard {
            name: "t".into(),
            params: FoamParams {
                mu: vec![12.0, 1.5, 0.3][..n].to_vec(),
                alpha: vec![8.0, 2.0, 20.0][..n].to_vec(),
                nu: vec![0.1; n],
            },
            density_kg_m3: Some(50.0),
            source: "test".into(),
        }
    }

    #[test]
    fn inp_lines_in_abaqus_order() {
        let s = card(3).to_inp();
        let lines: Vec<&str> = s.lines().collect();
        assert_eq!(lines[3], "*HYPERFOAM, N=3");
        let first: Vec<f64> = lines[4]
            .split(',')
            .map(|v| v.trim().parse().unwrap())
            .collect();
        assert_eq!(first, vec![0.012, 8.0, 0.0015, 2.0, 0.0003, 20.0, 0.1, 0.1]);
        assert_eq!(lines[5].trim().parse::<f64>().unwrap(), 0.1);
        assert_eq!(lines[7].parse::<f64>().unwrap(), 5e-11);
    }

    #[test]
    fn toml_round_trip_and_errors() {
        let c = card(2);
        let back = FoamCard::from_toml(&c.to_toml(), Path::new("c.toml")).unwrap();
        assert_eq!(back.params.alpha, c.params.alpha);
        for (a, b) in back.params.mu.iter().zip(&c.params.mu) {
            assert!((a - b).abs() < 1e-12 * b);
        }
        let e = FoamCard::from_toml(
            "name = 'x'\nlaw = 'hyperfoam'\nstress_unit = 'psi'\nmu=[1.0]\nalpha=[2.0]\nnu=[0.0]\n",
            Path::new("c.toml"),
        );
        assert!(e.unwrap_err().to_string().contains("psi"));
        let e = FoamCard::from_toml(
            "name = 'x'\nlaw = 'hyperfoam'\nmu = [1.0\n",
            Path::new("c.toml"),
        )
        .unwrap_err();
        assert!(matches!(e, FoamError::Input { .. }), "{e}");
    }
}
