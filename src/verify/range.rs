//! Checker of schema `rps3/reach/1`: "no pose in this operation mode, because legs i and j
//! cannot both close" (written by `rps3 solve` for lengths beyond the search's range).
//!
//! Nothing is read on trust: the design and the lengths are read exactly, the two triangle sides
//! |A_i A_j|^2 and |b_i b_j|^2 are rebuilt from the geometry (`robot::reach`, from the vertices of
//! `robot::geometry`), and |rho_i - rho_j| > |A_i A_j| + |b_i b_j| is decided in exact rational
//! arithmetic. The argument (triangle inequality through the rigid platform, see
//! `robot::reach`) holds for every pose of both modes, so the only claim it can prove is
//! 0 real solutions = 0 poses; any other claim is refused.

use super::input::{read_om, MAX_DIGITS};
use super::VerifyError;
use crate::robot::reach::{legs_cannot_close, side_squares};
use crate::robot::{parse_positive_rational, Design};
use rug::Rational;
use serde_json::Value;

/// The schema this file checks.
pub const SCHEMA: &str = crate::cert::reach::REACH_SCHEMA;

fn malformed(m: impl Into<String>) -> VerifyError {
    VerifyError::Malformed(m.into())
}

/// A positive length written as a string in any exact form `rps3 solve` reads (`3.24`, `81/25`,
/// `1e300`): the producer writes huge lengths compactly to stay within the digit limit.
fn length(x: Option<&Value>, what: &str) -> Result<Rational, VerifyError> {
    let s = x.and_then(Value::as_str).ok_or_else(|| malformed(format!("{what} must be an exact positive number written as a string")))?;
    if s.len() > 2 * MAX_DIGITS + 2 {
        return Err(malformed(format!("{what}: a number above the limit of {MAX_DIGITS} digits")));
    }
    parse_positive_rational(s).map_err(|e| malformed(format!("{what}: {e}")))
}

fn leg_pair(v: &Value) -> Result<(usize, usize), VerifyError> {
    let bad = || malformed("legs must be two different leg numbers from 1 to 3, e.g. [1, 2]");
    let a = v.get("legs").and_then(Value::as_array).ok_or_else(bad)?;
    let n: Vec<u64> = a.iter().map(|x| x.as_u64().filter(|k| (1..=3).contains(k)).ok_or_else(bad)).collect::<Result<_, _>>()?;
    match n.as_slice() {
        [i, j] if i != j => Ok((*i as usize - 1, *j as usize - 1)),
        _ => Err(bad()),
    }
}

/// Checks a reach certificate; Ok carries a one-line summary.
pub fn verify(v: &Value) -> Result<String, VerifyError> {
    v.as_object().ok_or_else(|| malformed("a reach certificate is a JSON object"))?;
    if v.get("schema").and_then(Value::as_str) != Some(SCHEMA) {
        return Err(malformed(format!("schema must be {SCHEMA:?}")));
    }
    // The shape (every field, no unknown one) is the typed certificate's (`cert::reach`).
    super::input::typed::<crate::cert::reach::ReachCertificate>(v, "reach certificate")?;
    let design = Design::new(length(v.get("g"), "g")?, length(v.get("h"), "h")?).map_err(VerifyError::Malformed)?;
    let r = v.get("rho").and_then(Value::as_array).filter(|a| a.len() == 3).ok_or_else(|| malformed("rho must be a list of three lengths"))?;
    let rho = [length(r.first(), "rho1")?, length(r.get(1), "rho2")?, length(r.get(2), "rho3")?];
    let om = read_om(v, "om")?;
    let (i, j) = leg_pair(v)?;
    let claim = v.get("claim").and_then(Value::as_object).ok_or_else(|| malformed("missing object \"claim\""))?;
    let count = |k: &str| claim.get(k).and_then(Value::as_u64).ok_or_else(|| malformed(format!("claim.{k} must be a non-negative integer")));
    let (real, poses) = (count("real_solutions")?, count("poses")?);
    if real != 0 || poses != 0 {
        return Err(VerifyError::Invalid(format!(
            "the claim ({real} real solutions, {poses} poses) is not what the argument proves (no pose: 0 and 0)"
        )));
    }
    if !legs_cannot_close(&design, &rho, i, j) {
        return Err(VerifyError::Invalid(format!(
            "|rho{} - rho{}| > |A{}A{}| + |b{}b{}| does not hold, so legs {} and {} can both close",
            i + 1, j + 1, i + 1, j + 1, i + 1, j + 1, i + 1, j + 1
        )));
    }
    let (da2, db2) = side_squares(&design, i, j).ok_or_else(|| VerifyError::Invalid("the triangle sides are not rational".into()))?;
    Ok(format!(
        "DKP OM{} at rho = ({}, {}, {}): no pose (0 real solutions): |rho{} - rho{}| > sqrt({da2}) + sqrt({db2}) = |A{}A{}| + |b{}b{}|, checked exactly ({})",
        om.number(),
        r[0].as_str().unwrap_or(""),
        r[1].as_str().unwrap_or(""),
        r[2].as_str().unwrap_or(""),
        i + 1, j + 1, i + 1, j + 1, i + 1, j + 1,
        super::input::design_text(&design)
    ))
}
