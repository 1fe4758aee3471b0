//! Cards: one keyword line with its parameters and the data lines that follow it, each
//! with the file and line it came from, plus the typed accessors that every keyword
//! handler uses to read parameters and fields with precise error messages.

use std::path::Path;
use std::sync::Arc;

use super::InpError;

/// Where a line came from: file and 1-based line number.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Pos {
    pub file: Arc<Path>,
    pub line: usize,
}

/// `KEY` or `KEY=value` on a keyword line; `key` upper case, `value` trimmed as written.
#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    pub key: String,
    pub value: Option<String>,
}

/// One data line split at commas (fields trimmed; empty fields kept as "").
#[derive(Clone, Debug, PartialEq)]
pub struct DataLine {
    pub fields: Vec<String>,
    /// The line as written (trimmed), for free text such as `*HEADING`.
    pub raw: String,
    /// The line ended with a comma (an element connectivity line continues on the next one).
    pub continued: bool,
    pub pos: Pos,
}

/// A keyword (upper case, single spaces, without `*`), its parameters and data lines.
#[derive(Clone, Debug, PartialEq)]
pub struct Card {
    pub keyword: String,
    pub params: Vec<Param>,
    pub data: Vec<DataLine>,
    pub pos: Pos,
}

impl Card {
    /// An error at the keyword line.
    pub fn err(&self, msg: impl Into<String>) -> InpError {
        InpError::at(&self.pos, &self.keyword, msg)
    }

    /// An error at a data line of this card.
    pub fn err_at(&self, line: &DataLine, msg: impl Into<String>) -> InpError {
        InpError::at(&line.pos, &self.keyword, msg)
    }

    /// Fails on any parameter not in `allowed` (so that nothing is silently ignored).
    pub fn allow_params(&self, allowed: &[&str]) -> Result<(), InpError> {
        for p in &self.params {
            if !allowed.contains(&p.key.as_str()) {
                let list = if allowed.is_empty() {
                    "none".to_string()
                } else {
                    allowed.join(", ")
                };
                return Err(self.err(format!(
                    "unsupported parameter '{}' (supported: {list})",
                    p.key
                )));
            }
        }
        Ok(())
    }

    fn find(&self, key: &str) -> Option<&Param> {
        self.params.iter().find(|p| p.key == key)
    }

    /// Whether a parameter is present (with or without value).
    pub fn has(&self, key: &str) -> bool {
        self.find(key).is_some()
    }

    /// The value of `KEY=value`, if present; an error if the key is given without a value.
    pub fn value(&self, key: &str) -> Result<Option<&str>, InpError> {
        match self.find(key) {
            None => Ok(None),
            Some(Param { value: Some(v), .. }) if !v.is_empty() => Ok(Some(v)),
            Some(_) => Err(self.err(format!("parameter {key} needs a value ({key}=...)"))),
        }
    }

    /// The upper-case value of a name parameter (`NSET=`, `MATERIAL=`, …).
    pub fn name(&self, key: &str) -> Result<Option<String>, InpError> {
        Ok(self.value(key)?.map(|v| v.to_ascii_uppercase()))
    }

    /// A required name parameter.
    pub fn required_name(&self, key: &str) -> Result<String, InpError> {
        self.name(key)?
            .ok_or_else(|| self.err(format!("missing required parameter {key}=")))
    }

    /// A positive integer parameter (`N=`, `INC=`, `FREQUENCY=`).
    pub fn usize_param(&self, key: &str) -> Result<Option<usize>, InpError> {
        match self.value(key)? {
            None => Ok(None),
            Some(v) => v
                .parse::<usize>()
                .map(Some)
                .map_err(|_| self.err(format!("{key}={v}: expected a non-negative integer"))),
        }
    }

    /// A flag parameter that may be written `KEY`, `KEY=YES` or `KEY=NO`.
    pub fn yes_no(&self, key: &str) -> Result<bool, InpError> {
        match self.find(key) {
            None => Ok(false),
            Some(Param { value: None, .. }) => Ok(true),
            Some(Param { value: Some(v), .. }) => match v.to_ascii_uppercase().as_str() {
                "YES" | "ON" | "TRUE" => Ok(true),
                "NO" | "OFF" | "FALSE" => Ok(false),
                _ => Err(self.err(format!("{key}={v}: expected YES or NO"))),
            },
        }
    }

    /// Fails if the card has data lines (keywords that take none).
    pub fn no_data(&self) -> Result<(), InpError> {
        match self.data.first() {
            Some(l) => Err(self.err_at(l, "this keyword takes no data lines")),
            None => Ok(()),
        }
    }

    /// All fields of all data lines in order, each with its line (for free-format lists
    /// such as material constants, which Abaqus spreads over 8 values per line).
    pub fn all_fields(&self) -> impl Iterator<Item = (&str, &DataLine)> {
        self.data
            .iter()
            .flat_map(|l| l.fields.iter().map(move |f| (f.as_str(), l)))
    }
}

/// Parses a real number as Abaqus writes it (`1.`, `.5`, `1e3`, `1.5D3`); finite only.
pub fn parse_real(s: &str) -> Option<f64> {
    let t = s.trim();
    if t.is_empty()
        || t.chars()
            .any(|c| c.is_ascii_alphabetic() && !"eEdD".contains(c))
    {
        return None;
    }
    let v: f64 = t.replace(['d', 'D'], "e").parse().ok()?;
    v.is_finite().then_some(v)
}

/// Parses an integer label.
pub fn parse_int(s: &str) -> Option<i64> {
    s.trim().parse().ok()
}

impl DataLine {
    /// Field `i` (0-based) or "" if the line is shorter.
    pub fn field(&self, i: usize) -> &str {
        self.fields.get(i).map_or("", |s| s.as_str())
    }

    /// Number of fields up to the last non-empty one.
    pub fn count(&self) -> usize {
        self.fields
            .iter()
            .rposition(|f| !f.is_empty())
            .map_or(0, |i| i + 1)
    }

    /// A required real number in field `i`.
    pub fn real(&self, card: &Card, i: usize, what: &str) -> Result<f64, InpError> {
        let f = self.field(i);
        parse_real(f).ok_or_else(|| {
            card.err_at(
                self,
                format!("field {}: expected {what} (a number), found '{f}'", i + 1),
            )
        })
    }

    /// An optional real number in field `i` (`None` if the field is blank or missing).
    pub fn opt_real(&self, card: &Card, i: usize, what: &str) -> Result<Option<f64>, InpError> {
        if self.field(i).is_empty() {
            Ok(None)
        } else {
            self.real(card, i, what).map(Some)
        }
    }

    /// A required integer in field `i`.
    pub fn int(&self, card: &Card, i: usize, what: &str) -> Result<i64, InpError> {
        let f = self.field(i);
        parse_int(f).ok_or_else(|| {
            card.err_at(
                self,
                format!("field {}: expected {what} (an integer), found '{f}'", i + 1),
            )
        })
    }

    /// Fails if the line has more than `n` non-empty fields.
    pub fn at_most(&self, card: &Card, n: usize) -> Result<(), InpError> {
        if self.count() > n {
            return Err(card.err_at(
                self,
                format!("expected at most {n} fields, found {}", self.count()),
            ));
        }
        Ok(())
    }
}
