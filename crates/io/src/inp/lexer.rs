//! Lexer: `.inp` text → [`Card`]s.
//!
//! Rules (Abaqus Keywords Reference, "Input syntax rules"): a line starting with `**` is a
//! comment; a line starting with `*` is a keyword line, `*KEYWORD, PARAM, PARAM=value, …`,
//! continued on the next line when it ends with a comma; every other non-blank line is a
//! data line of comma-separated fields belonging to the last keyword. Keywords and
//! parameter names are case-insensitive (stored upper case, inner blanks collapsed).
//! `*INCLUDE, INPUT=path` is expanded here, in place, with the path relative to the
//! including file, so that included files may hold whole cards or only data lines.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::InpError;
use super::card::{Card, DataLine, Param, Pos};

/// Maximum `*INCLUDE` nesting (guards against a file including itself).
const MAX_INCLUDE_DEPTH: usize = 16;

/// Where `*INCLUDE` files come from.
pub enum Includes {
    /// Read them from disk, relative to the including file.
    Files,
    /// Refuse them (text read from memory has no directory).
    Refuse,
}

/// Splits `text` (the contents of `file`) into cards, expanding includes.
pub fn lex(text: &str, file: &Path, includes: &Includes) -> Result<Vec<Card>, InpError> {
    let mut cards = Vec::new();
    lex_into(text, file, includes, 0, &mut cards)?;
    Ok(cards)
}

fn lex_into(
    text: &str,
    file: &Path,
    includes: &Includes,
    depth: usize,
    cards: &mut Vec<Card>,
) -> Result<(), InpError> {
    let file: Arc<Path> = Arc::from(file);
    let mut lines = text.lines().enumerate().peekable();
    while let Some((i, raw)) = lines.next() {
        let pos = Pos {
            file: file.clone(),
            line: i + 1,
        };
        let line = raw.trim();
        if line.is_empty() || line.starts_with("**") {
            continue;
        }
        if let Some(rest) = line.strip_prefix('*') {
            let mut kw_line = rest.to_string();
            while kw_line.trim_end().ends_with(',') {
                match lines.peek() {
                    Some((_, next)) if !next.trim().starts_with('*') => {
                        kw_line.push_str(next.trim());
                        lines.next();
                    }
                    _ => break,
                }
            }
            let card = keyword_card(&kw_line, pos)?;
            if card.keyword == "INCLUDE" {
                include(&card, includes, depth, cards)?;
            } else {
                cards.push(card);
            }
        } else {
            let data = DataLine {
                fields: split_fields(line),
                raw: line.to_string(),
                continued: line.ends_with(','),
                pos: pos.clone(),
            };
            match cards.last_mut() {
                Some(c) => c.data.push(data),
                None => {
                    return Err(InpError::at(
                        &pos,
                        "",
                        "data line before the first keyword (keyword lines start with '*')",
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Splits a data line at commas; a trailing comma does not make an extra empty field.
fn split_fields(line: &str) -> Vec<String> {
    let body = line.strip_suffix(',').unwrap_or(line);
    body.split(',').map(|f| f.trim().to_string()).collect()
}

/// Collapses runs of blanks and upper-cases a keyword or parameter name.
fn canonical(s: &str) -> String {
    s.split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .to_ascii_uppercase()
}

fn keyword_card(kw_line: &str, pos: Pos) -> Result<Card, InpError> {
    let mut parts = kw_line.split(',');
    let keyword = canonical(parts.next().unwrap_or(""));
    if keyword.is_empty() {
        return Err(InpError::at(&pos, "", "empty keyword after '*'"));
    }
    let mut params = Vec::new();
    for p in parts {
        if p.trim().is_empty() {
            continue;
        }
        let (key, value) = match p.split_once('=') {
            Some((k, v)) => (canonical(k), Some(v.trim().to_string())),
            None => (canonical(p), None),
        };
        if key.is_empty() {
            return Err(InpError::at(
                &pos,
                &keyword,
                format!("parameter without a name: '{}'", p.trim()),
            ));
        }
        params.push(Param { key, value });
    }
    Ok(Card {
        keyword,
        params,
        data: Vec::new(),
        pos,
    })
}

fn include(
    card: &Card,
    includes: &Includes,
    depth: usize,
    cards: &mut Vec<Card>,
) -> Result<(), InpError> {
    card.allow_params(&["INPUT"])?;
    card.no_data()?;
    let input = card
        .value("INPUT")?
        .ok_or_else(|| card.err("missing required parameter INPUT="))?;
    if matches!(includes, Includes::Refuse) {
        return Err(card.err("*INCLUDE is not available when reading text from memory"));
    }
    if depth >= MAX_INCLUDE_DEPTH {
        return Err(card.err(format!(
            "includes nested deeper than {MAX_INCLUDE_DEPTH} (a file including itself?)"
        )));
    }
    let path: PathBuf = card
        .pos
        .file
        .parent()
        .map_or_else(|| PathBuf::from(input), |d| d.join(input));
    let text = read_text(&path).map_err(|e| card.err(format!("{}: {e}", path.display())))?;
    lex_into(&text, &path, includes, depth + 1, cards)
}

/// Reads a file as UTF-8 text; a non-UTF-8 byte is reported with its line number.
pub fn read_text(path: &Path) -> Result<String, String> {
    let bytes = std::fs::read(path).map_err(|e| e.to_string())?;
    String::from_utf8(bytes).map_err(|e| {
        let upto = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = upto.iter().filter(|&&b| b == b'\n').count() + 1;
        format!("line {line}: not valid UTF-8 text")
    })
}
