//! Lines and fields of a text export, as found in the wild: UTF-8 byte-order mark, CRLF,
//! comma / semicolon / tab / whitespace separators, double-quoted fields (with `""` escapes)
//! and decimal commas inside quoted fields (or in unquoted ones when the separator is not a
//! comma). Every field keeps its 1-based line and column so that errors can point at it.

use super::ReadError;

/// One field of a line: its text (quotes removed), whether it was quoted, its 1-based column.
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    /// The field's text, unquoted and trimmed.
    pub text: String,
    /// Whether the field was written in double quotes.
    pub quoted: bool,
    /// 1-based column (in characters) where the field starts.
    pub column: usize,
}

/// One non-empty line of the file with its 1-based number and its fields.
#[derive(Clone, Debug)]
pub struct Line {
    /// 1-based line number in the file.
    pub number: usize,
    /// The raw text, without line terminator or byte-order mark.
    pub raw: String,
    /// The separator this line uses (`None` = whitespace).
    pub sep: Option<char>,
    /// The fields, split by [`split_fields`].
    pub fields: Vec<Field>,
}

/// Splits a text into its non-blank lines (blank = only whitespace and separators).
pub fn lines(text: &str) -> Vec<Line> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut out = Vec::new();
    for (i, raw) in text.split('\n').enumerate() {
        let raw = raw.strip_suffix('\r').unwrap_or(raw);
        if raw
            .chars()
            .all(|c| c.is_whitespace() || matches!(c, ',' | ';'))
        {
            continue;
        }
        let sep = detect_separator(raw);
        out.push(Line {
            number: i + 1,
            raw: raw.to_string(),
            sep,
            fields: split_fields(raw, sep),
        });
    }
    out
}

/// The field separator of a line: the first of tab, semicolon, comma found outside quotes;
/// `None` (whitespace) if there is none.
pub fn detect_separator(raw: &str) -> Option<char> {
    let mut in_q = false;
    let (mut tab, mut semi, mut comma) = (false, false, false);
    for ch in raw.chars() {
        match ch {
            '"' => in_q = !in_q,
            '\t' if !in_q => tab = true,
            ';' if !in_q => semi = true,
            ',' if !in_q => comma = true,
            _ => {}
        }
    }
    if tab && !tab_fields_hold_spaces(raw) {
        Some('\t')
    } else if semi {
        Some(';')
    } else if comma {
        Some(',')
    } else {
        None
    }
}

/// Whether some tab-separated field holds inner whitespace outside quotes (then the line is
/// whitespace-separated with a stray tab, e.g. `1.0   2.0\t3.0`).
fn tab_fields_hold_spaces(raw: &str) -> bool {
    raw.split('\t').any(|seg| {
        let mut in_q = false;
        seg.trim().chars().any(|c| {
            if c == '"' {
                in_q = !in_q;
            }
            !in_q && c == ' '
        })
    })
}

/// Splits a line into fields on `sep` (or on runs of whitespace when `None`), honouring
/// double quotes. Empty fields are kept for explicit separators (a blanked sensel).
pub fn split_fields(raw: &str, sep: Option<char>) -> Vec<Field> {
    let mut out = Vec::new();
    let chars: Vec<char> = raw.chars().collect();
    let mut i = 0;
    loop {
        // skip leading spaces of the field
        while i < chars.len() && (chars[i] == ' ' || (sep != Some('\t') && chars[i] == '\t')) {
            i += 1;
        }
        if sep.is_none() && i >= chars.len() {
            break;
        }
        let column = i + 1;
        let mut text = String::new();
        let mut quoted = false;
        if i < chars.len() && chars[i] == '"' {
            quoted = true;
            i += 1;
            while i < chars.len() {
                if chars[i] == '"' {
                    if i + 1 < chars.len() && chars[i + 1] == '"' {
                        text.push('"');
                        i += 2;
                        continue;
                    }
                    i += 1;
                    break;
                }
                text.push(chars[i]);
                i += 1;
            }
            // anything after the closing quote up to the separator is kept (rare, lenient)
            while i < chars.len() && !is_sep(chars[i], sep) {
                text.push(chars[i]);
                i += 1;
            }
        } else {
            while i < chars.len() && !is_sep(chars[i], sep) {
                text.push(chars[i]);
                i += 1;
            }
        }
        out.push(Field {
            text: text.trim().to_string(),
            quoted,
            column,
        });
        if i >= chars.len() {
            break;
        }
        i += 1; // the separator
        if sep.is_some() && i >= chars.len() {
            // a trailing separator ends an empty last field (a blank cell, or a trailing comma)
            out.push(Field {
                text: String::new(),
                quoted: false,
                column: i + 1,
            });
            break;
        }
    }
    out
}

fn is_sep(ch: char, sep: Option<char>) -> bool {
    match sep {
        Some(s) => ch == s,
        None => ch.is_whitespace(),
    }
}

/// A cell value: a number, or blank (masked sensel: empty field, `-`, `B`, `NaN`).
pub fn parse_cell(f: &Field, sep: Option<char>, line: usize) -> Result<Option<f64>, ReadError> {
    let t = f.text.as_str();
    if t.is_empty() || t == "-" || t.eq_ignore_ascii_case("b") || t.eq_ignore_ascii_case("nan") {
        return Ok(None);
    }
    parse_number(f, sep, line).map(Some)
}

/// A number, accepting a decimal comma when the field was quoted or the separator is not a
/// comma. Errors carry line and column.
pub fn parse_number(f: &Field, sep: Option<char>, line: usize) -> Result<f64, ReadError> {
    let t = f.text.trim();
    let decimal_comma_allowed = f.quoted || sep != Some(',');
    let candidate = if decimal_comma_allowed && t.matches(',').count() == 1 && !t.contains('.') {
        t.replace(',', ".")
    } else {
        t.to_string()
    };
    match candidate.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(ReadError::at(
            line,
            f.column,
            format!("expected a number, found '{t}'"),
        )),
    }
}

