//! The properties the fuzz targets check, in one file so that the cargo-fuzz targets
//! (`fuzz/fuzz_targets/*.rs`) and the proptest runs in CI (`tests/verify/fuzz_props.rs`)
//! exercise exactly the same code. Each function panics when its
//! property fails and returns normally otherwise; it must never panic inside rps3 itself.
#![allow(dead_code)]

use rps3::interval::{eval_natural, F64I, Interval};
use rps3::poly::{parse_poly, MPoly};
use rug::Rational;

/// Any bytes: if they are JSON, the checker answers Ok or Err, never panics.
pub fn verify_certificate_bytes(data: &[u8]) {
    if data.len() > 1 << 20 {
        return;
    }
    // the same strict reader `rps3 verify FILE` uses (duplicate keys, limits), then the checker
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(v) = rps3::verify::input::parse_strict(text) {
            let _ = rps3::verify::verify_value(&v);
        }
    }
}

pub const POLY_NAMES: [&str; 3] = ["x", "y", "z"];

/// Any text: parse_poly never panics; what it accepts prints to text that parses back to the
/// same polynomial.
pub fn poly_roundtrip(text: &str) {
    if text.len() > 4096 {
        return;
    }
    if let Ok(p) = parse_poly(text, &POLY_NAMES) {
        let printed = p.to_string_with(&POLY_NAMES);
        let back = parse_poly(&printed, &POLY_NAMES)
            .unwrap_or_else(|e| panic!("printed form {printed:?} of {text:?} does not parse: {e}"));
        assert_eq!(back, p, "round trip changed {text:?} (printed {printed:?})");
    }
}

/// Like [`poly_roundtrip`], but skips texts with a power of a bracket above 40: the parser
/// expands `(a + b + c)^672` before it looks further (known defect, see
/// tests/verify/fuzz_props.rs::short_power_of_a_sum_is_bounded), which would stop the fuzzer
/// at that one slow input instead of letting it look for others.
pub fn poly_roundtrip_skipping_big_powers(text: &str) {
    let b = text.as_bytes();
    for (i, _) in text.match_indices('^') {
        let before = b[..i].iter().rev().find(|c| !c.is_ascii_whitespace());
        if before == Some(&b')') {
            let digits: String = text[i + 1..].trim_start().chars().take_while(|c| c.is_ascii_digit()).collect();
            if digits.len() > 2 || digits.parse::<u32>().map_or(false, |k| k > 40) {
                return;
            }
        }
    }
    poly_roundtrip(text)
}

/// Any text: the positive-number parser and the CLI's rho parser never panic; what they accept
/// is positive and reads back from its exact printed form.
pub fn rho_parse(text: &str) {
    if text.len() > 4096 {
        return;
    }
    if let Ok(r) = rps3::robot::parse_positive_rational(text) {
        assert!(r > 0, "accepted non-positive {text:?} as {r}");
        let again = rps3::robot::parse_positive_rational(&r.to_string())
            .unwrap_or_else(|e| panic!("{text:?} read as {r}, whose printed form is rejected: {e}"));
        assert_eq!(again, r);
    }
    if let Ok(rho) = rps3::cli::solve::parse_rho(text) {
        let parts: Vec<&str> = text.split(',').collect();
        assert_eq!(parts.len(), 3, "parse_rho accepted {text:?} with {} parts", parts.len());
        for (p, r) in parts.iter().zip(rho.iter()) {
            assert!(*r > 0);
            assert_eq!(rps3::robot::parse_positive_rational(p).ok().as_ref(), Some(r), "{text:?}");
        }
    }
}

/// Reads bytes as a little program: a polynomial in 3 variables with at most 6 terms, small
/// exponents and small rational coefficients, a box with rational endpoints, and sample points.
struct Bytes<'a>(&'a [u8], usize);
impl Bytes<'_> {
    fn next(&mut self) -> u8 {
        let b = self.0.get(self.1).copied().unwrap_or(0);
        self.1 += 1;
        b
    }
    fn small_rational(&mut self) -> Rational {
        let n = self.next() as i8 as i32;
        let d = (self.next() % 16) as i32 + 1;
        let shift = self.next() % 8; // spread magnitudes a little: n/d * 2^(shift-4)
        let r = Rational::from((n, d));
        if shift >= 4 {
            r * Rational::from(1u32 << (shift - 4))
        } else {
            r / Rational::from(1u32 << (4 - shift))
        }
    }
}

