//! Reading the joint positions of a batch: CSV (header `rho1,rho2,rho3`, optional `id`, `g` and
//! `h` columns) or JSON lines (`{"rho": [..]}` or `{"rho1": .., "rho2": .., "rho3": ..}`,
//! optional `"id"`, `"g"`, `"h"`). A row's g and h (the robot's design) default to the batch's
//! `--g/--h`; one batch may mix designs.
//!
//! A file that cannot be read, is empty, or has a bad CSV header is a usage error for the whole
//! batch. A bad *row* is not: it becomes a [`BatchPoint`] whose `rho` is `Err(message)`, so the
//! batch goes on and the summary names the row. Blank lines are skipped and not counted: the row
//! index is the 0-based index among the non-blank data lines (the CSV header excluded).

use crate::robot::{parse_positive_rational, Design};
use rug::Rational;
use std::path::Path;

/// One joint position of the input, or why its line could not be read.
#[derive(Clone, Debug)]
pub struct BatchPoint {
    /// 0-based index among the data rows; the key of every output file.
    pub row: usize,
    /// 1-based line number in the input file (for error messages).
    pub line: usize,
    pub id: Option<String>,
    /// The three lengths as written (for the summary), empty where unreadable.
    pub rho_text: [String; 3],
    /// The exact lengths, or the per-row error (a bad g or h of the row included).
    pub rho: Result<[Rational; 3], String>,
    /// The row's design when it gives g or h (the other one defaults to 1); `None`: the batch's.
    pub design: Option<Design>,
}

/// A row's design from its g and h texts (empty or absent: not given). `Ok(None)` when neither.
fn parse_row_design(g: Option<&str>, h: Option<&str>) -> Result<Option<Design>, String> {
    let g = g.map(str::trim).filter(|s| !s.is_empty());
    let h = h.map(str::trim).filter(|s| !s.is_empty());
    if g.is_none() && h.is_none() {
        return Ok(None);
    }
    let read = |name: &str, t: Option<&str>| parse_positive_rational(t.unwrap_or("1")).map_err(|e| format!("{name}: {e}"));
    Design::new(read("g", g)?, read("h", h)?).map(Some)
}

/// The input format, from the file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputFormat {
    Csv,
    Jsonl,
}

impl InputFormat {
    pub fn from_path(path: &Path) -> Result<InputFormat, String> {
        match path.extension().and_then(|e| e.to_str()).map(|e| e.to_ascii_lowercase()).as_deref() {
            Some("csv") => Ok(InputFormat::Csv),
            Some("jsonl") | Some("ndjson") => Ok(InputFormat::Jsonl),
            _ => Err(format!("{}: the input must end in .csv or .jsonl", path.display())),
        }
    }
}

/// Reads all points of `path`. `Err` only for whole-file problems (unreadable, empty, bad header).
pub fn read_points(path: &Path) -> Result<Vec<BatchPoint>, String> {
    let format = InputFormat::from_path(path)?;
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let points = match format {
        InputFormat::Csv => parse_csv(&text).map_err(|e| format!("{}: {e}", path.display()))?,
        InputFormat::Jsonl => parse_jsonl(&text),
    };
    if points.is_empty() {
        return Err(format!("{}: no joint positions in the input (empty file)", path.display()));
    }
    Ok(points)
}

fn parse_rho(texts: [&str; 3]) -> Result<[Rational; 3], String> {
    let mut out: [Rational; 3] = Default::default();
    for (i, t) in texts.iter().enumerate() {
        out[i] = parse_positive_rational(t).map_err(|e| format!("rho{}: {e}", i + 1))?;
    }
    Ok(out)
}

/// CSV without quoting: fields are separated by commas and trimmed.
pub fn parse_csv(text: &str) -> Result<Vec<BatchPoint>, String> {
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let Some((_, header)) = lines.next() else { return Ok(Vec::new()) };
    let names: Vec<String> = header.split(',').map(|s| s.trim().trim_start_matches('\u{feff}').to_ascii_lowercase()).collect();
    let col = |n: &str| names.iter().position(|c| c == n);
    let (Some(c1), Some(c2), Some(c3)) = (col("rho1"), col("rho2"), col("rho3")) else {
        return Err(format!("the first line must be a header with columns rho1,rho2,rho3 (and optionally id, g, h), got {header:?}"));
    };
    if let Some(bad) = names.iter().find(|n| !matches!(n.as_str(), "rho1" | "rho2" | "rho3" | "id" | "g" | "h")) {
        return Err(format!("unknown column {bad:?} in the header (allowed: id, rho1, rho2, rho3, g, h)"));
    }
    if names.len() != {
        let mut u = names.clone();
        u.sort();
        u.dedup();
        u.len()
    } {
        return Err("a column is repeated in the header".into());
    }
    let cid = col("id");
    let (cg, ch) = (col("g"), col("h"));
    let mut out = Vec::new();
    for (row, (i, l)) in lines.enumerate() {
        let fields: Vec<&str> = l.split(',').map(str::trim).collect();
        let get = |c: usize| fields.get(c).copied().unwrap_or("");
        let id = cid.map(|c| get(c).to_string()).filter(|s| !s.is_empty());
        let rho_text = [get(c1).to_string(), get(c2).to_string(), get(c3).to_string()];
        let design = parse_row_design(cg.map(get), ch.map(get));
        let rho = if fields.len() != names.len() {
            Err(format!("line {}: {} fields, the header has {}", i + 1, fields.len(), names.len()))
        } else {
            parse_rho([get(c1), get(c2), get(c3)]).map_err(|e| format!("line {}: {e}", i + 1))
        };
        let (rho, design) = with_design(rho, design, i + 1);
        out.push(BatchPoint { row, line: i + 1, id, rho_text, rho, design });
    }
    Ok(out)
}