/// A header label normalised for matching: lower case, without a trailing colon, inner
/// whitespace collapsed, and any parenthesised unit removed (`"Average Pressure (N/cm2):"`
/// → `"average pressure"`). The unit, if any, is returned beside it.
pub fn normalise_label(label: &str) -> (String, Option<String>) {
    let l = label.trim().trim_end_matches(':').trim();
    let (name, unit) = match (l.find('('), l.rfind(')')) {
        (Some(a), Some(b)) if b > a => (
            format!("{}{}", &l[..a], &l[b + 1..]),
            Some(l[a + 1..b].trim().to_string()),
        ),
        _ => (l.to_string(), None),
    };
    let name = name
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .to_ascii_lowercase();
    (name.trim_end_matches(':').trim().to_string(), unit)
}

/// Splits a header line into (label, values): `Label: v1 v2`, `Label,v1,v2`, `LABEL v1`.
/// The label is the text before the first colon when that text holds a letter and no digit-only
/// form; otherwise the first field.
pub fn key_values(line: &Line) -> (String, Vec<Field>) {
    let raw = line.raw.trim_start_matches('\u{feff}');
    if let Some(pos) = label_colon(raw) {
        let rest = &raw[pos + 1..];
        let sep = match detect_separator(rest) {
            // `Label: 0,23` — one number with a decimal comma, not two values
            Some(',') if is_decimal_comma_number(rest.trim()) => None,
            s => s,
        };
        let offset = raw[..pos + 1].chars().count();
        let mut vals = split_fields(rest, sep);
        vals.retain(|f| !f.text.is_empty());
        for v in &mut vals {
            v.column += offset;
        }
        let label = raw[..pos].trim().trim_matches('"').to_string();
        return (label, vals);
    }
    let mut fields = line.fields.clone();
    if fields.is_empty() {
        return (String::new(), Vec::new());
    }
    let first = fields.remove(0);
    fields.retain(|f| !f.text.is_empty());
    (first.text, fields)
}

/// `-12,5`: digits, one comma, digits.
fn is_decimal_comma_number(s: &str) -> bool {
    let s = s.strip_prefix('-').unwrap_or(s);
    match s.split_once(',') {
        Some((a, b)) => {
            !a.is_empty()
                && !b.is_empty()
                && a.chars().all(|c| c.is_ascii_digit())
                && b.chars().all(|c| c.is_ascii_digit())
        }
        None => false,
    }
}

/// Byte index of the colon that ends a label (`Rows:`), ignoring colons inside quotes
/// and times such as `10:07:15` (a label must start with a letter).
fn label_colon(raw: &str) -> Option<usize> {
    let trimmed = raw.trim_start();
    if !trimmed
        .chars()
        .next()
        .is_some_and(|c| c.is_alphabetic() || c == '"')
    {
        return None;
    }
    let mut in_q = false;
    for (i, ch) in raw.char_indices() {
        match ch {
            '"' => in_q = !in_q,
            ':' if !in_q => return Some(i),
            ',' | ';' | '\t' if !in_q => return None,
            _ => {}
        }
    }
    None
}

/// Whether a line is an end-of-data marker (`END`, `End of file`, `EOF`, `@@`, `***END***`).
pub fn is_end_marker(raw: &str) -> bool {
    let t: String = raw
        .trim()
        .trim_matches(|c| matches!(c, '*' | '-' | '=' | '#' | ' ' | ','))
        .to_ascii_lowercase();
    matches!(
        t.as_str(),
        "end" | "end of file" | "eof" | "@@" | "end of data" | "end_of_file"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoted_decimal_commas_and_separators() {
        let l = &lines("\u{feff}\"0,13\",1.5,,\"a \"\"b\"\"\"\r\n")[0];
        assert_eq!(l.sep, Some(','));
        let t: Vec<&str> = l.fields.iter().map(|f| f.text.as_str()).collect();
        assert_eq!(t, ["0,13", "1.5", "", "a \"b\""]);
        assert_eq!(lines("1,2,")[0].fields.len(), 3);
        assert_eq!(parse_number(&l.fields[0], l.sep, 1).unwrap(), 0.13);
        let l = &lines("0,5;1,25;2")[0];
        assert_eq!(l.sep, Some(';'));
        assert_eq!(parse_number(&l.fields[1], l.sep, 1).unwrap(), 1.25);
        let l = &lines("  1.0   2.0\t3.0 ")[0];
        assert_eq!(l.fields.len(), 3);
    }

    #[test]
    fn labels_with_and_without_colons() {
        let ls =
            lines("Average Pressure (N/cm2): \"0,23\"\nROWS 36\nRows,36\nTime: \"10:07:15.110\"\n");
        let (k, v) = key_values(&ls[0]);
        assert_eq!(
            normalise_label(&k),
            ("average pressure".into(), Some("N/cm2".into()))
        );
        assert_eq!(v[0].text, "0,23");
        assert!(v[0].quoted);
        for l in &ls[1..3] {
            let (k, v) = key_values(l);
            assert_eq!(normalise_label(&k).0, "rows");
            assert_eq!(v[0].text, "36");
        }
        let (k, v) = key_values(&ls[3]);
        assert_eq!(k, "Time");
        assert_eq!(v[0].text, "10:07:15.110");
    }

    #[test]
    fn error_points_at_line_and_column() {
        let l = &lines("1,2,x3")[0];
        let e = parse_number(&l.fields[2], l.sep, 7).unwrap_err();
        assert_eq!((e.line, e.column), (7, 5));
    }
}