/// Builds the polynomial and the box from bytes; public for the regression tests.
pub fn poly_and_box(data: &[u8]) -> (MPoly, Vec<(Rational, Rational)>, Bytes2) {
    let mut b = Bytes(data, 0);
    let nterms = (b.next() % 6) as usize + 1;
    let mut terms = Vec::new();
    for _ in 0..nterms {
        let e = vec![(b.next() % 6) as u32, (b.next() % 5) as u32, (b.next() % 4) as u32];
        terms.push((e, b.small_rational()));
    }
    let p = MPoly::from_terms(3, terms);
    let mut bx = Vec::new();
    for _ in 0..3 {
        let a = b.small_rational();
        let c = b.small_rational();
        if a <= c {
            bx.push((a, c));
        } else {
            bx.push((c, a));
        }
    }
    (p, bx, Bytes2 { rest: data.get(b.1.min(data.len())..).unwrap_or(&[]).to_vec() })
}

/// The bytes left for choosing sample points.
pub struct Bytes2 {
    pub rest: Vec<u8>,
}

/// The F64I natural extension over a box holds the exact value of the polynomial at rational
/// points of the box (corners, the midpoint and points chosen by the remaining bytes).
pub fn interval_kernel(data: &[u8]) {
    let (p, bx, rest) = poly_and_box(data);
    let ibox: Vec<F64I> = bx.iter().map(|(lo, hi)| F64I::from_rational_bounds(lo, hi, &())).collect();
    let enc = eval_natural::<F64I>(&p, &ibox, &());
    let mut points: Vec<Vec<Rational>> = Vec::new();
    points.push(bx.iter().map(|(lo, _)| lo.clone()).collect());
    points.push(bx.iter().map(|(_, hi)| hi.clone()).collect());
    points.push(bx.iter().map(|(lo, hi)| Rational::from(lo + hi) / 2u32).collect());
    for chunk in rest.rest.chunks(3).take(8) {
        let pt = bx
            .iter()
            .enumerate()
            .map(|(i, (lo, hi))| {
                let t = Rational::from((*chunk.get(i).unwrap_or(&0) as u32, 255u32));
                Rational::from(lo + Rational::from(hi - lo) * t)
            })
            .collect();
        points.push(pt);
    }
    for pt in &points {
        let exact = p.eval(pt);
        assert!(
            enc.contains_rational(&exact),
            "natural extension {enc:?} of {} over {bx:?} misses p({pt:?}) = {exact}",
            p.to_string_with(&POLY_NAMES)
        );
    }
}

/// The certificate kinds with their own fuzz target: the checker of that kind is called on any
/// JSON (the schema string need not match), so the fuzzer explores one kind's reader and proof
/// steps from that kind's seeds instead of the dispatch.
#[derive(Clone, Copy, Debug)]
pub enum Kind {
    Dkp,
    Reach,
    Dv,
    Slice,
    Cad3,
    Path,
    Wall,
    Aspects,
    AspectWalls,
    WorkspaceSlice,
    CuspTubes,
}

/// Any bytes: if they are JSON, the checker of `kind` answers Ok or Err, never panics; and an
/// accepted certificate is accepted by the dispatching `verify_value` with the same summary
/// (the kind's checker accepts nothing that `rps3 verify` would refuse).
pub fn verify_kind_bytes(kind: Kind, data: &[u8]) {
    if data.len() > 1 << 20 {
        return;
    }
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(v) = rps3::verify::input::parse_strict(text) else { return };
    use rps3::verify::*;
    let r = match kind {
        Kind::Dkp => verify_dkp(&v),
        Kind::Reach => range::verify(&v),
        Kind::Dv => dv::verify(&v),
        Kind::Slice => slice::verify(&v),
        Kind::Cad3 => cad3::verify(&v),
        Kind::Path => path::verify(&v),
        Kind::Wall => path::verify_separation(&v),
        Kind::Aspects => aspects::verify(&v),
        Kind::AspectWalls => aspect_walls::verify(&v),
        Kind::WorkspaceSlice => workspace_slice::verify(&v),
        Kind::CuspTubes => cusp_tubes::verify(&v),
    };
    if let Ok(summary) = r {
        let again = verify_value(&v).unwrap_or_else(|e| panic!("{kind:?} checker accepted what verify_value refuses: {e}"));
        assert_eq!(without_time(&again), without_time(&summary), "{kind:?}: the same certificate, two summaries");
    }
}

/// A summary without a trailing "; 1.23 s" (the DV checker reports its time).
fn without_time(summary: &str) -> &str {
    match summary.rsplit_once("; ") {
        Some((head, tail)) if tail.strip_suffix(" s").is_some_and(|t| t.parse::<f64>().is_ok()) => head,
        _ => summary,
    }
}