/// A JSON value that stands for a length: a number (its shortest decimal form, read exactly) or a
/// string in the syntax of `parse_positive_rational`.
fn length_text(v: &serde_json::Value) -> Option<String> {
    match v {
        serde_json::Value::Number(n) => Some(n.to_string()),
        serde_json::Value::String(s) => Some(s.clone()),
        _ => None,
    }
}

/// A bad design makes the row an error row (its lengths are not solved for a design it did not ask).
fn with_design(rho: Result<[Rational; 3], String>, design: Result<Option<Design>, String>, line: usize) -> (Result<[Rational; 3], String>, Option<Design>) {
    match design {
        Ok(d) => (rho, d),
        Err(e) => (Err(format!("line {line}: {e}")), None),
    }
}

type JsonRow = (Option<String>, [String; 3], Result<[Rational; 3], String>, Result<Option<Design>, String>);

fn parse_json_line(l: &str) -> JsonRow {
    let (id, text, rho) = parse_json_rho(l);
    let v: Option<serde_json::Value> = serde_json::from_str(l).ok();
    let field = |k: &str| v.as_ref().and_then(|v| v.get(k)).map(|x| length_text(x).ok_or(format!("{k} is not a number/string")));
    let design = match (field("g").transpose(), field("h").transpose()) {
        (Ok(g), Ok(h)) => parse_row_design(g.as_deref(), h.as_deref()),
        (Err(e), _) | (_, Err(e)) => Err(e),
    };
    (id, text, rho, design)
}

fn parse_json_rho(l: &str) -> (Option<String>, [String; 3], Result<[Rational; 3], String>) {
    let empty = || [String::new(), String::new(), String::new()];
    let v: serde_json::Value = match serde_json::from_str(l) {
        Ok(v) => v,
        Err(e) => return (None, empty(), Err(format!("not JSON: {e}"))),
    };
    let Some(obj) = v.as_object() else { return (None, empty(), Err("not a JSON object".into())) };
    let id = obj.get("id").map(|i| match i {
        serde_json::Value::String(s) => s.clone(),
        other => other.to_string(),
    });
    let vals: Vec<Option<String>> = if let Some(r) = obj.get("rho") {
        match r.as_array() {
            Some(a) if a.len() == 3 => a.iter().map(length_text).collect(),
            _ => return (id, empty(), Err("\"rho\" must be an array of three lengths".into())),
        }
    } else {
        ["rho1", "rho2", "rho3"].iter().map(|k| obj.get(*k).and_then(length_text)).collect()
    };
    let text: [String; 3] = std::array::from_fn(|i| vals[i].clone().unwrap_or_default());
    if let Some(i) = vals.iter().position(Option::is_none) {
        return (id, text, Err(format!("rho{} is missing or not a number/string (use {{\"rho\": [a, b, c]}} or rho1, rho2, rho3)", i + 1)));
    }
    let rho = parse_rho([&text[0], &text[1], &text[2]]);
    (id, text, rho)
}

pub fn parse_jsonl(text: &str) -> Vec<BatchPoint> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .enumerate()
        .map(|(row, (i, l))| {
            let (id, rho_text, rho, design) = parse_json_line(l);
            let (rho, design) = with_design(rho.map_err(|e| format!("line {}: {e}", i + 1)), design, i + 1);
            BatchPoint { row, line: i + 1, id, rho_text, rho, design }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_with_and_without_id() {
        let p = parse_csv("rho1,rho2,rho3\n3.9,3.24,81/25\n\n1,2\n").unwrap();
        assert_eq!(p.len(), 2);
        assert_eq!(p[0].rho.as_ref().unwrap()[2], Rational::from((81, 25)));
        assert!(p[1].rho.as_ref().unwrap_err().contains("line 4"));
        let p = parse_csv("id, rho3 ,rho1,rho2\na,3,1,2\n").unwrap();
        assert_eq!(p[0].id.as_deref(), Some("a"));
        assert_eq!(p[0].rho.as_ref().unwrap()[0], Rational::from(1));
        assert_eq!(p[0].rho.as_ref().unwrap()[2], Rational::from(3));
        assert!(parse_csv("3,3,3\n").is_err());
        assert!(parse_csv("rho1,rho2,rho3,zz\n").is_err());
        assert!(parse_csv("rho1,rho2,rho3\n-1,2,3\n").unwrap()[0].rho.is_err());
        assert!(parse_csv("rho1,rho2,rho3\nnan,2,3\n").unwrap()[0].rho.is_err());
    }

    #[test]
    fn jsonl_forms() {
        let p = parse_jsonl("{\"rho\":[3.9,\"3.24\",3.24]}\n{\"rho1\":1,\"rho2\":2,\"rho3\":3,\"id\":7}\n[1]\n{\"rho\":[1,2]}\n");
        assert_eq!(p.len(), 4);
        assert_eq!(p[0].rho.as_ref().unwrap()[0], Rational::from((39, 10)));
        assert_eq!(p[1].id.as_deref(), Some("7"));
        assert!(p[2].rho.is_err() && p[3].rho.is_err());
    }
}
