//! What the checker accepts as input, before any mathematics: strict JSON and bounded sizes.
//!
//! Why by hand: serde_json keeps the *last* of two equal keys, so a file could show its reader one
//! claim and have another checked; no crate option refuses duplicates for `Value`, so the map
//! visitor below does. The limits make every file decided (accepted or refused) in bounded time
//! and memory: each is named in the error, and a refusal is `Malformed` (exit 2). The numbers are
//! a few times the largest the committed certificates use (docs/trust.md, "Limits").

use super::VerifyError;
use crate::robot::{Design, Om};
use rug::Rational;
use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Value};
use std::fmt;

/// Largest certificate file read (bytes). The largest committed certificate is far below it.
pub const MAX_FILE_BYTES: u64 = 64 << 20;
/// Longest certificate text once a gzip file is decompressed (bytes): 3D decompositions of
/// other designs reach 157 MB of JSON (OM2, h/g = 3; about 2 GB of memory while checked).
pub const MAX_TEXT_BYTES: u64 = 256 << 20;
/// Longest run of decimal digits in any string of a certificate (numbers, polynomial
/// coefficients, tree tokens). The committed certificates use at most 107 (a DV coefficient).
pub const MAX_DIGITS: usize = 400;
/// Longest digit run in a DKP solution box's `center` and `precond`: free data (any value is
/// sound, they only decide whether the Krawczyk test passes), which the high-precision stage
/// writes exactly from MPFR (up to 1,107 digits near the OM1 DV, tests/solve/highprec.rs). The
/// DKP checkers' exact-test budgets bound the work they cause.
pub const MAX_DIGITS_FREE: usize = 1_500;
/// Longest digit run in a coefficient of a 3D decomposition's `critical_basis` (the level-1
/// projection of OM1 has coefficients of ~5,000 bits, 1,505 digits); the cad/3 checker bounds
/// the degree and multiplies them back into the level-1 polynomials it recomputes.
pub const MAX_DIGITS_BASIS: usize = 6_000;
/// Largest number of bits of a coefficient (numerator plus denominator) in a parsed polynomial:
/// `1e1000` or `(x + 1e100)^50` written compactly still ends here. The committed DV
/// polynomials use about 360 bits; projections of slices about 500, those of the sample slices
/// of the OM1 3D decomposition up to ~4,100 (samples of larger height next to clustered
/// critical values).
pub const MAX_COEFF_BITS: u32 = 8192;
/// Largest number of terms of a parsed polynomial (the OM1 DV has 383, a slice projection 46).
pub const MAX_POLY_TERMS: usize = 20_000;
/// Largest degree of a parsed polynomial in any one variable.
pub const MAX_POLY_DEGREE: u32 = 256;

/// A JSON value whose objects have no repeated key.
struct StrictValue(Value);

impl<'de> de::Deserialize<'de> for StrictValue {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(StrictVisitor).map(StrictValue)
    }
}

struct StrictVisitor;

impl<'de> Visitor<'de> for StrictVisitor {
    type Value = Value;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, b: bool) -> Result<Value, E> {
        Ok(Value::Bool(b))
    }
    fn visit_i64<E>(self, n: i64) -> Result<Value, E> {
        Ok(Value::from(n))
    }
    fn visit_u64<E>(self, n: u64) -> Result<Value, E> {
        Ok(Value::from(n))
    }
    fn visit_f64<E>(self, x: f64) -> Result<Value, E> {
        Ok(serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number))
    }
    fn visit_str<E>(self, s: &str) -> Result<Value, E> {
        Ok(Value::String(s.to_owned()))
    }
    fn visit_string<E>(self, s: String) -> Result<Value, E> {
        Ok(Value::String(s))
    }
    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_none<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut out = Vec::new();
        while let Some(StrictValue(v)) = seq.next_element()? {
            out.push(v);
        }
        Ok(Value::Array(out))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut out = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            let StrictValue(v) = map.next_value()?;
            if out.contains_key(&key) {
                return Err(de::Error::custom(format!("duplicate key {key:?}")));
            }
            out.insert(key, v);
        }
        Ok(Value::Object(out))
    }
}

