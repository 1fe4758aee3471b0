//! Reading a seat TOML file: parse errors and refused values carry the file, line and field.

use crate::SeatError;
use crate::spec::SeatSpec;

/// 1-based line of byte offset `pos` in `text`.
fn line_of(text: &str, pos: usize) -> usize {
    text[..pos.min(text.len())].matches('\n').count() + 1
}

/// Dotted name of the field set on 1-based line `line` (its table header plus key), if any.
fn field_at(text: &str, line: usize) -> Option<String> {
    let mut current = String::new();
    for (n, raw) in text.lines().enumerate().take(line) {
        let l = raw.split('#').next().unwrap_or("").trim();
        if let Some(h) = l.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            current = h.trim().to_string();
        } else if n + 1 == line {
            let k: String = l
                .split_once('=')?
                .0
                .chars()
                .filter(|c| !c.is_whitespace())
                .collect();
            return Some(if current.is_empty() {
                k
            } else {
                format!("{current}.{k}")
            });
        }
    }
    None
}

/// Line on which the dotted field `path` (e.g. `cushion.bolster_angle`) is set: under its `[table]`
/// header, or as a dotted key. `None` if the file does not set it (it has its default).
pub fn field_line(text: &str, path: &str) -> Option<usize> {
    let mut current = String::new();
    for (n, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if let Some(h) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            current = h.trim().to_string();
            continue;
        }
        let Some((k, _)) = line.split_once('=') else {
            continue;
        };
        let k: String = k.chars().filter(|c| !c.is_whitespace()).collect();
        let full = if current.is_empty() {
            k
        } else {
            format!("{current}.{k}")
        };
        if full == path {
            return Some(n + 1);
        }
    }
    None
}

/// Parses a seat from TOML text; `file` names it in errors. Values are checked against their limits
/// ([`crate::limits::check`]); a refused value is reported at the line that sets it.
pub fn parse(text: &str, file: &str) -> Result<SeatSpec, SeatError> {
    let spec: SeatSpec = toml::from_str(text).map_err(|e| {
        let line = e.span().map_or(1, |s| line_of(text, s.start));
        let message = match field_at(text, line) {
            Some(f) => format!("field {f}: {}", e.message().trim()),
            None => e.message().trim().to_string(),
        };
        SeatError::Toml {
            file: file.to_string(),
            line,
            message,
        }
    })?;
    crate::limits::check(&spec).map_err(|e| locate(e, text, file))?;
    Ok(spec)
}

/// Reads and parses a seat TOML file.
pub fn read(path: &std::path::Path) -> Result<SeatSpec, SeatError> {
    let text = std::fs::read_to_string(path).map_err(|source| SeatError::Io {
        path: path.display().to_string(),
        source,
    })?;
    parse(&text, &path.display().to_string())
}

/// Attaches the file and line of the offending field to a limit error.
pub fn locate(e: SeatError, text: &str, file: &str) -> SeatError {
    let line = match &e {
        SeatError::Limit { field, .. } => field_line(text, field),
        _ => None,
    };
    match line {
        Some(line) => SeatError::At {
            file: file.to_string(),
            line,
            inner: Box::new(e),
        },
        None => e,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_field_and_wrong_type_name_the_field_and_line() {
        let text = "[cushion]\nlength = 450\nbolster_angel = 30\n";
        let e = parse(text, "s.toml").unwrap_err().to_string();
        assert!(e.starts_with("s.toml:3:"), "{e}");
        assert!(e.contains("bolster_angel"), "{e}");
        let text = "[backrest]\n\nrecline = \"steep\"\n";
        let e = parse(text, "s.toml").unwrap_err().to_string();
        assert!(e.starts_with("s.toml:3:"), "{e}");
        assert!(e.contains("field backrest.recline: invalid type"), "{e}");
    }

    #[test]
    fn refused_value_names_field_line_and_limit() {
        let text = "# my seat\n[cushion]\nlength = 450\nbolster_angle = 12\n";
        let e = parse(text, "s.toml").unwrap_err().to_string();
        assert!(e.starts_with("s.toml:4: cushion.bolster_angle = 12"), "{e}");
        assert!(e.contains("limit: "), "{e}");
        let text = "backrest.lumbar_profile = -60\n";
        let e = parse(text, "b.toml").unwrap_err().to_string();
        assert!(
            e.starts_with("b.toml:1: backrest.lumbar_profile = -60"),
            "{e}"
        );
    }
}
