//! Pressure units of pressure-mat exports and their exact conversion to kPa.
//!
//! Every map inside seatlab-comfort holds kPa; readers convert once, on the way in.
//! The factors follow from the SI definitions, with no rounding beyond f64:
//! - g/cm² (gram-force): 1 gf = 9.80665 mN (standard gravity, CGPM 1901), 1 cm² = 1e-4 m²
//!   → 98.0665 Pa.
//! - N/cm²: 1 N / 1e-4 m² = 10 kPa.
//! - mmHg (conventional millimetre of mercury): ρ_Hg = 13 595.1 kg/m³ × g_n × 1 mm
//!   = 133.322 387 415 Pa (ISO 80000-4 / BIPM).
//! - psi: 1 lbf / in² = 0.453 592 37 kg × 9.806 65 m/s² / (0.0254 m)² = 6 894.757 293 168 … Pa
//!   (international pound and inch, 1959).

use std::fmt;
use std::str::FromStr;

/// A unit of pressure found in mat exports.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum PressureUnit {
    /// Kilopascal.
    KPa,
    /// Gram-force per square centimetre (the thesis' "gr/cm²").
    GPerCm2,
    /// Newton per square centimetre (XSENSOR's default).
    NPerCm2,
    /// Conventional millimetre of mercury (Tekscan's clinical default).
    MmHg,
    /// Pound-force per square inch.
    Psi,
}

/// Standard acceleration of gravity g_n in m/s² (CGPM 1901, exact).
pub const STANDARD_GRAVITY: f64 = 9.806_65;

impl PressureUnit {
    /// All units, for listings and error messages.
    pub const ALL: [PressureUnit; 5] = [
        PressureUnit::KPa,
        PressureUnit::GPerCm2,
        PressureUnit::NPerCm2,
        PressureUnit::MmHg,
        PressureUnit::Psi,
    ];

    /// How many kPa one of this unit is (exact by definition, see the module doc).
    pub fn kpa_per_unit(self) -> f64 {
        match self {
            PressureUnit::KPa => 1.0,
            // 1e-3 kg · g_n / 1e-4 m² = 98.0665 Pa
            PressureUnit::GPerCm2 => 0.098_066_5,
            PressureUnit::NPerCm2 => 10.0,
            // 13 595.1 kg/m³ · g_n · 1e-3 m = 133.322 387 415 Pa
            PressureUnit::MmHg => 0.133_322_387_415,
            // 0.453 592 37 kg · g_n / 0.0254² m² = 6 894.757 293 168 361 Pa
            PressureUnit::Psi => 6.894_757_293_168_361,
        }
    }

    /// Converts a value in this unit to kPa.
    pub fn to_kpa(self, value: f64) -> f64 {
        value * self.kpa_per_unit()
    }

    /// Converts a value in kPa to this unit.
    pub fn from_kpa(self, kpa: f64) -> f64 {
        kpa / self.kpa_per_unit()
    }

    /// The unit's canonical label, as written in outputs.
    pub fn label(self) -> &'static str {
        match self {
            PressureUnit::KPa => "kPa",
            PressureUnit::GPerCm2 => "g/cm2",
            PressureUnit::NPerCm2 => "N/cm2",
            PressureUnit::MmHg => "mmHg",
            PressureUnit::Psi => "psi",
        }
    }
}

impl fmt::Display for PressureUnit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.label())
    }
}

/// The unit label was not one of the supported units.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("unknown pressure unit '{0}' (expected one of kPa, g/cm2, N/cm2, mmHg, psi)")]
pub struct UnknownUnit(pub String);

impl FromStr for PressureUnit {
    type Err = UnknownUnit;

    /// Parses the spellings found in exports: case-insensitive, with `cm2`, `cm^2`, `cm²`,
    /// `gr`/`gf`/`g`, `N/cm2`, `mm Hg`, `lbf/in2`, surrounding quotes and brackets ignored.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t: String = s
            .trim()
            .trim_matches(|c| matches!(c, '"' | '\'' | '(' | ')' | '[' | ']'))
            .chars()
            .filter(|c| !c.is_whitespace())
            .collect::<String>()
            .to_ascii_lowercase()
            .replace("cm^2", "cm2")
            .replace("cm²", "cm2")
            .replace("in^2", "in2")
            .replace("in²", "in2");
        match t.as_str() {
            "kpa" => Ok(PressureUnit::KPa),
            "g/cm2" | "gr/cm2" | "gf/cm2" | "gram/cm2" => Ok(PressureUnit::GPerCm2),
            "n/cm2" => Ok(PressureUnit::NPerCm2),
            "mmhg" | "torr" => Ok(PressureUnit::MmHg),
            "psi" | "lbf/in2" | "lb/in2" => Ok(PressureUnit::Psi),
            _ => Err(UnknownUnit(s.trim().to_string())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The coded factors against the SI definitions, recomputed here from the base constants
    /// (standard gravity, mercury density, international pound and inch), to the last bit
    /// f64 allows; and against NIST SP 811 Appendix B.8's rounded table values.
    #[test]
    fn factors_follow_from_definitions() {
        let rel = |a: f64, b: f64| ((a - b) / b).abs();
        let g_per_cm2 = 1e-3 * STANDARD_GRAVITY / 1e-4 / 1e3;
        let mmhg = 13_595.1 * STANDARD_GRAVITY * 1e-3 / 1e3;
        let psi = 0.453_592_37 * STANDARD_GRAVITY / (0.0254 * 0.0254) / 1e3;
        let n_per_cm2 = 1.0 / 1e-4 / 1e3;
        assert!(rel(PressureUnit::GPerCm2.kpa_per_unit(), g_per_cm2) < 2.0 * f64::EPSILON);
        assert!(rel(PressureUnit::MmHg.kpa_per_unit(), mmhg) < 2.0 * f64::EPSILON);
        assert!(rel(PressureUnit::Psi.kpa_per_unit(), psi) < 2.0 * f64::EPSILON);
        assert!(rel(PressureUnit::NPerCm2.kpa_per_unit(), n_per_cm2) < 2.0 * f64::EPSILON);
        // NIST SP 811 B.8 (rounded to 7 digits): mmHg 1.333 224 E+02 Pa, psi 6.894 757 E+03 Pa.
        assert!(rel(PressureUnit::MmHg.kpa_per_unit(), 0.133_322_4) < 1e-6);
        assert!(rel(PressureUnit::Psi.kpa_per_unit(), 6.894_757) < 1e-6);
    }

    #[test]
    fn round_trip_is_exact_to_rounding() {
        for u in PressureUnit::ALL {
            for v in [0.0, 0.07, 1.0, 2.7, 123.456] {
                let back = u.from_kpa(u.to_kpa(v));
                assert!(
                    (back - v).abs() <= 4.0 * f64::EPSILON * v.abs(),
                    "{u}: {v} -> {back}"
                );
            }
        }
    }

    #[test]
    fn parses_export_spellings() {
        let cases = [
            ("N/cm2", PressureUnit::NPerCm2),
            ("n/CM^2", PressureUnit::NPerCm2),
            ("(N/cm²)", PressureUnit::NPerCm2),
            ("gr/cm2", PressureUnit::GPerCm2),
            ("mm Hg", PressureUnit::MmHg),
            ("MMHG", PressureUnit::MmHg),
            ("PSI", PressureUnit::Psi),
            ("kPa", PressureUnit::KPa),
        ];
        for (s, u) in cases {
            assert_eq!(s.parse::<PressureUnit>(), Ok(u), "{s}");
        }
        assert!("bar".parse::<PressureUnit>().is_err());
    }
}