/// Parses certificate text as strict JSON (no repeated key in any object) within the limits.
pub fn parse_strict(text: &str) -> Result<Value, VerifyError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let StrictValue(v) = de::Deserialize::deserialize(&mut de).map_err(|e| VerifyError::Malformed(format!("not strict JSON: {e}")))?;
    de.end().map_err(|e| VerifyError::Malformed(format!("not strict JSON: {e}")))?;
    check_limits(&v)?;
    Ok(v)
}

/// Refuses a value with a run of more than [`MAX_DIGITS`] digits in any string or key.
pub fn check_limits(v: &Value) -> Result<(), VerifyError> {
    fn longest_digit_run(s: &str) -> usize {
        let (mut best, mut cur) = (0, 0);
        for b in s.bytes() {
            if b.is_ascii_digit() {
                cur += 1;
                best = best.max(cur);
            } else {
                cur = 0;
            }
        }
        best
    }
    // (value, limit): the free data of a DKP solution box may be longer (see MAX_DIGITS_FREE)
    let mut stack = vec![(v, MAX_DIGITS)];
    while let Some((x, limit)) = stack.pop() {
        match x {
            Value::String(s) => {
                let n = longest_digit_run(s);
                if n > limit {
                    return Err(VerifyError::Malformed(format!(
                        "a number of {n} digits: above the limit of {limit} digits per number"
                    )));
                }
            }
            Value::Array(a) => stack.extend(a.iter().map(|y| (y, limit))),
            Value::Object(m) => {
                for (k, x) in m {
                    if longest_digit_run(k) > MAX_DIGITS {
                        return Err(VerifyError::Malformed(format!("a key with more than {MAX_DIGITS} digits")));
                    }
                    let lim = match k.as_str() {
                        "center" | "precond" => MAX_DIGITS_FREE,
                        "critical_basis" | "level2" => MAX_DIGITS_BASIS,
                        // a 3D decomposition's sample slices at rho1 of larger height (OM1: up to
                        // 1,106 digits); the polynomial parser's bit limit still applies
                        "projection" | "slice_poly" => MAX_DIGITS_FREE,
                        _ => limit,
                    };
                    stack.push((x, lim));
                }
            }
            _ => {}
        }
    }
    Ok(())
}

/// Reads and strictly parses a certificate file (plain or gzip-compressed JSON), refusing files
/// above [`MAX_FILE_BYTES`] on disk or above [`MAX_TEXT_BYTES`] once decompressed.
pub fn read_certificate(path: &std::path::Path) -> Result<Value, VerifyError> {
    let mal = |m: String| VerifyError::Malformed(m);
    let meta = std::fs::metadata(path).map_err(|e| mal(format!("cannot read {}: {e}", path.display())))?;
    if meta.is_dir() {
        return Err(mal(format!("cannot read {}: it is a directory", path.display())));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(mal(format!("{}: {} bytes, above the limit of {MAX_FILE_BYTES} bytes per certificate", path.display(), meta.len())));
    }
    let bytes = std::fs::read(path).map_err(|e| mal(format!("cannot read {}: {e}", path.display())))?;
    let text = if bytes.starts_with(&[0x1f, 0x8b]) {
        // gzip (the large committed certificates): the limit holds for the decompressed text,
        // so a small file cannot expand without bound
        use std::io::Read;
        let mut out = Vec::new();
        flate2::read::GzDecoder::new(&bytes[..])
            .take(MAX_TEXT_BYTES + 1)
            .read_to_end(&mut out)
            .map_err(|e| mal(format!("{}: not a readable gzip file: {e}", path.display())))?;
        if out.len() as u64 > MAX_TEXT_BYTES {
            return Err(mal(format!("{}: more than {MAX_TEXT_BYTES} bytes once decompressed, above the limit per certificate", path.display())));
        }
        String::from_utf8(out).map_err(|_| mal(format!("{}: the decompressed text is not UTF-8", path.display())))?
    } else {
        String::from_utf8(bytes).map_err(|_| mal(format!("cannot read {}: not UTF-8 text", path.display())))?
    };
    parse_strict(&text).map_err(|e| match e {
        VerifyError::Malformed(m) => mal(format!("{}: {m}", path.display())),
        other => other,
    })
}

/// The operation mode in field `key`: exactly the integer 1 or 2 (no wrapping, no strings).
pub fn read_om(v: &Value, key: &str) -> Result<Om, VerifyError> {
    let x = v.get(key).ok_or_else(|| VerifyError::Malformed(format!("missing field {key:?}")))?;
    x.as_u64()
        .and_then(|n| if n <= 2 { Om::from_number(n as u8) } else { None })
        .ok_or_else(|| VerifyError::Malformed(format!("{key} must be the integer 1 or 2 (the operation mode), not {x}")))
}

/// An index or count in field `key`, at most `max` (refuses what does not fit, never wraps).
pub fn read_count(v: &Value, key: &str, max: u64) -> Result<usize, VerifyError> {
    let x = v.get(key).ok_or_else(|| VerifyError::Malformed(format!("missing field {key:?}")))?;
    match x.as_u64() {
        Some(n) if n <= max => Ok(n as usize),
        _ => Err(VerifyError::Malformed(format!("{key} must be an integer from 0 to {max}, not {x}"))),
    }
}

/// An exact rational written as a string ("3", "-7/2"), within [`MAX_DIGITS`].
pub fn parse_rational(s: &str, what: &str) -> Result<Rational, VerifyError> {
    if s.len() > 2 * MAX_DIGITS + 2 {
        return Err(VerifyError::Malformed(format!("{what}: a number above the limit of {MAX_DIGITS} digits")));
    }
    s.parse::<Rational>().map_err(|_| VerifyError::Malformed(format!("{what}: {s:?} is not an exact rational")))
}

/// The design (g, h) of a certificate: both fields present, exact positive rationals written as
/// strings. The checker rebuilds the model from it; it is never assumed to be g = h = 1.
pub fn read_design(v: &Value) -> Result<Design, VerifyError> {
    let one = |k: &str| -> Result<Rational, VerifyError> {
        let x = v.get(k).ok_or_else(|| VerifyError::Malformed(format!("missing field {k:?} (the design)")))?;
        let s = x.as_str().ok_or_else(|| VerifyError::Malformed(format!("{k} must be an exact rational written as a string")))?;
        parse_rational(s, k)
    };
    Design::new(one("g")?, one("h")?).map_err(VerifyError::Malformed)
}

/// "g = 1, h = 1": the design as a summary prints it.
pub fn design_text(d: &Design) -> String {
    format!("g = {}, h = {}", d.g, d.h)
}

/// Refuses a parsed polynomial above the limits on terms, degree and coefficient size.
pub fn check_poly_size(p: &crate::poly::MPoly, what: &str) -> Result<(), VerifyError> {
    if p.num_terms() > MAX_POLY_TERMS {
        return Err(VerifyError::Malformed(format!("{what}: {} terms, above the limit of {MAX_POLY_TERMS}", p.num_terms())));
    }
    for i in 0..p.nvars() {
        if p.degree_in(i).unwrap_or(0) > MAX_POLY_DEGREE {
            return Err(VerifyError::Malformed(format!("{what}: degree above the limit of {MAX_POLY_DEGREE} in one variable")));
        }
    }
    for (_, c) in p.terms() {
        let bits = c.numer().significant_bits() + c.denom().significant_bits();
        if bits > MAX_COEFF_BITS {
            return Err(VerifyError::Malformed(format!("{what}: a coefficient of {bits} bits, above the limit of {MAX_COEFF_BITS}")));
        }
    }
    Ok(())
}

/// Parses a polynomial of a certificate in the variables `names`, within the limits.
pub fn parse_poly_bounded(text: &str, names: &[&str], what: &str) -> Result<crate::poly::MPoly, VerifyError> {
    let p = crate::poly::parse_poly(text, names).map_err(|e| VerifyError::Malformed(format!("{what}: {e}")))?;
    check_poly_size(&p, what)?;
    Ok(p)
}

/// `v` read into the typed certificate `T` of `crate::cert` (whose structs deny unknown
/// fields): the shape of a file is checked by serde, and a mismatch is malformed (exit 2).
pub fn typed<T: serde::de::DeserializeOwned>(v: &Value, what: &str) -> Result<T, VerifyError> {
    T::deserialize(v).map_err(|e| VerifyError::Malformed(format!("{what}: {e}")))
}
